#pragma once
// The ROS adapter's parameters (config/ros.yaml): topics, frames, how the LiDAR and the RC come
// in, and how commands go out to the autopilot. Plain data, without ROS types, so that another
// middleware's adapter reads the same file.

#include <cstdint>
#include <filesystem>
#include <string>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::ros {

struct Topics {
  std::string lidar = "/livox/lidar";
  std::string imu = "/livox/imu";
  std::string rc = "/mavros/rc/in";
  std::string joy = "/joy";
  std::string state = "/mavros/state";
  std::string attitude = "/mavros/setpoint_raw/attitude";
  std::string ground_truth = "/ground_truth";
  std::string odometry = "/slopenav/odometry";
  std::string registered_cloud = "/slopenav/registered_cloud";
  std::string occupied = "/slopenav/map/occupied";
  std::string inflated = "/slopenav/map/inflated";
  std::string path = "/slopenav/reference_path";
  std::string corridor = "/slopenav/corridor";
  std::string status = "/slopenav/status";
  std::string fallbacks = "/slopenav/fallbacks";
};

struct Frames {
  std::string world = "world";
  std::string body = "base_link";
};

enum class LidarInput : std::uint8_t { CustomMsg, PointCloud2 };
enum class NoReturnDirections : std::uint8_t { Pattern, Spherical };

struct LidarSettings {
  LidarInput input = LidarInput::CustomMsg;
  NoReturnDirections no_return_directions = NoReturnDirections::Pattern;
  double pattern_epoch_s = 1000.0;
};

enum class RcSource : std::uint8_t { RcIn, Joy };

/// The pilot's transmitter: which channel is which, and how PWM becomes a stick position.
struct RcConfig {
  RcSource source = RcSource::RcIn;
  int forward_channel = 2, left_channel = 1, up_channel = 3, yaw_channel = 4;  ///< 1-based
  int mode_channel = 5, gain_channel = 6, gimbal_channel = 7;
  bool forward_reversed = false, left_reversed = true, up_reversed = false, yaw_reversed = true;
  double pwm_center = 1500.0;
  double pwm_half_range = 500.0;
  double deadband = 0.02;
  double assisted_above_pwm = 1500.0;
  double gain_1_above_pwm = 1300.0;
  double gain_2_above_pwm = 1700.0;
  double pwm_valid_min = 900.0;
  double pwm_valid_max = 2100.0;

  /// The number of channels a message must carry (the highest channel used).
  int channelsNeeded() const;
  static RcConfig fromYaml(const ConfigNode& node);
};

struct AutopilotSettings {
  double hover_thrust = 0.5;  ///< PX4's MPC_THR_HOVER
  std::string offboard_mode = "OFFBOARD";
  double setpoint_rate_hz = 100.0;
};

struct OutputSettings {
  double map_rate_hz = 2.0;
  Vec3 inflated_half_extent_m = Vec3(6.0, 6.0, 2.5);
  double status_rate_hz = 10.0;
};

struct SimOverRos {
  double epoch_s = 1000.0;
  double offboard_warmup_s = 0.5;
  double offboard_loss_s = 0.5;
};

struct RosConfig {
  Topics topics;
  Frames frames;
  LidarSettings lidar;
  RcConfig rc;
  AutopilotSettings autopilot;
  OutputSettings output;
  SimOverRos sim;

  static RosConfig fromYaml(const ConfigNode& node);
  /// ros.yaml of the configuration folder; unknown keys are errors.
  static RosConfig load(const std::filesystem::path& config_dir);
};

}  // namespace slopenav::ros
