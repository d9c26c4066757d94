#include "slopenav/vehicle/quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

QuadrotorState QuadrotorState::hovering(const QuadrotorParams& params, const Vec3& position, double yaw) {
  QuadrotorState s;
  s.position = position;
  s.orientation = yawRotation(yaw);
  s.motor_thrust.fill(params.mass_kg * kGravity / kMotorCount);
  return s;
}

QuadrotorState QuadrotorState::standing(const QuadrotorParams& params, const Vec2& xy, double ground_height,
                                        double yaw) {
  QuadrotorState s;
  s.position = Vec3(xy.x(), xy.y(), ground_height + params.landing_gear_height_m);
  s.orientation = yawRotation(yaw);
  return s;
}

struct Quadrotor::Derivative {
  Vec3 velocity;
  Vec3 acceleration;
  Eigen::Vector4d orientation_rate;  // quaternion coefficients (x, y, z, w)
  Vec3 angular_acceleration;
  MotorArray thrust_rate;
};

Quadrotor::Quadrotor(const QuadrotorParams& params, const QuadrotorState& initial, TimeNs start_time)
    : params_(params),
      period_(periodOf(params.integration_rate_hz)),
      dt_s_(toSeconds(period_)),
      max_motor_thrust_(params.maxMotorThrust()),
      hover_motor_thrust_(params.mass_kg * kGravity / kMotorCount),
      motor_positions_(params.motorPositions()),
      inertia_(params.inertia_kgm2.asDiagonal()),
      inertia_inverse_(params.inertia_kgm2.cwiseInverse().asDiagonal()),
      state_(initial),
      time_(start_time) {
  reset(initial, start_time);
}

void Quadrotor::reset(const QuadrotorState& state, TimeNs time) {
  if (!state.position.allFinite() || !state.velocity.allFinite() || !state.orientation.coeffs().allFinite() ||
      !state.body_rate.allFinite() || state.orientation.norm() < 1e-6) {
    throw std::invalid_argument("Quadrotor: the state must be finite with a valid orientation");
  }
  state_ = state;
  state_.orientation.normalize();
  time_ = time;
  landed_ = false;
  // Accelerations for motors holding their present thrust, so motion() is meaningful at once.
  MotorArray holding{};
  for (int i = 0; i < kMotorCount; ++i) holding[i] = state_.motor_thrust[i] / max_motor_thrust_;
  const Derivative d = derivative(state_, holding, Vec3::Zero(), Vec3::Zero());
  linear_acceleration_ = d.acceleration;
  angular_acceleration_ = d.angular_acceleration;
}

Quadrotor::Derivative Quadrotor::derivative(const QuadrotorState& s, const MotorArray& commands,
                                            const Vec3& wind, const Vec3& external_force) const {
  const Quat q = s.orientation.normalized();
  const Mat3 R = q.toRotationMatrix();
  const auto yaw_signs = QuadrotorParams::yawTorqueSigns();

  double total_thrust = 0.0;
  Vec3 torque = Vec3::Zero();
  Derivative d;
  for (int i = 0; i < kMotorCount; ++i) {
    const double thrust = s.motor_thrust[i];
    total_thrust += thrust;
    // r x (0, 0, T) = (y T, -x T, 0), plus the propeller's reaction torque.
    torque += Vec3(motor_positions_[i].y() * thrust, -motor_positions_[i].x() * thrust,
                   yaw_signs[i] * params_.yaw_torque_per_thrust_m * thrust);
    d.thrust_rate[i] = (commands[i] * max_motor_thrust_ - thrust) / params_.motor_time_constant_s;
  }
  const Vec3 airspeed_body = R.transpose() * (s.velocity - wind);
  const Vec3 force_body =
      Vec3(0.0, 0.0, total_thrust) - params_.rotor_drag_n_per_mps.cwiseProduct(airspeed_body);

  d.velocity = s.velocity;
  d.acceleration = (R * force_body + external_force) / params_.mass_kg + Vec3(0.0, 0.0, -kGravity);
  const Vec3& w = s.body_rate;
  d.angular_acceleration = inertia_inverse_ * (torque - w.cross(inertia_ * w));
  const Quat q_dot_half = q * Quat(0.0, w.x(), w.y(), w.z());
  d.orientation_rate = 0.5 * q_dot_half.coeffs();
  return d;
}

