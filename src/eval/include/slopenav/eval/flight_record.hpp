#pragma once
// What the evaluator records of one closed-loop flight (truth side), and the run's settings.

#include <cstdint>
#include <string>
#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/control/mpc_controller.hpp"
#include "slopenav/nav/fallback_cause.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::eval {

/// One sample of the report's time series (10 Hz by default).
struct SeriesSample {
  double t = 0.0;                      ///< s
  Vec3 position = Vec3::Zero();        ///< truth, world
  Vec3 velocity = Vec3::Zero();        ///< truth, world
  double d_min = 0.0;                  ///< drone centre to the nearest obstacle, m
  double clearance = 0.0;              ///< body to the nearest obstacle, m
  Vec3 stick_velocity = Vec3::Zero();  ///< the pilot's velocity command (v_joy), world, m/s
  double battery_percent = 0.0;
  vehicle::LedState led;
  control::CommandMode mode = control::CommandMode::LevelHover;
  nav::FallbackCause cause = nav::FallbackCause::None;
  bool commanded_direction_clear = false;  ///< the body fits 2 m along the stick's direction
  bool pilot_manual = false;               ///< the pilot's mode switch at manual: the sticks fly the drone
};

struct FlightRecord {
  std::string assistant;
  std::vector<SeriesSample> series;
  std::vector<StampedPose> truth_trajectory;      ///< body, at the IMU rate, the whole flight
  std::vector<StampedPose> estimated_trajectory;  ///< the assistant's odometry, when it has one
  std::vector<StampedPose> truth_at_estimates;    ///< the truth at each estimate's stamp (for the ATE)
  std::vector<sim::Contact> contacts;
  /// When the drone had first risen its own size above the ground (0 for a start in the air;
  /// -1 if it never took off). The clearances below count from then.
  double airborne_at_s = -1.0;
  double min_clearance = std::numeric_limits<double>::infinity();  ///< over every contact check
  double min_centre_distance = std::numeric_limits<double>::infinity();
  double trajectory_length = 0.0;
  double max_speed = 0.0;
  double flight_time_s = 0.0;
  double battery_used_percent = 0.0;
  std::size_t waypoints_reached = 0;
  std::size_t waypoints_total = 0;
};

}  // namespace slopenav::eval
