# Built-in scenario field-bnd2: 11SE-B/ND2, Lei Yue Mun Estate
# Modelled on the paper's Table "Flight Data from Six Field Tests", test 5: trajectory length
# 154.34 m, max speed 1.29 m/s. The route below (start + waypoints) is 154.26 m long.
# Layout: the slope rises along +y at 36 deg; the barrier runs along x at y = 20; the
# maintenance-access stairs climb to it at x = -4. The pilot climbs the access, inspects the
# barrier from below (low and high passes, 0.7 m from the net) and from above (1 m behind it), holding for photos at every other post, and comes back down.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Field test 5, barrier 11SE-B/ND2 (Lei Yue Mun Estate): 154 m inspection of a netted barrier in dense vegetation"
seed: 42
duration_s: 210
avoidance_distance_m: 0.3          # planner override: inspection at about the drone's size
start: {position: [-4, 7, 7.22], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, 0]
    max_xy: [45.8, 35]
    inclination_deg: 36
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
      to: [27.8, 20]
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
    - {position: [-4, 7], size_m: [1.2, 1.2, 0.2]}   # the take-off pad at the foot of the stairs
  stairs:
    - {from: [-4, 8], to: [-4, 18], width_m: 1.2, tread_m: 0.3, handrail: true}

actors: []

targets:                     # inspection targets: barrier posts (mid-height)
  - [0, 20, 16.53]
  - [4.63, 20, 16.53]
  - [9.27, 20, 16.53]
  - [13.9, 20, 16.53]
  - [18.53, 20, 16.53]
  - [23.17, 20, 16.53]
  - [27.8, 20, 16.53]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 0.95                # m/s, cruise along the route (the table's max speed is a peak)
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 14.55], hold_s: 0}
    - {p: [-1.2, 19.3, 15.52], hold_s: 0}
    - {p: [3.83, 19.3, 15.52], hold_s: 0}
    - {p: [8.87, 19.3, 15.52], hold_s: 3}
    - {p: [13.9, 19.3, 15.52], hold_s: 0}
    - {p: [18.93, 19.3, 15.52], hold_s: 3}
    - {p: [23.97, 19.3, 15.52], hold_s: 0}
    - {p: [29, 19.3, 15.52], hold_s: 0}
    - {p: [29, 21, 16.76], hold_s: 0}
    - {p: [23.97, 21, 16.76], hold_s: 0}
    - {p: [18.93, 21, 16.76], hold_s: 0}
    - {p: [13.9, 21, 16.76], hold_s: 0}
    - {p: [8.87, 21, 16.76], hold_s: 0}
    - {p: [3.83, 21, 16.76], hold_s: 0}
    - {p: [-1.2, 21, 16.76], hold_s: 0}
    - {p: [-1.2, 19.3, 17.02], hold_s: 0}
    - {p: [3.83, 19.3, 17.02], hold_s: 0}
    - {p: [8.87, 19.3, 17.02], hold_s: 3}
    - {p: [13.9, 19.3, 17.02], hold_s: 0}
    - {p: [18.93, 19.3, 17.02], hold_s: 3}
    - {p: [23.97, 19.3, 17.02], hold_s: 0}
    - {p: [29, 19.3, 17.02], hold_s: 0}
    - {p: [29, 19.3, 15.52], hold_s: 0}
    - {p: [18.93, 19.3, 15.52], hold_s: 0}
    - {p: [8.87, 19.3, 15.52], hold_s: 0}
    - {p: [-1.2, 19.3, 15.52], hold_s: 0}
    - {p: [-4, 17, 14.55], hold_s: 0}
    - {p: [-4, 9.5, 8.4], hold_s: 0}
