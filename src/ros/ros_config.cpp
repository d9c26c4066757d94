#include "slopenav/ros/ros_config.hpp"

#include <algorithm>

namespace slopenav::ros {

namespace {

void readTopic(const ConfigNode& node, std::string_view key, std::string& topic) {
  node.read(key, topic);
  if (topic.empty() || topic.front() != '/')
    node.fail(key, "expected an absolute topic name (starting with '/')");
}

void readChannel(const ConfigNode& node, std::string_view key, int& channel) {
  node.read(key, channel, 1, 18);
}

}  // namespace

int RcConfig::channelsNeeded() const {
  return std::max(
      {forward_channel, left_channel, up_channel, yaw_channel, mode_channel, gain_channel, gimbal_channel});
}

RcConfig RcConfig::fromYaml(const ConfigNode& node) {
  RcConfig c;
  std::string source = "rc_in";
  node.read("source", source, {"rc_in", "joy"});
  c.source = source == "joy" ? RcSource::Joy : RcSource::RcIn;
  readChannel(node, "forward_channel", c.forward_channel);
  readChannel(node, "left_channel", c.left_channel);
  readChannel(node, "up_channel", c.up_channel);
  readChannel(node, "yaw_channel", c.yaw_channel);
  readChannel(node, "mode_channel", c.mode_channel);
  readChannel(node, "gain_channel", c.gain_channel);
  readChannel(node, "gimbal_channel", c.gimbal_channel);
  node.read("forward_reversed", c.forward_reversed);
  node.read("left_reversed", c.left_reversed);
  node.read("up_reversed", c.up_reversed);
  node.read("yaw_reversed", c.yaw_reversed);
  node.read("pwm_center", c.pwm_center, Range::closed(1000.0, 2000.0));
  node.read("pwm_half_range", c.pwm_half_range, Range::closed(100.0, 1000.0));
  node.read("deadband", c.deadband, {0.0, 0.5, false, true});
  node.read("assisted_above_pwm", c.assisted_above_pwm, Range::closed(800.0, 2200.0));
  node.read("gain_1_above_pwm", c.gain_1_above_pwm, Range::closed(800.0, 2200.0));
  node.read("gain_2_above_pwm", c.gain_2_above_pwm, Range::closed(800.0, 2200.0));
  if (c.gain_2_above_pwm <= c.gain_1_above_pwm)
    node.fail("gain_2_above_pwm", "must be above gain_1_above_pwm");
  node.read("pwm_valid_min", c.pwm_valid_min, Range::closed(0.0, 3000.0));
  node.read("pwm_valid_max", c.pwm_valid_max, Range::closed(0.0, 3000.0));
  if (c.pwm_valid_max <= c.pwm_valid_min) node.fail("pwm_valid_max", "must be above pwm_valid_min");
  return c;
}

RosConfig RosConfig::fromYaml(const ConfigNode& node) {
  RosConfig c;
  const ConfigNode topics = node.child("topics");
  Topics& t = c.topics;
  for (auto [key, topic] : {std::pair<std::string_view, std::string*>{"lidar", &t.lidar},
                            {"imu", &t.imu},
                            {"rc", &t.rc},
                            {"joy", &t.joy},
                            {"state", &t.state},
                            {"attitude", &t.attitude},
                            {"ground_truth", &t.ground_truth},
                            {"odometry", &t.odometry},
                            {"registered_cloud", &t.registered_cloud},
                            {"occupied", &t.occupied},
                            {"inflated", &t.inflated},
                            {"path", &t.path},
                            {"corridor", &t.corridor},
                            {"status", &t.status},
                            {"fallbacks", &t.fallbacks}})
    readTopic(topics, key, *topic);

  const ConfigNode frames = node.child("frames");
  frames.read("world", c.frames.world);
  frames.read("body", c.frames.body);

  const ConfigNode lidar = node.child("lidar");
  std::string input = "custom_msg", directions = "pattern";
  lidar.read("input", input, {"custom_msg", "point_cloud2"});
  lidar.read("no_return_directions", directions, {"pattern", "spherical"});
  c.lidar.input = input == "point_cloud2" ? LidarInput::PointCloud2 : LidarInput::CustomMsg;
  c.lidar.no_return_directions =
      directions == "spherical" ? NoReturnDirections::Spherical : NoReturnDirections::Pattern;
  if (c.lidar.no_return_directions == NoReturnDirections::Spherical &&
      c.lidar.input != LidarInput::PointCloud2)
    lidar.fail("no_return_directions", "spherical needs input: point_cloud2 (CustomMsg carries no angles)");
  lidar.read("pattern_epoch_s", c.lidar.pattern_epoch_s, Range::nonNegative());

  c.rc = RcConfig::fromYaml(node.child("rc"));

  const ConfigNode autopilot = node.child("autopilot");
  autopilot.read("hover_thrust", c.autopilot.hover_thrust, Range::open(0.0, 1.0));
  autopilot.read("offboard_mode", c.autopilot.offboard_mode);
  autopilot.read("setpoint_rate_hz", c.autopilot.setpoint_rate_hz, Range::closed(2.0, 1000.0));

  const ConfigNode output = node.child("output");
  output.read("map_rate_hz", c.output.map_rate_hz, {0.0, 30.0, true, false});
  output.read("inflated_half_extent_m", c.output.inflated_half_extent_m, Range::closed(0.5, 50.0));
  output.read("status_rate_hz", c.output.status_rate_hz, {0.0, 100.0, true, false});

  const ConfigNode sim = node.child("sim");
  sim.read("epoch_s", c.sim.epoch_s, Range::closed(1.0, 4e9));
  sim.read("offboard_warmup_s", c.sim.offboard_warmup_s, Range::closed(0.0, 10.0));
  sim.read("offboard_loss_s", c.sim.offboard_loss_s, Range::closed(0.05, 10.0));
  return c;
}

RosConfig RosConfig::load(const std::filesystem::path& config_dir) {
  return loadConfigFile<RosConfig>(config_dir / "ros.yaml");
}

}  // namespace slopenav::ros
