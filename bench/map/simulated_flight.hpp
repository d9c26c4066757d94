#pragma once
// The map benchmark's default source of frames: a flight recorded from the simulator.
//
// The scenario's world is built as the scenario defines it (its route kept clear, its seed),
// but the pilot flies only the longest straight run of that route, from its start to its end
// at a set speed, in the unassisted mode (no obstacle avoidance, the true state as feedback),
// with the scenario's stick noise. Every Mid-360 frame the simulator publishes (invalid returns
// included) is registered with the TRUE LiDAR poses (nav::TruthRegistration, fed the truth at
// every IMU sample), so the benchmark measures mapping alone, without localization error.
// Same scenario, configuration and seed: the same frames, bit for bit.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::bench {

struct SimulatedFlightConfig {
  std::string scenario = "mavic-bench";  ///< a name in <config_dir>/scenarios, or a path
  std::filesystem::path config_dir;      ///< the simulator's configuration folder
  double speed = 2.0;                    ///< m/s, the pilot's cruise speed along the run
  double duration = 0.0;                 ///< s of flight; 0: the run's length at `speed`
  std::optional<std::uint64_t> seed;     ///< seed of the flight's random processes; absent: the scenario's
};

/// A straight piece of a polyline: consecutive legs whose directions differ by less than 1 deg.
struct StraightRun {
  Vec3 start = Vec3::Zero();
  Vec3 end = Vec3::Zero();
  double length() const { return (end - start).norm(); }
};

/// The longest straight run of `route` (the first of equal ones); a zero-length run at the
/// first point when no leg is longer than 1 mm. `route` must not be empty.
StraightRun longestStraightRun(const std::vector<Vec3>& route);

struct SimulatedFlight {
  std::string scenario;  ///< the scenario's name
  StraightRun run;
  std::vector<msgs::RegisteredFrame> frames;
  msgs::Mid360Pattern pattern;  ///< the simulated sensor's scan pattern
  std::size_t contacts = 0;     ///< contacts of the body with the scene during the flight
};

/// Flies and records; throws ConfigError for an unknown scenario or a bad configuration.
SimulatedFlight recordSimulatedFlight(const SimulatedFlightConfig& config);

}  // namespace slopenav::bench
