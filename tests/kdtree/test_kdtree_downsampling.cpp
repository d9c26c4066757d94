// On-tree downsampling: each voxel keeps exactly the point nearest its centre.

#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "brute_force_cloud.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::kdtree {
namespace {

using testing::BruteForceCloud;
using testing::nearerVoxelCentre;
using testing::sortedCopy;
using testing::voxelCellOf;

using CellKey = std::tuple<double, double, double>;

CellKey keyOf(const Vec3f& p, float voxel) {
  const Eigen::Vector3d c = voxelCellOf(p, voxel);
  return {c.x(), c.y(), c.z()};
}

// Points around the origin (negative cells too); a third snapped to a 1/8 grid, where two points
// of a 0.5 m voxel are often exactly equally far from its centre.
std::vector<Vec3f> mixedCloud(Rng& rng, std::size_t count, float half_side) {
  std::vector<Vec3f> points;
  for (std::size_t i = 0; i < count; ++i) {
    Vec3f p = testing::uniformPoint(rng, -half_side, half_side);
    if (i % 3 == 0) p = (p * 8.0f).array().round().matrix() / 8.0f;
    points.push_back(p);
  }
  return points;
}

TEST(IncrementalKdTreeDownsampling, EachVoxelKeepsThePointNearestItsCentre) {
  const float voxel = 0.5f;
  Rng rng(21);
  const auto offered = mixedCloud(rng, 30'000, 2.5f);  // ~30 points per voxel

  IncrementalKdTree tree;
  for (std::size_t i = 0; i < offered.size(); i += 500) {
    tree.insertDownsampled({offered.begin() + static_cast<std::ptrdiff_t>(i),
                            offered.begin() + static_cast<std::ptrdiff_t>(std::min(i + 500, offered.size()))},
                           voxel);
  }

  // Independent of the order the points came in: the best of everything each voxel was offered.
  std::map<CellKey, Vec3f> best;
  for (const Vec3f& p : offered) {
    const auto [it, added] = best.try_emplace(keyOf(p, voxel), p);
    if (!added && nearerVoxelCentre(p, it->second, voxel)) it->second = p;
  }
  std::vector<Vec3f> expected;
  for (const auto& [cell, p] : best) expected.push_back(p);

  std::vector<Vec3f> content;
  tree.collectPoints(content);
  EXPECT_EQ(content.size(), best.size()) << "one point per occupied voxel";
  EXPECT_NO_THROW(tree.validate());
  EXPECT_EQ(sortedCopy(content), sortedCopy(expected));
}

TEST(IncrementalKdTreeDownsampling, ThinsVoxelsFilledByPlainInsertions) {
  const float voxel = 0.5f;
  Rng rng(22);
  IncrementalKdTree tree;
  BruteForceCloud reference;
  const auto dense = mixedCloud(rng, 4'000, 1.0f);  // ~60 points per voxel
  tree.insert(dense);
  reference.insert(dense);
  const Eigen::AlignedBox3f hole(Vec3f(-0.3f, -0.3f, -0.3f), Vec3f(0.6f, 0.6f, 0.6f));
  EXPECT_EQ(tree.deleteBox(hole), reference.deleteBox(hole));

  const auto sparse = mixedCloud(rng, 300, 1.2f);
  tree.insertDownsampled(sparse, voxel);
  reference.insertDownsampled(sparse, voxel);

  std::vector<Vec3f> content;
  tree.collectPoints(content);
  EXPECT_EQ(sortedCopy(content), sortedCopy(reference.points()));
  // Every voxel touched by the downsampled batch now holds a single point.
  std::map<CellKey, int> per_voxel;
  for (const Vec3f& p : content) ++per_voxel[keyOf(p, voxel)];
  for (const Vec3f& p : sparse) EXPECT_EQ(per_voxel[keyOf(p, voxel)], 1);
}

TEST(IncrementalKdTreeDownsampling, AnIdenticalPointIsNotAddedTwice) {
  IncrementalKdTree tree;
  const Vec3f p(0.2f, 0.2f, 0.2f);
  tree.insertDownsampled({p, p, p, Vec3f(0.4f, 0.4f, 0.4f)}, 0.5f);
  std::vector<Vec3f> content;
  tree.collectPoints(content);
  EXPECT_EQ(content, std::vector<Vec3f>{p});
}

TEST(IncrementalKdTreeDownsampling, AtEqualDistanceTheSmallerCoordinatesWin) {
  // Both exactly 0.125 m per axis from the centre (0.25, 0.25, 0.25) of their voxel.
  const Vec3f low(0.125f, 0.125f, 0.125f);
  const Vec3f high(0.375f, 0.125f, 0.125f);
  for (const auto& order : {std::vector<Vec3f>{low, high}, std::vector<Vec3f>{high, low}}) {
    IncrementalKdTree tree;
    tree.insertDownsampled(order, 0.5f);
    std::vector<Vec3f> content;
    tree.collectPoints(content);
    EXPECT_EQ(content, std::vector<Vec3f>{low});
  }
}

}  // namespace
}  // namespace slopenav::kdtree
