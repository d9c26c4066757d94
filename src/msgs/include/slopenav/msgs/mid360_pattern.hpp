#pragma once
// The scan pattern of the Livox Mid-360: a pure function of firing time and laser line.
//
// The sensor fires 200,000 points/s, interleaved over 4 lines. Its head spins about the sensor z
// axis at ~170 rev/s while the 4 lines (a vertical fan, 2.4 degrees apart) nod together across
// the -7 ... +52 degree band. The nod frequency is an irrational multiple of the spin frequency,
// so the pattern never repeats and angular coverage fills in over about a second (measured in
// docs/benchmarks.md). Because the pattern depends only on (time, line), any consumer recovers
// the direction of a beam that returned nothing from its firing time and line, as a real
// system does from the sensor's published pattern.
//
// Times are on the shared clock; the sensor's firing sequence starts at time 0.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/msgs/beam_pattern.hpp"

namespace slopenav::msgs {

struct Mid360PatternConfig {
  int lines = 4;
  double points_per_second = 200'000.0;
  double spin_rate_hz = 170.0;
  double nod_rate_hz = 574.93422;  ///< 170 x 3.381966, about 5 minus the golden ratio: never repeats
  double elevation_min = degToRad(-7.0);
  double elevation_max = degToRad(52.0);
  double line_spacing = degToRad(2.4);  ///< elevation between adjacent lines

  /// Reads the `pattern` section of lidar.yaml (angles in degrees).
  static Mid360PatternConfig fromYaml(const ConfigNode& node);
};

class Mid360Pattern final : public BeamPattern {
 public:
  explicit Mid360Pattern(const Mid360PatternConfig& config = {});

  const Mid360PatternConfig& config() const { return config_; }

  /// Nanoseconds between consecutive firings (over all lines).
  TimeNs firingPeriod() const { return firing_period_ns_; }
  /// Firing time of the k-th firing since the sensor started.
  TimeNs firingTime(std::uint64_t k) const { return static_cast<TimeNs>(k) * firing_period_ns_; }
  /// Line of the k-th firing.
  int firingLine(std::uint64_t k) const { return static_cast<int>(k % config_.lines); }
  /// Index of the first firing at or after time t (t >= 0).
  std::uint64_t firstFiringAtOrAfter(TimeNs t) const;

  /// Azimuth (about sensor z, counter-clockwise from x) of any beam fired at time t.
  double azimuth(TimeNs t) const;
  /// Elevation above the sensor's xy plane of the beam of `line` fired at time t.
  double elevation(TimeNs t, int line) const;
  int lines() const override { return config_.lines; }
  /// Unit direction, sensor frame, of the beam of `line` fired at time t.
  Vec3 direction(TimeNs t, int line) const override;

 private:
  Mid360PatternConfig config_;
  TimeNs firing_period_ns_;
};

}  // namespace slopenav::msgs
