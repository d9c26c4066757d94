# The ROS 1 adapter: slopenav_node on the drone, `slopenav replay --bag`, `slopenav sim --rosbag`
# and the simulator node. Topics as the real drivers publish them (livox_ros_driver2, MAVROS).

topics:
  lidar: /livox/lidar                      # livox_ros_driver2/CustomMsg (or PointCloud2, see lidar.input)
  imu: /livox/imu                          # sensor_msgs/Imu, acceleration in g on a Mid-360 (detected)
  rc: /mavros/rc/in                        # mavros_msgs/RCIn (rc.source: rc_in)
  joy: /joy                                # sensor_msgs/Joy (rc.source: joy)
  state: /mavros/state                     # mavros_msgs/State
  attitude: /mavros/setpoint_raw/attitude  # mavros_msgs/AttitudeTarget out: body rates + thrust
  ground_truth: /ground_truth              # nav_msgs/Odometry, the simulator's truth (bags only)
  odometry: /slopenav/odometry             # nav_msgs/Odometry out, at the IMU rate
  registered_cloud: /slopenav/registered_cloud  # sensor_msgs/PointCloud2 out, world frame, per frame
  occupied: /slopenav/map/occupied         # sensor_msgs/PointCloud2 out, the occupancy map's Occupied cells
  inflated: /slopenav/map/inflated         # sensor_msgs/PointCloud2 out, inflated cells (field `state`: 1 unknown, 2 occupied)
  path: /slopenav/reference_path           # visualization_msgs/Marker out, line strip
  corridor: /slopenav/corridor             # visualization_msgs/Marker out, one square per face
  status: /slopenav/status                 # std_msgs/String out: mode, fallback cause, hand-over state
  fallbacks: /slopenav/fallbacks           # std_msgs/String out, on every change of fallback cause

frames:
  world: world                             # the odometry's ENU world frame
  body: base_link                          # the drone's body (FLU)

lidar:
  input: custom_msg                        # custom_msg | point_cloud2 (fields x y z, offset_time or timestamp, line, optional theta phi)
  # Where the beams of no-return points (at the origin) come from: pattern (the stack's scan
  # pattern, from each point's firing time and line) or spherical (the angles theta, phi the
  # unit reports with every point in its spherical-coordinate output; point_cloud2 input only).
  no_return_directions: pattern
  # ROS time, s, at which the scan pattern's time 0 falls (the firing sequence's start). The
  # simulator's epoch below; on a real unit the time of the pattern's recording, see docs/ros.md.
  pattern_epoch_s: 1000.0

rc:
  source: rc_in                            # rc_in (MAVROS RCIn, PWM) | joy (sensor_msgs/Joy, axes in [-1, 1])
  # Channels, 1-based as PX4's RC_MAP_* parameters (for joy: 1-based axis numbers). Sticks in
  # the vehicle's yaw frame: forward, left, up (climb), yaw (counter-clockwise).
  forward_channel: 2
  left_channel: 1
  up_channel: 3
  yaw_channel: 4
  mode_channel: 5                          # the pilot's assisted / manual switch
  gain_channel: 6                          # the three-position speed gain switch
  gimbal_channel: 7                        # the camera gimbal's pitch
  forward_reversed: false                  # a channel whose PWM falls when the stick asks for +
  left_reversed: true                      # roll stick right raises the PWM: that is -left
  up_reversed: false
  yaw_reversed: true                       # yaw stick right raises the PWM: that is -yaw
  pwm_center: 1500                         # us, [1000, 2000]
  pwm_half_range: 500                      # us from the centre to full stick, [100, 1000]
  deadband: 0.02                           # normalized stick magnitude read as centred, [0, 0.5)
  assisted_above_pwm: 1500                 # mode switch above this: assisted (ours flies); below: manual
  gain_1_above_pwm: 1300                   # gain switch above this: gain level 1
  gain_2_above_pwm: 1700                   # above this: gain level 2 (below both: 0)
  # A channel outside this PWM window is not a stick position (a receiver's failsafe value): the
  # sticks are passed as invalid and the stack brakes and holds.
  pwm_valid_min: 900
  pwm_valid_max: 2100

autopilot:
  # PX4's hover thrust (MPC_THR_HOVER) on this drone: the normalized thrust the AttitudeTarget
  # carries is the stack's collective thrust scaled so that hover maps to it. (0, 1)
  hover_thrust: 0.5
  offboard_mode: OFFBOARD                  # the State.mode string of offboard control
  # Setpoint stream, Hz, [2, 1000]: at the MPC rate; PX4 needs > 2 Hz before and during OFFBOARD.
  setpoint_rate_hz: 100.0

output:
  map_rate_hz: 2.0                         # occupied and inflated clouds, Hz, (0, 30]
  inflated_half_extent_m: [6.0, 6.0, 2.5]  # the inflated cloud's box around the drone, m
  status_rate_hz: 10.0                     # status string, Hz, (0, 100]

sim:
  # The simulator over ROS: ROS time = simulated time + epoch_s (ROS has no time 0).
  epoch_s: 1000.0
  # The PX4 emulation of the simulator node: setpoints must have streamed this long before the
  # mode switch can enter OFFBOARD, and a stream silent this long falls back to position control
  # (PX4's COM_OF_LOSS_T). s
  offboard_warmup_s: 0.5
  offboard_loss_s: 0.5
