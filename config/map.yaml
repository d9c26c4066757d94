# Robocentric occupancy map (mapping module). Lengths in metres, probabilities in (0, 1).
# Every key is optional; the values below are the defaults (the field configuration of the
# paper's released code, and the paper's 1 m blind distance of the Mid-360).

resolution: 0.1               # cell side, m; [0.01, 1]
# Threads that update the map (the caller and threads - 1 of the map's own): 1, 2, 4 or 8, at
# most the window's y side / 4. The map is the same for any value; only the update time changes:
# 2 takes 3.8-4.5 ms a frame where 1 takes 6.2-6.6 ms (frames at 30 Hz, a second core free). When
# another busy process shares the cores, 2 is no faster than 1 (6.1-8.8 vs 6.6-8.6 ms) and its p99
# after the first second can be longer (9.6-19.9 vs 10.7-12.8 ms): there, use 1.
threads: 2

window:
  # Cells per axis (x, y, z), each a power of two in [4, 4096]; at most 2^28 cells in total.
  # 256 x 256 x 128 at 0.1 m = 25.6 x 25.6 x 12.8 m around the sensor, 8 bytes per cell = 64 MiB.
  size_cells: [256, 256, 128]
  # The window follows the sensor by the excess over this distance from its centre, per axis
  # (one slab at a time in steady flight), m; [0, a quarter of the smallest side].
  slide_threshold: 0.5

probability:                  # log-odds Bayesian update
  p_hit: 0.9                  # a point ends in the cell; (0.5, 0.9999]
  p_miss: 0.4                 # a ray crosses the cell; [0.0001, 0.5)
  p_min: 0.12                 # clamp, low end; [0.0001, 0.5), <= p_free
  p_max: 0.95                 # clamp, high end; (0.5, 0.9999], >= p_occ
  p_occ: 0.6                  # Occupied iff P >= p_occ; (0.5, 0.9999]
  p_free: 0.4                 # Known Free iff P <= p_free (Unknown in between); [0.0001, 0.5)

rays:
  range_min: 0.2              # closer points are skipped (the drone itself), m; [0, 100]
  range_max: 10.0             # farther points clear up to this range and never hit, m; (0, 1000]
  sanity_distance: 1000.0     # farther points are absurd: skipped and counted, m; >= range_max

inflation:
  # A flight (fly, experiments, campaign, bench plan) sets both radii from its scenario:
  # r_occ = avoidance_distance_m, r_unk = unknown_inflation_m if the scenario gives it, else the
  # same as r_occ. The values here apply where nothing sets them (bench map, a map of your own).
  r_occ: 0.3                  # occupied inflation radius = avoidance distance (drone size), m; [0, 24 cells]
  r_unk: 0.3                  # unknown inflation radius, m; [0, 24 cells]
  unknown_inflation: true     # the paper's Unknown Grid Cells Inflation (false: occupied only)

infinite_points:
  enabled: true               # the paper's Infinite Points Ray Casting (false: invalid returns ignored)
  blind_check_range: 1.0      # an Occupied cell this close along the beam makes it a blind point, m; [0, 10]
  ray_length: 10.0            # free ray of an infinite point (= range_max), clipped at the window border, m; (0, 1000]

frontiers:
  enabled: true               # the paper's Incremental Frontiers Update (false: no frontier counters)
