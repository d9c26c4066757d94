# Built-in scenario field-bnd1: 11SE-B/ND1, Lei Yue Mun Estate
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 4: trajectory length
# 274.68 m, max speed 1.37 m/s. The route below (start + waypoints) is 274.68 m long.
# Layout: the slope rises along +y at 38 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below (low and high passes, 0.7 m from the net) and from above (1 m behind it), holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 4, barrier 11SE-B/ND1 (Lei Yue Mun Estate): 275 m inspection of a long netted barrier in dense vegetation"
seed: 41
duration_s: 340
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 3, 4.51], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, -4]
    max_xy: [73.2, 35]
    inclination_deg: 38
    rise_direction_deg: 90
    roughness_m: 0.25
    roughness_wavelength_m: 5.0
    cell_m: 0.5
  route_margin_m: 1.0              # trunks, thick branches, canopy and stones keep 1 m from the route
  thin_margin_m: 0.5               # thin branches and vines come as close as 0.5 m
  trees:
    density_per_100m2: 5.5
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
      to: [55.2, 20]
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
    - {position: [-4, 3], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 4], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 17.63]
  - [5.02, 20, 17.63]
  - [10.04, 20, 17.63]
  - [15.05, 20, 17.63]
  - [20.07, 20, 17.63]
  - [25.09, 20, 17.63]
  - [30.11, 20, 17.63]
  - [35.13, 20, 17.63]
  - [40.15, 20, 17.63]
  - [45.16, 20, 17.63]
  - [50.18, 20, 17.63]
  - [55.2, 20, 17.63]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 1                   # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 15.48], hold_s: 0}
    - {p: [-1.2, 19.3, 16.58], hold_s: 0}
    - {p: [3.6, 19.3, 16.58], hold_s: 0}
    - {p: [8.4, 19.3, 16.58], hold_s: 3}
    - {p: [13.2, 19.3, 16.58], hold_s: 0}
    - {p: [18, 19.3, 16.58], hold_s: 3}
    - {p: [22.8, 19.3, 16.58], hold_s: 0}
    - {p: [27.6, 19.3, 16.58], hold_s: 3}
    - {p: [32.4, 19.3, 16.58], hold_s: 0}
    - {p: [37.2, 19.3, 16.58], hold_s: 3}
    - {p: [42, 19.3, 16.58], hold_s: 0}
    - {p: [46.8, 19.3, 16.58], hold_s: 3}
    - {p: [51.6, 19.3, 16.58], hold_s: 0}
    - {p: [56.4, 19.3, 16.58], hold_s: 0}
    - {p: [56.4, 21, 17.91], hold_s: 0}
    - {p: [51.6, 21, 17.91], hold_s: 0}
    - {p: [46.8, 21, 17.91], hold_s: 0}
    - {p: [42, 21, 17.91], hold_s: 0}
    - {p: [37.2, 21, 17.91], hold_s: 0}
    - {p: [32.4, 21, 17.91], hold_s: 0}
    - {p: [27.6, 21, 17.91], hold_s: 0}
    - {p: [22.8, 21, 17.91], hold_s: 0}
    - {p: [18, 21, 17.91], hold_s: 0}
    - {p: [13.2, 21, 17.91], hold_s: 0}
    - {p: [8.4, 21, 17.91], hold_s: 0}
    - {p: [3.6, 21, 17.91], hold_s: 0}
    - {p: [-1.2, 21, 17.91], hold_s: 0}
    - {p: [-1.2, 19.3, 18.08], hold_s: 0}
    - {p: [3.6, 19.3, 18.08], hold_s: 0}
    - {p: [8.4, 19.3, 18.08], hold_s: 3}
    - {p: [13.2, 19.3, 18.08], hold_s: 0}
    - {p: [18, 19.3, 18.08], hold_s: 3}
    - {p: [22.8, 19.3, 18.08], hold_s: 0}
    - {p: [27.6, 19.3, 18.08], hold_s: 3}
    - {p: [32.4, 19.3, 18.08], hold_s: 0}
    - {p: [37.2, 19.3, 18.08], hold_s: 3}
    - {p: [42, 19.3, 18.08], hold_s: 0}
    - {p: [46.8, 19.3, 18.08], hold_s: 3}
    - {p: [51.6, 19.3, 18.08], hold_s: 0}
    - {p: [56.4, 19.3, 18.08], hold_s: 0}
    - {p: [56.4, 19.3, 16.58], hold_s: 0}
    - {p: [46.8, 19.3, 16.58], hold_s: 0}
    - {p: [37.2, 19.3, 16.58], hold_s: 0}
    - {p: [27.6, 19.3, 16.58], hold_s: 0}
    - {p: [18, 19.3, 16.58], hold_s: 0}
    - {p: [8.4, 19.3, 16.58], hold_s: 0}
    - {p: [-1.2, 19.3, 16.58], hold_s: 0}
    - {p: [-4, 17, 15.48], hold_s: 0}
    - {p: [-4, 5.5, 5.8], hold_s: 0}
