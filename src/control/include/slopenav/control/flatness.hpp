#pragma once
// Differential flatness (the paper's eq. 13) and throttle (eq. 14): from the MPC's acceleration
// a, jerk j and the yaw reference to the body-rate and throttle command of the autopilot.
//
//   t   = a + g e_z,  z_B = t / ||t||,  x_C = (cos psi, sin psi, 0),
//   y_B = z_B x x_C / ||z_B x x_C||,  x_B = y_B x z_B,
//   h_w = (j - (z_B . j) z_B) / ||t||,
//   p_r = -h_w . y_B,  q_r = h_w . x_B,  r_r = k_yaw wrap(psi_r - psi) (z_B . e_z),
//   T_r = C_T ||t||,  C_T = hover_throttle / g.
// The paper prints ||a|| in the denominator of h_w; the derivation it cites (Mellinger & Kumar
// 2011) divides by the mass-normalised thrust ||t||, which is also the only reading that is
// regular at hover (a = 0), so ||t|| it is.
//
// Eq. 14 assumes the vehicle's thrust axis is z_B. The rates only steer the attitude towards it,
// so the actual axis z_act lags whenever the plan turns the thrust; the collective then gives the
// planned vertical acceleration only if it is T_r = C_T t_z / (z_act . e_z), which is eq. 14
// exactly when z_act = z_B. That is the throttle sent (z_act . e_z is floored at cos max_tilt).
// Measured on the vehicle model (docs/control.md): a 3 m/s brake sags 10 cm with the plain
// eq. 14, 2 cm with this one.
//
// Clamps, in this order: the thrust direction is kept within max_tilt of vertical (and its
// vertical part above min_vertical_acceleration), the roll/pitch rate vector is scaled down to
// max_roll_pitch_rate, the yaw rate is clipped to max_yaw_rate, the throttle to
// [throttle_min, throttle_max].

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/msgs/body_rate_thrust.hpp"

namespace slopenav {
class ConfigNode;
}

namespace slopenav::control {

struct FlatnessConfig {
  /// Throttle that holds a hover; the simulator's drone hovers at weight / max thrust = 1/3
  /// (the field drone needs 0.36).
  double hover_throttle = 1.0 / 3.0;
  double throttle_min = 0.05;  ///< field configuration
  double throttle_max = 0.9;   ///< field configuration
  double max_tilt = degToRad(60.0);
  /// Lowest vertical part of t, m/s^2: keeps the thrust pointing up (and the tilt defined).
  double min_vertical_acceleration = 0.2 * kGravity;
  /// |(p, q)| limit, rad/s: the rate autopilot's own limit (220 deg/s), so what is sent is what
  /// is flown.
  double max_roll_pitch_rate = degToRad(220.0);
  double max_yaw_rate = degToRad(200.0);  ///< rad/s, the autopilot's yaw-rate limit
  double yaw_gain = 1.0;                  ///< k_yaw, 1/s: eq. 13 uses the yaw error itself

  double throttleCoefficient() const { return hover_throttle / kGravity; }  ///< C_T
  static FlatnessConfig fromYaml(const ConfigNode& node);
};

struct FlatnessCommand {
  msgs::BodyRateThrust command;
  Vec3 thrust_direction = Vec3::UnitZ();  ///< z_B after the tilt clamp
  bool tilt_clamped = false;
  bool rate_clamped = false;
  bool throttle_clamped = false;
};

/// Eq. 13-14 for the world-frame acceleration (gravity removed) and jerk, the yaw reference
/// psi_r and the vehicle's current attitude (body to world; its yaw is psi, its z axis z_act).
/// All inputs must be finite, the attitude a unit quaternion.
FlatnessCommand bodyRatesFromFlatOutputs(const Vec3& acceleration, const Vec3& jerk, double yaw_reference,
                                         const Quat& attitude, const FlatnessConfig& config, TimeNs stamp);

}  // namespace slopenav::control
