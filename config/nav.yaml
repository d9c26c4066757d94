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
