#pragma once
// Test harness: the manual flight controller (100 Hz) on the rate autopilot and the quadrotor
// (1 kHz), fed with the true state, as the simulator will glue them.

#include "slopenav/vehicle/manual_flight_controller.hpp"
#include "slopenav/vehicle/quadrotor.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"

namespace slopenav::vehicle::testing {

class ClosedLoopVehicle {
 public:
  explicit ClosedLoopVehicle(const QuadrotorState& start, const QuadrotorParams& params = {},
                             const ManualFlightParams& manual = {}, const RateAutopilotParams& rates = {})
      : quadrotor_(params, start), autopilot_(rates, params), manual_(manual) {
    rate_command_.throttle = params.hoverThrottle();
  }

  /// One dynamics tick with the joystick command in force.
  void tick(const msgs::JoystickCommand& joystick, const Vec3& wind = Vec3::Zero()) {
    const TimeNs t = quadrotor_.time();
    if (t % kControlPeriod == 0) rate_command_ = manual_.update(t, quadrotor_.truthOdometry(), joystick);
    const MotorArray& motors =
        autopilot_.update(rate_command_, quadrotor_.state().body_rate, toSeconds(quadrotor_.period()));
    quadrotor_.step(motors, wind);
  }

  /// Runs `seconds` with a fixed joystick whose stamp follows the clock.
  void run(double seconds, msgs::JoystickCommand joystick, const Vec3& wind = Vec3::Zero()) {
    const TimeNs end = quadrotor_.time() + fromSeconds(seconds);
    while (quadrotor_.time() < end) {
      joystick.stamp = quadrotor_.time();
      tick(joystick, wind);
    }
  }

  const Quadrotor& quadrotor() const { return quadrotor_; }
  const ManualFlightController& manual() const { return manual_; }

  static constexpr TimeNs kControlPeriod = 10'000'000;  // 100 Hz

 private:
  Quadrotor quadrotor_;
  RateAutopilot autopilot_;
  ManualFlightController manual_;
  msgs::BodyRateThrust rate_command_;
};

}  // namespace slopenav::vehicle::testing
