#pragma once
// The odometry flown on the simulator. The scenario's pilot flies the drone unassisted (the
// vehicle's manual controller on the true state, so the flight is the same whatever the
// odometry does), and the LIO receives exactly what the drone's computer receives: the IMU
// samples and the Mid-360 frames, in the order and at the steps they are produced, never the
// truth. process() runs after every IMU sample, as in the navigation stack. The truth is
// recorded beside it, only for the metrics.

#include <cstdint>
#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/eval/metrics.hpp"
#include "slopenav/lio/lio_config.hpp"
#include "slopenav/lio/lio_stats.hpp"
#include "slopenav/sim/scenario.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::bench {

struct LioSimFlight {
  std::vector<StampedPose> estimate;  ///< LIO body pose at the end of every processed frame
  std::vector<StampedPose> truth;     ///< true body pose at the same stamps
  eval::TrajectoryError error;        ///< ATE after SE(3) alignment, drift
  /// Position error of every 200 Hz odometry output against the truth at its stamp, after the
  /// alignment of the ATE (the forward-propagated output between frames, not only frame ends).
  std::vector<double> odometry_errors_m;
  lio::LioStats stats;
  std::size_t odometry_outputs = 0;
  TimeNs first_odometry = 0, last_odometry = 0;
  double flight_s = 0.0;       ///< simulated time flown
  double length_m = 0.0;       ///< true path length
  double max_speed_mps = 0.0;  ///< true, of the body origin
  double max_yaw_rate = 0.0;   ///< true body yaw rate, rad/s
  double max_body_rate = 0.0;  ///< true |body rate|, rad/s
  std::size_t contacts = 0;    ///< body contacts with the world (the flight is unassisted)
  double wall_s = 0.0;         ///< wall time of simulator and odometry together

  /// Outputs per second between the first and the last odometry output.
  double odometryRateHz() const;
};

/// Flies `scenario` for `duration` (or until the simulator finishes) with the LIO of `lio_config`
/// on board. The odometry's world frame is its own (config.initial_state); the metrics align it.
LioSimFlight flyLioOnSimulator(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                               const lio::LioConfig& lio_config, std::uint64_t seed, TimeNs duration);

}  // namespace slopenav::bench