namespace {

QuadrotorState advanced(const QuadrotorState& s, const auto& d, double h) {
  QuadrotorState out;
  out.position = s.position + h * d.velocity;
  out.velocity = s.velocity + h * d.acceleration;
  out.orientation.coeffs() = s.orientation.coeffs() + h * d.orientation_rate;
  out.body_rate = s.body_rate + h * d.angular_acceleration;
  for (int i = 0; i < kMotorCount; ++i) out.motor_thrust[i] = s.motor_thrust[i] + h * d.thrust_rate[i];
  return out;
}

}  // namespace

void Quadrotor::step(const MotorArray& motor_commands, const Vec3& wind_velocity,
                     const Vec3& external_force) {
  MotorArray u{};
  for (int i = 0; i < kMotorCount; ++i) {
    if (!std::isfinite(motor_commands[i]))
      throw std::invalid_argument("Quadrotor::step: non-finite motor command");
    u[i] = std::clamp(motor_commands[i], 0.0, 1.0);
  }
  if (!wind_velocity.allFinite() || !external_force.allFinite()) {
    throw std::invalid_argument("Quadrotor::step: non-finite wind or external force");
  }

  if (landed_) {
    stepLanded(u);
    return;
  }
  const double h = dt_s_;
  const Derivative k1 = derivative(state_, u, wind_velocity, external_force);
  const Derivative k2 = derivative(advanced(state_, k1, 0.5 * h), u, wind_velocity, external_force);
  const Derivative k3 = derivative(advanced(state_, k2, 0.5 * h), u, wind_velocity, external_force);
  const Derivative k4 = derivative(advanced(state_, k3, h), u, wind_velocity, external_force);

  const double w = h / 6.0;
  state_.position += w * (k1.velocity + 2.0 * k2.velocity + 2.0 * k3.velocity + k4.velocity);
  state_.velocity += w * (k1.acceleration + 2.0 * k2.acceleration + 2.0 * k3.acceleration + k4.acceleration);
  state_.orientation.coeffs() +=
      w * (k1.orientation_rate + 2.0 * k2.orientation_rate + 2.0 * k3.orientation_rate + k4.orientation_rate);
  state_.orientation.normalize();
  state_.body_rate += w * (k1.angular_acceleration + 2.0 * k2.angular_acceleration +
                           2.0 * k3.angular_acceleration + k4.angular_acceleration);
  for (int i = 0; i < kMotorCount; ++i) {
    state_.motor_thrust[i] =
        std::max(0.0, state_.motor_thrust[i] + w * (k1.thrust_rate[i] + 2.0 * k2.thrust_rate[i] +
                                                    2.0 * k3.thrust_rate[i] + k4.thrust_rate[i]));
  }
  time_ += period_;

  const Derivative end = derivative(state_, u, wind_velocity, external_force);
  linear_acceleration_ = end.acceleration;
  angular_acceleration_ = end.angular_acceleration;
}

void Quadrotor::land(double ground_height) {
  const MotorArray thrust = state_.motor_thrust;
  state_ =
      QuadrotorState::standing(params_, state_.position.head<2>(), ground_height, yawOf(state_.orientation));
  state_.motor_thrust = thrust;
  linear_acceleration_.setZero();
  angular_acceleration_.setZero();
  landed_ = true;
}

void Quadrotor::stepLanded(const MotorArray& u) {
  // The motors' first-order lag, exact over the period; the gear holds the frame still.
  const double decay = std::exp(-dt_s_ / params_.motor_time_constant_s);
  double total = 0.0;
  for (int i = 0; i < kMotorCount; ++i) {
    const double target = u[i] * max_motor_thrust_;
    state_.motor_thrust[i] = target + (state_.motor_thrust[i] - target) * decay;
    total += state_.motor_thrust[i];
  }
  time_ += period_;
  if (total > params_.mass_kg * kGravity) landed_ = false;  // lifts off from the next step
}

RigidBodyMotion Quadrotor::motion() const {
  double total = 0.0;
  for (double t : state_.motor_thrust) total += t;
  return {state_.orientation, state_.body_rate, angular_acceleration_, linear_acceleration_,
          total / (kMotorCount * hover_motor_thrust_)};
}

msgs::Odometry Quadrotor::truthOdometry() const {
  msgs::Odometry odom;
  odom.stamp = time_;
  odom.position = state_.position;
  odom.orientation = state_.orientation;
  odom.velocity = state_.velocity;
  odom.acceleration = linear_acceleration_;
  odom.angular_velocity = state_.body_rate;
  odom.source = msgs::OdometrySource::GroundTruth;
  return odom;
}

}  // namespace slopenav::vehicle
