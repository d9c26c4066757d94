# The navigation stack: rates, failure detection and switches. The modules it owns have their
# own files (lio.yaml, map.yaml, planner.yaml, control.yaml; the scan pattern in lidar.yaml).

path_rate_hz: 10.0            # reference path + corridor, Hz, [1, 100] (the paper's 10 Hz)
mpc_rate_hz: 100.0            # MPC + body-rate command, Hz, [10, 1000] (the paper's 100 Hz)
joystick_timeout_s: 0.5       # no RC command for this long: brake and hold, s, [0.05, 10]
map_timeout_s: 0.2            # no map update for this long (LiDAR dropout): brake, s, [0.05, 10]
degenerate_updates_to_brake: 3  # consecutive degenerate LIO updates before braking, [1, 1000]
# Odometry from the simulator's truth instead of the LIO, to isolate faults. Every output it
# touches says so (odometry source "ground_truth" in the summary and the report).
ground_truth_odometry: false
# Delay each module's output by its measured compute time, so that latency is part of the
# experiment (results then depend on the machine and are not bit-reproducible).
inject_latency: false
