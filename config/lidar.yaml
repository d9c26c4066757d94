# Livox Mid-360 LiDAR. Angles in degrees, distances in metres.

# The scan pattern: a pure function of firing time and line, shared by the simulator and by the
# mapping module (which recovers the direction of beams that returned nothing).
pattern:
  lines: 4                     # laser lines
  points_per_second: 200000    # firings per second over all lines
  spin_rate_hz: 170.0          # head revolutions per second
  nod_rate_hz: 574.934         # nodding of the line fan (irrational multiple of the spin)
  elevation_min_deg: -7.0
  elevation_max_deg: 52.0
  line_spacing_deg: 2.4        # elevation between adjacent lines
