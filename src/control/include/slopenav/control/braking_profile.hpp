#pragma once
// The maximal stop: per axis, the time-optimal jerk-limited stop from (v0, a0) to zero velocity
// and zero acceleration within the MPC's acceleration and jerk limits, in closed form. It says
// where the fastest possible stop ends and what it must overshoot: the hold point of the brake in
// a corridor and the relaxation of an infeasible QP are built from it. It is never flown as a
// feedback law: its bang-bang jerk has an infinite gain at rest and chatters on a noisy estimate
// (the last-resort brake is BrakeLaw).
//
// Each axis runs at most three phases: jerk towards a braking acceleration alpha (capped by the
// acceleration limit of that direction), an optional hold at the cap, and jerk back to zero
// acceleration, timed so that the velocity reaches zero exactly when the acceleration does.

#include <array>

#include "slopenav/control/mpc_config.hpp"
#include "slopenav/control/triple_integrator.hpp"

namespace slopenav::control {

class BrakingProfile {
 public:
  /// From `start` (velocity and acceleration matter; position is carried along) with the
  /// acceleration and jerk limits of `limits`. Requires finite values.
  BrakingProfile(const KinematicState& start, const MpcLimits& limits);

  /// The state `t` >= 0 seconds after the start.
  KinematicState stateAt(double t) const;
  /// Time until every axis is at rest.
  double duration() const;

 private:
  struct Phase {
    double jerk = 0.0;
    double duration = 0.0;
  };
  using AxisPlan = std::array<Phase, 3>;
  static AxisPlan planAxis(double v0, double a0, double accel_up, double accel_down, double jerk_max);

  KinematicState start_;
  std::array<AxisPlan, 3> plans_;
};

}  // namespace slopenav::control
