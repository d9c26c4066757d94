# Built-in scenario field-nd3: 11SW-C/ND3, Victoria Road, Pokfulam
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 1: trajectory length
# 133.49 m, max speed 1.33 m/s. The route below (start + waypoints) is 133.47 m long.
# Layout: the slope rises along +y at 35 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below (low and high passes, 0.7 m from the net) and from above (1 m behind it), holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 1, barrier 11SW-C/ND3 (Victoria Road, Pokfulam): 133 m inspection of a netted barrier in dense vegetation"
seed: 3
duration_s: 180
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 9, 8.42], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, 2]
    max_xy: [41.9, 35]
    inclination_deg: 35
    rise_direction_deg: 90
    roughness_m: 0.25
    roughness_wavelength_m: 5.0
    cell_m: 0.5
  route_margin_m: 1.0              # trunks, thick branches, canopy and stones keep 1 m from the route
  thin_margin_m: 0.5               # thin branches and vines come as close as 0.5 m
  trees:
    density_per_100m2: 5
    height_m: [6, 12]
    trunk_diameter_m: [0.12, 0.35]
    min_spacing_m: 1.5
    branch_levels: 3
    first_level_branches: 6
    child_branches: 3
    crown_start: 0.3
    min_branch_diameter_m: 0.015
    foliage:
      tip_probability: 0.7
      leaves_per_cluster: 10
      cluster_radius_m: 0.45
      leaf_size_m: 0.19
      return_probability: 0.6
  vines: {count: 60, diameter_m: 0.01, length_m: [1.0, 3.5]}
  barriers:
    - from: [0, 20]
      to: [23.9, 20]
      height_m: 4.0
      post_spacing_m: 5.0
      post_diameter_m: 0.25
      rope_diameter_m: 0.022
      horizontal_ropes: 3
      inclined_ropes: true
      anchor_distance_m: 5.0
      net: true
      net_return_probability: 0.6
  boxes:
    - {position: [-4, 9], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 10], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 16]
  - [4.78, 20, 16]
  - [9.56, 20, 16]
  - [14.34, 20, 16]
  - [19.12, 20, 16]
  - [23.9, 20, 16]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 1                   # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 14.1], hold_s: 0}
    - {p: [-1.2, 19.3, 15.01], hold_s: 0}
    - {p: [4.06, 19.3, 15.01], hold_s: 0}
    - {p: [9.32, 19.3, 15.01], hold_s: 3}
    - {p: [14.58, 19.3, 15.01], hold_s: 0}
    - {p: [19.84, 19.3, 15.01], hold_s: 3}
    - {p: [25.1, 19.3, 15.01], hold_s: 0}
    - {p: [25.1, 21, 16.2], hold_s: 0}
    - {p: [19.84, 21, 16.2], hold_s: 0}
    - {p: [14.58, 21, 16.2], hold_s: 0}
    - {p: [9.32, 21, 16.2], hold_s: 0}
    - {p: [4.06, 21, 16.2], hold_s: 0}
    - {p: [-1.2, 21, 16.2], hold_s: 0}
    - {p: [-1.2, 19.3, 16.51], hold_s: 0}
    - {p: [4.06, 19.3, 16.51], hold_s: 0}
    - {p: [9.32, 19.3, 16.51], hold_s: 3}
    - {p: [14.58, 19.3, 16.51], hold_s: 0}
    - {p: [19.84, 19.3, 16.51], hold_s: 3}
    - {p: [25.1, 19.3, 16.51], hold_s: 0}
    - {p: [25.1, 19.3, 15.01], hold_s: 0}
    - {p: [16.33, 19.3, 15.01], hold_s: 0}
    - {p: [7.57, 19.3, 15.01], hold_s: 0}
    - {p: [-1.2, 19.3, 15.01], hold_s: 0}
    - {p: [-4, 17, 14.1], hold_s: 0}
    - {p: [-4, 11.5, 9.55], hold_s: 0}
