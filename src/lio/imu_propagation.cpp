#include "slopenav/lio/imu_propagation.hpp"

#include "slopenav/lio/so3.hpp"

namespace slopenav::lio {

ImuReading interpolateReading(const ImuReading& a, const ImuReading& b, TimeNs t) {
  const double s = static_cast<double>(t - a.stamp) / static_cast<double>(b.stamp - a.stamp);
  return {t, a.angular_velocity + s * (b.angular_velocity - a.angular_velocity),
          a.specific_force + s * (b.specific_force - a.specific_force)};
}

Pose ImuInterval::imuPoseAt(TimeNs t) const {
  const double tau = toSeconds(t - start);
  return {position + velocity * tau + 0.5 * tau * tau * acceleration,
          (attitude * expSO3(angular_velocity * tau)).normalized()};
}

ImuInterval integrate(NavigationState& state, const ImuReading& a, const ImuReading& b) {
  ImuInterval in;
  in.start = a.stamp;
  in.end = b.stamp;
  in.position = state.position;
  in.attitude = state.attitude;
  in.velocity = state.velocity;
  in.angular_velocity = 0.5 * (a.angular_velocity + b.angular_velocity) - state.gyro_bias;
  in.specific_force = 0.5 * (a.specific_force + b.specific_force) - state.accel_bias;
  const double dt = in.duration();
  const Quat mid_attitude = state.attitude * expSO3(0.5 * dt * in.angular_velocity);
  in.acceleration = mid_attitude * in.specific_force + state.gravity;

  const Pose end = in.imuPoseAt(in.end);
  state.position = end.position;
  state.attitude = end.orientation;
  state.velocity += in.acceleration * dt;
  return in;
}

StateCovariance transitionMatrix(const ImuInterval& in, const Vec3& gravity) {
  using namespace idx;
  const double dt = in.duration();
  const Vec3 rotation = in.angular_velocity * dt;
  const Mat3 mid = (in.attitude * expSO3(0.5 * rotation)).toRotationMatrix();
  // Sensitivities of the world acceleration to the attitude, accel bias and gravity errors.
  const Mat3 acc_attitude = -mid * skew(in.specific_force);
  const Mat3 acc_bias = -mid;
  const Eigen::Matrix<double, 3, 2> acc_gravity = gravityJacobian(gravity);

  StateCovariance f = StateCovariance::Identity();
  f.block<3, 3>(kAttitude, kAttitude) = expSO3(-rotation).toRotationMatrix();
  f.block<3, 3>(kAttitude, kGyroBias) = -rightJacobianSO3(rotation) * dt;
  f.block<3, 3>(kVelocity, kAttitude) = acc_attitude * dt;
  f.block<3, 3>(kVelocity, kAccelBias) = acc_bias * dt;
  f.block<3, 2>(kVelocity, kGravity) = acc_gravity * dt;
  f.block<3, 3>(kPosition, kVelocity) = Mat3::Identity() * dt;
  f.block<3, 3>(kPosition, kAttitude) = 0.5 * dt * dt * acc_attitude;
  f.block<3, 3>(kPosition, kAccelBias) = 0.5 * dt * dt * acc_bias;
  f.block<3, 2>(kPosition, kGravity) = 0.5 * dt * dt * acc_gravity;
  return f;
}

void propagateCovariance(StateCovariance& covariance, const ImuInterval& in, const Vec3& gravity,
                         const ImuNoise& noise) {
  using namespace idx;
  const StateCovariance f = transitionMatrix(in, gravity);
  covariance = f * covariance * f.transpose();

  // Noise enters through the same paths as the biases it corrupts (G Q G^T, written out).
  const double dt = in.duration();
  const double dt2 = dt * dt;
  const Mat3 jr = rightJacobianSO3(in.angular_velocity * dt);
  covariance.block<3, 3>(kAttitude, kAttitude) += noise.gyro_variance * dt2 * jr * jr.transpose();
  // The rotated accelerometer noise is isotropic: R (s I) R^T = s I.
  covariance.block<3, 3>(kVelocity, kVelocity) += noise.accel_variance * dt2 * Mat3::Identity();
  covariance.block<3, 3>(kPosition, kPosition) += noise.accel_variance * 0.25 * dt2 * dt2 * Mat3::Identity();
  const Mat3 pos_vel = noise.accel_variance * 0.5 * dt2 * dt * Mat3::Identity();
  covariance.block<3, 3>(kPosition, kVelocity) += pos_vel;
  covariance.block<3, 3>(kVelocity, kPosition) += pos_vel;
  covariance.block<3, 3>(kGyroBias, kGyroBias) += noise.gyro_bias_walk_variance * dt2 * Mat3::Identity();
  covariance.block<3, 3>(kAccelBias, kAccelBias) += noise.accel_bias_walk_variance * dt2 * Mat3::Identity();
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
}

}  // namespace slopenav::lio
