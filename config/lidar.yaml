# Livox Mid-360 LiDAR. Angles in degrees, distances in metres.

# The scan pattern: a pure function of firing time and line, shared by the simulator and by the
# mapping module (which recovers the direction of beams that returned nothing).
pattern:
  lines: 4                     # laser lines
  points_per_second: 200000    # firings per second over all lines
  spin_rate_hz: 170.0          # head revolutions per second
  nod_rate_hz: 574.93422       # nodding of the line fan (170 x 3.381966, about 5 minus the golden ratio)
  elevation_min_deg: -7.0
  elevation_max_deg: 52.0
  line_spacing_deg: 2.4        # elevation between adjacent lines

# The sensor model of the simulator (slopenav::world::Mid360Sensor).
sensor:
  lidar_id: 0                  # id written in every frame, 0-255
  frame_rate_hz: 30.0          # frames per second, 1-100 (the paper's 30 Hz; the driver's default is 10)
  range_noise_sigma_m: 0.02    # range noise, 1 sigma, m, 0-0.5 (Mid-360 precision ~2 cm)
  min_range_m: 0.1             # spec blind zone: nothing closer returns, m, 0-5
  # Maximum range by reflectivity, m, 1-500: the power law R(rho) = R10 * (rho / 0.1)^k through
  # the two data-sheet points, k = ln(R80 / R10) / ln 8 (0.27 with 40 m and 70 m). A hit beyond
  # the range for its reflectivity is a no-return.
  max_range_at_10pct_m: 40.0
  max_range_at_80pct_m: 70.0
  # Near-range blind effect, measured in the paper (Sec. Infinite Points Ray Casting, Fig.
  # inf_point): an object within ~1 m turns a share of its returns invalid, about 80 % very close
  # and 10 % at 1 m, ~0 beyond. Piecewise linear between the points (m, share in [0, 1]), held
  # constant past the ends.
  blind_zone:
    distance_m: [0.1, 1.0, 1.2]
    invalid_ratio: [0.8, 0.1, 0.0]

# Mounting of the LiDAR on the drone.
extrinsic:
  position_m: [0.0, 0.0, 0.10]       # LiDAR origin in the body frame (FLU), m, each in [-2, 2]
  rpy_deg: [0.0, 0.0, 0.0]           # LiDAR orientation in the body frame, roll/pitch/yaw, deg
  imu_offset_m: [0.011, 0.02329, -0.04412]  # built-in IMU position in the LiDAR frame, m (real unit)
