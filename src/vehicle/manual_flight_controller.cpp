#include "slopenav/vehicle/manual_flight_controller.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::vehicle {

ManualFlightParams ManualFlightParams::fromYaml(const ConfigNode& node) {
  ManualFlightParams p;
  node.read("full_stick_speed_mps", p.full_stick_speed_mps, Range{0.0, 30.0, true, false});
  node.read("full_stick_climb_mps", p.full_stick_climb_mps, Range{0.0, 10.0, true, false});
  node.readDegrees("full_stick_yaw_rate_deg_s", p.full_stick_yaw_rate, Range{0.0, 720.0, true, false});
  std::vector<double> gains(p.gain_factors.begin(), p.gain_factors.end());
  node.read("gain_factors", gains, Range{0.0, 5.0, true, false}, 3);
  std::copy(gains.begin(), gains.end(), p.gain_factors.begin());
  node.read("deadband", p.deadband, Range{0.0, 0.5, false, true});
  node.read("setpoint_acceleration_horizontal", p.setpoint_acceleration_horizontal,
            Range{0.0, 30.0, true, false});
  node.read("setpoint_acceleration_vertical", p.setpoint_acceleration_vertical,
            Range{0.0, 30.0, true, false});
  node.read("velocity_kp_horizontal", p.velocity_kp_horizontal, Range{0.0, 20.0, true, false});
  node.read("velocity_kp_vertical", p.velocity_kp_vertical, Range{0.0, 20.0, true, false});
  node.read("velocity_ki", p.velocity_ki, Range::closed(0.0, 20.0));
  node.read("velocity_integral_limit", p.velocity_integral_limit, Range::closed(0.0, 10.0));
  node.read("acceleration_kd", p.acceleration_kd, Range::closed(0.0, 1.0));
  node.readDegrees("max_tilt_deg", p.max_tilt, Range{0.0, 70.0, true, false});
  node.read("max_climb_acceleration", p.max_climb_acceleration, Range{0.0, 30.0, true, false});
  node.read("max_descent_acceleration", p.max_descent_acceleration, Range{0.0, kGravity, true, true});
  node.read("attitude_gain_tilt", p.attitude_gain_tilt, Range{0.0, 50.0, true, false});
  node.read("attitude_gain_yaw", p.attitude_gain_yaw, Range{0.0, 50.0, true, false});
  node.readDegrees("max_tilt_rate_deg_s", p.max_tilt_rate, Range{0.0, 2000.0, true, false});
  node.readDegrees("max_yaw_rate_deg_s", p.max_yaw_rate, Range{0.0, 2000.0, true, false});
  node.read("hover_throttle", p.hover_throttle, Range{0.0, 1.0, true, true});
  node.read("min_throttle", p.min_throttle, Range::closed(0.0, 1.0));
  node.read("max_throttle", p.max_throttle, Range{0.0, 1.0, true, false});
  node.read("joystick_timeout_s", p.joystick_timeout_s, Range{0.0, 10.0, true, false});
  if (p.min_throttle >= p.max_throttle) node.fail("min_throttle", "must be below max_throttle");
  if (p.hover_throttle <= p.min_throttle || p.hover_throttle >= p.max_throttle) {
    node.fail("hover_throttle", "must lie between min_throttle and max_throttle");
  }
  return p;
}

ManualFlightController::ManualFlightController(const ManualFlightParams& params) : params_(params) {}

double ManualFlightController::shapedStick(double value) const {
  const double v = std::clamp(value, -1.0, 1.0);
  if (std::abs(v) <= params_.deadband) return 0.0;
  // Rescale beyond the deadband so that the output is continuous and full stick stays 1.
  return std::copysign((std::abs(v) - params_.deadband) / (1.0 - params_.deadband), v);
}

