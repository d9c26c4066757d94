# Built-in scenario dynamic: the paper's dynamic-environment functional test (Fig. "indoor_dyn").
# The drone hovers 1.5 m above open ground facing +x; a person walks toward it along the x axis
# at 0.8 m/s, through the drone's position, while the pilot pushes the stick toward the person.
# The avoidance distance is 0.9 m, as in the paper. A few boxes and trees stand well off the
# person's path so that the scene is not a bare plane.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Dynamic environment: a person walks toward the hovering drone while the pilot pushes toward the person"
seed: 2
duration_s: 40
avoidance_distance_m: 0.9          # planner override, as in the paper's dynamic test
start: {position: [0, 0, 1.5], yaw_deg: 0}

world:
  terrain:
    min_xy: [-30, -30]
    max_xy: [30, 30]
    inclination_deg: 0
    roughness_m: 0.05
    roughness_wavelength_m: 4.0
    cell_m: 1.0
  boxes:
    - {position: [6, 9], size_m: [1.2, 1.0, 1.0]}
    - {position: [-7, -8], size_m: [2.0, 1.0, 1.5], yaw_deg: 30}
    - {position: [-10, 6], size_m: [1.0, 1.0, 2.0]}
    # Around the hover point, off the person's path, faces along every axis: over flat ground
    # with the structures only on one side the LIO's view is degenerate (nothing fixes the other
    # horizontal axis) and the drone would spend the test braking on that instead of avoiding.
    - {position: [4, -5], size_m: [1.5, 1.0, 2.5], yaw_deg: 20}
    - {position: [-4, 5], size_m: [1.0, 2.0, 2.5], yaw_deg: -25}
    - {position: [-12, -3], size_m: [1.0, 3.0, 3.0], yaw_deg: 10}
    - {position: [10, 5], size_m: [2.0, 1.0, 3.0], yaw_deg: 40}
    - {position: [9, -6], size_m: [1.0, 1.0, 3.0]}
  trees:
    density_per_100m2: 0.5
    min_xy: [-25, 8]
    max_xy: [25, 25]
    height_m: [5, 9]

actors:
  - type: person
    path: [{p: [12, 0, 0]}, {p: [-8, 0, 0]}]
    speed_mps: 0.8                 # slow walk toward the drone
    start_delay_s: 5
    height_m: 1.75

targets:
  - [0, 0, 1.5]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 0.5
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [0, 0, 1.5], hold_s: 40}   # hover in place
  segments:
    # Adverse: toward the person, aimed at the line it walks (a stick held "forward" would follow
    # the yaw the pilot's shaky hands drift by, some 10 deg, and fly beside the person instead).
    - {start_s: 10, duration_s: 12, push_toward: [12, 0, 1.5], strength: 0.6}
