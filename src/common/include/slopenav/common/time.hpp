#pragma once
// Time in slopenav is a parameter, never read from a wall clock by an algorithm.
//
// Every timestamp is an integer count of nanoseconds on one clock shared by the simulator and
// the navigation stack (simulated time in simulation, the sensor-synchronised clock on a real
// drone). Integers keep a long simulation exact and deterministic.

#include <cstdint>

namespace slopenav {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;

/// The longest flight slopenav simulates, s: the cap of a scenario's duration and of every
/// command-line duration (far inside the nanosecond clock's range of 292 years).
inline constexpr double kMaxFlightSeconds = 3600.0;

inline constexpr double toSeconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }

/// Rounds to the nearest nanosecond.
inline constexpr TimeNs fromSeconds(double seconds) {
  const double ns = seconds * 1e9;
  return static_cast<TimeNs>(ns >= 0.0 ? ns + 0.5 : ns - 0.5);
}

/// Period of a rate given in Hz, rounded to the nearest nanosecond.
inline constexpr TimeNs periodOf(double rate_hz) { return fromSeconds(1.0 / rate_hz); }

}  // namespace slopenav
