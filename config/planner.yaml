# Planner frontend: joystick -> local goal (eq. 9-10), reference path search (Algorithm 1), and
# safe flight corridor. Distances in metres, speeds in m/s, times in seconds, angles in degrees.
# docs/planning.md explains every choice.

joystick:
  # Fraction of stick travel read as zero; the rest is rescaled so full stick stays full. [0, 0.5)
  deadband: 0.1
  # Sticks up to 1 + this are clamped to full travel; beyond, the command is invalid input and
  # the vehicle brakes. [0, 0.5]
  stick_tolerance: 0.05
  # Speed at full stick on gain level 0, per yaw-frame axis (forward, left, up). Each in [0, 10].
  # With the gain levels below, full stick flies 1.4 / 2.1 / 2.8 m/s: the field's 1.3-2.8 m/s.
  full_stick_speed: [1.4, 1.4, 0.8]
  # Speed multiplier per position (0, 1, 2) of the gain switch. Each in (0, 5].
  gain_levels: [1.0, 1.5, 2.0]
  # Yaw rate at full yaw stick, deg/s (2.0 rad/s). [0, 360]; times yaw_lookahead_s below 180.
  max_yaw_rate_deg: 114.59156
  # Look-ahead of the local goal (the dt of eq. 9): the MPC's horizon, 15 x 0.1 s, so the path
  # is long enough for the MPC to fly at the stick's speed. (0, 5]
  goal_lookahead_s: 1.5
  # Look-ahead of the yaw reference (the dt of eq. 10): 1 s makes the yaw error of eq. 13 equal
  # to the commanded yaw rate. (0, 5]
  yaw_lookahead_s: 1.0

path_search:
  # Breadth-first search graph: 6 (faces) or 26 (faces, edges, corners) neighbours.
  connectivity: 26
  # The maximum search radius (beta of Algorithm 1) around the start or the goal. It must
  # reach out of the unknown inflation of the sensor's blind cones (nothing seen above 52 or
  # below -7 degrees): with r_unk = 0.9 m a drone hovering still has its nearest No Inflation
  # cell ~2 m away. (0, 5]
  max_search_radius: 2.5
  # Cells the search may expand: bounds its cost deterministically (a 2.5 m ball at 0.1 m
  # holds ~65,400 cells). [1, 10000000]
  node_budget: 70000
  # Minimum reference speed while the path leaves inflation, so released sticks still get the
  # vehicle out. (0, 5]
  escape_speed: 0.5

corridor:
  # The quadrotor's radius over its propellers (422 x 422 mm frame). (0, 2]
  drone_radius: 0.3
  # Ball around the seed always kept inside the shrunk corridor. (0, 1]
  seed_clearance: 0.1
  # Each face is shrunk by drone_radius beyond the obstacle cells' cubes where the seed is far
  # enough from them (drone_radius + seed_clearance), otherwise by what keeps seed_clearance
  # around the seed, but never by less than this: a seed closer than seed_clearance + min_shrink
  # to an obstacle cube gets no corridor. (0, drone_radius]
  min_shrink: 0.1
  # Growth of the path segment's bounding box on each side (x, y, z). Obstacles are gathered
  # from exactly this box, whose faces also close the corridor. Each in (drone_radius +
  # seed_clearance, 10].
  box_margin: [1.5, 1.5, 1.0]
  # Faces of the corridor including the 6 box faces (the MPC's corridor rows per step). [6, 64]
  max_faces: 20
  # Obstacle cells: occupied_and_frontier (the paper's) or occupied_and_unknown (every Unknown
  # cell: slower, for comparison).
  obstacle_cells: occupied_and_frontier