msgs::BodyRateThrust ManualFlightController::update(TimeNs t, const msgs::Odometry& odometry,
                                                    const msgs::JoystickCommand& joystick) {
  msgs::BodyRateThrust out;
  out.stamp = t;
  const bool odometry_valid = odometry.position.allFinite() && odometry.velocity.allFinite() &&
                              odometry.orientation.coeffs().allFinite() && odometry.orientation.norm() > 0.5;
  if (!odometry_valid) {
    ++rejected_odometry_;
    out.throttle = params_.hover_throttle;
    return out;
  }
  const Quat q = odometry.orientation.normalized();
  const double yaw = yawOf(q);
  double dt = 0.0;
  const bool first_update = !initialised_;
  if (first_update) {
    initialised_ = true;
    yaw_setpoint_ = yaw;
  } else if (t > last_time_) {
    dt = std::min(toSeconds(t - last_time_), 0.1);  // a long gap does not wind anything up
  }
  last_time_ = t;

  // Sticks: centred when invalid or stale.
  double forward = 0.0, left = 0.0, up = 0.0, yaw_stick = 0.0;
  const bool joystick_finite = std::isfinite(joystick.forward) && std::isfinite(joystick.left) &&
                               std::isfinite(joystick.up) && std::isfinite(joystick.yaw);
  const bool joystick_stale = toSeconds(t - joystick.stamp) > params_.joystick_timeout_s;
  if (!joystick_finite) {
    ++rejected_joystick_;
  } else if (joystick_stale) {
    ++stale_joystick_;
  } else {
    forward = shapedStick(joystick.forward);
    left = shapedStick(joystick.left);
    up = shapedStick(joystick.up);
    yaw_stick = shapedStick(joystick.yaw);
  }
  const double gain = params_.gain_factors[std::clamp(joystick.gain_level, 0, 2)];

  // Velocity target in the yaw frame, rotated into the world; the setpoint ramps toward it.
  const Vec3 v_yaw_frame(forward * params_.full_stick_speed_mps * gain,
                         left * params_.full_stick_speed_mps * gain,
                         up * params_.full_stick_climb_mps * gain);
  const Vec3 target = yawRotation(yaw) * v_yaw_frame;
  Vec3 ramp = target - velocity_setpoint_;
  const double max_horizontal_step = params_.setpoint_acceleration_horizontal * dt;
  const double horizontal_step = ramp.head<2>().norm();
  if (horizontal_step > max_horizontal_step) ramp.head<2>() *= max_horizontal_step / horizontal_step;
  ramp.z() = std::clamp(ramp.z(), -params_.setpoint_acceleration_vertical * dt,
                        params_.setpoint_acceleration_vertical * dt);
  if (first_update) {
    velocity_setpoint_ = odometry.velocity;  // start from the present motion
    ramp.setZero();
  } else {
    velocity_setpoint_ += ramp;
  }
  const Vec3 feed_forward = dt > 0.0 ? Vec3(ramp / dt) : Vec3::Zero();
  const double yaw_rate_sp = yaw_stick * params_.full_stick_yaw_rate;
  // The setpoint leads the heading by at most a bounded angle, so a blocked yaw cannot wind up.
  constexpr double kMaxYawLead = degToRad(30.0);
  yaw_setpoint_ =
      yaw + std::clamp(wrapAngle(yaw_setpoint_ + yaw_rate_sp * dt - yaw), -kMaxYawLead, kMaxYawLead);

  // Velocity loop.
  const Vec3 error = velocity_setpoint_ - odometry.velocity;
  const Vec3 measured_acceleration = odometry.acceleration.allFinite() ? odometry.acceleration : Vec3::Zero();
  Vec3 accel(params_.velocity_kp_horizontal * error.x(), params_.velocity_kp_horizontal * error.y(),
             params_.velocity_kp_vertical * error.z());
  accel += feed_forward + velocity_integral_ - params_.acceleration_kd * measured_acceleration;
  const double max_horizontal = kGravity * std::tan(params_.max_tilt);
  const double horizontal = std::hypot(accel.x(), accel.y());
  const bool horizontal_saturated = horizontal > max_horizontal;
  if (horizontal_saturated) accel.head<2>() *= max_horizontal / horizontal;
  const bool vertical_saturated =
      accel.z() > params_.max_climb_acceleration || accel.z() < -params_.max_descent_acceleration;
  accel.z() = std::clamp(accel.z(), -params_.max_descent_acceleration, params_.max_climb_acceleration);
  // Integrate only where the output is not limited (anti-windup).
  if (!horizontal_saturated) velocity_integral_.head<2>() += params_.velocity_ki * error.head<2>() * dt;
  if (!vertical_saturated) velocity_integral_.z() += params_.velocity_ki * error.z() * dt;
  velocity_integral_ =
      velocity_integral_.cwiseMax(-params_.velocity_integral_limit).cwiseMin(params_.velocity_integral_limit);

  // Attitude and thrust (the flatness construction: z along the thrust, x toward the heading).
  const Vec3 thrust_accel = accel + Vec3(0.0, 0.0, kGravity);
  const Vec3 z_des = thrust_accel.normalized();
  const Vec3 x_heading(std::cos(yaw_setpoint_), std::sin(yaw_setpoint_), 0.0);
  const Vec3 y_des = z_des.cross(x_heading).normalized();
  const Vec3 x_des = y_des.cross(z_des);
  Mat3 r_des;
  r_des << x_des, y_des, z_des;
  const Quat q_des(r_des);
  const Vec3 z_body = q * Vec3::UnitZ();
  out.throttle = std::clamp(params_.hover_throttle * thrust_accel.dot(z_body) / kGravity,
                            params_.min_throttle, params_.max_throttle);

  Quat q_err = q.conjugate() * q_des;
  if (q_err.w() < 0.0) q_err.coeffs() = -q_err.coeffs();
  const Vec3 err = 2.0 * q_err.vec();
  Vec3 rates(params_.attitude_gain_tilt * err.x(), params_.attitude_gain_tilt * err.y(),
             params_.attitude_gain_yaw * err.z());
  rates += q.conjugate() * Vec3(0.0, 0.0, yaw_rate_sp);
  rates.head<2>() = rates.head<2>().cwiseMax(-params_.max_tilt_rate).cwiseMin(params_.max_tilt_rate);
  rates.z() = std::clamp(rates.z(), -params_.max_yaw_rate, params_.max_yaw_rate);
  out.body_rate = rates;
  return out;
}

}  // namespace slopenav::vehicle
