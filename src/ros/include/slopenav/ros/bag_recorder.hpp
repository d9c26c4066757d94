#pragma once
// The simulator's flight recorded as a ROS bag with the real drone's topics and types, as the
// drivers fill them: livox_ros_driver2/CustomMsg on /livox/lidar (time base and offsets in ns,
// no-returns at the origin), sensor_msgs/Imu on /livox/imu with the acceleration in g,
// mavros_msgs/RCIn on /mavros/rc/in (the pilot's sticks as PWM through ros.yaml's channel map),
// and the truth as nav_msgs/Odometry on /ground_truth at the IMU rate. ROS time is simulated
// time plus ros.yaml's sim epoch.

#include <cstdint>
#include <filesystem>

#include "slopenav/ros/ros_config.hpp"
#include "slopenav/ros/transport.hpp"
#include "slopenav/sim/simulator.hpp"

namespace slopenav::ros {

/// The Mid-360's IMU reports in g: what a simulator sample in m/s^2 becomes on /livox/imu.
inline constexpr double kMetresPerSecondSquaredToG = 1.0 / kGravity;

class SimBagRecorder {
 public:
  /// Throws std::runtime_error naming the file when it cannot be written.
  SimBagRecorder(const std::filesystem::path& file, const RosConfig& config, bool imu_in_g);

  /// One simulator step's outputs (the truth with each IMU sample).
  void record(const sim::Simulator& sim, const sim::SensorOutputs& outputs);

  std::uint64_t lidarFrames() const { return lidar_frames_; }
  std::uint64_t imuSamples() const { return imu_samples_; }
  std::uint64_t rcMessages() const { return rc_messages_; }

 private:
  BagWriter bag_;
  RosConfig config_;
  TimeNs epoch_;
  double accel_to_g_;
  std::uint64_t lidar_frames_ = 0, imu_samples_ = 0, rc_messages_ = 0;
};

}  // namespace slopenav::ros
