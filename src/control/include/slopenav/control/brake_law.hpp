#pragma once
// The last-resort brake: a saturated feedback cascade on the world-frame state,
//   v_des = (p_hold - p) / tau_p, no faster than max_hold_speed          (weak position hold)
//   a_des = limit_a((v_des - v) / tau_v)                                 (velocity loop)
//   j     = limit_j((a_des - a) / tau_a)                                 (acceleration loop)
// with tau_v >= 4 tau_a (critically damped at 4: the velocity and the acceleration settle without
// overshoot). The limits are the MPC's: vertically a_z in [a_z,min, a_z,max] and |j_z| <= j_z,max;
// horizontally the vectors are scaled down to the smaller of the x and y limits, so that the brake
// acts along the motion whatever its heading and never leaves the per-axis box. It needs no map,
// no corridor and no solver.
//
// Unlike the time-optimal stop (BrakingProfile), whose bang-bang jerk has an infinite gain at rest
// and so chatters on a noisy state estimate, the cascade has a finite gain everywhere. It is quiet
// at rest and still brakes hard when fast: both time constants shrink with the speed,
//   tau = tau_rest / (1 + |v| / speed_scale),
// so a fast drone is braked at the acceleration and jerk limits, and the gains relax to their rest
// values, where the estimate's noise matters, as it slows down.
//
// The position term pulls towards a hold point (the caller keeps one per brake episode, the point
// where the braking stops), so that a long "brake and hold" does not drift with wind or bias.

#include "slopenav/control/mpc_config.hpp"
#include "slopenav/control/triple_integrator.hpp"

namespace slopenav {
class ConfigNode;
}

namespace slopenav::control {

struct BrakeLawConfig {
  /// tau_a at rest, s: the acceleration loop. The jerk it asks for from an acceleration error e is
  /// e / tau_a, so an estimate's acceleration noise sigma_a becomes jerk noise sigma_a / tau_a, and
  /// body-rate noise sigma_a / (tau_a g): 0.3 m/s^2 gives 0.3 rad/s commanded.
  double acceleration_time_constant = 0.1;
  /// tau_v at rest, s: the velocity loop; 4 tau_a makes the cascade critically damped.
  double velocity_time_constant = 0.4;
  /// m/s: the time constants shrink as 1 / (1 + |v| / speed_scale), so that from 3 m/s the brake
  /// runs at the acceleration and jerk limits. 1 m/s stops 2 cm shorter from 3 m/s but the vehicle,
  /// whose attitude lags the law, then swings back at 0.3 m/s (docs/control.md).
  double speed_scale = 2.0;
  /// tau_p, s: the position hold, weak against the braking (tau_p >> tau_v).
  double position_time_constant = 2.0;
  /// m/s: the speed the position hold may ask for, so that it never drives a fast motion.
  double max_hold_speed = 0.5;
  /// m/s: the hold point is the predicted stop of every tick until the speed falls below this,
  /// and fixed from then on (3 times the 3D speed noise of the estimate, 0.035 m/s).
  double hold_settle_speed = 0.1;

  /// What the rest time constants are multiplied by at the speed `speed` (m/s).
  double speedFactor(double speed) const { return 1.0 / (1.0 + speed / speed_scale); }
  static BrakeLawConfig fromYaml(const ConfigNode& node);
};

class BrakeLaw {
 public:
  BrakeLaw(const BrakeLawConfig& config, const MpcLimits& limits);

  /// The jerk of the law at `state`, holding towards `*hold` (no position term when null).
  Vec3 jerk(const KinematicState& state, const Vec3* hold) const;
  /// The state `duration` >= 0 seconds later under the law, integrated exactly with the jerk held
  /// over sub-steps of kSubstep.
  KinematicState advance(const KinematicState& state, const Vec3* hold, double duration) const;
  /// Where the law without the position term brings the motion from `state` to rest.
  Vec3 stopPoint(const KinematicState& state) const;

  /// Integration sub-step, s: below a quarter of the smallest time constant the law reaches (tau_a
  /// at 8 m/s, 0.02 s with the defaults), so the integration follows the continuous law.
  static constexpr double kSubstep = 0.005;

  const BrakeLawConfig& config() const { return config_; }

 private:
  BrakeLawConfig config_;
  MpcLimits limits_;
};

}  // namespace slopenav::control
