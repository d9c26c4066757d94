#include "slopenav/control/braking_profile.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::control {

namespace {
// Below this the axis counts as already at rest.
constexpr double kRestTolerance = 1e-12;
}  // namespace

BrakingProfile::AxisPlan BrakingProfile::planAxis(double v0, double a0, double accel_up, double accel_down,
                                                  double jerk_max) {
  AxisPlan plan{};
  const double J = jerk_max;
  // Velocity left if the acceleration were ramped straight to zero: it decides the direction
  // sigma of the braking acceleration.
  const double v_after = v0 + a0 * std::abs(a0) / (2.0 * J);
  if (std::abs(v_after) <= kRestTolerance && std::abs(a0) <= kRestTolerance) return plan;
  const double sigma =
      std::abs(v_after) > kRestTolerance ? (v_after > 0.0 ? -1.0 : 1.0) : (a0 > 0.0 ? -1.0 : 1.0);
  const double cap = sigma > 0.0 ? accel_up : accel_down;
  // Peak magnitude without a hold: v0 + sigma (2 alpha^2 - a0^2) / (2 J) = 0.
  double alpha = std::sqrt(std::max(0.0, (a0 * a0 - 2.0 * J * sigma * v0) / 2.0));
  double hold = 0.0;
  if (alpha > cap) {
    // Capped: hold the cap for as long as the remaining velocity needs.
    alpha = cap;
    const double ramp_in = std::abs(sigma * alpha - a0) / J;
    const double dv_in = (a0 + sigma * alpha) / 2.0 * ramp_in;
    const double dv_out = sigma * alpha * alpha / (2.0 * J);
    hold = std::max(0.0, -(v0 + dv_in + dv_out) / (sigma * alpha));
  }
  const double peak = sigma * alpha;
  plan[0] = {peak >= a0 ? J : -J, std::abs(peak - a0) / J};
  plan[1] = {0.0, hold};
  plan[2] = {-sigma * J, alpha / J};
  return plan;
}

BrakingProfile::BrakingProfile(const KinematicState& start, const MpcLimits& limits) : start_(start) {
  for (int axis = 0; axis < 3; ++axis) {
    plans_[static_cast<std::size_t>(axis)] =
        planAxis(start.velocity[axis], start.acceleration[axis], limits.accelerationMax(axis),
                 -limits.accelerationMin(axis), limits.jerk[axis]);
  }
}

KinematicState BrakingProfile::stateAt(double t) const {
  KinematicState s = start_;
  for (int axis = 0; axis < 3; ++axis) {
    double remaining = std::max(t, 0.0);
    for (const Phase& phase : plans_[static_cast<std::size_t>(axis)]) {
      const double dt = std::min(remaining, phase.duration);
      advanceAxis(s.position[axis], s.velocity[axis], s.acceleration[axis], phase.jerk, dt);
      remaining -= dt;
      if (remaining <= 0.0) break;
    }
    if (remaining > 0.0) {
      // At rest: drop the rounding residue so the state holds exactly.
      s.velocity[axis] = 0.0;
      s.acceleration[axis] = 0.0;
    }
  }
  return s;
}

double BrakingProfile::duration() const {
  double longest = 0.0;
  for (const AxisPlan& plan : plans_) {
    longest = std::max(longest, plan[0].duration + plan[1].duration + plan[2].duration);
  }
  return longest;
}

}  // namespace slopenav::control
