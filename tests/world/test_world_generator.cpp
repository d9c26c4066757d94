#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "slopenav/world/scene.hpp"
#include "slopenav/world/world_generator.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

WorldSpec forestSlope() {
  WorldSpec s;
  s.terrain.min_xy = {-15, -10};
  s.terrain.max_xy = {15, 10};
  s.terrain.inclination = degToRad(35.0);
  s.trees.density_per_100m2 = 4.0;
  s.vines.count = 20;
  s.stones.count = 10;
  BarrierSpec b;
  b.from = {-10, 2};
  b.to = {10, 2};
  s.barriers.push_back(b);
  StairsSpec st;
  st.from = {-12, -9};
  st.to = {-12, 8};
  s.stairs.push_back(st);
  ScaffoldSpec sc;
  sc.position = {5, -8};
  s.scaffolds.push_back(sc);
  BoxSpec box;
  box.position = {0, -6};
  s.boxes.push_back(box);
  return s;
}

bool sameWorld(const World& a, const World& b) {
  if (a.meshes.size() != b.meshes.size() || a.curves.size() != b.curves.size()) return false;
  for (std::size_t i = 0; i < a.meshes.size(); ++i) {
    const auto& m = a.meshes[i];
    const auto& n = b.meshes[i];
    if (m.kind != n.kind || m.reflectivity != n.reflectivity ||
        m.return_probability != n.return_probability || m.vertices.size() != n.vertices.size() ||
        m.triangles != n.triangles ||
        std::memcmp(m.vertices.data(), n.vertices.data(), m.vertices.size() * sizeof(Vec3f)) != 0) {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    const auto& c = a.curves[i];
    const auto& d = b.curves[i];
    if (c.kind != d.kind || c.points.size() != d.points.size() ||
        std::memcmp(c.points.data(), d.points.data(), c.points.size() * sizeof(CurvePoint)) != 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(WorldGenerator, SameSpecAndSeedGiveABitIdenticalWorld) {
  const WorldSpec spec = forestSlope();
  const World a = generateWorld(spec, 5), b = generateWorld(spec, 5), c = generateWorld(spec, 6);
  EXPECT_TRUE(sameWorld(a, b));
  EXPECT_FALSE(sameWorld(a, c));
  EXPECT_GT(a.triangleCount(), 10000u);
  EXPECT_GT(a.curveSegmentCount(), 1000u);
}

TEST(WorldGenerator, ElementsHaveTheirSpecifiedSizes) {
  const WorldSpec spec = forestSlope();
  const World w = generateWorld(spec, 9);
  int counts[kObjectKindCount] = {};
  double thinnest_branch = 1e9, thickest_trunk = 0;
  for (const auto& c : w.curves) {
    counts[static_cast<int>(c.kind)]++;
    for (const auto& p : c.points) {
      const double d = 2.0 * p.radius;
      if (c.kind == ObjectKind::Branch) thinnest_branch = std::min(thinnest_branch, d);
      if (c.kind == ObjectKind::Trunk) thickest_trunk = std::max(thickest_trunk, d);
      if (c.kind == ObjectKind::Vine) {
        EXPECT_NEAR(d, 0.01, 1e-6);
      }
      if (c.kind == ObjectKind::WireRope) {
        EXPECT_NEAR(d, 0.022, 1e-6);
      }
      if (c.kind == ObjectKind::ScaffoldRod) {
        EXPECT_NEAR(d, 0.03, 1e-6);
      }
    }
  }
  for (const auto& m : w.meshes) {
    counts[static_cast<int>(m.kind)]++;
    if (m.kind == ObjectKind::Foliage) {
      EXPECT_LT(m.return_probability, 1.0f);
    }
    if (m.kind == ObjectKind::Net) {
      EXPECT_FLOAT_EQ(m.return_probability, 0.6f);
    }
  }
  // Branches taper down to the 1.5 cm tips; trunks stay within their range.
  EXPECT_NEAR(thinnest_branch, 0.015, 1e-6);
  EXPECT_LE(thickest_trunk, 0.35 + 1e-6);
  for (const ObjectKind k :
       {ObjectKind::Terrain, ObjectKind::Trunk, ObjectKind::Branch, ObjectKind::Foliage, ObjectKind::Vine,
        ObjectKind::Post, ObjectKind::WireRope, ObjectKind::Net, ObjectKind::ScaffoldRod, ObjectKind::Box,
        ObjectKind::Stone, ObjectKind::Stairs}) {
    EXPECT_GT(counts[static_cast<int>(k)], 0) << "no " << toString(k);
  }
  // Five barrier posts (20 m at 5 m spacing).
  EXPECT_EQ(counts[static_cast<int>(ObjectKind::Post)], 5);
}

TEST(WorldGenerator, TerrainHasTheSpecifiedInclinationAndRoughness) {
  const WorldSpec spec = forestSlope();
  const TerrainField terrain(spec.terrain, 3);
  // The mean rise over 20 m uphill matches tan(35 deg); the bumps stay within +-roughness.
  double max_bump = 0.0;
  for (double x = -14; x <= 14; x += 0.37) {
    for (double y = -9; y <= 9; y += 0.41) {
      const double plane = std::tan(spec.terrain.inclination) * y;
      max_bump = std::max(max_bump, std::fabs(terrain.height(x, y) - plane));
    }
  }
  EXPECT_LE(max_bump, spec.terrain.roughness_m + 1e-6);
  EXPECT_GT(max_bump, 0.3 * spec.terrain.roughness_m);
  double rise = 0.0;
  for (double x = -14; x <= 14; x += 1.0) rise += terrain.height(x, 9.0) - terrain.height(x, -9.0);
  EXPECT_NEAR(radToDeg(std::atan(rise / 29.0 / 18.0)), 35.0, 1.0);
  // height() is the mesh's own height: a vertical ray lands exactly there.
  World w;
  w.meshes.push_back(terrain.mesh());
  const Scene scene(w);
  for (const Vec2& xy : {Vec2(0.13, 0.77), Vec2(-7.3, 4.1), Vec2(11.9, -8.8)}) {
    const auto hit = scene.intersect(Vec3(xy.x(), xy.y(), 50.0), -Vec3::UnitZ(), 100.0, 0, 0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(50.0 - hit->distance, terrain.height(xy), 1e-4);
  }
}

TEST(WorldGenerator, KeepsTheRouteClearOfTrunksCanopyAndThinBranches) {
  WorldSpec spec = forestSlope();
  spec.trees.density_per_100m2 = 10.0;
  spec.vines.count = 60;
  // A route weaving through the crowns below the barrier, 2.5 m above the slope.
  for (double x = -13; x <= 13; x += 2.0) {
    const double y = -4.0 + 2.0 * std::sin(x / 3.0);
    spec.route.push_back(Vec3(x, y, std::tan(spec.terrain.inclination) * y + 2.5));
  }
  const World w = generateWorld(spec, 4);
  // The closest approach of the route to the objects of some kinds.
  auto closestApproach = [&](std::initializer_list<ObjectKind> kinds) {
    World only;
    auto wanted = [&](ObjectKind k) { return std::find(kinds.begin(), kinds.end(), k) != kinds.end(); };
    for (const auto& m : w.meshes) {
      if (wanted(m.kind)) only.meshes.push_back(m);
    }
    for (const auto& c : w.curves) {
      if (wanted(c.kind)) only.curves.push_back(c);
    }
    const Scene scene(only);
    double closest = 1e9;
    for (std::size_t i = 0; i + 1 < spec.route.size(); ++i) {
      for (double u = 0; u < 1.0; u += 0.01) {
        closest = std::min(
            closest, scene.nearest(spec.route[i] + u * (spec.route[i + 1] - spec.route[i]), 5.0, 0).distance);
      }
    }
    return closest;
  };
  EXPECT_GE(closestApproach({ObjectKind::Trunk, ObjectKind::Foliage, ObjectKind::Stone}),
            spec.route_margin_m - 1e-3);
  const double thin = closestApproach({ObjectKind::Branch, ObjectKind::Vine});
  EXPECT_GE(thin, spec.thin_margin_m - 1e-3);
  // Thin branches and vines do come closer than the canopy (pruning leaves no wide tunnel).
  EXPECT_LT(thin, spec.route_margin_m);
}

TEST(WorldGenerator, SpecLoadsFromYamlAndRejectsBadValues) {
  const ConfigNode node = ConfigNode::fromString(R"(
terrain: {min_xy: [-10, -5], max_xy: [10, 5], inclination_deg: 25, roughness_m: 0.1}
trees: {density_per_100m2: 3, height_m: [4, 8], foliage: {return_probability: 0.5}}
barriers:
  - {from: [-5, 0], to: [5, 0], post_spacing_m: 2.5, net_return_probability: 0.65}
boxes:
  - {position: [0, -3], size_m: [1, 1, 1], yaw_deg: 30}
)",
                                                 "scenario.yaml");
  const WorldSpec spec = WorldSpec::fromYaml(node);
  node.finish();
  EXPECT_NEAR(radToDeg(spec.terrain.inclination), 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(spec.trees.height_m.max, 8.0);
  EXPECT_DOUBLE_EQ(spec.trees.foliage.return_probability, 0.5);
  ASSERT_EQ(spec.barriers.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.barriers[0].net_return_probability, 0.65);
  EXPECT_NEAR(radToDeg(spec.boxes[0].yaw), 30.0, 1e-12);
  EXPECT_EQ(generateWorld(spec, 1).curves.size() > 0, true);

  auto parse = [](const std::string& text) {
    const ConfigNode n = ConfigNode::fromString(text, "scenario.yaml");
    WorldSpec::fromYaml(n);
    n.finish();
  };
  EXPECT_THROW(parse("terrain: {inclination_deg: 75}\n"), ConfigError);
  EXPECT_THROW(parse("terrain: {min_xy: [0, 0], max_xy: [-1, 5]}\n"), ConfigError);
  EXPECT_THROW(parse("trees: {height_m: [8, 4]}\n"), ConfigError);
  EXPECT_THROW(parse("trees: {foliage: {return_probability: 0}}\n"), ConfigError);
  EXPECT_THROW(parse("barriers: [{from: [0, 0]}]\n"), ConfigError);  // 'to' is required
  EXPECT_THROW(parse("trees: {densty_per_100m2: 3}\n"), ConfigError);
  EXPECT_THROW(parse("nets: [{origin: [0, 0, 0], edge_u: [1, 0, 0], edge_v: [2, 0, 0]}]\n"), ConfigError);
  // An element off the terrain is reported when generating.
  WorldSpec off = WorldSpec{};
  BoxSpec box;
  box.position = {100, 0};
  off.boxes.push_back(box);
  EXPECT_THROW(generateWorld(off, 1), std::invalid_argument);
}
