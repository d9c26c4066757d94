#include "slopenav/world/world_spec.hpp"

#include <cmath>
#include <string>

namespace slopenav::world {

namespace {

constexpr double kCoordinateLimit = 1e4;  // m, any world coordinate

void readVec2(const ConfigNode& node, std::string_view key, Vec2& value, const Range& range) {
  std::vector<double> v{value.x(), value.y()};
  node.read(key, v, range, 2);
  value = Vec2(v[0], v[1]);
}

void readInterval(const ConfigNode& node, std::string_view key, Interval& value, const Range& range) {
  std::vector<double> v{value.min, value.max};
  node.read(key, v, range, 2);
  if (v[0] > v[1]) node.fail(key, "expected [min, max] with min <= max");
  value = Interval{v[0], v[1]};
}

void readRegion(const ConfigNode& node, Vec2& min_xy, Vec2& max_xy) {
  readVec2(node, "min_xy", min_xy, Range::closed(-kCoordinateLimit, kCoordinateLimit));
  readVec2(node, "max_xy", max_xy, Range::closed(-kCoordinateLimit, kCoordinateLimit));
  if ((max_xy.array() < min_xy.array()).any()) node.fail("max_xy", "must not be below min_xy");
}

void readReflectivity(const ConfigNode& node, std::string_view key, double& value) {
  node.read(key, value, Range::closed(0.01, 1.0));
}

Vec2 readPoint2(const ConfigNode& node, std::string_view key, const Vec2& fallback) {
  Vec2 p = fallback;
  readVec2(node, key, p, Range::closed(-kCoordinateLimit, kCoordinateLimit));
  return p;
}

TerrainSpec readTerrain(const ConfigNode& n) {
  TerrainSpec t;
  readVec2(n, "min_xy", t.min_xy, Range::closed(-kCoordinateLimit, kCoordinateLimit));
  readVec2(n, "max_xy", t.max_xy, Range::closed(-kCoordinateLimit, kCoordinateLimit));
  if ((t.max_xy.array() <= t.min_xy.array()).any()) n.fail("max_xy", "must be above min_xy in x and y");
  n.readDegrees("inclination_deg", t.inclination, Range::closed(0.0, 60.0));
  n.readDegrees("rise_direction_deg", t.rise_direction, Range::closed(-360.0, 360.0));
  n.read("roughness_m", t.roughness_m, Range::closed(0.0, 5.0));
  n.read("roughness_wavelength_m", t.roughness_wavelength_m, Range::closed(0.5, 100.0));
  n.read("cell_m", t.cell_m, Range::closed(0.1, 5.0));
  readReflectivity(n, "reflectivity", t.reflectivity);
  const Vec2 cells = (t.max_xy - t.min_xy) / t.cell_m;
  if (cells.x() * cells.y() > 4e6)
    n.fail("cell_m", "the heightfield would exceed 4 million cells; use larger cells");
  return t;
}

FoliageSpec readFoliage(const ConfigNode& n) {
  FoliageSpec f;
  n.read("tip_probability", f.tip_probability, Range::closed(0.0, 1.0));
  n.read("leaves_per_cluster", f.leaves_per_cluster, 0, 500);
  n.read("cluster_radius_m", f.cluster_radius_m, Range::closed(0.05, 3.0));
  n.read("leaf_size_m", f.leaf_size_m, Range::closed(0.02, 0.5));
  n.read("return_probability", f.return_probability, Range{0.0, 1.0, true, false});
  readReflectivity(n, "reflectivity", f.reflectivity);
  return f;
}

TreesSpec readTrees(const ConfigNode& n) {
  TreesSpec t;
  n.read("density_per_100m2", t.density_per_100m2, Range::closed(0.0, 50.0));
  readRegion(n, t.min_xy, t.max_xy);
  readInterval(n, "height_m", t.height_m, Range::closed(1.0, 40.0));
  readInterval(n, "trunk_diameter_m", t.trunk_diameter_m, Range::closed(0.03, 2.0));
  n.read("min_spacing_m", t.min_spacing_m, Range::closed(0.3, 20.0));
  n.read("branch_levels", t.branch_levels, 0, 4);
  n.read("first_level_branches", t.first_level_branches, 0, 20);
  n.read("child_branches", t.child_branches, 0, 8);
  n.read("crown_start", t.crown_start, Range::closed(0.05, 0.95));
  n.read("min_branch_diameter_m", t.min_branch_diameter_m, Range::closed(0.005, 0.1));
  readReflectivity(n, "reflectivity", t.reflectivity);
  if (auto f = n.optionalChild("foliage")) t.foliage = readFoliage(*f);
  return t;
}

VinesSpec readVines(const ConfigNode& n) {
  VinesSpec v;
  n.read("count", v.count, 0, 10000);
  n.read("diameter_m", v.diameter_m, Range::closed(0.002, 0.05));
  readInterval(n, "length_m", v.length_m, Range::closed(0.2, 20.0));
  readReflectivity(n, "reflectivity", v.reflectivity);
  return v;
}

StonesSpec readStones(const ConfigNode& n) {
  StonesSpec s;
  n.read("count", s.count, 0, 10000);
  readRegion(n, s.min_xy, s.max_xy);
  readInterval(n, "diameter_m", s.diameter_m, Range::closed(0.05, 5.0));
  readReflectivity(n, "reflectivity", s.reflectivity);
  return s;
}

// The required `from` and `to` ground points of a barrier or a flight of stairs.
void readSpan(const ConfigNode& n, Vec2& from, Vec2& to, const std::string& what) {
  n.require("from");
  n.require("to");
  from = readPoint2(n, "from", from);
  to = readPoint2(n, "to", to);
  if ((to - from).norm() < 1.0) n.fail("to", "the " + what + " must be at least 1 m long");
}

BarrierSpec readBarrier(const ConfigNode& n) {
  BarrierSpec b;
  readSpan(n, b.from, b.to, "barrier");
  n.read("height_m", b.height_m, Range::closed(0.5, 10.0));
  n.read("post_spacing_m", b.post_spacing_m, Range::closed(1.0, 30.0));
  n.read("post_diameter_m", b.post_diameter_m, Range::closed(0.05, 0.6));
  n.read("rope_diameter_m", b.rope_diameter_m, Range::closed(0.005, 0.1));
  n.read("horizontal_ropes", b.horizontal_ropes, 0, 10);
  n.read("inclined_ropes", b.inclined_ropes);
  n.read("anchor_distance_m", b.anchor_distance_m, Range::closed(0.5, 20.0));
  n.read("net", b.net);
  n.read("net_return_probability", b.net_return_probability, Range{0.0, 1.0, true, false});
  readReflectivity(n, "net_reflectivity", b.net_reflectivity);
  readReflectivity(n, "steel_reflectivity", b.steel_reflectivity);
  return b;
}

NetPanelSpec readNetPanel(const ConfigNode& n) {
  NetPanelSpec p;
  n.require("origin");
  n.require("edge_u");
  n.require("edge_v");
  const Range coord = Range::closed(-kCoordinateLimit, kCoordinateLimit);
  n.read("origin", p.origin, coord);
  n.read("edge_u", p.edge_u, coord);
  n.read("edge_v", p.edge_v, coord);
  if (p.edge_u.cross(p.edge_v).norm() < 1e-3)
    n.fail("edge_v", "edge_u and edge_v must span a panel (not parallel)");
  n.read("return_probability", p.return_probability, Range{0.0, 1.0, true, false});
  readReflectivity(n, "reflectivity", p.reflectivity);
  return p;
}

RopeSpec readRope(const ConfigNode& n) {
  RopeSpec r;
  n.require("from");
  n.require("to");
  const Range coord = Range::closed(-kCoordinateLimit, kCoordinateLimit);
  n.read("from", r.from, coord);
  n.read("to", r.to, coord);
  if ((r.to - r.from).norm() < 0.1) n.fail("to", "the rope must be at least 0.1 m long");
  n.read("diameter_m", r.diameter_m, Range::closed(0.003, 0.1));
  n.read("sag_m", r.sag_m, Range::closed(0.0, 10.0));
  readReflectivity(n, "reflectivity", r.reflectivity);
  return r;
}

ScaffoldSpec readScaffold(const ConfigNode& n) {
  ScaffoldSpec s;
  n.require("position");
  s.position = readPoint2(n, "position", s.position);
  n.read("size_m", s.size_m, Range::closed(0.3, 50.0));
  n.readDegrees("yaw_deg", s.yaw, Range::closed(-360.0, 360.0));
  n.read("bay_m", s.bay_m, Range::closed(0.5, 5.0));
  n.read("lift_m", s.lift_m, Range::closed(0.5, 5.0));
  n.read("rod_diameter_m", s.rod_diameter_m, Range::closed(0.005, 0.1));
  readReflectivity(n, "reflectivity", s.reflectivity);
  return s;
}

BoxSpec readBox(const ConfigNode& n) {
  BoxSpec b;
  n.require("position");
  b.position = readPoint2(n, "position", b.position);
  n.read("size_m", b.size_m, Range::closed(0.05, 20.0));
  n.readDegrees("yaw_deg", b.yaw, Range::closed(-360.0, 360.0));
  readReflectivity(n, "reflectivity", b.reflectivity);
  return b;
}

StairsSpec readStairs(const ConfigNode& n) {
  StairsSpec s;
  readSpan(n, s.from, s.to, "stairs");
  n.read("width_m", s.width_m, Range::closed(0.4, 5.0));
  n.read("tread_m", s.tread_m, Range::closed(0.15, 1.0));
  n.read("handrail", s.handrail);
  readReflectivity(n, "reflectivity", s.reflectivity);
  return s;
}

template <typename Spec, typename Reader>
std::vector<Spec> readList(const ConfigNode& node, std::string_view key, Reader reader) {
  std::vector<Spec> out;
  for (const ConfigNode& item : node.childList(key)) out.push_back(reader(item));
  return out;
}

}  // namespace

WorldSpec WorldSpec::fromYaml(const ConfigNode& node) {
  WorldSpec w;
  if (auto n = node.optionalChild("terrain")) w.terrain = readTerrain(*n);
  if (auto n = node.optionalChild("trees")) w.trees = readTrees(*n);
  if (auto n = node.optionalChild("vines")) w.vines = readVines(*n);
  if (auto n = node.optionalChild("stones")) w.stones = readStones(*n);
  w.barriers = readList<BarrierSpec>(node, "barriers", readBarrier);
  w.nets = readList<NetPanelSpec>(node, "nets", readNetPanel);
  w.ropes = readList<RopeSpec>(node, "ropes", readRope);
  w.scaffolds = readList<ScaffoldSpec>(node, "scaffolds", readScaffold);
  w.boxes = readList<BoxSpec>(node, "boxes", readBox);
  w.stairs = readList<StairsSpec>(node, "stairs", readStairs);
  node.read("route_margin_m", w.route_margin_m, Range::closed(0.0, 5.0));
  node.read("thin_margin_m", w.thin_margin_m, Range::closed(0.0, 5.0));
  node.read("thin_branch_diameter_m", w.thin_branch_diameter_m, Range::closed(0.005, 0.2));
  return w;
}

}  // namespace slopenav::world
