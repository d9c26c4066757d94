#include "slopenav/lio/so3.hpp"

#include <cmath>

namespace slopenav::lio {

namespace {
// Below this angle the closed forms lose precision; their Taylor series are used instead.
constexpr double kSmallAngle = 1e-6;
}  // namespace

Quat expSO3(const Vec3& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < kSmallAngle) {
    const Vec3 half = 0.5 * rotation_vector;
    return Quat(1.0, half.x(), half.y(), half.z()).normalized();
  }
  const Vec3 axis_sin = rotation_vector * (std::sin(0.5 * angle) / angle);
  return Quat(std::cos(0.5 * angle), axis_sin.x(), axis_sin.y(), axis_sin.z());
}

Vec3 logSO3(const Quat& rotation) {
  Quat q = rotation.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the same rotation, angle in [0, pi]
  const Vec3 v = q.vec();
  const double sin_half = v.norm();
  if (sin_half < kSmallAngle) return 2.0 * v / q.w();
  const double angle = 2.0 * std::atan2(sin_half, q.w());
  return v * (angle / sin_half);
}

Mat3 rightJacobianSO3(const Vec3& phi) {
  const double angle = phi.norm();
  const Mat3 k = skew(phi);
  if (angle < kSmallAngle) return Mat3::Identity() - 0.5 * k;
  const double a2 = angle * angle;
  return Mat3::Identity() - (1.0 - std::cos(angle)) / a2 * k +
         (angle - std::sin(angle)) / (a2 * angle) * k * k;
}

Mat3 rightJacobianInverseSO3(const Vec3& phi) {
  const double angle = phi.norm();
  const Mat3 k = skew(phi);
  if (angle < kSmallAngle) return Mat3::Identity() + 0.5 * k;
  const double a2 = angle * angle;
  const double coeff = 1.0 / a2 - (1.0 + std::cos(angle)) / (2.0 * angle * std::sin(angle));
  return Mat3::Identity() + 0.5 * k + coeff * k * k;
}

}  // namespace slopenav::lio
