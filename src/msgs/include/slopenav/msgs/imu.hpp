#pragma once
// One IMU sample (sensor_msgs/Imu without orientation).

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::msgs {

struct ImuSample {
  TimeNs stamp = 0;
  /// Angular velocity in the IMU frame (FLU), rad/s.
  Vec3 angular_velocity = Vec3::Zero();
  /// Specific force in the IMU frame (FLU): a unit at rest reads +1 g upward. Units are m/s^2,
  /// or g when the sensor is configured like the Mid-360's built-in IMU; consumers detect which.
  Vec3 linear_acceleration = Vec3::Zero();
};

}  // namespace slopenav::msgs
