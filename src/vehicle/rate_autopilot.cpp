#include "slopenav/vehicle/rate_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopenav::vehicle {

RateAutopilotParams RateAutopilotParams::fromYaml(const ConfigNode& node) {
  RateAutopilotParams p;
  node.read("kp_per_s", p.kp_per_s, Range::closed(0.0, 500.0));
  node.read("ki_per_s2", p.ki_per_s2, Range::closed(0.0, 5000.0));
  node.read("kd", p.kd, Range::closed(0.0, 10.0));
  node.read("kff_per_s", p.kff_per_s, Range::closed(0.0, 100.0));
  node.read("integral_limit_rad_s2", p.integral_limit_rad_s2, Range::closed(0.0, 1000.0));
  Vec3 max_rate_deg = p.max_rate * (180.0 / kPi);
  node.read("max_rate_deg_s", max_rate_deg, Range{0.0, 2000.0, true, false});
  p.max_rate = max_rate_deg * (kPi / 180.0);
  node.read("max_thrust_boost", p.max_thrust_boost, Range::closed(0.0, 1.0));
  return p;
}

RateAutopilot::RateAutopilot(const RateAutopilotParams& params, const QuadrotorParams& vehicle)
    : params_(params),
      mixer_(vehicle, params.max_thrust_boost),
      inertia_(vehicle.inertia_kgm2.asDiagonal()) {}

void RateAutopilot::reset() {
  integral_.setZero();
  has_previous_rate_ = false;
  last_mix_ = MixerOutput{};
}

const MotorArray& RateAutopilot::update(const msgs::BodyRateThrust& command, const Vec3& body_rate,
                                        double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) throw std::invalid_argument("RateAutopilot: dt must be > 0");
  if (!body_rate.allFinite()) throw std::invalid_argument("RateAutopilot: non-finite body rate");
  if (command.body_rate.allFinite() && std::isfinite(command.throttle)) {
    last_valid_ = command;
  } else {
    ++rejected_commands_;
  }
  const Vec3 rate_sp = last_valid_.body_rate.cwiseMax(-params_.max_rate).cwiseMin(params_.max_rate);
  const double throttle = std::clamp(last_valid_.throttle, 0.0, 1.0);

  const Vec3 error = rate_sp - body_rate;
  const Vec3 rate_change = has_previous_rate_ ? Vec3((body_rate - previous_rate_) / dt_s) : Vec3::Zero();
  previous_rate_ = body_rate;
  has_previous_rate_ = true;

  // Anti-windup: an axis the mixer could not honour last time does not integrate.
  const bool frozen[3] = {last_mix_.roll_pitch_saturated, last_mix_.roll_pitch_saturated,
                          last_mix_.yaw_saturated};
  for (int axis = 0; axis < 3; ++axis) {
    if (!frozen[axis]) integral_[axis] += params_.ki_per_s2[axis] * error[axis] * dt_s;
  }
  integral_ = integral_.cwiseMax(-params_.integral_limit_rad_s2).cwiseMin(params_.integral_limit_rad_s2);

  const Vec3 angular_acceleration = params_.kp_per_s.cwiseProduct(error) + integral_ -
                                    params_.kd.cwiseProduct(rate_change) +
                                    params_.kff_per_s.cwiseProduct(rate_sp);
  const Vec3 torque = inertia_ * angular_acceleration + body_rate.cross(inertia_ * body_rate);
  last_mix_ = mixer_.mix(throttle, torque);
  return last_mix_.commands;
}

}  // namespace slopenav::vehicle
