# Wind: a mean vector plus gusts (first-order Gauss-Markov per world axis). World ENU, m/s.
# Every key is optional; the values below are the defaults (calm air). See docs/vehicle.md.

mean_velocity_mps: [0.0, 0.0, 0.0]      # where the air moves to; e.g. [7, 0, 0] = 7 m/s toward east, each [-30, 30]
gust_std_mps: [0.0, 0.0, 0.0]           # gust intensity (standard deviation) per axis, [0, 15]
gust_correlation_time_s: [2.0, 2.0, 1.0]  # per axis, (0, 600]
grid_step_s: 0.01                       # step of the gust process (linear in between), [0.0005, 0.1]
