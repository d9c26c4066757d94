# Built-in scenario field-nd11: 11SW-C/ND11, Victoria Road, Pokfulam (part 1)
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 6 part 1: trajectory length
# 186.18 m, max speed 1.91 m/s. The route below (start + waypoints) is 186.13 m long.
# Layout: the slope rises along +y at 33 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below (low and high passes, 0.7 m from the net) and from above (1 m behind it), holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 6 part 1, barrier 11SW-C/ND11 (Victoria Road, Pokfulam): 186 m inspection in dense vegetation with hanging vines"
seed: 11
duration_s: 190
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 5, 5.34], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, -2]
    max_xy: [52.8, 35]
    inclination_deg: 33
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
  vines: {count: 120, diameter_m: 0.01, length_m: [1.0, 3.5]}
  barriers:
    - from: [0, 20]
      to: [34.8, 20]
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
    - {position: [-4, 5], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 6], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 14.99]
  - [4.97, 20, 14.99]
  - [9.94, 20, 14.99]
  - [14.91, 20, 14.99]
  - [19.89, 20, 14.99]
  - [24.86, 20, 14.99]
  - [29.83, 20, 14.99]
  - [34.8, 20, 14.99]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 1.4                 # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 13.24], hold_s: 0}
    - {p: [-1.2, 19.3, 14.03], hold_s: 0}
    - {p: [4.11, 19.3, 14.03], hold_s: 0}
    - {p: [9.43, 19.3, 14.03], hold_s: 3}
    - {p: [14.74, 19.3, 14.03], hold_s: 0}
    - {p: [20.06, 19.3, 14.03], hold_s: 3}
    - {p: [25.37, 19.3, 14.03], hold_s: 0}
    - {p: [30.69, 19.3, 14.03], hold_s: 3}
    - {p: [36, 19.3, 14.03], hold_s: 0}
    - {p: [36, 21, 15.14], hold_s: 0}
    - {p: [30.69, 21, 15.14], hold_s: 0}
    - {p: [25.37, 21, 15.14], hold_s: 0}
    - {p: [20.06, 21, 15.14], hold_s: 0}
    - {p: [14.74, 21, 15.14], hold_s: 0}
    - {p: [9.43, 21, 15.14], hold_s: 0}
    - {p: [4.11, 21, 15.14], hold_s: 0}
    - {p: [-1.2, 21, 15.14], hold_s: 0}
    - {p: [-1.2, 19.3, 15.53], hold_s: 0}
    - {p: [4.11, 19.3, 15.53], hold_s: 0}
    - {p: [9.43, 19.3, 15.53], hold_s: 3}
    - {p: [14.74, 19.3, 15.53], hold_s: 0}
    - {p: [20.06, 19.3, 15.53], hold_s: 3}
    - {p: [25.37, 19.3, 15.53], hold_s: 0}
    - {p: [30.69, 19.3, 15.53], hold_s: 3}
    - {p: [36, 19.3, 15.53], hold_s: 0}
    - {p: [36, 19.3, 14.03], hold_s: 0}
    - {p: [26.7, 19.3, 14.03], hold_s: 0}
    - {p: [17.4, 19.3, 14.03], hold_s: 0}
    - {p: [8.1, 19.3, 14.03], hold_s: 0}
    - {p: [-1.2, 19.3, 14.03], hold_s: 0}
    - {p: [-4, 17, 13.24], hold_s: 0}
    - {p: [-4, 7.5, 6.37], hold_s: 0}
