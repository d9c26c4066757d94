# One frame of a Livox LiDAR, as livox_ros_driver2 publishes it on /livox/lidar
# (wire-compatible definition).
std_msgs/Header header
uint64 timebase         # ns, time of the first point
uint32 point_num
uint8 lidar_id
uint8[3] rsvd
CustomPoint[] points
