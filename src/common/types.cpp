#include "slopenav/common/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slopenav/common/pose.hpp"

namespace slopenav {

double wrapAngle(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double yawOf(const Quat& q) {
  // Heading of the body x axis projected on the horizontal plane; well defined for any tilt
  // below 90 degrees.
  const Vec3 x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

Quat yawRotation(double yaw) { return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())); }

Quat rotationFromRollPitchYaw(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .normalized();
}

Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  return {a.position + s * (b.position - a.position), a.orientation.slerp(s, b.orientation)};
}

SlerpArc SlerpArc::between(const Quat& a, const Quat& b) {
  SlerpArc arc;
  const double d = a.dot(b);
  const double abs_d = std::abs(d);
  arc.sign_b = d < 0.0 ? -1.0 : 1.0;
  // Eigen's threshold for interpolating linearly.
  if (abs_d < 1.0 - std::numeric_limits<double>::epsilon()) {
    arc.theta = std::acos(abs_d);
    arc.sin_theta = std::sin(arc.theta);
  }
  return arc;
}

Quat SlerpArc::at(const Quat& a, const Quat& b, double s) const {
  double scale_a = 1.0 - s, scale_b = s;
  if (theta > 0.0) {
    scale_a = std::sin((1.0 - s) * theta) / sin_theta;
    scale_b = std::sin(s * theta) / sin_theta;
  }
  return Quat(scale_a * a.coeffs() + (sign_b * scale_b) * b.coeffs());
}

Pose poseAt(const std::vector<StampedPose>& trajectory, TimeNs t) {
  if (trajectory.empty()) return {};
  if (t <= trajectory.front().stamp) return trajectory.front().pose;
  if (t >= trajectory.back().stamp) return trajectory.back().pose;
  const auto after =
      std::upper_bound(trajectory.begin(), trajectory.end(), t,
                       [](TimeNs time, const StampedPose& sample) { return time < sample.stamp; });
  const auto before = after - 1;
  const double s = static_cast<double>(t - before->stamp) / static_cast<double>(after->stamp - before->stamp);
  return interpolate(before->pose, after->pose, s);
}

}  // namespace slopenav
