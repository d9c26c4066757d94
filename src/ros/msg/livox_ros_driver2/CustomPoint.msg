# One return of a Livox LiDAR, as livox_ros_driver2 publishes it (wire-compatible definition).
uint32 offset_time      # ns after the message's timebase
float32 x               # m, sensor frame; a no-return is (0, 0, 0)
float32 y
float32 z
uint8 reflectivity      # 0-150 diffuse, 151-255 retro-reflective
uint8 tag               # Livox tag bits
uint8 line              # laser line, 0-3 on a Mid-360
