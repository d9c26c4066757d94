#include "slopenav/lio/lio_config.hpp"

namespace slopenav::lio {

namespace {

ImuNoise imuNoiseFromYaml(const ConfigNode& node) {
  ImuNoise n;
  node.read("gyro_variance", n.gyro_variance, Range::nonNegative());
  node.read("accel_variance", n.accel_variance, Range::nonNegative());
  node.read("gyro_bias_walk_variance", n.gyro_bias_walk_variance, Range::nonNegative());
  node.read("accel_bias_walk_variance", n.accel_bias_walk_variance, Range::nonNegative());
  return n;
}

// A pose written as position (m) and roll, pitch, yaw (degrees, R = Rz(yaw) Ry(pitch) Rx(roll)).
// An absent key keeps the default.
void readPose(const ConfigNode& node, const std::string& prefix, Pose& pose) {
  node.read(prefix + "_position_m", pose.position, Range::closed(-10.0, 10.0));
  const std::string rpy_key = prefix + "_rpy_deg";
  const bool rpy_given = node.has(rpy_key);
  Vec3 rpy_deg = Vec3::Zero();
  node.read(rpy_key, rpy_deg, Range::closed(-180.0, 180.0));
  if (!rpy_given) return;
  pose.orientation = Quat(Eigen::AngleAxisd(degToRad(rpy_deg.z()), Vec3::UnitZ()) *
                          Eigen::AngleAxisd(degToRad(rpy_deg.y()), Vec3::UnitY()) *
                          Eigen::AngleAxisd(degToRad(rpy_deg.x()), Vec3::UnitX()));
}

}  // namespace

ExtrinsicsConfig ExtrinsicsConfig::fromYaml(const ConfigNode& node) {
  ExtrinsicsConfig c;
  readPose(node, "lidar_in_body", c.lidar_in_body);
  readPose(node, "imu_in_lidar", c.imu_in_lidar);
  return c;
}

InitialStateConfig InitialStateConfig::fromYaml(const ConfigNode& node) {
  InitialStateConfig c;
  node.read("body_position_m", c.body_position, Range::any());
  node.readDegrees("body_yaw_deg", c.body_yaw, Range::closed(-180.0, 180.0));
  node.read("position_variance", c.position_variance, Range::positive());
  node.read("attitude_variance", c.attitude_variance, Range::positive());
  node.read("velocity_variance", c.velocity_variance, Range::positive());
  node.read("lidar_rotation_variance", c.lidar_rotation_variance, Range::positive());
  node.read("lidar_position_variance", c.lidar_position_variance, Range::positive());
  node.read("gyro_bias_variance", c.gyro_bias_variance, Range::positive());
  node.read("accel_bias_variance", c.accel_bias_variance, Range::positive());
  node.read("gravity_variance", c.gravity_variance, Range::positive());
  if (!allFinite(c.body_position)) node.fail("body_position_m", "must be finite");
  return c;
}

ScanConfig ScanConfig::fromYaml(const ConfigNode& node) {
  ScanConfig c;
  node.read("voxel", c.voxel, Range::closed(0.01, 10.0));
  node.read("blind_distance", c.blind_distance, Range::closed(0.0, 10.0));
  return c;
}

InputConfig InputConfig::fromYaml(const ConfigNode& node) {
  InputConfig c;
  node.read("max_imu_gap_s", c.max_imu_gap_s, Range::positive());
  node.read("max_pending_frames", c.max_pending_frames, 1, 1000);
  node.read("max_frame_duration_s", c.max_frame_duration_s, Range::positive());
  node.read("max_lidar_latency_s", c.max_lidar_latency_s, Range::positive());
  return c;
}

LioConfig LioConfig::fromYaml(const ConfigNode& root) {
  LioConfig c;
  if (const auto n = root.optionalChild("imu_noise")) c.imu_noise = imuNoiseFromYaml(*n);
  if (const auto n = root.optionalChild("initialisation")) c.initialisation = StaticInitConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("initial_state")) c.initial_state = InitialStateConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("scan")) c.scan = ScanConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("registration")) c.registration = RegistrationConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("map")) c.map = LocalMapConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("kdtree")) c.kdtree = kdtree::KdTreeConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("extrinsics")) c.extrinsics = ExtrinsicsConfig::fromYaml(*n);
  if (const auto n = root.optionalChild("input")) c.input = InputConfig::fromYaml(*n);
  root.read("degenerate_position_information", c.degenerate_position_information, Range::nonNegative());
  return c;
}

}  // namespace slopenav::lio
