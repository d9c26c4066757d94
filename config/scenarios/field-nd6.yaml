# Built-in scenario field-nd6: 11SW-C/ND6, Victoria Road, Pokfulam
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 2: trajectory length
# 79.31 m, max speed 1.28 m/s. The route below (start + waypoints) is 79.30 m long.
# Layout: the slope rises along +y at 32 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below (low and high passes, 0.7 m from the net), holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 2, barrier 11SW-C/ND6 (Victoria Road, Pokfulam): 79 m inspection of a netted barrier in dense vegetation"
seed: 6
duration_s: 130
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 11, 8.95], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, 4]
    max_xy: [45.4, 35]
    inclination_deg: 32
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
      to: [27.4, 20]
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
    - {position: [-4, 11], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 12], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 14.5]
  - [5.48, 20, 14.5]
  - [10.96, 20, 14.5]
  - [16.44, 20, 14.5]
  - [21.92, 20, 14.5]
  - [27.4, 20, 14.5]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 0.95                # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 12.82], hold_s: 0}
    - {p: [-1.2, 19.3, 13.56], hold_s: 0}
    - {p: [3.77, 19.3, 13.56], hold_s: 0}
    - {p: [8.73, 19.3, 13.56], hold_s: 3}
    - {p: [13.7, 19.3, 13.56], hold_s: 0}
    - {p: [18.67, 19.3, 13.56], hold_s: 3}
    - {p: [23.63, 19.3, 13.56], hold_s: 0}
    - {p: [28.6, 19.3, 13.56], hold_s: 0}
    - {p: [28.6, 19.3, 15.06], hold_s: 0}
    - {p: [23.63, 19.3, 15.06], hold_s: 0}
    - {p: [18.67, 19.3, 15.06], hold_s: 3}
    - {p: [13.7, 19.3, 15.06], hold_s: 0}
    - {p: [8.73, 19.3, 15.06], hold_s: 3}
    - {p: [3.77, 19.3, 15.06], hold_s: 0}
    - {p: [-1.2, 19.3, 15.06], hold_s: 0}
    - {p: [-4, 17, 12.82], hold_s: 0}
    - {p: [-4, 13.5, 9.94], hold_s: 0}
