#pragma once
// A LiDAR frame registered in the world frame by the localization module, as the mapping
// module consumes it. Invalid returns keep their firing time and line so that their beam
// direction can be recovered from the sensor's scan pattern (infinite-point ray casting), or the
// direction itself when the sensor reported it.

#include <cstdint>
#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/msgs/odometry.hpp"

namespace slopenav::msgs {

struct RegisteredPoint {
  Vec3f position;                    ///< world frame, m
  std::uint32_t offset_time_ns = 0;  ///< firing time minus the frame's time base
};

struct InvalidReturn {
  std::uint32_t offset_time_ns = 0;
  std::uint8_t line = 0;
  /// The beam's unit direction in the sensor frame when the sensor reported it
  /// (LidarFrame::invalid_directions); zero: recovered from the scan pattern.
  Vec3f direction = Vec3f::Zero();
};

struct RegisteredFrame {
  TimeNs timebase_ns = 0;  ///< time base of the source LidarFrame
  TimeNs stamp = 0;        ///< time of the estimate that registered it (the frame's end)
  /// World pose of the LiDAR over the frame, sorted by time, covering every firing time (at
  /// least the frame's start and end). Ray origins are interpolated from it.
  std::vector<StampedPose> sensor_trajectory;
  std::vector<RegisteredPoint> points;
  std::vector<InvalidReturn> invalid;
  OdometrySource source = OdometrySource::Lio;

  /// World pose of the LiDAR at time t, interpolated (clamped to the trajectory's ends).
  Pose sensorPoseAt(TimeNs t) const;
};

}  // namespace slopenav::msgs
