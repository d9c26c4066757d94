#pragma once
// The recipe of a procedural world: the `world:` section of a scenario file. Angles are in
// degrees in YAML and radians here; lengths in metres. Every element has sane defaults, so a
// scenario only writes what differs.

#include <optional>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/types.hpp"

namespace slopenav::world {

/// A [min, max] interval, written `[min, max]` in YAML.
struct Interval {
  double min = 0.0;
  double max = 0.0;
};

/// A triangulated heightfield: a plane inclined along `rise_direction` plus smooth bumps.
/// Height 0 (before bumps) passes through the world origin.
struct TerrainSpec {
  Vec2 min_xy{-20.0, -20.0};
  Vec2 max_xy{20.0, 20.0};
  double inclination = degToRad(30.0);     ///< slope angle; slopes 20-45 deg, 0 for a flat floor
  double rise_direction = degToRad(90.0);  ///< azimuth of the uphill direction (ENU, from +x)
  double roughness_m = 0.25;               ///< amplitude of the bumps
  double roughness_wavelength_m = 5.0;
  double cell_m = 0.5;        ///< grid spacing of the heightfield
  double reflectivity = 0.2;  ///< soil and leaf litter
};

struct FoliageSpec {
  double tip_probability = 0.7;  ///< share of the finest branch tips that carry a leaf cluster
  int leaves_per_cluster = 10;
  double cluster_radius_m = 0.45;
  double leaf_size_m = 0.19;
  double return_probability = 0.6;  ///< beams that echo from a leaf they meet (leaf gaps, edges)
  double reflectivity = 0.35;
};

struct TreesSpec {
  double density_per_100m2 = 0.0;  ///< 0: no trees
  Vec2 min_xy{0.0, 0.0};           ///< region; min == max means the whole terrain
  Vec2 max_xy{0.0, 0.0};
  Interval height_m{5.0, 10.0};
  Interval trunk_diameter_m{0.12, 0.35};
  double min_spacing_m = 1.5;  ///< between trunks
  int branch_levels = 3;       ///< levels below the trunk
  int first_level_branches = 6;
  int child_branches = 3;                ///< per parent branch, at each further level
  double crown_start = 0.35;             ///< lowest branch, as a share of the tree height
  double min_branch_diameter_m = 0.015;  ///< diameter at the finest tips
  double reflectivity = 0.3;             ///< bark
  FoliageSpec foliage;
};

struct VinesSpec {
  int count = 0;
  double diameter_m = 0.01;
  Interval length_m{1.0, 3.5};
  double reflectivity = 0.25;
};

/// A flexible debris-resisting barrier across the slope: steel posts, horizontal wire ropes
/// between them, inclined ropes from each post top to an anchor upslope, and a fine net.
struct BarrierSpec {
  Vec2 from{0.0, 0.0};
  Vec2 to{10.0, 0.0};
  double height_m = 4.0;
  double post_spacing_m = 5.0;
  double post_diameter_m = 0.25;
  double rope_diameter_m = 0.022;
  int horizontal_ropes = 3;
  bool inclined_ropes = true;
  double anchor_distance_m = 5.0;  ///< horizontal, upslope, from each post to its anchor
  bool net = true;
  double net_return_probability = 0.6;
  double net_reflectivity = 0.35;
  double steel_reflectivity = 0.45;
};

/// A lone wire rope between two points (absolute coordinates), sagging in the middle.
struct RopeSpec {
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::UnitX();
  double diameter_m = 0.02;
  double sag_m = 0.0;  ///< drop of the middle below the straight line
  double reflectivity = 0.45;
};

/// A flat parallelogram of fine net: corners origin, origin + edge_u, origin + edge_v, ...
struct NetPanelSpec {
  Vec3 origin = Vec3::Zero();
  Vec3 edge_u = Vec3::UnitX();
  Vec3 edge_v = Vec3::UnitZ();
  double return_probability = 0.6;
  double reflectivity = 0.35;
};

/// A scaffold of thin tubes: standards on a bay grid, ledgers at each lift, face braces.
struct ScaffoldSpec {
  Vec2 position{0.0, 0.0};  ///< a corner, on the ground
  Vec3 size_m{3.6, 1.2, 4.0};
  double yaw = 0.0;
  double bay_m = 1.8;
  double lift_m = 2.0;
  double rod_diameter_m = 0.03;
  double reflectivity = 0.5;
};

struct BoxSpec {
  Vec2 position{0.0, 0.0};  ///< centre of the footprint, on the ground
  Vec3 size_m{0.6, 0.4, 0.4};
  double yaw = 0.0;
  double reflectivity = 0.6;
};

struct StonesSpec {
  int count = 0;
  Vec2 min_xy{0.0, 0.0};  ///< region; min == max means the whole terrain
  Vec2 max_xy{0.0, 0.0};
  Interval diameter_m{0.3, 1.2};
  double reflectivity = 0.3;
};

/// Maintenance-access stairs climbing the terrain from `from` to `to`, with a handrail.
struct StairsSpec {
  Vec2 from{0.0, 0.0};
  Vec2 to{0.0, 10.0};
  double width_m = 1.0;
  double tread_m = 0.3;
  bool handrail = true;
  double reflectivity = 0.4;
};

struct WorldSpec {
  TerrainSpec terrain;
  TreesSpec trees;
  VinesSpec vines;
  StonesSpec stones;
  std::vector<BarrierSpec> barriers;
  std::vector<NetPanelSpec> nets;
  std::vector<RopeSpec> ropes;
  std::vector<ScaffoldSpec> scaffolds;
  std::vector<BoxSpec> boxes;
  std::vector<StairsSpec> stairs;
  /// Clearance the generator keeps between the route and trunks, thick branches, dense
  /// canopy and stones.
  double route_margin_m = 1.0;
  /// Clearance it keeps between the route and thin branches and vines (these may come close:
  /// inspection flies at about the drone's size from the barrier).
  double thin_margin_m = 0.5;
  /// Branches thinner than this count as thin.
  double thin_branch_diameter_m = 0.04;

  /// The inspection route (a polyline) the generator keeps clear. Not a key of `world:`: the
  /// scenario's pilot waypoints are copied here by the scenario loader.
  std::vector<Vec3> route;
  /// Where the drone takes off to from the ground below it, when it starts on the ground: the
  /// vertical column below this point is kept clear like the route. Not a key of `world:` either.
  std::optional<Vec3> takeoff_point;

  /// Reads a `world:` mapping. Unknown keys are left for the caller's finish().
  static WorldSpec fromYaml(const ConfigNode& node);
};

}  // namespace slopenav::world
