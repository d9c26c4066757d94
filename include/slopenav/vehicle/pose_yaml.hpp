#pragma once
// A rigid pose written in a configuration file as
//   {position: [x, y, z], rpy_deg: [roll, pitch, yaw]}   (metres; degrees, rotation Rz Ry Rx)
// Absent keys keep the value of `defaults`.

#include "slopenav/common/config.hpp"
#include "slopenav/common/pose.hpp"

namespace slopenav::vehicle {

Pose readPose(const ConfigNode& node, const Pose& defaults);

/// Rotation from roll, pitch, yaw (radians): R = Rz(yaw) Ry(pitch) Rx(roll).
Quat rotationFromRollPitchYaw(const Vec3& rpy);

}  // namespace slopenav::vehicle
