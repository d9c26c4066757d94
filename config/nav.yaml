# The navigation stack: rates, failure detection and its localization. The modules it owns have
# their own files (lio.yaml, map.yaml, planner.yaml, control.yaml).

path_rate_hz: 10.0            # reference path + corridor, Hz, [1, 100] (the paper's 10 Hz)
mpc_rate_hz: 100.0            # MPC + body-rate command, Hz, [10, 1000] (the paper's 100 Hz)
joystick_timeout_s: 0.5       # no RC command for this long: brake and hold, s, [0.05, 10]
map_timeout_s: 0.2            # no map update for this long (LiDAR dropout): brake, s, [0.05, 10]
degenerate_updates_to_brake: 3  # consecutive degenerate LIO updates before braking, [1, 1000]
# Where odometry and registered frames come from: lio (the stack's own LiDAR-inertial odometry)
# or external (another estimator's, given to the stack; `slopenav fly --ground-truth-odometry`
# gives it the simulator's truth this way).
localization: lio
# The start: the stack begins standing on the ground (as the drone is armed there), idles the
# motors until its odometry is initialised and the pilot pushes the up stick, then climbs
# straight up inside a column and hands over to the assisted flight.
takeoff:
  on_ground: true             # false: the stack starts in flight (tests that spawn the drone hovering)
  stick: 0.5                  # up stick that asks for the take-off, (0, 1]
  height_m: 1.0               # climb above where the drone stood, m, [0.3, 10]
  speed_mps: 0.5              # climb speed, m/s, (0, 2]
  half_width_m: 0.3           # the column corridor's half width, m, [0.05, 2]
  clearance_m: 0.3            # a known obstacle this close to the column blocks the take-off, m, [0, 2]
