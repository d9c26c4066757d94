#include "lio_sim_flight.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/common/stopwatch.hpp"
#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "slopenav/sim/unassisted_flight.hpp"

namespace slopenav::bench {

namespace {

// The manual controller's rate in the unassisted mode, as `slopenav sim` flies it.
constexpr double kControlRateHz = 100.0;

}  // namespace

double LioSimFlight::odometryRateHz() const {
  if (odometry_outputs < 2 || last_odometry <= first_odometry) return 0.0;
  // In integer nanoseconds: outputs exactly 5 ms apart then give exactly 200 Hz.
  return static_cast<double>(odometry_outputs - 1) * 1e9 /
         static_cast<double>(last_odometry - first_odometry);
}

LioSimFlight flyLioOnSimulator(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                               const lio::LioConfig& lio_config, std::uint64_t seed, TimeNs duration) {
  LioSimFlight flight;
  const Stopwatch wall;
  sim::Simulator sim(scenario, sim_config, seed);
  lio::LidarInertialOdometry lio(lio_config);

  // The truth at every physics step (1 kHz), to be read at the odometry's stamps afterwards.
  std::vector<StampedPose> truth_track;
  truth_track.reserve(static_cast<std::size_t>(duration / sim.physicsPeriod()) + 2);
  const auto record_truth = [&](const sim::Simulator& s) {
    const auto& state = s.truthState();
    if (!truth_track.empty()) flight.length_m += (state.position - truth_track.back().pose.position).norm();
    truth_track.push_back({s.now(), {state.position, state.orientation}});
    flight.max_speed_mps = std::max(flight.max_speed_mps, state.velocity.norm());
    flight.max_body_rate = std::max(flight.max_body_rate, state.body_rate.norm());
    // Yaw rate: the body rate's component about world z.
    flight.max_yaw_rate = std::max(flight.max_yaw_rate, std::abs((state.orientation * state.body_rate).z()));
  };
  record_truth(sim);

  std::vector<StampedPose> odometry;
  odometry.reserve(static_cast<std::size_t>(toSeconds(duration) * 200.0) + 16);
  const TimeNs start = sim.now();
  sim::flyUnassisted(sim, duration, kControlRateHz,
                     [&](const sim::Simulator& s, const sim::SensorOutputs& out) {
                       record_truth(s);
                       if (out.imu) {
                         if (const auto odom = lio.addImu(*out.imu))
                           odometry.push_back({odom->stamp, {odom->position, odom->orientation}});
                         lio.process();
                         // Nobody maps here: the registered frames are taken so that none piles up (or is
                         // counted lost).
                         while (lio.takeRegisteredFrame()) {
                         }
                       }
                       if (out.lidar) lio.addLidar(*out.lidar);
                     });
  flight.flight_s = toSeconds(sim.now() - start);
  flight.contacts = sim.contacts().size();

  flight.estimate = lio.trajectory();
  flight.truth.reserve(flight.estimate.size());
  for (const auto& e : flight.estimate) flight.truth.push_back({e.stamp, poseAt(truth_track, e.stamp)});
  flight.error = eval::trajectoryError(flight.truth, flight.estimate);

  flight.odometry_outputs = odometry.size();
  if (!odometry.empty()) {
    flight.first_odometry = odometry.front().stamp;
    flight.last_odometry = odometry.back().stamp;
  }
  if (flight.estimate.size() >= 2) {
    const Pose alignment = eval::alignTrajectories(flight.truth, flight.estimate, 0, flight.estimate.size());
    flight.odometry_errors_m.reserve(odometry.size());
    for (const auto& o : odometry) {
      flight.odometry_errors_m.push_back(
          (alignment.apply(o.pose.position) - poseAt(truth_track, o.stamp).position).norm());
    }
  }
  flight.stats = lio.stats();
  flight.wall_s = wall.elapsedMs() * 1e-3;
  return flight;
}

}  // namespace slopenav::bench
