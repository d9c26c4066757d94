# LiDAR-inertial odometry (FAST-LIO2 style iterated error-state Kalman filter).
# Every key is optional; an absent key keeps the default shown here. Angles in degrees,
# distances in metres, times in seconds. docs/lio.md explains each choice.

# IMU noise, per reading (FAST-LIO2's convention: each propagation step of dt seconds adds
# dt^2 * variance).
imu_noise:
  gyro_variance: 0.1               # (rad/s)^2, >= 0
  accel_variance: 0.1              # (m/s^2)^2, >= 0
  gyro_bias_walk_variance: 0.0001  # (rad/s)^2, >= 0
  accel_bias_walk_variance: 0.0001 # (m/s^2)^2, >= 0

# Static initialisation: gravity direction, gyro bias, accelerometer unit (g or m/s^2).
initialisation:
  samples: 100               # window length in IMU samples (0.5 s at 200 Hz), [10, 10000]
  max_accel_std_ratio: 0.05  # per-axis std of the specific force over its mean norm, > 0
  max_gyro_std: 0.05         # rad/s, per axis, > 0
  max_gyro_mean: 0.1         # rad/s; a larger mean rate is a rotation, not a bias, > 0
  max_norm_error: 0.02       # |mean specific force| within this fraction of 1 g; a moving or windblown start is refused, (0, 0.5]

# Placement of the world frame (z up) and the prior of the state at initialisation.
initial_state:
  body_position_m: [0.0, 0.0, 0.0]  # body origin in the world at initialisation
  body_yaw_deg: 0.0                 # heading, [-180, 180]; roll and pitch come from gravity
  position_variance: 1.0            # m^2, > 0 (free relative to a prior map)
  attitude_variance: 1.0            # rad^2, > 0
  velocity_variance: 1.0            # (m/s)^2, > 0
  lidar_rotation_variance: 0.00001  # rad^2, > 0 (used when estimate_extrinsic is true)
  lidar_position_variance: 0.00001  # m^2, > 0 (used when estimate_extrinsic is true)
  gyro_bias_variance: 0.0001        # (rad/s)^2, > 0
  accel_bias_variance: 0.001        # (m/s^2)^2, > 0
  gravity_variance: 0.00001         # rad^2, > 0

# Which points of a frame are registered.
scan:
  voxel: 0.5           # downsampling voxel of the scan, [0.01, 10]
  blind_distance: 0.1  # closer returns are not registered (Mid-360 blind zone), [0, 10]

# The measurement update.
registration:
  max_neighbour_distance: 2.2360679775  # the 5th nearest map point must be this close, (0, 100]
  max_plane_distance: 0.1               # the plane must fit all 5 points this well, (0, 10]
  max_residual_per_sqrt_range: 0.1111111111 # gate, m per sqrt(m) of range, > 0
  measurement_variance: 0.001           # m^2 per point-to-plane residual, > 0
  max_iterations: 3                     # FAST-LIO2's Mid-360 launch value, [1, 100]
  convergence_threshold: 0.001          # every state change below this ends the iteration, > 0
  min_residuals: 20                     # fewer valid residuals: no update, [6, 1000000]
  estimate_extrinsic: false             # also estimate the LiDAR-IMU extrinsic

# The local map: points on an incremental kd-tree, within a cube that follows the sensor.
map:
  insert_voxel: 0.5      # on-tree downsampling voxel, [0.01, 10]
  cube_side: 300.0       # side of the cube, > 2 * move_threshold * detection_range
  detection_range: 70.0  # Mid-360: 40 m at 10 % reflectivity, 70 m at 80 %
  move_threshold: 1.5    # move when within this many detection ranges of a face, > 1

# The kd-tree's rebuild criteria (ikd-Tree's alpha_bal and alpha_del).
kdtree:
  balance_alpha: 0.6  # (0.5, 1]
  delete_alpha: 0.5   # (0, 1]

# Sensor placement. Body: FLU, origin at the centre of mass. Rotations roll, pitch, yaw in
# degrees (R = Rz(yaw) Ry(pitch) Rx(roll)); positions in metres, each in [-10, 10].
extrinsics:
  lidar_in_body_position_m: [0.0, 0.0, 0.1]  # the Mid-360 on top of the airframe
  lidar_in_body_rpy_deg: [0.0, 0.0, 0.0]
  imu_in_lidar_position_m: [0.011, 0.02329, -0.04412]  # the Mid-360's built-in IMU
  imu_in_lidar_rpy_deg: [0.0, 0.0, 0.0]

# Robustness against the input streams.
input:
  max_imu_gap_s: 0.02        # a longer IMU silence is counted and warned about, > 0
  max_pending_frames: 5      # frames waiting for IMU data (older are dropped), [1, 1000]
  max_frame_duration_s: 0.5  # a frame spanning more is refused as corrupt, > 0
  max_lidar_latency_s: 0.5   # without frames the filter runs on the IMU this far behind the
                             # newest sample; a frame older than the filter is refused, > 0

# An update whose smallest position information eigenvalue (1/m^2) is below this is counted as
# degenerate (1e4 = ten perfectly aligned residuals at measurement_variance 0.001), >= 0.
degenerate_position_information: 10000.0
