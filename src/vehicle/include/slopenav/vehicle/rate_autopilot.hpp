#pragma once
// The body-rate autopilot, like a PX4 multicopter rate loop (the `rate_autopilot` section of
// config/vehicle.yaml).
//
// Per axis (p, q, r): angular acceleration = kp e + ki integral(e) - kd d(rate)/dt + kff rate_sp,
// e = rate_sp - rate (derivative on the measurement, as PX4). It becomes a torque through the
// inertia plus the gyroscopic term w x I w, and the X mixer turns torque and the collective
// throttle into four motor commands. The integral is clamped and frozen on an axis while the
// mixer saturates it (anti-windup).
//
// It reads the body rate from the true state: PX4 closes this loop on its own filtered gyro at
// kHz rates; we assume that loop is fast and clean. It runs at the dynamics rate.
//
// A command with a non-finite value is rejected and counted; the last valid command is kept
// (initially zero rates, zero throttle). Rates are clamped to the configured maxima.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"
#include "slopenav/vehicle/mixer.hpp"
#include "slopenav/vehicle/quadrotor_params.hpp"

namespace slopenav::vehicle {

struct RateAutopilotParams {
  Vec3 kp_per_s{40.0, 40.0, 10.0};              ///< rad/s^2 per rad/s of rate error
  Vec3 ki_per_s2{5.0, 5.0, 1.0};                ///< rad/s^2 per rad of integrated error
  Vec3 kd{1.0, 1.0, 0.0};                       ///< rad/s^2 per rad/s^2 of measured rate change
  Vec3 kff_per_s{0.0, 0.0, 0.0};                ///< rad/s^2 per rad/s of rate setpoint
  Vec3 integral_limit_rad_s2{10.0, 10.0, 5.0};  ///< clamp of the integral term
  Vec3 max_rate{degToRad(220.0), degToRad(220.0), degToRad(200.0)};  ///< rad/s (yaml: *_deg_s)
  /// Largest raise of the collective to keep roll/pitch authority at low throttle.
  double max_thrust_boost = 0.1;

  static RateAutopilotParams fromYaml(const ConfigNode& node);
};

class RateAutopilot {
 public:
  RateAutopilot(const RateAutopilotParams& params, const QuadrotorParams& vehicle);

  /// One control step: the command, the measured body rate (rad/s) and the time since the
  /// previous step (s, > 0). Returns the motor commands.
  const MotorArray& update(const msgs::BodyRateThrust& command, const Vec3& body_rate, double dt_s);

  /// Clears the integral and the derivative memory (e.g. when disarmed).
  void reset();

  const MixerOutput& lastMix() const { return last_mix_; }
  std::uint64_t rejectedCommands() const { return rejected_commands_; }

 private:
  RateAutopilotParams params_;
  QuadXMixer mixer_;
  Mat3 inertia_;
  msgs::BodyRateThrust last_valid_;
  Vec3 integral_ = Vec3::Zero();
  Vec3 previous_rate_ = Vec3::Zero();
  bool has_previous_rate_ = false;
  MixerOutput last_mix_;
  std::uint64_t rejected_commands_ = 0;
};

}  // namespace slopenav::vehicle
