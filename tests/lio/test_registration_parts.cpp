// The pieces of the measurement update: plane fits, scan downsampling, the residual's Jacobian,
// the local map cube.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <tuple>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/voxel_traversal.hpp"
#include "slopenav/lio/iterated_update.hpp"
#include "slopenav/lio/local_map.hpp"
#include "slopenav/lio/plane_fit.hpp"
#include "slopenav/lio/so3.hpp"
#include "slopenav/lio/voxel_downsampler.hpp"

using namespace slopenav;
using namespace slopenav::lio;

TEST(PlaneFit, RecoversAPlaneAndRejectsWhatIsNotOne) {
  const Vec3 n = Vec3(0.3, -0.2, 0.9).normalized();
  const Vec3 u = n.cross(Vec3::UnitX()).normalized(), v = n.cross(u);
  Rng rng(4);
  std::vector<Vec3f> pts;
  for (int i = 0; i < 5; ++i) {
    const Vec3 p = Vec3(1, 2, 3) + rng.uniform(-1, 1) * u + rng.uniform(-1, 1) * v + 0.01 * rng.normal() * n;
    pts.push_back(p.cast<float>());
  }
  const auto plane = fitPlane(pts.data(), 5, 0.1);
  ASSERT_TRUE(plane.has_value());
  EXPECT_GT(std::fabs(plane->normal.dot(n)), 0.995);
  EXPECT_NEAR(std::fabs(plane->signedDistance(Vec3(1, 2, 3))), 0.0, 0.03);

  // One point 0.3 m off the plane: no longer a plane within 0.1 m.
  std::vector<Vec3f> bumped = pts;
  bumped[2] += (0.3 * n).cast<float>();
  EXPECT_FALSE(fitPlane(bumped.data(), 5, 0.1).has_value());
  // Collinear points (a branch) span no plane.
  std::vector<Vec3f> line;
  for (int i = 0; i < 5; ++i) line.push_back(Vec3f(0.2f * i, 0.1f * i, 1.0f));
  EXPECT_FALSE(fitPlane(line.data(), 5, 0.1).has_value());
  // A strip 1 m long and 3 cm wide (one scan line across distant ground, with range noise) fixes
  // its line but not the normal around it: no plane either.
  std::vector<Vec3f> strip;
  for (int i = 0; i < 5; ++i) {
    strip.push_back((Vec3(1, 2, 3) + (0.25 * i - 0.5) * u + 0.015 * rng.uniform(-1, 1) * v).cast<float>());
  }
  EXPECT_FALSE(fitPlane(strip.data(), 5, 0.1).has_value());
}

TEST(VoxelDownsampler, KeepsThePointNearestEachVoxelCentreLikeBruteForce) {
  Rng rng(11);
  std::vector<Vec3> points;
  for (int i = 0; i < 5000; ++i)
    points.emplace_back(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1));
  for (const double voxel : {0.2, 0.5, 1.3}) {
    VoxelDownsampler sampler;
    std::vector<Vec3> out;
    sampler.downsample(points, voxel, out);
    // Brute force: per voxel, the nearest point to the centre.
    std::map<std::tuple<int, int, int>, Vec3> best;
    for (const auto& p : points) {
      const Vec3i c = cellIndexOf(p, voxel);
      const auto key = std::make_tuple(c.x(), c.y(), c.z());
      const Vec3 centre = cellCenterOf(c, voxel);
      auto it = best.find(key);
      if (it == best.end() || (p - centre).squaredNorm() < (it->second - centre).squaredNorm()) best[key] = p;
    }
    ASSERT_EQ(out.size(), best.size());
    for (const auto& p : out) {
      const Vec3i c = cellIndexOf(p, voxel);
      EXPECT_EQ(p, best.at(std::make_tuple(c.x(), c.y(), c.z())));
    }
  }
  // Reusing the sampler on a smaller input gives the same as a fresh one.
  VoxelDownsampler reused, fresh;
  std::vector<Vec3> a, b;
  reused.downsample(points, 0.3, a);
  const std::vector<Vec3> few(points.begin(), points.begin() + 100);
  reused.downsample(few, 0.3, a);
  fresh.downsample(few, 0.3, b);
  EXPECT_EQ(a, b);
}

