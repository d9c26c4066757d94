# The simulated quadrotor of the paper, its autopilot, battery, gimbal and the simple manual
# flight mode. SI units; angles in degrees only in *_deg keys. Every key is optional: an absent
# key keeps the default (the values below). docs/vehicle.md explains each value.

quadrotor:
  mass_kg: 2.1                    # take-off mass, (0.1, 50]
  arm_length_m: 0.16              # centre to motor axis = 320 mm wheelbase / 2, [0.03, 2]
  overall_size_m: [0.422, 0.422, 0.26]   # length, width, height incl. guards, each [0.05, 5]
  propeller_diameter_m: 0.1778    # 7-inch propellers; must not overlap (< 1.414 * arm)
  thrust_to_weight: 3.0           # max total thrust / weight, (1, 10]
  inertia_kgm2: [0.013, 0.015, 0.018]    # principal moments about body x, y, z (lumped-mass estimate)
  motor_time_constant_s: 0.03     # first-order lag of a motor's thrust, (0, 0.5]
  rotor_drag_n_per_mps: [0.75, 0.75, 0.2]  # drag force per m/s of body-frame airspeed, [0, 20]
  yaw_torque_per_thrust_m: 0.016  # propeller reaction torque per newton of thrust, (0, 0.2]
  rotor_height_m: 0.02            # rotor plane above the centre of mass (guard spheres), [-0.5, 0.5]
  guard_sphere_radius_m: 0.098    # collision sphere per propeller guard (>= propeller radius)
  core_sphere_radius_m: 0.13      # collision sphere of the central body, (0, 2]
  landing_gear_height_m: 0.16     # centre of mass to the feet (stands on the ground), below every sphere, (0, 2]
  integration_rate_hz: 1000.0     # RK4 rate, [500, 20000]

rate_autopilot:                   # PX4-like body-rate PID, gains per axis (roll, pitch, yaw)
  kp_per_s: [40.0, 40.0, 10.0]    # angular acceleration per rate error, [0, 500]
  ki_per_s2: [5.0, 5.0, 1.0]       # ... per integrated rate error, [0, 5000]
  kd: [1.0, 1.0, 0.0]             # ... per measured angular acceleration (damping), [0, 10]
  kff_per_s: [0.0, 0.0, 0.0]      # ... per rate setpoint (feed-forward), [0, 100]
  integral_limit_rad_s2: [10.0, 10.0, 5.0]  # clamp of the integral term, [0, 1000]
  max_rate_deg_s: [220.0, 220.0, 200.0]     # commanded rates are clamped to this, (0, 2000]
  max_thrust_boost: 0.1           # largest raise of the collective to keep roll/pitch at low throttle, [0, 1]

manual_flight:                    # unassisted flight mode: sticks -> velocity -> body rates
  full_stick_speed_mps: 2.0       # horizontal speed at full stick (gain level 0), (0, 30]
  full_stick_climb_mps: 1.0       # vertical speed at full stick (gain level 0), (0, 10]
  full_stick_yaw_rate_deg_s: 114.59  # yaw rate at full stick (2 rad/s), (0, 720]
  gain_factors: [1.0, 1.5, 2.0]   # speed multiplier per gain switch position, each (0, 5]
  deadband: 0.05                  # stick magnitude treated as centred, [0, 0.5)
  setpoint_acceleration_horizontal: 4.0  # the velocity setpoint ramps at most this fast, m/s^2, (0, 30]
  setpoint_acceleration_vertical: 3.0    # m/s^2, (0, 30]
  velocity_kp_horizontal: 2.0     # acceleration per velocity error, 1/s, (0, 20]
  velocity_kp_vertical: 3.0       # 1/s, (0, 20]
  velocity_ki: 1.0                # integral gain against wind and drag, 1/s^2, [0, 20]
  velocity_integral_limit: 5.0    # m/s^2, [0, 10]
  acceleration_kd: 0.05           # damping on the measured acceleration, s, [0, 1]
  max_tilt_deg: 35.0              # (0, 70]
  max_climb_acceleration: 5.0     # m/s^2, (0, 30]
  max_descent_acceleration: 4.0   # m/s^2, (0, 9.80665)
  attitude_gain_tilt: 8.0         # body rate per attitude error, roll/pitch, 1/s, (0, 50]
  attitude_gain_yaw: 3.0          # yaw, 1/s, (0, 50]
  max_tilt_rate_deg_s: 200.0      # (0, 2000]
  max_yaw_rate_deg_s: 150.0       # (0, 2000]
  hover_throttle: 0.3333333       # weight / max thrust = 1 / thrust_to_weight, (0, 1)
  min_throttle: 0.05              # [0, 1], below max_throttle
  max_throttle: 0.9               # (0, 1]
  joystick_timeout_s: 0.5         # older sticks count as centred (brake and hold), (0, 10]

battery:                          # ACE 6S 5300 mAh LiPo
  cells: 6                        # [1, 14]
  capacity_mah: 5300.0            # (0, 100000]
  internal_resistance_ohm: 0.02   # pack and wiring, [0, 1]
  initial_charge: 1.0             # state of charge at start, [0, 1]
  avionics_power_w: 50.0          # NUC, Mid-360, O3 air unit, flight controller, gimbal, [0, 2000]
  propulsive_efficiency: 0.35     # ideal induced power / electrical power; calibrated: hover lasts 12 min, (0, 1]
  air_density_kg_m3: 1.225        # [0.5, 1.5]
  green_above: 0.40               # LEDs green above this charge, [0, 1]
  red_from: 0.25                  # red in [red_from, green_above], flashing red below, [0, 1]
  flash_period_s: 0.5             # flashing red: on for the first half of each period, (0, 10]

gimbal:                           # FPV camera pitch axis
  min_pitch_deg: -90.0            # channel -1: looking straight down, [-180, 180]
  max_pitch_deg: 30.0             # channel +1: looking up, above min_pitch_deg
  max_rate_deg_s: 90.0            # slew rate, (0, 3600]
  initial_pitch_deg: 0.0          # within [min_pitch_deg, max_pitch_deg]
