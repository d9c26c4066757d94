#pragma once
// Shared pieces of the controller tests: corridors, paths, odometry, and a kinematic vehicle that
// realises a command with the lags of a multicopter (closed_loop_fixture.hpp flies the real
// vehicle model).

#include <cmath>

#include "slopenav/control/mpc_controller.hpp"

namespace slopenav::control::testing {

inline msgs::Corridor boxCorridor(const Vec3& lo, const Vec3& hi, TimeNs stamp = 0) {
  msgs::Corridor c;
  c.stamp = stamp;
  c.seed = 0.5 * (lo + hi);
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 n = Vec3::Zero();
    n[axis] = 1.0;
    c.faces.push_back({n, hi[axis]});
    c.faces.push_back({-n, -lo[axis]});
  }
  return c;
}

inline msgs::ReferencePath straightPath(const Vec3& from, const Vec3& to, double speed, TimeNs stamp = 0) {
  msgs::ReferencePath p;
  p.stamp = stamp;
  p.points = {from, to};
  p.goal = to;
  p.reference_speed = speed;
  p.yaw_reference = 0.0;
  return p;
}

inline msgs::Odometry odometryOf(const KinematicState& s, TimeNs stamp, double yaw = 0.0) {
  msgs::Odometry o;
  o.stamp = stamp;
  o.position = s.position;
  o.velocity = s.velocity;
  o.acceleration = s.acceleration;
  o.orientation = yawRotation(yaw);
  return o;
}

/// p'' = a, realising a command as a multicopter does: the horizontal acceleration is the
/// attitude, which integrates the body rates, so it integrates the commanded jerk (followed
/// through the rate loop's lag); the vertical acceleration is the thrust, which follows the
/// commanded one through the motors' lag.
struct LaggedVehicle {
  KinematicState state;
  Vec3 jerk = Vec3::Zero();  // realised horizontal jerk
  double rate_lag = 0.04;    // s, the rate autopilot's time constant
  double thrust_lag = 0.03;  // s, the simulated motors' time constant

  void step(const Command& command, double dt) {
    const double rate_gain = 1.0 - std::exp(-dt / rate_lag);
    jerk.head<2>() += (command.jerk_setpoint.head<2>() - jerk.head<2>()) * rate_gain;
    Vec3 a_next = state.acceleration;
    a_next.head<2>() += jerk.head<2>() * dt;
    a_next.z() +=
        (command.acceleration_setpoint.z() - state.acceleration.z()) * (1.0 - std::exp(-dt / thrust_lag));
    state.position += state.velocity * dt + (2.0 * state.acceleration + a_next) * dt * dt / 6.0;
    state.velocity += 0.5 * (state.acceleration + a_next) * dt;
    state.acceleration = a_next;
  }
};

/// True when the command is finite and within the flatness clamps.
inline bool commandIsBounded(const Command& cmd, const FlatnessConfig& f) {
  const msgs::BodyRateThrust& out = cmd.output;
  return out.body_rate.allFinite() && std::isfinite(out.throttle) && out.throttle >= f.throttle_min &&
         out.throttle <= f.throttle_max && out.body_rate.head<2>().norm() <= f.max_roll_pitch_rate + 1e-9 &&
         std::abs(out.body_rate.z()) <= f.max_yaw_rate + 1e-9;
}

}  // namespace slopenav::control::testing
