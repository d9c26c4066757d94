# Built-in scenario narrow: the paper's narrow-environment functional test (Fig. "indoor").
# A 20 x 10 m enclosure of fine nets (walls and ceiling, 5 m high) with boxes and a scaffold of
# 3 cm rods in the middle. The route (start + waypoints) is 100.00 m long, like the paper's
# ~99.46 m flight: a lap of the perimeter 1.2 m inside the nets, a weave between the boxes and
# around the scaffold, and a last leg along the north net. The avoidance distance is the drone's
# size (0.3 m), as in the paper.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Narrow environment: a 20 x 10 m enclosure of fine nets with boxes and a scaffold of thin rods, ~100 m flight"
seed: 1
duration_s: 160
avoidance_distance_m: 0.3          # planner override: the drone's size, as in the paper
start: {position: [1.2, 1.2, 1], yaw_deg: 0}

world:
  terrain:                         # the flat floor of the test site
    min_xy: [-6, -6]
    max_xy: [26, 16]
    inclination_deg: 0
    roughness_m: 0.02
    roughness_wavelength_m: 2.0
    cell_m: 1.0
    reflectivity: 0.3
  nets:                            # the enclosure: four walls and a ceiling of fine net
    - {origin: [0, 0, -0.05], edge_u: [20, 0, 0], edge_v: [0, 0, 5.05]}
    - {origin: [20, 0, -0.05], edge_u: [0, 10, 0], edge_v: [0, 0, 5.05]}
    - {origin: [20, 10, -0.05], edge_u: [-20, 0, 0], edge_v: [0, 0, 5.05]}
    - {origin: [0, 10, -0.05], edge_u: [0, -10, 0], edge_v: [0, 0, 5.05]}
    - {origin: [0, 0, 5], edge_u: [20, 0, 0], edge_v: [0, 10, 0]}
  boxes:
    - {position: [4.0, 3.5], size_m: [1.0, 1.0, 1.0]}
    - {position: [4.0, 6.8], size_m: [0.8, 0.8, 1.6], yaw_deg: 15}
    - {position: [15.5, 3.2], size_m: [1.2, 0.8, 0.8]}
    - {position: [15.5, 6.8], size_m: [1.0, 1.0, 1.2], yaw_deg: -10}
    - {position: [10.0, 8.0], size_m: [0.8, 0.6, 0.6]}
    - {position: [10.0, 2.0], size_m: [0.6, 0.6, 1.0]}
  scaffolds:
    - {position: [8.2, 4.1], size_m: [3.6, 1.8, 3.0], bay_m: 1.8, lift_m: 1.5, rod_diameter_m: 0.03}

actors: []

targets:                     # the scaffold's corners and the boxes
  - [8.2, 4.1, 1.5]
  - [11.8, 5.9, 1.5]
  - [4.0, 3.5, 0.5]
  - [15.5, 6.8, 0.6]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 0.8                 # m/s, cruise along the route
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [1.2, 1.2, 1.4], hold_s: 0}
    - {p: [18.8, 1.2, 1.4], hold_s: 0}
    - {p: [18.8, 8.8, 1.4], hold_s: 0}
    - {p: [1.2, 8.8, 1.4], hold_s: 0}
    - {p: [1.2, 1.2, 1.4], hold_s: 0}
    - {p: [2.5, 5, 1.8], hold_s: 0}
    - {p: [7, 5, 1.8], hold_s: 0}
    - {p: [7, 3.2, 1.8], hold_s: 0}
    - {p: [13, 3.2, 1.8], hold_s: 0}
    - {p: [13, 5, 1.8], hold_s: 0}
    - {p: [17.3, 5, 1.8], hold_s: 3}
    - {p: [13, 5, 1.8], hold_s: 0}
    - {p: [13, 6.8, 1.8], hold_s: 0}
    - {p: [7, 6.8, 1.8], hold_s: 0}
    - {p: [7, 5, 1.8], hold_s: 0}
    - {p: [2.5, 5, 1.8], hold_s: 0}
    - {p: [1.2, 8.8, 1.2], hold_s: 0}
    - {p: [5.5, 8.8, 1.2], hold_s: 0}
  segments:
    - {start_s: 35, duration_s: 3, push_toward: [20, 1.2, 1.4], strength: 1.0}   # adverse push into the east net
    - {start_s: 70, duration_s: 3, push_toward: [9.5, 5.0, 1.8], strength: 1.0}   # adverse push into the scaffold
