#pragma once
// The simulated flights of `slopenav bench lio`: built-in field scenarios with the pilot's
// script overridden for the benchmark. Every flight starts with the drone hovering for
// kInitialHoverS (the sticks centred), as an operator lets it settle before flying off, so that
// the odometry initialises from a static IMU.

#include <filesystem>
#include <string>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/sim/scenario.hpp"

namespace slopenav::bench {

constexpr double kInitialHoverS = 1.5;

struct LioBenchFlight {
  std::string name;         ///< "inspection", "aggressive"
  std::string description;  ///< one line
  sim::Scenario scenario;   ///< world and pilot script (overridden)
  TimeNs duration = 0;      ///< simulated flight time
};

/// Field test 4 (field-bnd1): up the maintenance access and along the netted barrier in dense
/// vegetation, low pass and the pass behind it, ~138 m at 1.5 m/s without the photo holds.
LioBenchFlight inspectionFlight(const std::filesystem::path& config_dir);

/// Over the landslide slope of field test 3 (field-yiu-hing): a zig-zag up and down the 28 deg
/// slope among the stones and trees, 2.5 m above the ground, at 3 m/s (gain switch 2), the pilot
/// yawing at full stick through the ~134 deg turns.
LioBenchFlight aggressiveFlight(const std::filesystem::path& config_dir);

/// Both flights (inspection first), each cut to at most `max_duration_s` of flight (<= 0: whole).
std::vector<LioBenchFlight> lioBenchFlights(const std::filesystem::path& config_dir,
                                            double max_duration_s = 0.0);

}  // namespace slopenav::bench