TEST(PointToPlane, JacobianMatchesFiniteDifferences) {
  Rng rng(12);
  NavigationState s;
  s.position = Vec3(1, -2, 3);
  s.attitude = expSO3(Vec3(0.3, -0.2, 1.1));
  s.lidar_rotation = expSO3(Vec3(0.02, 0.01, -0.03));
  s.lidar_position = Vec3(-0.011, -0.023, 0.044);
  const Plane plane{Vec3(0.2, 0.5, -0.8).normalized(), 1.5};
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3 p(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-3, 3));
    const auto h = pointToPlaneJacobian(s, p, plane.normal);
    const double eps = 1e-6;
    for (int k = 0; k < kStateDim; ++k) {
      const auto residual = [&](const NavigationState& x) {
        return plane.signedDistance(x.lidarPose().apply(p));
      };
      const double numeric =
          (residual(s.boxplus(eps * ErrorState::Unit(k))) - residual(s.boxplus(-eps * ErrorState::Unit(k)))) /
          (2 * eps);
      const double analytic = k < idx::kMeasuredDim ? h(k) : 0.0;
      EXPECT_NEAR(numeric, analytic, 1e-6) << "dimension " << k;
    }
  }
}

TEST(LocalMap, CubeFollowsTheSensorAndDeletesTheVacatedSlab) {
  LocalMapConfig config;
  config.insert_voxel = 0.5;
  config.cube_side = 40.0;
  config.detection_range = 5.0;
  config.move_threshold = 1.5;  // moves within 7.5 m of a face
  LocalMap map(config);
  map.followSensor(Vec3::Zero());  // cube [-20, 20]^3
  std::vector<Vec3f> line;
  for (float x = -19.75f; x < 20.0f; x += 0.5f) line.emplace_back(x, 0.25f, 0.25f);
  map.insert(line);
  ASSERT_EQ(map.size(), line.size());

  EXPECT_EQ(map.followSensor(Vec3(12.0, 0, 0)), 0u);  // 8 m from the face: stays
  EXPECT_EQ(map.moves(), 0u);
  const std::size_t deleted = map.followSensor(Vec3(13.0, 0, 0));
  EXPECT_EQ(map.moves(), 1u);
  // step = max((40 - 15) / 2 * 0.9, 0.5 * 5) = 11.25 m: the cube is now [-8.75, 31.25] in x.
  EXPECT_NEAR(map.cube().min().x(), -8.75, 1e-9);
  EXPECT_NEAR(map.cube().max().x(), 31.25, 1e-9);
  EXPECT_GT(deleted, 0u);
  std::vector<Vec3f> kept;
  map.tree().collectPoints(kept);
  EXPECT_EQ(kept.size() + deleted, line.size());
  for (const auto& p : kept) EXPECT_GT(p.x(), -8.75f);  // everything left is inside the cube
  for (const auto& p : line) {
    if (p.x() > -8.75f) {
      EXPECT_NE(std::find(kept.begin(), kept.end(), p), kept.end());
    }
  }
  // Points outside the cube are not inserted.
  map.insert({Vec3f(-15.0f, 0.0f, 0.0f)});
  EXPECT_EQ(map.size(), kept.size());
  // A jump out of the cube re-centres it and clears the map.
  map.followSensor(Vec3(500.0, 0, 0));
  EXPECT_TRUE(map.cube().contains(Vec3(500.0, 0, 0)));
  EXPECT_TRUE(map.empty());
}

TEST(LocalMap, RejectsACubeTooSmallForItsMargins) {
  const auto node =
      ConfigNode::fromString("cube_side: 100\ndetection_range: 40\nmove_threshold: 1.5\n", "lio.yaml");
  EXPECT_THROW(LocalMapConfig::fromYaml(node), ConfigError);
}
