#pragma once
// Deterministic random numbers: the same seed gives the same sequence on every platform and
// compiler (the standard library's distributions do not promise that).

#include <cstdint>

namespace slopenav {

/// Mixes a 64-bit value into a well-distributed 64-bit hash (SplitMix64 finaliser).
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Hash of several integers, for stateless per-item decisions (e.g. "does this beam return?").
constexpr std::uint64_t hashOf(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  return mix64(a ^ mix64(b ^ mix64(c)));
}

/// Maps a hash to [0, 1).
constexpr double unitFromHash(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

/// xoshiro256** generator with Gaussian sampling. Copyable; a copy continues the same sequence.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// An independent generator for a named sub-stream (e.g. one per sensor), so adding a
  /// consumer never shifts another consumer's numbers.
  Rng fork(std::uint64_t stream) const;

  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t uniformIndex(std::uint64_t n);
  /// Standard normal.
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace slopenav
