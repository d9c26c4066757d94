# The IMU (the Mid-360's built-in ICM-40609-class part). SI units; angles in degrees only in
# *_deg keys. Every key is optional; the values below are the defaults. See docs/vehicle.md.
# The IMU's position on the drone is not set here: it sits inside the Mid-360, so it follows
# the LiDAR mounting and IMU offset of lidar.yaml.

rate_hz: 200.0                    # sample rate, [1, 10000]
gyro_noise_density: 7.854e-5      # rad/s/sqrt(Hz) = 4.5 mdps/sqrt(Hz) (ICM-40609-D datasheet), [0, 1]
accel_noise_density: 9.807e-4     # m/s^2/sqrt(Hz) = 100 ug/sqrt(Hz) (datasheet), [0, 10]
gyro_bias_random_walk: 2.0e-5     # rad/s^2/sqrt(Hz), typical of the MEMS class, [0, 1]
accel_bias_random_walk: 3.0e-3    # m/s^3/sqrt(Hz), typical of the MEMS class, [0, 10]
gyro_bias_initial_sigma: 0.002    # turn-on gyro bias per axis, rad/s, [0, 1]
accel_bias_initial_sigma: 0.02    # turn-on accelerometer bias per axis, m/s^2, [0, 5]
vibration_gyro_sigma: 0.0         # extra white noise at hover rotor load, rad/s (0: off), [0, 5]
vibration_accel_sigma: 0.0        # extra white noise at hover rotor load, m/s^2 (0: off), [0, 50]
output_in_g: false                # true: specific force in g, as the Mid-360 driver publishes it
