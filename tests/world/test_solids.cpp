#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/solids.hpp"
#include "slopenav/world/world_generator.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

// Reference inside test by ray parity: the crossings of a ray from p with the mesh's triangles
// (Moller-Trumbore), in a direction no edge of these meshes lines up with.
bool insideByParity(const TriangleMesh& mesh, const Vec3& p) {
  const Vec3 dir = Vec3(0.31, 0.57, 0.76).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
               c = mesh.vertices[t[2]].cast<double>();
    const Vec3 e1 = b - a, e2 = c - a, h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-12) continue;
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    const Vec3 q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// A flat, smooth terrain with one yawed box and a field of stones on it.
World boxAndStones() {
  WorldSpec spec;
  spec.terrain.min_xy = {-5, -5};
  spec.terrain.max_xy = {5, 5};
  spec.terrain.inclination = 0.0;
  spec.terrain.roughness_m = 0.0;
  BoxSpec box;
  box.position = {1.0, -0.5};
  box.size_m = {1.2, 0.6, 0.8};
  box.yaw = degToRad(30.0);
  spec.boxes.push_back(box);
  spec.stones.count = 12;
  spec.stones.min_xy = {-4, 1};
  spec.stones.max_xy = {4, 4};
  return generateWorld(spec, 3);
}

}  // namespace

TEST(Solids, ABoxContainsExactlyThePointsOfItsVolume) {
  const World w = boxAndStones();
  std::uint32_t box_id = 0;
  while (w.meshes[box_id].kind != ObjectKind::Box) ++box_id;
  // The box as the generator places it on flat ground: its bottom 2 cm below the ground.
  const Mat3 to_box = Eigen::AngleAxisd(-degToRad(30.0), Vec3::UnitZ()).toRotationMatrix();
  Rng rng(1);
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 p(rng.uniform(0.0, 2.0), rng.uniform(-1.5, 0.5), rng.uniform(-0.3, 1.1));
    const Vec3 q = to_box * (p - Vec3(1.0, -0.5, 0.0));
    const Vec3 margin(0.6 - std::abs(q.x()), 0.3 - std::abs(q.y()), std::min(q.z() + 0.02, 0.8 - q.z()));
    if (margin.cwiseAbs().minCoeff() < 1e-4) continue;  // on a face: either answer is right
    const bool expected = (margin.array() > 0).all();
    ASSERT_EQ(insideClosedMesh(w.meshes[box_id], p), expected) << p.transpose();
    ASSERT_EQ(solidContaining(w, p), expected ? std::optional(box_id) : std::nullopt) << p.transpose();
    inside += expected;
  }
  EXPECT_GT(inside, 400);
}

TEST(Solids, StonesAgreeWithRayParity) {
  const World w = boxAndStones();
  Rng rng(2);
  int stones = 0, inside = 0;
  for (std::size_t i = 0; i < w.meshes.size(); ++i) {
    const TriangleMesh& stone = w.meshes[i];
    if (stone.kind != ObjectKind::Stone) continue;
    ++stones;
    Aabb box = boundsOf(stone);
    box.inflate(0.05);
    for (int k = 0; k < 300; ++k) {
      const Vec3 p(rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y()),
                   rng.uniform(box.min.z(), box.max.z()));
      const bool expected = insideByParity(stone, p);
      ASSERT_EQ(insideClosedMesh(stone, p), expected) << "stone " << i << " at " << p.transpose();
      inside += expected;
    }
  }
  EXPECT_GE(stones, 5);
  EXPECT_GT(inside, 300);
}

TEST(Solids, OnlyBoxesStonesAndStairsAreSolids) {
  for (int k = 0; k < kObjectKindCount; ++k) {
    const auto kind = static_cast<ObjectKind>(k);
    EXPECT_EQ(isClosedSolid(kind),
              kind == ObjectKind::Box || kind == ObjectKind::Stone || kind == ObjectKind::Stairs)
        << toString(kind);
  }
  // Terrain is no solid: below the ground is not "inside" a mesh.
  const World w = boxAndStones();
  EXPECT_FALSE(solidContaining(w, Vec3(-3, -3, -1)));
}
