#pragma once
// Order statistics for timings and metrics.

#include <array>
#include <cstdint>
#include <vector>

namespace slopenav {

/// The q-quantile (q in [0, 1]) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> values, double q);
inline double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }
double mean(const std::vector<double>& values);
double rms(const std::vector<double>& values);

/// Summary of a set of samples (e.g. per-call compute times in milliseconds).
struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
Summary summarize(const std::vector<double>& values);

/// The same summary of an unbounded stream of non-negative samples (compute times in
/// milliseconds) in fixed memory: count, mean, max and the last sample are exact; the median
/// and p99 come from log-spaced buckets, within kRelativeError of an exact order statistic for
/// samples in [kSmallest, kLargest] (smaller ones count as kSmallest, larger as kLargest).
class StreamingSummary {
 public:
  static constexpr double kSmallest = 1e-4;
  static constexpr double kLargest = 1e5;
  static constexpr double kRelativeError = 0.01;

  /// Non-finite or negative samples are not recorded, but counted in rejected().
  void add(double value);
  std::size_t count() const { return count_; }
  std::size_t rejected() const { return rejected_; }
  /// The latest recorded sample (0 before the first).
  double last() const { return last_; }
  /// The q-quantile (q in [0, 1]): the smallest or largest sample exactly, else the centre of the
  /// bucket holding the order statistic of rank floor(q (n - 1)); NaN when empty.
  double quantile(double q) const;
  Summary summary() const;

 private:
  // Bucket i holds samples in [kSmallest r^i, kSmallest r^(i+1)) with r = (1 + e)^2: its
  // geometric centre c = kSmallest r^(i + 1/2) is within e of every sample x it holds
  // (|c - x| / x <= e), over the 9 decades from kSmallest to kLargest.
  static constexpr std::size_t kBuckets = 1042;
  static std::size_t bucketOf(double value);
  static double centreOf(std::size_t bucket);

  std::array<std::uint32_t, kBuckets> buckets_{};
  std::size_t count_ = 0;
  std::size_t rejected_ = 0;
  double sum_ = 0.0;
  double max_ = 0.0;
  double min_ = 0.0;
  double last_ = 0.0;
};

}  // namespace slopenav
