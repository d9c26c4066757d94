#include "slopenav/vehicle/pose_yaml.hpp"

namespace slopenav::vehicle {

Quat rotationFromRollPitchYaw(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .normalized();
}

Pose readPose(const ConfigNode& node, const Pose& defaults) {
  Pose pose = defaults;
  node.read("position", pose.position, Range::closed(-10.0, 10.0));
  if (node.has("rpy_deg")) {
    Vec3 rpy_deg = Vec3::Zero();
    node.read("rpy_deg", rpy_deg, Range::closed(-180.0, 180.0));
    pose.orientation = rotationFromRollPitchYaw(rpy_deg * (kPi / 180.0));
  }
  return pose;
}

}  // namespace slopenav::vehicle
