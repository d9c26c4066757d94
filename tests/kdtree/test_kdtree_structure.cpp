// Structure of the incremental kd-tree: balance after adversarial insertions, lazy deletion and its
// accounting, re-insertion, bad input and configuration.

#include <gtest/gtest.h>

#include <cmath>

#include "brute_force_cloud.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::kdtree {
namespace {

using testing::BruteForceCloud;
using testing::heightBound;

std::vector<Vec3f> uniformCloud(Rng& rng, std::size_t count, float side) {
  std::vector<Vec3f> points;
  for (std::size_t i = 0; i < count; ++i) {
    points.push_back(testing::uniformPoint(rng, 0.0, side));
  }
  return points;
}

::testing::AssertionResult nearestMatchesBruteForce(const IncrementalKdTree& tree,
                                                    const BruteForceCloud& reference, Rng& rng, int queries,
                                                    float side) {
  std::vector<Vec3f> points;
  std::vector<float> distances;
  for (int i = 0; i < queries; ++i) {
    const Vec3f q = testing::uniformPoint(rng, -1.0, side + 1.0);
    tree.nearest(q, 5, points, distances);
    const auto expected = reference.nearest(q, 5);
    if (points != expected.points || distances != expected.squared_distances) {
      return ::testing::AssertionFailure() << "query " << i << " differs from brute force";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(IncrementalKdTreeBalance, SortedInsertionsKeepTheHeightLogarithmic) {
  const std::size_t n = 100'000;
  const KdTreeConfig config;
  Rng rng(3);
  auto points = uniformCloud(rng, n, 50.0f);
  const auto along = [&](int axis, bool descending) {
    std::sort(points.begin(), points.end(), [&](const Vec3f& a, const Vec3f& b) {
      return descending ? a[axis] > b[axis] : a[axis] < b[axis];
    });
    return points;
  };
  for (const auto& [axis, descending] : {std::pair{0, false}, std::pair{1, true}, std::pair{2, false}}) {
    IncrementalKdTree tree(config);
    BruteForceCloud reference;
    const auto sorted = along(axis, descending);
    for (std::size_t i = 0; i < n; i += 1000) {  // a sensor sweeping across the scene
      const std::vector<Vec3f> batch(sorted.begin() + static_cast<std::ptrdiff_t>(i),
                                     sorted.begin() + static_cast<std::ptrdiff_t>(i + 1000));
      tree.insert(batch);
      reference.insert(batch);
      ASSERT_LE(tree.height(), heightBound(tree.size(), config)) << "after " << tree.size() << " points";
    }
    EXPECT_EQ(tree.size(), n);
    EXPECT_NO_THROW(tree.validate());
    // (A perfect tree of 100k nodes has height 17, the bound is 28; a plain kd-tree would be a chain.)
    EXPECT_TRUE(nearestMatchesBruteForce(tree, reference, rng, 200, 50.0f));
  }
}

TEST(IncrementalKdTreeBalance, BuildGivesAMinimalHeight) {
  Rng rng(5);
  IncrementalKdTree tree;
  tree.build(uniformCloud(rng, 1023, 10.0f));
  EXPECT_EQ(tree.height(), 10);  // 2^10 - 1 nodes: a perfect tree
  EXPECT_EQ(tree.nodeCount(), 1023u);
}

// Long runs of equal coordinates are the hard case of a median selection (a quickselect makes
// little progress on them); the tree must still split at the exact median and stay exact.
TEST(IncrementalKdTreeBalance, BuildSplitsAtTheMedianDespiteEqualCoordinates) {
  Rng rng(8);
  std::vector<Vec3f> points;
  for (int i = 0; i < 4095; ++i) {
    // Three x values, a coarse y grid, z mostly equal: every axis has long runs of equal keys.
    const auto x = static_cast<float>(i % 3);
    const auto y = std::floor(testing::uniformPoint(rng, 0.0, 4.0).y());
    const float z = i % 10 == 0 ? testing::uniformPoint(rng, 0.0, 1.0).z() : 0.5f;
    points.emplace_back(x, y, z);
  }
  for (const auto& cloud : {points, std::vector<Vec3f>(2047, Vec3f(1.0f, 2.0f, 3.0f))}) {
    IncrementalKdTree tree;
    tree.build(cloud);
    BruteForceCloud reference;
    reference.build(cloud);
    // 2^h - 1 nodes split at the median of each range: a perfect tree, whatever the keys.
    EXPECT_EQ(tree.height(), static_cast<int>(std::log2(static_cast<double>(cloud.size() + 1))));
    EXPECT_NO_THROW(tree.validate());
    EXPECT_TRUE(nearestMatchesBruteForce(tree, reference, rng, 200, 4.0f));
  }
}

TEST(IncrementalKdTreeDeletion, DeletionsAreLazyUntilARebuild) {
  KdTreeConfig config;
  config.delete_alpha = 1.0;  // never rebuild for deletions
  Rng rng(8);
  const auto cloud = uniformCloud(rng, 10'000, 10.0f);
  IncrementalKdTree tree(config);
  tree.build(cloud);
  BruteForceCloud reference;
  reference.build(cloud);
  const std::size_t rebuilds = tree.rebuildCount();

  const std::vector<Vec3f> victims(cloud.begin(), cloud.begin() + 100);
  EXPECT_EQ(tree.deletePoints(victims), 100u);
  reference.deletePoints(victims);
  EXPECT_EQ(tree.size(), 9'900u);
  EXPECT_EQ(tree.nodeCount(), 10'000u);  // flagged, still in the tree

  const Eigen::AlignedBox3f half(Vec3f(0, 0, 0), Vec3f(5, 10, 10));
  EXPECT_EQ(tree.deleteBox(half), reference.deleteBox(half));
  EXPECT_EQ(tree.size(), reference.size());
  EXPECT_EQ(tree.nodeCount(), 10'000u);
  EXPECT_EQ(tree.rebuildCount(), rebuilds);
  EXPECT_NO_THROW(tree.validate());
  EXPECT_TRUE(nearestMatchesBruteForce(tree, reference, rng, 500, 10.0f));  // deleted points never come back
}

TEST(IncrementalKdTreeDeletion, MostlyDeletedSubtreesAreRebuiltWithoutTheirDeletedNodes) {
  const KdTreeConfig config;
  Rng rng(9);
  const auto cloud = uniformCloud(rng, 20'000, 10.0f);
  IncrementalKdTree tree(config);
  tree.build(cloud);
  BruteForceCloud reference;
  reference.build(cloud);
  // Deleting most of the cloud breaks the criterion at the root: the whole tree is rebuilt at once.
  const Eigen::AlignedBox3f most(Vec3f(-1, -1, -1), Vec3f(7, 11, 11));
  ASSERT_EQ(tree.deleteBox(most), reference.deleteBox(most));
  EXPECT_EQ(tree.nodeCount(), tree.size());
  EXPECT_EQ(tree.rebuildCount(), 2u);
  for (int i = 0; i < 40; ++i) {
    const Vec3f corner = testing::uniformPoint(rng, -2.0, 10.0);
    const Eigen::AlignedBox3f box(corner,
                                  corner + Vec3f::Constant(static_cast<float>(rng.uniform(0.5, 4.0))));
    ASSERT_EQ(tree.deleteBox(box), reference.deleteBox(box));
    const auto batch = uniformCloud(rng, 200, 10.0f);  // keeps the tree from emptying
    tree.insert(batch);
    reference.insert(batch);
    // The root obeys the deletion criterion after every operation: at most half the nodes are dead.
    ASSERT_LE(static_cast<double>(tree.nodeCount() - tree.size()), config.delete_alpha * tree.nodeCount());
    ASSERT_NO_THROW(tree.validate());  // ... and so does every other subtree
  }
  EXPECT_TRUE(nearestMatchesBruteForce(tree, reference, rng, 300, 10.0f));
}

TEST(IncrementalKdTreeDeletion, ADeletedPointCanBeInsertedAgain) {
  Rng rng(10);
  const auto cloud = uniformCloud(rng, 5'000, 10.0f);
  IncrementalKdTree tree;
  tree.build(cloud);
  const Vec3f p = cloud[1234];
  std::vector<Vec3f> points;
  std::vector<float> distances;

  EXPECT_EQ(tree.deletePoints({p}), 1u);
  EXPECT_EQ(tree.deletePoints({p}), 0u);  // already gone
  tree.nearest(p, 1, points, distances);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_GT(distances[0], 0.0f);
  tree.insert({p});
  tree.nearest(p, 1, points, distances);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0], p);
  EXPECT_EQ(distances[0], 0.0f);
  EXPECT_EQ(tree.size(), cloud.size());

  // Into a region whose subtrees were flagged deleted as a whole: only the new point is there.
  const Eigen::AlignedBox3f region(Vec3f(2, 2, 2), Vec3f(6, 6, 6));
  const std::size_t deleted = tree.deleteBox(region);
  EXPECT_GT(deleted, 200u);
  const Vec3f q(4.0f, 4.0f, 4.0f);
  tree.insert({q});
  tree.radiusSearch(q, 1.9f, points);
  EXPECT_EQ(points, std::vector<Vec3f>{q});
  EXPECT_EQ(tree.size(), cloud.size() - deleted + 1);
}

TEST(IncrementalKdTreeInput, NonFinitePointsAreSkippedAndCounted) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  IncrementalKdTree tree;
  tree.build({Vec3f(0, 0, 0), Vec3f(nan, 0, 0)});
  tree.insert({Vec3f(1, 0, 0), Vec3f(0, inf, 0)});
  tree.insertDownsampled({Vec3f(2, 0, 0), Vec3f(0, 0, -inf)}, 0.5f);
  EXPECT_EQ(tree.size(), 3u);
  EXPECT_EQ(tree.skippedPointCount(), 3u);
  EXPECT_EQ(tree.deletePoints({Vec3f(nan, nan, nan)}), 0u);

  std::vector<Vec3f> points;
  std::vector<float> distances;
  tree.nearest(Vec3f(nan, 0, 0), 2, points, distances);
  EXPECT_TRUE(points.empty());
  tree.radiusSearch(Vec3f(0, inf, 0), 10.0f, points);
  EXPECT_TRUE(points.empty());
}

TEST(IncrementalKdTreeInput, BadArgumentsAreRejected) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  IncrementalKdTree tree;
  tree.insert({Vec3f(0, 0, 0), Vec3f(1, 1, 1)});
  std::vector<Vec3f> points;
  std::vector<float> distances;
  EXPECT_THROW(tree.nearest(Vec3f::Zero(), -1, points, distances), std::invalid_argument);
  EXPECT_THROW(tree.nearest(Vec3f::Zero(), 1, points, distances, nan), std::invalid_argument);
  EXPECT_THROW(tree.nearest(Vec3f::Zero(), 1, points, distances, -1.0f), std::invalid_argument);
  EXPECT_THROW(tree.radiusSearch(Vec3f::Zero(), nan, points), std::invalid_argument);
  EXPECT_THROW(tree.radiusSearch(Vec3f::Zero(), -0.5f, points), std::invalid_argument);
  EXPECT_THROW(tree.insertDownsampled({Vec3f::Zero()}, 0.0f), std::invalid_argument);
  EXPECT_THROW(tree.insertDownsampled({Vec3f::Zero()}, -1.0f), std::invalid_argument);
  EXPECT_THROW(tree.insertDownsampled({Vec3f::Zero()}, nan), std::invalid_argument);
  EXPECT_THROW(tree.insertDownsampled({Vec3f::Zero()}, std::numeric_limits<float>::infinity()),
               std::invalid_argument);

  // Boxes that hold nothing delete nothing.
  EXPECT_EQ(tree.deleteBox(Eigen::AlignedBox3f()), 0u);  // empty
  EXPECT_EQ(tree.deleteBox(Eigen::AlignedBox3f(Vec3f(nan, 0, 0), Vec3f(2, 2, 2))), 0u);
  EXPECT_EQ(tree.size(), 2u);
  // An unbounded box deletes everything.
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(tree.deleteBox(Eigen::AlignedBox3f(Vec3f::Constant(-inf), Vec3f::Constant(inf))), 2u);
}

TEST(KdTreeConfig, ReadsAndValidatesYaml) {
  const auto node =
      ConfigNode::fromString("balance_alpha: 0.7\ndelete_alpha: 0.3\nmin_rebuild_size: 32\n", "lio.yaml");
  const KdTreeConfig config = KdTreeConfig::fromYaml(node);
  node.finish();
  EXPECT_DOUBLE_EQ(config.balance_alpha, 0.7);
  EXPECT_DOUBLE_EQ(config.delete_alpha, 0.3);
  EXPECT_EQ(config.min_rebuild_size, 32);

  EXPECT_THROW(KdTreeConfig::fromYaml(ConfigNode::fromString("balance_alpha: 0.5\n", "lio.yaml")),
               ConfigError);
  EXPECT_THROW(KdTreeConfig::fromYaml(ConfigNode::fromString("balance_alpha: 1.0\n", "lio.yaml")),
               ConfigError);
  EXPECT_THROW(KdTreeConfig::fromYaml(ConfigNode::fromString("delete_alpha: 0\n", "lio.yaml")), ConfigError);
  EXPECT_THROW(KdTreeConfig::fromYaml(ConfigNode::fromString("min_rebuild_size: 0\n", "lio.yaml")),
               ConfigError);
  const auto typo = ConfigNode::fromString("balance_alhpa: 0.7\n", "lio.yaml");
  KdTreeConfig::fromYaml(typo);
  EXPECT_THROW(typo.finish(), ConfigError);

  EXPECT_THROW(IncrementalKdTree(KdTreeConfig{0.5, 0.5, 10}), std::invalid_argument);
  EXPECT_THROW(IncrementalKdTree(KdTreeConfig{0.6, 1.5, 10}), std::invalid_argument);
  EXPECT_THROW(IncrementalKdTree(KdTreeConfig{0.6, 0.5, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace slopenav::kdtree
