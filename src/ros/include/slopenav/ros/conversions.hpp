#pragma once
// ROS 1 messages to the stack's plain structs and back. Stamps: the stack's clock is ROS time in
// nanoseconds (TimeNs), so a stamp converts without an offset.

#include <geometry_msgs/TransformStamped.h>
#include <livox_ros_driver2/CustomMsg.h>
#include <mavros_msgs/AttitudeTarget.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/Marker.h>

#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/corridor.hpp"
#include "slopenav/msgs/imu.hpp"
#include "slopenav/msgs/lidar.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/msgs/reference_path.hpp"
#include "slopenav/msgs/registered_frame.hpp"
#include "slopenav/ros/ros_config.hpp"

namespace slopenav::ros {

TimeNs toTimeNs(const ::ros::Time& t);
/// Throws std::invalid_argument for a negative time (ROS has none).
::ros::Time toRosTime(TimeNs t);

// LiDAR: the Livox driver's frame, as it fills it (time base and offsets in ns, lines, no-returns at
// the origin).
msgs::LidarFrame fromCustomMsg(const livox_ros_driver2::CustomMsg& msg);
livox_ros_driver2::CustomMsg toCustomMsg(const msgs::LidarFrame& frame, const std::string& frame_id);

/// Why a PointCloud2 could not be read as a LiDAR frame (the missing or mistyped fields).
struct CloudError {
  std::string what;
};
/// A PointCloud2 as a frame: float32 x y z; the firing time as uint32 `offset_time` (ns after the
/// header stamp) or float64 `timestamp` (ns, absolute, as livox_ros_driver2 writes it); uint8
/// `line` when present (else 0). With `spherical`, float32 `theta` (from +z) and `phi` (from +x
/// towards +y), rad, give the beams of the points at the origin (no returns).
std::variant<msgs::LidarFrame, CloudError> fromPointCloud2(const sensor_msgs::PointCloud2& msg,
                                                           bool spherical);

/// The IMU sample as the sensor reports it (a Mid-360's acceleration stays in g: the LIO finds
/// the unit at initialisation).
msgs::ImuSample fromImu(const sensor_msgs::Imu& msg);
sensor_msgs::Imu toImu(const msgs::ImuSample& sample, const std::string& frame_id);

nav_msgs::Odometry toOdometry(const msgs::Odometry& odometry, const Frames& frames);
geometry_msgs::TransformStamped toTransform(const msgs::Odometry& odometry, const Frames& frames);
/// A pose from an Odometry message (the ground truth of a recorded flight).
msgs::Odometry fromOdometry(const nav_msgs::Odometry& msg);

/// The stack's body rates and collective throttle as PX4's rates-and-thrust setpoint: the thrust
/// scaled so that the stack's hover throttle maps to the autopilot's hover thrust.
mavros_msgs::AttitudeTarget toAttitudeTarget(const msgs::BodyRateThrust& command, double stack_hover_throttle,
                                             double hover_thrust);
/// The inverse (the simulated autopilot's view of a setpoint); a setpoint whose type mask does
/// not ask for rates and thrust gives nothing.
std::optional<msgs::BodyRateThrust> fromAttitudeTarget(const mavros_msgs::AttitudeTarget& msg,
                                                       double stack_hover_throttle, double hover_thrust);

/// Points as a PointCloud2 of float32 x y z (and, when given, one float32 `state` per point).
sensor_msgs::PointCloud2 toPointCloud2(std::span<const Vec3f> points, TimeNs stamp,
                                       const std::string& frame_id, std::span<const float> state = {});
/// The reference path as a line strip.
visualization_msgs::Marker toPathMarker(const msgs::ReferencePath& path, const std::string& frame_id);
/// The corridor as one translucent square per face, centred where the face is nearest its seed.
visualization_msgs::Marker toCorridorMarker(const msgs::Corridor& corridor, const std::string& frame_id);

}  // namespace slopenav::ros
