#pragma once
// The simple unassisted flight mode (no obstacle avoidance), so the simulator can be flown
// before the navigation stack exists (the `manual_flight` section of config/vehicle.yaml).
//
//   sticks -> velocity target in the yaw frame (deadband, full-stick speeds, gain switch)
//          -> velocity setpoint: the target approached at a bounded acceleration, which is fed
//             forward (so the loop's error, and its integral, stay small in manoeuvres)
//          -> acceleration: a = a_ff + kp (v_sp - v) + ki integral(v_sp - v) - kd a_measured
//             (PD on the velocity error, derivative taken on the measurement; the small
//             integral holds against wind and drag), limited by a tilt angle and vertical bounds
//          -> attitude: body z along a + g, heading = the yaw setpoint (integrated yaw stick)
//             collective throttle = hover_throttle * (a + g) . z_body / g
//          -> body rates from the attitude error (quaternion error times a gain, plus the
//             yaw-rate feed-forward) -> msgs::BodyRateThrust.
//
// Safety: a non-finite joystick value or a joystick older than joystick_timeout_s means
// "sticks centred" (brake and hold); a non-finite state estimate gives zero rates at the hover
// throttle. Both are counted.

#include <array>
#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/odometry.hpp"

namespace slopenav::vehicle {

struct ManualFlightParams {
  double full_stick_speed_mps = 2.0;                  ///< horizontal speed at full stick, gain level 0
  double full_stick_climb_mps = 1.0;                  ///< vertical speed at full stick, gain level 0
  double full_stick_yaw_rate = 2.0;                   ///< rad/s (yaml: full_stick_yaw_rate_deg_s)
  std::array<double, 3> gain_factors{1.0, 1.5, 2.0};  ///< per gain switch position
  double deadband = 0.05;                             ///< stick magnitude treated as centred
  double setpoint_acceleration_horizontal = 4.0;      ///< m/s^2, ramp of the velocity setpoint
  double setpoint_acceleration_vertical = 3.0;        ///< m/s^2
  double velocity_kp_horizontal = 2.0;                ///< 1/s
  double velocity_kp_vertical = 3.0;                  ///< 1/s
  double velocity_ki = 1.0;                           ///< 1/s^2
  double velocity_integral_limit = 5.0;               ///< m/s^2
  double acceleration_kd = 0.05;                      ///< s
  double max_tilt = degToRad(35.0);                   ///< rad (yaml: max_tilt_deg)
  double max_climb_acceleration = 5.0;                ///< m/s^2
  double max_descent_acceleration = 4.0;              ///< m/s^2
  double attitude_gain_tilt = 8.0;                    ///< 1/s
  double attitude_gain_yaw = 3.0;                     ///< 1/s
  double max_tilt_rate = degToRad(200.0);             ///< rad/s (yaml: max_tilt_rate_deg_s)
  double max_yaw_rate = degToRad(150.0);              ///< rad/s (yaml: max_yaw_rate_deg_s)
  double hover_throttle = 1.0 / 3.0;                  ///< weight / max thrust of the vehicle
  double min_throttle = 0.05;
  double max_throttle = 0.9;
  double joystick_timeout_s = 0.5;

  static ManualFlightParams fromYaml(const ConfigNode& node);
};

class ManualFlightController {
 public:
  explicit ManualFlightController(const ManualFlightParams& params);

  /// One control step at time t from the state estimate and the latest joystick command.
  msgs::BodyRateThrust update(TimeNs t, const msgs::Odometry& odometry,
                              const msgs::JoystickCommand& joystick);

  /// The velocity setpoint of the last update (world, m/s) and the yaw setpoint (rad).
  const Vec3& velocitySetpoint() const { return velocity_setpoint_; }
  double yawSetpoint() const { return yaw_setpoint_; }

  std::uint64_t rejectedJoystick() const { return rejected_joystick_; }
  std::uint64_t staleJoystick() const { return stale_joystick_; }
  std::uint64_t rejectedOdometry() const { return rejected_odometry_; }

 private:
  double shapedStick(double value) const;

  ManualFlightParams params_;
  bool initialised_ = false;
  TimeNs last_time_ = 0;
  double yaw_setpoint_ = 0.0;
  Vec3 velocity_setpoint_ = Vec3::Zero();
  Vec3 velocity_integral_ = Vec3::Zero();
  std::uint64_t rejected_joystick_ = 0;
  std::uint64_t stale_joystick_ = 0;
  std::uint64_t rejected_odometry_ = 0;
};

}  // namespace slopenav::vehicle
