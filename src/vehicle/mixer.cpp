#include "slopenav/vehicle/mixer.hpp"

#include <algorithm>
#include <limits>

namespace slopenav::vehicle {

QuadXMixer::QuadXMixer(const QuadrotorParams& params, double max_thrust_boost)
    : max_thrust_boost_(max_thrust_boost) {
  // Allocation: (total thrust, roll, pitch, yaw torque) from the four motor thrusts.
  Eigen::Matrix4d allocation;
  const auto positions = params.motorPositions();
  const auto yaw_signs = QuadrotorParams::yawTorqueSigns();
  for (int i = 0; i < kMotorCount; ++i) {
    allocation(0, i) = 1.0;
    allocation(1, i) = positions[i].y();
    allocation(2, i) = -positions[i].x();
    allocation(3, i) = yaw_signs[i] * params.yaw_torque_per_thrust_m;
  }
  const Eigen::Matrix4d thrust_per_input = allocation.inverse();
  const double max_thrust = params.maxMotorThrust();
  command_per_input_.col(0) = thrust_per_input.col(0) * (kMotorCount * max_thrust) / max_thrust;
  command_per_input_.rightCols<3>() = thrust_per_input.rightCols<3>() / max_thrust;
}

namespace {

using Column = Eigen::Matrix<double, kMotorCount, 1>;

// Largest k in [0, 1] with 0 <= base + k * delta <= 1 on every motor (base inside [0, 1]).
double largestFittingScale(const Column& base, const Column& delta) {
  double k = 1.0;
  for (int i = 0; i < kMotorCount; ++i) {
    if (delta[i] > 0.0) k = std::min(k, (1.0 - base[i]) / delta[i]);
    if (delta[i] < 0.0) k = std::min(k, base[i] / -delta[i]);
  }
  return std::clamp(k, 0.0, 1.0);
}

}  // namespace

MixerOutput QuadXMixer::mix(double throttle, const Vec3& torque) const {
  MixerOutput out;
  const Column base = command_per_input_.col(0) * std::clamp(throttle, 0.0, 1.0);
  Column roll_pitch = command_per_input_.col(1) * torque.x() + command_per_input_.col(2) * torque.y();
  const Column yaw = command_per_input_.col(3) * torque.z();

  const double spread = roll_pitch.maxCoeff() - roll_pitch.minCoeff();
  if (spread > 1.0) {
    roll_pitch /= spread;
    out.roll_pitch_saturated = true;
  }
  const Column with_roll_pitch = base + roll_pitch;
  double shift = 0.0;
  if (with_roll_pitch.maxCoeff() > 1.0) {
    shift = 1.0 - with_roll_pitch.maxCoeff();
  } else if (with_roll_pitch.minCoeff() < 0.0) {
    shift = std::min(-with_roll_pitch.minCoeff(), max_thrust_boost_);
  }
  out.thrust_shift = shift;
  const Column collective = (base.array() + shift).cwiseMax(0.0).cwiseMin(1.0).matrix();
  const double roll_pitch_scale = largestFittingScale(collective, roll_pitch);
  if (roll_pitch_scale < 1.0) {
    roll_pitch *= roll_pitch_scale;
    out.roll_pitch_saturated = true;
  }
  const Column attitude = collective + roll_pitch;
  const double yaw_scale = largestFittingScale(attitude, yaw);
  out.yaw_saturated = yaw_scale < 1.0;
  const Column commands = attitude + yaw_scale * yaw;
  for (int i = 0; i < kMotorCount; ++i) out.commands[i] = std::clamp(commands[i], 0.0, 1.0);
  return out;
}

}  // namespace slopenav::vehicle
