# The planner's backend: the MPC (the paper's eq. 11-12), its QP solver, the differential-flatness
# map to body rates and throttle (eq. 13-14), and the fallbacks. SI units; angles in degrees only
# in *_deg keys. Every key is optional: an absent key keeps its default (the values below).
# docs/control.md and docs/qp.md explain each value.

mpc:
  horizon_steps: 15        # N, [2, 100]
  step_s: 0.1              # dt of the model, s, (0, 1]
  weights:                 # per axis (x, y, z), each >= 0; position or jerk must be > 0 on every axis
    position: [200, 200, 200]             # R_p, path-following error
    jerk: [0, 0, 0]                       # R_u, control effort
    jerk_change: [0.2, 0.2, 0.2]          # R_c, ||u_{n+1} - u_n||^2 (with its coupling)
    terminal_velocity: [10, 10, 10]       # R_{v,N}
    terminal_acceleration: [10, 10, 10]   # R_{a,N}
  limits:
    velocity: [8, 8, 8]        # |v| per axis, m/s, > 0
    acceleration_x: 10.0       # |a_x|, m/s^2, > 0
    acceleration_y: 10.0       # |a_y|, m/s^2, > 0
    acceleration_z_min: -4.903325  # m/s^2 (gravity removed), (-g, 0): -g/2 keeps half the hover thrust
    acceleration_z_max: 10.0   # m/s^2, (0, 5 g]: leaves ~1 g of a T/W-3 drone for the horizontal axes
    jerk: [100, 100, 100]      # |j| per axis, m/s^3, > 0
  corridor_face_capacity: 20   # corridor rows per step kept in the QP (grows if exceeded), [1, 1000]
  recovery_steps: 10           # steps over which a relaxed corridor tightens back, [1, 1000]
  recovery_margin_m: 0.05      # extra allowance of a relaxed corridor row, m, [0, 1]
  command_lookahead_s: 0.1     # the throttle's vertical acceleration is the plan's this far ahead, s, [0, N dt]

solver:                        # the ADMM QP solver (docs/qp.md)
  rho: 0.1                     # initial step size, in [rho_min, rho_max]
  rho_min: 1.0e-6
  rho_max: 1.0e+6
  equality_rho_factor: 1000    # rho of equality rows / rho, [1, 1e6]
  sigma: 1.0e-6                # (0, 1]
  alpha: 1.6                   # over-relaxation, (0, 2)
  eps_abs: 1.0e-5              # [0, 1]; the relative test is dominated by the jerk rows, hence tight
  eps_rel: 1.0e-5              # [0, 1]
  eps_primal_infeasible: 1.0e-4   # (0, 1]
  eps_dual_infeasible: 1.0e-4     # (0, 1]
  max_iterations: 400          # [1, 1e6]
  check_interval: 5            # iterations between termination checks, [1, 1000]
  adaptive_rho: true
  adaptive_rho_interval: 25    # a multiple of check_interval
  adaptive_rho_tolerance: 5    # adopt a new rho only when it differs by this factor, (1, 1e6]
  scaling_passes: 3            # Ruiz passes, [0, 100] (3 measured better than 10 here)
  polish: true                 # end the solve by an exact, KKT-checked active-set solve
  polish_tolerance: 1.0e-6     # KKT tolerance of an accepted polish, (0, 1]
  polish_regularization: 1.0e-6   # (0, 1]
  polish_refinement_iterations: 3 # [0, 100]
  polish_active_set_rounds: 10    # primal-dual active-set corrections of a rejected polish, [0, 100]

flatness:
  hover_throttle: 0.3333333333333333  # throttle that holds a hover (the simulated drone: weight / max thrust), (0, 1)
  throttle_min: 0.05           # [0, 1], below throttle_max
  throttle_max: 0.9            # [0, 1]
  max_tilt_deg: 60.0           # (0, 80)
  min_vertical_acceleration: 1.96133  # lowest vertical thrust acceleration, m/s^2, (0, g]
  max_roll_pitch_rate_deg: 220.0      # |(p, q)|, deg/s, the rate autopilot's limit, (0, 3600]
  max_yaw_rate_deg: 200.0             # |r|, deg/s, (0, 3600]
  yaw_gain: 1.0                # k_yaw in r = k_yaw (psi_r - psi) z_B.z, 1/s, [0, 20]

fallback:
  odometry_timeout_s: 0.05     # older odometry is stale, s, (0, 10]
  plan_timeout_s: 0.3          # older path or corridor is stale, s, (0, 10]
  level_gain: 4.0              # attitude levelling rate without a state estimate, 1/s, (0, 100]

brake:                         # the last-resort brake without corridor or solver (docs/control.md)
  acceleration_time_constant_s: 0.1   # tau_a at rest, s, [0.01, 1]: acceleration noise / tau_a becomes jerk noise
  velocity_time_constant_s: 0.4       # tau_v at rest, s, [0.04, 10], >= 4 tau_a (4: critically damped)
  speed_scale_mps: 2.0                # both shrink as 1 / (1 + |v| / this): at the limits when fast, m/s, (0, 100]
  position_time_constant_s: 2.0       # tau_p of the weak hold towards the stop point, s, [0.1, 100], >= 2 tau_v
  max_hold_speed_mps: 0.5             # fastest the hold may ask for, m/s, [0, 5]
  hold_settle_speed_mps: 0.1          # the hold point is fixed once slower than this, m/s, (0, 5]
