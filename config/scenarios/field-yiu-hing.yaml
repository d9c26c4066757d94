# Built-in scenario field-yiu-hing: landslide slope next to Yiu Hing Road
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 3: trajectory length
# 425.99 m, max speed 2.82 m/s. The route below (start + waypoints) is 425.97 m long.
# Layout: the slope rises along +y at 28 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below and from above, surveys the landslide stones uphill in four rows 2.5 m above
# the ground, holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 3, landslide slope next to Yiu Hing Road: 426 m survey of landslide stones and a barrier's posts and ropes in a wide space"
seed: 23
duration_s: 260
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 7, 5.74], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, 0]
    max_xy: [73.5, 55]
    inclination_deg: 28
    rise_direction_deg: 90
    roughness_m: 0.25
    roughness_wavelength_m: 5.0
    cell_m: 0.5
  route_margin_m: 1.0              # trunks, thick branches, canopy and stones keep 1 m from the route
  thin_margin_m: 0.5               # thin branches and vines come as close as 0.5 m
  trees:
    density_per_100m2: 1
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
  stones:
    count: 60
    min_xy: [-5, 25]
    max_xy: [60.5, 44]
    diameter_m: [0.3, 1.2]
  barriers:
    - from: [0, 20]
      to: [55.5, 20]
      height_m: 4.0
      post_spacing_m: 5.0
      post_diameter_m: 0.25
      rope_diameter_m: 0.022
      horizontal_ropes: 3
      inclined_ropes: true
      anchor_distance_m: 5.0
      net: false
      net_return_probability: 0.6
  boxes:
    - {position: [-4, 7], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 8], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 12.63]
  - [5.05, 20, 12.63]
  - [10.09, 20, 12.63]
  - [15.14, 20, 12.63]
  - [20.18, 20, 12.63]
  - [25.23, 20, 12.63]
  - [30.27, 20, 12.63]
  - [35.32, 20, 12.63]
  - [40.36, 20, 12.63]
  - [45.41, 20, 12.63]
  - [50.45, 20, 12.63]
  - [55.5, 20, 12.63]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 2                   # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 11.24], hold_s: 0}
    - {p: [-1.2, 19.3, 11.76], hold_s: 0}
    - {p: [3.62, 19.3, 11.76], hold_s: 0}
    - {p: [8.45, 19.3, 11.76], hold_s: 3}
    - {p: [13.28, 19.3, 11.76], hold_s: 0}
    - {p: [18.1, 19.3, 11.76], hold_s: 3}
    - {p: [22.93, 19.3, 11.76], hold_s: 0}
    - {p: [27.75, 19.3, 11.76], hold_s: 3}
    - {p: [32.58, 19.3, 11.76], hold_s: 0}
    - {p: [37.4, 19.3, 11.76], hold_s: 3}
    - {p: [42.23, 19.3, 11.76], hold_s: 0}
    - {p: [47.05, 19.3, 11.76], hold_s: 3}
    - {p: [51.88, 19.3, 11.76], hold_s: 0}
    - {p: [56.7, 19.3, 11.76], hold_s: 0}
    - {p: [56.7, 21, 12.67], hold_s: 0}
    - {p: [51.88, 21, 12.67], hold_s: 0}
    - {p: [47.05, 21, 12.67], hold_s: 0}
    - {p: [42.23, 21, 12.67], hold_s: 0}
    - {p: [37.4, 21, 12.67], hold_s: 0}
    - {p: [32.58, 21, 12.67], hold_s: 0}
    - {p: [27.75, 21, 12.67], hold_s: 0}
    - {p: [22.92, 21, 12.67], hold_s: 0}
    - {p: [18.1, 21, 12.67], hold_s: 0}
    - {p: [13.27, 21, 12.67], hold_s: 0}
    - {p: [8.45, 21, 12.67], hold_s: 0}
    - {p: [3.62, 21, 12.67], hold_s: 0}
    - {p: [-1.2, 21, 12.67], hold_s: 0}
    - {p: [-1.2, 27, 16.86], hold_s: 0}
    - {p: [8.45, 27, 16.86], hold_s: 0}
    - {p: [18.1, 27, 16.86], hold_s: 0}
    - {p: [27.75, 27, 16.86], hold_s: 0}
    - {p: [37.4, 27, 16.86], hold_s: 0}
    - {p: [47.05, 27, 16.86], hold_s: 0}
    - {p: [56.7, 27, 16.86], hold_s: 0}
    - {p: [56.7, 32, 19.51], hold_s: 0}
    - {p: [47.05, 32, 19.51], hold_s: 0}
    - {p: [37.4, 32, 19.51], hold_s: 0}
    - {p: [27.75, 32, 19.51], hold_s: 0}
    - {p: [18.1, 32, 19.51], hold_s: 0}
    - {p: [8.45, 32, 19.51], hold_s: 0}
    - {p: [-1.2, 32, 19.51], hold_s: 0}
    - {p: [-1.2, 37, 22.17], hold_s: 0}
    - {p: [8.45, 37, 22.17], hold_s: 0}
    - {p: [18.1, 37, 22.17], hold_s: 0}
    - {p: [27.75, 37, 22.17], hold_s: 0}
    - {p: [37.4, 37, 22.17], hold_s: 0}
    - {p: [47.05, 37, 22.17], hold_s: 0}
    - {p: [56.7, 37, 22.17], hold_s: 0}
    - {p: [56.7, 42, 24.83], hold_s: 0}
    - {p: [47.05, 42, 24.83], hold_s: 0}
    - {p: [37.4, 42, 24.83], hold_s: 0}
    - {p: [27.75, 42, 24.83], hold_s: 0}
    - {p: [18.1, 42, 24.83], hold_s: 0}
    - {p: [8.45, 42, 24.83], hold_s: 0}
    - {p: [-1.2, 42, 24.83], hold_s: 0}
    - {p: [-1.2, 21, 12.67], hold_s: 0}
    - {p: [-1.2, 19.3, 11.76], hold_s: 0}
    - {p: [-4, 17, 11.24], hold_s: 0}
    - {p: [-4, 9.5, 6.55], hold_s: 0}
