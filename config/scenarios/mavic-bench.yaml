# Built-in scenario mavic-bench: the Lei Yue Mun scene of the paper's comparison with the DJI
# Mavic 3 (11SE-B/ND1, Sec. "Benchmark with DJI Mavic 3"): fine nets, a lone wire rope, thin
# branches, a dense canopy and the maintenance access. The pilot climbs the access, inspects the
# netted barrier from below and from above, and three times pushes the drone where the Mavic 3
# collided: into a thin branch, into the fine net and forward-downward toward the wire rope.
# Route 71.71 m.
# The keys of world: and actors: (meaning, unit, range) are documented in docs/world.md.

description: "Lei Yue Mun benchmark scene (vs DJI Mavic 3): fine nets, a lone wire rope, thin branches, dense canopy, maintenance access"
seed: 5
duration_s: 120
avoidance_distance_m: 0.3
start: {position: [-4, 9, 8.67], yaw_deg: 90}   # above the take-off pad at the foot of the stairs

world:
  terrain:
    min_xy: [-18, 2]
    max_xy: [38, 35]
    inclination_deg: 36
    rise_direction_deg: 90
    roughness_m: 0.25
    roughness_wavelength_m: 5.0
    cell_m: 0.5
  route_margin_m: 1.0
  thin_margin_m: 0.45              # thin branches brush closer here than on the other slopes
  trees:
    density_per_100m2: 7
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
  vines: {count: 80, diameter_m: 0.01, length_m: [1.0, 3.5]}
  barriers:
    - from: [0, 20]
      to: [20, 20]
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
  ropes:                           # a lone wire rope across the access, where the Mavic 3 hit one
    - {from: [-8, 15, 14.2], to: [-1, 15, 14.2], diameter_m: 0.02, sag_m: 0.3}
  nets:                            # a second fine net hung beside the access
    - {origin: [-6.5, 14, 9.67], edge_u: [0, 3, 2.18], edge_v: [0, 0, 3.5]}

actors:
  - type: branch                   # a thin branch swaying over the access
    base: [-6.0, 16, 14.82]
    tip: [-4.6, 16, 14.62]
    base_diameter_m: 0.03
    tip_diameter_m: 0.012
    amplitude_deg: 10
    period_s: 2.5

targets:                     # barrier posts (mid-height) and the lone rope's lowest point
  - [0, 20, 16.53]
  - [5, 20, 16.53]
  - [10, 20, 16.53]
  - [15, 20, 16.53]
  - [20, 20, 16.53]
  - [-4, 15, 13.9]

pilot:                       # parsed by the vehicle module's PilotScript
  rate_hz: 10
  speed_mps: 0.9                 # m/s, cruise along the route
  gain_level: 0
  noise: 0.05
  waypoints:
    - {p: [-4, 17, 14.55], hold_s: 0}
    - {p: [-1.2, 19.3, 15.52], hold_s: 0}
    - {p: [4.4, 19.3, 15.52], hold_s: 0}
    - {p: [10, 19.3, 15.52], hold_s: 3}
    - {p: [15.6, 19.3, 15.52], hold_s: 0}
    - {p: [21.2, 19.3, 15.52], hold_s: 0}
    - {p: [21.2, 21, 16.76], hold_s: 0}
    - {p: [15.6, 21, 16.76], hold_s: 0}
    - {p: [10, 21, 16.76], hold_s: 0}
    - {p: [4.4, 21, 16.76], hold_s: 0}
    - {p: [-1.2, 21, 16.76], hold_s: 0}
    - {p: [-4, 17, 14.55], hold_s: 0}
    - {p: [-4, 11.5, 9.86], hold_s: 0}
  segments:
    - {start_s: 8, duration_s: 2.5, push_toward: [-4.9, 16, 14.66], strength: 1.0}   # into the thin swaying branch over the access (the Mavic 3 hit thin branches in Nifty Bypass)
    - {start_s: 35, duration_s: 3, push_toward: [15.6, 20, 15.52], strength: 1.0}   # into the fine net (the Mavic 3 collided here in Brake mode)
    - {start_s: 62, duration_s: 3, push_toward: [-4, 15, 13.9], strength: 1.0}   # toward the lone wire rope over the access
