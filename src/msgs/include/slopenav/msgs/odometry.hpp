#pragma once
// The vehicle's state estimate (nav_msgs/Odometry plus what the MPC needs).

#include <cstdint>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

enum class OdometrySource : std::uint8_t {
  Lio,          ///< LiDAR-inertial odometry: what the drone really has
  GroundTruth,  ///< the simulator's truth, only when the ground-truth switch is on
};

struct Odometry {
  TimeNs stamp = 0;
  Vec3 position = Vec3::Zero();          ///< body origin in the world frame, m
  Quat orientation = Quat::Identity();   ///< body to world
  Vec3 velocity = Vec3::Zero();          ///< world frame, m/s
  Vec3 acceleration = Vec3::Zero();      ///< world frame, gravity removed, m/s^2
  Vec3 angular_velocity = Vec3::Zero();  ///< body frame, rad/s
  /// Smallest eigenvalue of the position block of the last update's information matrix;
  /// small values flag a degenerate view (one wall, only ground). 0 when not computed.
  double degeneracy = 0.0;
  OdometrySource source = OdometrySource::Lio;
};

}  // namespace slopenav::msgs
