#include "slopenav/lio/navigation_state.hpp"

#include <cmath>

#include "slopenav/lio/so3.hpp"

namespace slopenav::lio {

GravityBasis gravityTangentBasis(const Vec3& gravity) {
  const Vec3 down = gravity.normalized();
  // Any axis far from g gives a smooth basis around it; world x is perpendicular to "down".
  const Vec3 reference = std::fabs(down.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = down.cross(reference).normalized();
  const Vec3 b2 = down.cross(b1);
  GravityBasis basis;
  basis.col(0) = b1;
  basis.col(1) = b2;
  return basis;
}

Eigen::Matrix<double, 3, 2> gravityJacobian(const Vec3& gravity) {
  return -skew(gravity) * gravityTangentBasis(gravity);
}

NavigationState NavigationState::boxplus(const ErrorState& dx) const {
  NavigationState s = *this;
  s.position += dx.segment<3>(idx::kPosition);
  s.attitude = (attitude * expSO3(dx.segment<3>(idx::kAttitude))).normalized();
  s.lidar_rotation = (lidar_rotation * expSO3(dx.segment<3>(idx::kLidarRotation))).normalized();
  s.lidar_position += dx.segment<3>(idx::kLidarPosition);
  s.velocity += dx.segment<3>(idx::kVelocity);
  s.gyro_bias += dx.segment<3>(idx::kGyroBias);
  s.accel_bias += dx.segment<3>(idx::kAccelBias);
  const Vec3 tilt = gravityTangentBasis(gravity) * dx.segment<2>(idx::kGravity);
  s.gravity = expSO3(tilt) * gravity;
  return s;
}

ErrorState NavigationState::boxminus(const NavigationState& reference) const {
  ErrorState dx;
  dx.segment<3>(idx::kPosition) = position - reference.position;
  dx.segment<3>(idx::kAttitude) = logSO3(reference.attitude.conjugate() * attitude);
  dx.segment<3>(idx::kLidarRotation) = logSO3(reference.lidar_rotation.conjugate() * lidar_rotation);
  dx.segment<3>(idx::kLidarPosition) = lidar_position - reference.lidar_position;
  dx.segment<3>(idx::kVelocity) = velocity - reference.velocity;
  dx.segment<3>(idx::kGyroBias) = gyro_bias - reference.gyro_bias;
  dx.segment<3>(idx::kAccelBias) = accel_bias - reference.accel_bias;
  // The rotation carrying the reference gravity onto this one, about an axis perpendicular to
  // the reference: its vector lies in the tangent plane, so the basis expresses it exactly.
  const Vec3 from = reference.gravity.normalized();
  const Vec3 to = gravity.normalized();
  const Vec3 axis = from.cross(to);
  const double sin_angle = axis.norm();
  const double angle = std::atan2(sin_angle, from.dot(to));
  const Vec3 tilt = sin_angle > 1e-12 ? Vec3(axis * (angle / sin_angle)) : Vec3(Vec3::Zero());
  dx.segment<2>(idx::kGravity) = gravityTangentBasis(reference.gravity).transpose() * tilt;
  return dx;
}

}  // namespace slopenav::lio
