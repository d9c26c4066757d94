#pragma once
// The pilot's sticks to a local goal and a yaw reference: the paper's eq. (9) and (10).
//
//   v_joy = gain * (shape(forward) * s_x, shape(left) * s_y, shape(up) * s_z)   (yaw frame, FLU)
//   w     = shape(yaw) * w_max
//   p_g   = R(psi, 0, 0) * v_joy * dt_goal + p_odom                            (eq. 9)
//   psi_r = wrap(psi + w * dt_yaw)                                              (eq. 10)
//   v_r   = |v_joy|  (the speed the MPC samples the reference path at)
//
// shape() applies the deadband and rescales the rest of the travel to [0, 1], so the command is
// continuous at the deadband's edge and full stick still gives full speed.

#include <array>
#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/msgs/joystick.hpp"

namespace slopenav::planning {

struct JoystickMappingParams {
  double deadband = 0.1;          ///< stick fraction read as zero, [0, 0.5)
  double stick_tolerance = 0.05;  ///< |stick| up to 1 + this is clamped to 1; beyond is invalid input
  /// Speed at full stick on gain level 0, m/s, per yaw-frame axis (forward, left, up).
  Vec3 full_stick_speed{1.4, 1.4, 0.8};
  /// Speed multiplier per position (0, 1, 2) of the gain switch.
  std::array<double, 3> gain_levels{1.0, 1.5, 2.0};
  double max_yaw_rate = 2.0;    ///< rad/s at full yaw stick (not scaled by the gain switch)
  double goal_lookahead = 1.5;  ///< s, the dt of eq. (9)
  double yaw_lookahead = 1.0;   ///< s, the dt of eq. (10)

  /// Reads the `joystick` section of planner.yaml.
  static JoystickMappingParams fromYaml(const ConfigNode& node);
};

enum class JoystickStatus : std::uint8_t {
  Ok,
  NonFiniteStick,    ///< a stick is NaN or infinite
  StickOutOfRange,   ///< a stick is beyond [-1 - tolerance, 1 + tolerance]
  InvalidGainLevel,  ///< the gain switch is not 0, 1 or 2
  NonFiniteState,    ///< the odometry position or yaw is NaN or infinite
};
const char* toString(JoystickStatus status);

/// The local goal of one joystick command. When `status` is not Ok nothing else is meaningful
/// beyond a hold (goal = current position, zero speed): the caller brakes and counts it.
struct LocalGoal {
  JoystickStatus status = JoystickStatus::Ok;
  Vec3 velocity_yaw_frame = Vec3::Zero();  ///< v_joy, m/s, yaw frame (FLU)
  double yaw_rate = 0.0;                   ///< w, rad/s
  Vec3 goal = Vec3::Zero();                ///< p_g, world frame, m
  double yaw_reference = 0.0;              ///< psi_r, rad, in (-pi, pi]
  double reference_speed = 0.0;            ///< v_r = |v_joy|, m/s

  bool valid() const { return status == JoystickStatus::Ok; }
};

class JoystickMapping {
 public:
  explicit JoystickMapping(const JoystickMappingParams& params = {});

  const JoystickMappingParams& params() const { return params_; }

  /// Maps one command given the vehicle's position (world) and yaw (rad).
  LocalGoal map(const msgs::JoystickCommand& command, const Vec3& position, double yaw) const;

  /// Deadband and rescaling of one stick value in [-1, 1].
  double shapeStick(double stick) const;

 private:
  JoystickMappingParams params_;
};

}  // namespace slopenav::planning
