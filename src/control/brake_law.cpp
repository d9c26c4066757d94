#include "slopenav/control/brake_law.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/common/config.hpp"

namespace slopenav::control {

namespace {
// stopPoint() integrates until the motion is this still, or for kStopHorizon at most (the slowest
// mode of the law, at rest, decays at 2 / tau_v: 5 1/s with the defaults).
constexpr double kStillSpeed = 1e-4;         // m/s
constexpr double kStillAcceleration = 1e-3;  // m/s^2
constexpr double kStopHorizon = 20.0;        // s

// Scales the horizontal part of v down to a norm of at most `limit`.
void clampNorm2(Vec3& v, double limit) {
  const double norm = v.head<2>().norm();
  if (norm > limit) v.head<2>() *= limit / norm;
}

// Scales the horizontal part of v down, keeping its direction, until |v_x| <= x_max and
// |v_y| <= y_max: the largest vector of that heading inside the per-axis box.
void scaleIntoBox2(Vec3& v, double x_max, double y_max) {
  double scale = 1.0;
  if (std::abs(v.x()) > x_max) scale = x_max / std::abs(v.x());
  if (std::abs(v.y()) * scale > y_max) scale = y_max / std::abs(v.y());
  v.head<2>() *= scale;
}
}  // namespace

BrakeLawConfig BrakeLawConfig::fromYaml(const ConfigNode& node) {
  BrakeLawConfig c;
  node.read("acceleration_time_constant_s", c.acceleration_time_constant, Range::closed(0.01, 1.0));
  node.read("velocity_time_constant_s", c.velocity_time_constant, Range::closed(0.04, 10.0));
  node.read("speed_scale_mps", c.speed_scale, Range{0.0, 100.0, true, false});
  node.read("position_time_constant_s", c.position_time_constant, Range::closed(0.1, 100.0));
  node.read("max_hold_speed_mps", c.max_hold_speed, Range::closed(0.0, 5.0));
  node.read("hold_settle_speed_mps", c.hold_settle_speed, Range{0.0, 5.0, true, false});
  if (c.velocity_time_constant < 4.0 * c.acceleration_time_constant) {
    node.fail("velocity_time_constant_s",
              "must be at least 4 acceleration_time_constant_s (else the brake oscillates)");
  }
  if (c.position_time_constant < 2.0 * c.velocity_time_constant) {
    node.fail("position_time_constant_s",
              "must be at least 2 velocity_time_constant_s (the hold must stay weak)");
  }
  return c;
}

BrakeLaw::BrakeLaw(const BrakeLawConfig& config, const MpcLimits& limits)
    : config_(config), limits_(limits) {}

Vec3 BrakeLaw::jerk(const KinematicState& state, const Vec3* hold) const {
  const double factor = config_.speedFactor(state.velocity.norm());
  const double tau_v = config_.velocity_time_constant * factor;
  const double tau_a = config_.acceleration_time_constant * factor;
  Vec3 velocity_target = Vec3::Zero();
  if (hold != nullptr) {
    velocity_target = (*hold - state.position) / config_.position_time_constant;
    const double speed = velocity_target.norm();
    if (speed > config_.max_hold_speed) velocity_target *= config_.max_hold_speed / speed;
  }
  // Horizontally the limits keep the direction of the vectors, so that the brake acts along the
  // motion whatever its heading: the acceleration is scaled into the per-axis box (diagonally it
  // may use the box's corner), the jerk to the smaller of the x and y limits (a corner's 141 m/s^3
  // is far beyond what the vehicle's rate limit can turn). Vertically a_z keeps its own bounds.
  Vec3 a_target = (velocity_target - state.velocity) / tau_v;
  scaleIntoBox2(a_target, limits_.acceleration_x, limits_.acceleration_y);
  a_target.z() = std::clamp(a_target.z(), limits_.acceleration_z_min, limits_.acceleration_z_max);
  Vec3 jerk = (a_target - state.acceleration) / tau_a;
  clampNorm2(jerk, std::min(limits_.jerk.x(), limits_.jerk.y()));
  jerk.z() = std::clamp(jerk.z(), -limits_.jerk.z(), limits_.jerk.z());
  return jerk;
}

KinematicState BrakeLaw::advance(const KinematicState& state, const Vec3* hold, double duration) const {
  KinematicState s = state;
  double remaining = std::max(duration, 0.0);
  while (remaining > 0.0) {
    const double h = std::min(kSubstep, remaining);
    s = control::advance(s, jerk(s, hold), h);
    remaining -= h;
  }
  return s;
}

Vec3 BrakeLaw::stopPoint(const KinematicState& state) const {
  KinematicState s = state;
  for (double t = 0.0; t < kStopHorizon; t += kSubstep) {
    if (s.velocity.norm() < kStillSpeed && s.acceleration.norm() < kStillAcceleration) break;
    s = control::advance(s, jerk(s, nullptr), kSubstep);
  }
  return s.position;
}

}  // namespace slopenav::control
