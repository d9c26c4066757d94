#pragma once
// Parameters of the MPC backend (the paper's eq. 11). Defaults are the field configuration of the
// released code where it has one (N, dt, weights, |v|, |a|, |j|); the vertical acceleration bounds
// are chosen for a thrust-to-weight ratio of 3 (see docs/control.md).

#include "slopenav/common/types.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav {
class ConfigNode;
}

namespace slopenav::control {

/// Diagonal weights, one value per world axis (x, y, z).
struct MpcWeights {
  Vec3 position = Vec3::Constant(200.0);              ///< R_p: reference-path following error, 1/m^2
  Vec3 jerk = Vec3::Zero();                           ///< R_u: control effort
  Vec3 jerk_change = Vec3::Constant(0.2);             ///< R_c: ||u_{n+1} - u_n||^2
  Vec3 terminal_velocity = Vec3::Constant(10.0);      ///< R_{v,N}
  Vec3 terminal_acceleration = Vec3::Constant(10.0);  ///< R_{a,N}
};

struct MpcLimits {
  Vec3 velocity = Vec3::Constant(8.0);  ///< |v_i| <= v_i,max, m/s
  double acceleration_x = 10.0;         ///< |a_x| <= a_x,max, m/s^2
  double acceleration_y = 10.0;         ///< |a_y| <= a_y,max, m/s^2
  /// a_z,min <= a_z <= a_z,max (m/s^2, gravity removed). -0.5 g keeps at least half the hover
  /// thrust, so the attitude stays controllable; +10 leaves ~1 g of a T/W-3 drone's thrust for
  /// the horizontal axes at full vertical demand.
  double acceleration_z_min = -0.5 * kGravity;
  double acceleration_z_max = 10.0;
  /// |j_i| <= j_i,max, m/s^3 (field configuration). The vehicle turns its thrust at most at the
  /// autopilot's 220 deg/s, 37.7 m/s^3 at hover thrust; beyond, the flatness clamp scales the rates
  /// down. Measured on the vehicle model, 35 (a plan the rate limit can fly) stops and tracks no
  /// better than 100 (docs/control.md), so the field value stays.
  Vec3 jerk = Vec3::Constant(100.0);

  double accelerationMax(int axis) const {
    return axis == 0 ? acceleration_x : axis == 1 ? acceleration_y : acceleration_z_max;
  }
  double accelerationMin(int axis) const {
    return axis == 0 ? -acceleration_x : axis == 1 ? -acceleration_y : acceleration_z_min;
  }
};

struct MpcConfig {
  int horizon_steps = 15;  ///< N
  double step = 0.1;       ///< dt, s
  MpcWeights weights;
  MpcLimits limits;
  /// Corridor rows per step kept in the QP (unused ones are free rows); grows when a corridor has
  /// more faces, at the price of one rebuild of the solver.
  int corridor_face_capacity = 20;
  /// When the corridor must be relaxed (the drone is outside it, or cannot stop inside it), the
  /// relaxation returns to zero over this many steps after its peak.
  int recovery_steps = 10;
  /// Extra allowance of a relaxed corridor row beyond the braking stop's overshoot, m: room for
  /// the plan, so that it is not pinned to the maximal stop.
  double recovery_margin = 0.05;
  /// The setpoint sent through the flatness map is the predicted trajectory this far past `now`
  /// (the odometry's age is made up for too): one MPC step, as the released code sends and flies.
  /// It leads the vehicle's thrust and attitude lag; see docs/control.md for the measured effect.
  double command_lookahead = 0.1;
  qp::AdmmSettings solver = defaultSolverSettings();

  /// Solver settings for this problem class (measured in docs/control.md).
  static qp::AdmmSettings defaultSolverSettings();
  /// Reads the `mpc` and `solver` mappings of the control configuration.
  static MpcConfig fromYaml(const ConfigNode& mpc, const ConfigNode* solver);
};

}  // namespace slopenav::control
