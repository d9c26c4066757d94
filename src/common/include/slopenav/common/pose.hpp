#pragma once
// Rigid transforms.

#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav {

/// A rigid transform from a child frame into a parent frame: p_parent = R * p_child + t.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 apply(const Vec3& p_child) const { return orientation * p_child + position; }
  Vec3 rotate(const Vec3& v_child) const { return orientation * v_child; }
  Pose compose(const Pose& child) const {
    return {apply(child.position), (orientation * child.orientation).normalized()};
  }
  Pose inverse() const {
    const Quat q_inv = orientation.conjugate();
    return {-(q_inv * position), q_inv};
  }
};

struct StampedPose {
  TimeNs stamp = 0;
  Pose pose;
};

/// Linear interpolation of position and spherical interpolation of orientation; `s` in [0, 1].
Pose interpolate(const Pose& a, const Pose& b, double s);

/// The arc of Eigen's slerp between two orientations, set up once for many interpolations
/// between the same two (the samples around a stretch of firing times): its acos and one sine.
struct SlerpArc {
  double theta = 0.0;      ///< angle of the arc; 0 where the two are equal to rounding (linear)
  double sin_theta = 0.0;  ///< sin(theta), where theta > 0
  double sign_b = 1.0;     ///< -1 where the arc runs to -b (the shorter way)

  static SlerpArc between(const Quat& a, const Quat& b);
  /// a.slerp(s, b), bit for bit (the same operations as Eigen's).
  Quat at(const Quat& a, const Quat& b, double s) const;
};

/// The pose at time t of a trajectory sorted by stamp, interpolated between the samples around
/// t and clamped to the ends; identity when empty.
Pose poseAt(const std::vector<StampedPose>& trajectory, TimeNs t);

}  // namespace slopenav
