#include "slopenav/planning/joystick_mapping.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace slopenav::planning {

JoystickMappingParams JoystickMappingParams::fromYaml(const ConfigNode& node) {
  JoystickMappingParams p;
  node.read("deadband", p.deadband, Range{0.0, 0.5, false, true});
  node.read("stick_tolerance", p.stick_tolerance, Range::closed(0.0, 0.5));
  node.read("full_stick_speed", p.full_stick_speed, Range::closed(0.0, 10.0));
  std::vector<double> gains(p.gain_levels.begin(), p.gain_levels.end());
  node.read("gain_levels", gains, Range{0.0, 5.0, true, false}, p.gain_levels.size());
  for (std::size_t i = 0; i < p.gain_levels.size(); ++i) p.gain_levels[i] = gains[i];
  node.readDegrees("max_yaw_rate_deg", p.max_yaw_rate, Range::closed(0.0, 360.0));
  node.read("goal_lookahead_s", p.goal_lookahead, Range{0.0, 5.0, true, false});
  node.read("yaw_lookahead_s", p.yaw_lookahead, Range{0.0, 5.0, true, false});
  // psi_r - psi is wrapped downstream (eq. 13); beyond half a turn it would flip direction.
  if (p.max_yaw_rate * p.yaw_lookahead >= kPi) {
    node.fail("yaw_lookahead_s",
              "max_yaw_rate_deg * yaw_lookahead_s must stay below 180 degrees, or a full "
              "yaw stick would turn the wrong way");
  }
  return p;
}

const char* toString(JoystickStatus status) {
  switch (status) {
    case JoystickStatus::Ok:
      return "ok";
    case JoystickStatus::NonFiniteStick:
      return "non_finite_stick";
    case JoystickStatus::StickOutOfRange:
      return "stick_out_of_range";
    case JoystickStatus::InvalidGainLevel:
      return "invalid_gain_level";
    case JoystickStatus::NonFiniteState:
      return "non_finite_state";
  }
  return "unknown";
}

JoystickMapping::JoystickMapping(const JoystickMappingParams& params) : params_(params) {
  if (!(params.deadband >= 0.0 && params.deadband < 1.0) || !(params.stick_tolerance >= 0.0)) {
    throw std::invalid_argument("joystick parameters: need deadband in [0, 1) and stick_tolerance >= 0");
  }
}

double JoystickMapping::shapeStick(double stick) const {
  const double magnitude = std::fabs(stick);
  if (magnitude <= params_.deadband) return 0.0;
  return std::copysign((std::fmin(magnitude, 1.0) - params_.deadband) / (1.0 - params_.deadband), stick);
}

LocalGoal JoystickMapping::map(const msgs::JoystickCommand& command, const Vec3& position, double yaw) const {
  LocalGoal out;
  out.goal = position;
  out.yaw_reference = yaw;
  const auto fail = [&out](JoystickStatus status) {
    out.status = status;
    return out;
  };
  if (!allFinite(position) || !std::isfinite(yaw)) {
    out.yaw_reference = 0.0;
    return fail(JoystickStatus::NonFiniteState);
  }
  out.yaw_reference = wrapAngle(yaw);
  const double sticks[4] = {command.forward, command.left, command.up, command.yaw};
  for (const double s : sticks) {
    if (!std::isfinite(s)) return fail(JoystickStatus::NonFiniteStick);
  }
  for (const double s : sticks) {
    if (std::fabs(s) > 1.0 + params_.stick_tolerance) return fail(JoystickStatus::StickOutOfRange);
  }
  if (command.gain_level < 0 || command.gain_level >= static_cast<int>(params_.gain_levels.size())) {
    return fail(JoystickStatus::InvalidGainLevel);
  }

  const double gain = params_.gain_levels[static_cast<std::size_t>(command.gain_level)];
  out.velocity_yaw_frame =
      gain * Vec3(shapeStick(command.forward), shapeStick(command.left), shapeStick(command.up))
                 .cwiseProduct(params_.full_stick_speed);
  out.yaw_rate = shapeStick(command.yaw) * params_.max_yaw_rate;
  out.goal = yawRotation(yaw) * out.velocity_yaw_frame * params_.goal_lookahead + position;  // eq. (9)
  out.yaw_reference = wrapAngle(yaw + out.yaw_rate * params_.yaw_lookahead);                 // eq. (10)
  out.reference_speed = out.velocity_yaw_frame.norm();
  return out;
}

}  // namespace slopenav::planning
