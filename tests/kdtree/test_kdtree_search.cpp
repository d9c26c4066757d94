// k-nearest and radius searches of the incremental kd-tree against brute force, after random
// sequences of every modification (inserts, downsampled inserts, point and box deletions, rebuilds).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "brute_force_cloud.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::kdtree {
namespace {

using testing::BruteForceCloud;
using testing::heightBound;
using testing::Neighbours;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kCube = 8.0f;  // side of the cube the random clouds live in (m)

std::string describe(const Vec3f& p) { return fmt::format("({}, {}, {})", p.x(), p.y(), p.z()); }

::testing::AssertionResult samePoints(const std::vector<Vec3f>& actual, const std::vector<Vec3f>& expected) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " points instead of " << expected.size();
  }
  for (std::size_t i = 0; i < actual.size(); ++i) {
    if (actual[i] != expected[i]) {
      return ::testing::AssertionFailure()
             << "point " << i << " is " << describe(actual[i]) << " instead of " << describe(expected[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult sameNeighbours(const IncrementalKdTree& tree, const BruteForceCloud& reference,
                                          const Vec3f& query, int k, float max_distance) {
  std::vector<Vec3f> points;
  std::vector<float> distances;
  tree.nearest(query, k, points, distances, max_distance);
  const Neighbours expected = reference.nearest(query, k, max_distance);
  auto result = samePoints(points, expected.points);
  if (result && distances != expected.squared_distances)
    result = ::testing::AssertionFailure() << "distances differ";
  if (!result) {
    result << " (query " << describe(query) << ", k " << k << ", max_distance " << max_distance << ", "
           << reference.size() << " points)";
  }
  return result;
}

::testing::AssertionResult sameRadiusResult(const IncrementalKdTree& tree, const BruteForceCloud& reference,
                                            const Vec3f& query, float radius) {
  std::vector<Vec3f> points;
  tree.radiusSearch(query, radius, points);
  auto result = samePoints(points, reference.radius(query, radius));
  if (!result) result << " (radius query " << describe(query) << ", radius " << radius << ")";
  return result;
}

// Half the points on a 0.25 m grid, so that duplicates and equal distances are frequent.
Vec3f randomPoint(Rng& rng) {
  Vec3f p = testing::uniformPoint(rng, 0.0, kCube);
  if (rng.uniform() < 0.5) p = (p * 4.0f).array().round().matrix() / 4.0f;
  return p;
}

std::vector<Vec3f> randomBatch(Rng& rng, const BruteForceCloud& reference, std::size_t count) {
  std::vector<Vec3f> batch;
  for (std::size_t i = 0; i < count; ++i) {
    if (reference.size() > 0 && rng.uniform() < 0.1) {
      batch.push_back(reference.points()[rng.uniformIndex(reference.size())]);  // a duplicate
    } else {
      batch.push_back(randomPoint(rng));
    }
  }
  return batch;
}

Eigen::AlignedBox3f randomBox(Rng& rng, float max_side) {
  const Vec3f corner = randomPoint(rng) - Vec3f::Constant(1.0f);
  const Vec3f side = testing::uniformPoint(rng, 0.0, max_side);
  return Eigen::AlignedBox3f(corner, corner + side);
}

// Queries on stored points (distance 0, ties), near them, anywhere in the cube, and far outside.
Vec3f randomQuery(Rng& rng, const BruteForceCloud& reference) {
  const double kind = rng.uniform();
  if (kind < 0.5 && reference.size() > 0) {
    Vec3f q = reference.points()[rng.uniformIndex(reference.size())];
    if (kind < 0.25) q += testing::normalVector(rng, 0.1);
    return q;
  }
  if (kind < 0.8) return randomPoint(rng);
  const Vec3f direction = testing::normalVector(rng, 1.0).normalized();
  return Vec3f::Constant(kCube / 2) + direction * static_cast<float>(rng.uniform(3.0 * kCube, 5.0 * kCube));
}

void checkQueries(const IncrementalKdTree& tree, const BruteForceCloud& reference, Rng& rng, int queries) {
  ASSERT_EQ(tree.size(), reference.size());
  const int big_k = static_cast<int>(reference.size()) + 3;
  const int ks[] = {1, 2, 5, 5, 17, 64, big_k};
  const float max_distances[] = {kInf, kInf, 0.5f, 2.0f};
  const float radii[] = {0.25f, 1.0f, 3.0f};
  for (int i = 0; i < queries; ++i) {
    const Vec3f query = randomQuery(rng, reference);
    const int k = ks[rng.uniformIndex(std::size(ks))];
    const float max_distance = max_distances[rng.uniformIndex(std::size(max_distances))];
    ASSERT_TRUE(sameNeighbours(tree, reference, query, k, max_distance));
    ASSERT_TRUE(sameRadiusResult(tree, reference, query, radii[rng.uniformIndex(std::size(radii))]));
  }
}

struct Scenario {
  const char* name;
  KdTreeConfig config;
  bool rebuilds_partially;
};

void PrintTo(const Scenario& scenario, std::ostream* os) { *os << scenario.name; }

class IncrementalKdTreeRandomOperations : public ::testing::TestWithParam<Scenario> {};

TEST_P(IncrementalKdTreeRandomOperations, SearchesMatchBruteForceAfterEveryOperation) {
  const Scenario& scenario = GetParam();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    IncrementalKdTree tree(scenario.config);
    BruteForceCloud reference;
    std::size_t builds = 0;
    checkQueries(tree, reference, rng, 5);  // the empty tree
    for (int round = 0; round < 600; ++round) {
      const std::uint64_t operation = rng.uniformIndex(10);
      if (round % 150 == 149) {
        std::vector<Vec3f> content = reference.points();
        std::reverse(content.begin(), content.end());
        content.push_back(randomPoint(rng));
        tree.build(content);
        reference.build(content);
        ++builds;
      } else if (operation < 4) {
        const auto batch = randomBatch(rng, reference, 1 + rng.uniformIndex(60));
        tree.insert(batch);
        reference.insert(batch);
      } else if (operation < 5) {
        const auto batch = randomBatch(rng, reference, 1 + rng.uniformIndex(60));
        const float voxel = rng.uniform() < 0.5 ? 0.5f : 0.3f;
        tree.insertDownsampled(batch, voxel);
        reference.insertDownsampled(batch, voxel);
      } else if (operation < 7) {
        std::vector<Vec3f> victims{randomPoint(rng)};
        for (int i = 0; i < 5 && reference.size() > 0; ++i) {
          victims.push_back(reference.points()[rng.uniformIndex(reference.size())]);
        }
        ASSERT_EQ(tree.deletePoints(victims), reference.deletePoints(victims));
      } else {
        const auto box = randomBox(rng, operation == 9 ? kCube : 3.0f);
        ASSERT_EQ(tree.deleteBox(box), reference.deleteBox(box)) << "round " << round;
      }
      checkQueries(tree, reference, rng, 6);
      if (::testing::Test::HasFatalFailure()) return;
      ASSERT_NO_THROW(tree.validate()) << "round " << round;
      // The rebuild criteria hold after every operation: the height stays bounded, and (checked at
      // the root) at most delete_alpha of the nodes are lazily deleted ones.
      ASSERT_LE(tree.height(), heightBound(tree.nodeCount(), scenario.config)) << "round " << round;
      if (tree.nodeCount() >= static_cast<std::size_t>(scenario.config.min_rebuild_size)) {
        ASSERT_LE(static_cast<double>(tree.nodeCount() - tree.size()),
                  scenario.config.delete_alpha * static_cast<double>(tree.nodeCount()))
            << "round " << round;
      }
    }
    if (scenario.rebuilds_partially) {
      EXPECT_GT(tree.rebuildCount(), builds + 50) << "the scenario must exercise partial rebuilds";
    } else {
      EXPECT_EQ(tree.rebuildCount(), builds);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Configurations, IncrementalKdTreeRandomOperations,
    ::testing::Values(Scenario{"ikd_tree_defaults", KdTreeConfig{}, true},
                      Scenario{"eager_rebuilds", KdTreeConfig{0.55, 0.2, 2}, true},
                      Scenario{"no_partial_rebuilds", KdTreeConfig{0.95, 1.0, 4096}, false}),
    [](const ::testing::TestParamInfo<Scenario>& info) { return std::string(info.param.name); });

TEST(IncrementalKdTreeSearch, EmptyTreeHasNoNeighbours) {
  IncrementalKdTree tree;
  std::vector<Vec3f> points{Vec3f::Zero()};
  std::vector<float> distances{1.0f};
  tree.nearest(Vec3f::Zero(), 5, points, distances);
  EXPECT_TRUE(points.empty());
  EXPECT_TRUE(distances.empty());
  tree.radiusSearch(Vec3f::Zero(), 100.0f, points);
  EXPECT_TRUE(points.empty());
  // Emptied by deletion: the same.
  tree.insert({Vec3f(1, 2, 3), Vec3f(1, 2, 4)});
  EXPECT_EQ(tree.deleteBox(Eigen::AlignedBox3f(Vec3f::Zero(), Vec3f::Constant(10))), 2u);
  tree.nearest(Vec3f::Zero(), 5, points, distances);
  EXPECT_TRUE(points.empty());
  EXPECT_EQ(tree.size(), 0u);
}

TEST(IncrementalKdTreeSearch, EqualDistancesAreOrderedByCoordinates) {
  // The 8 corners of a unit cube, all at the same distance from its centre.
  std::vector<Vec3f> corners;
  for (int i = 7; i >= 0; --i)
    corners.emplace_back(static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1),
                         static_cast<float>((i >> 2) & 1));
  IncrementalKdTree tree;
  tree.insert(corners);
  std::vector<Vec3f> points;
  std::vector<float> distances;
  tree.nearest(Vec3f::Constant(0.5f), 3, points, distances);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0], Vec3f(0, 0, 0));
  EXPECT_EQ(points[1], Vec3f(0, 0, 1));
  EXPECT_EQ(points[2], Vec3f(0, 1, 0));
  EXPECT_EQ(distances, std::vector<float>(3, 0.75f));
}

TEST(IncrementalKdTreeSearch, DuplicatesAreAllReturnedAndAllDeleted) {
  IncrementalKdTree tree;
  const Vec3f p(1.0f, 1.0f, 1.0f);
  tree.insert({p, Vec3f(3, 3, 3), p, p});
  std::vector<Vec3f> points;
  std::vector<float> distances;
  tree.nearest(p, 10, points, distances);
  EXPECT_TRUE(samePoints(points, {p, p, p, Vec3f(3, 3, 3)}));
  EXPECT_EQ(tree.deletePoints({p}), 3u);
  EXPECT_EQ(tree.size(), 1u);
}

TEST(IncrementalKdTreeSearch, ResultsDependOnTheContentOnlyNotOnTheTreeShape) {
  Rng rng(7);
  BruteForceCloud reference;
  const auto points = randomBatch(rng, reference, 3000);
  IncrementalKdTree built;
  built.build(points);
  IncrementalKdTree inserted;
  std::vector<Vec3f> shuffled = points;
  for (std::size_t i = shuffled.size() - 1; i > 0; --i)
    std::swap(shuffled[i], shuffled[rng.uniformIndex(i + 1)]);
  inserted.insert(shuffled);
  ASSERT_NE(built.height(), inserted.height()) << "the two trees should differ in shape";
  std::vector<Vec3f> a, b;
  std::vector<float> da, db;
  for (int i = 0; i < 2000; ++i) {
    const Vec3f q = randomPoint(rng);
    built.nearest(q, 8, a, da);
    inserted.nearest(q, 8, b, db);
    ASSERT_TRUE(samePoints(a, b));
    ASSERT_EQ(da, db);
  }
}

TEST(IncrementalKdTreeSearch, SameOperationsGiveTheSameTree) {
  auto run = [](IncrementalKdTree& tree) {
    Rng rng(11);
    BruteForceCloud unused;
    for (int round = 0; round < 200; ++round) {
      tree.insert(randomBatch(rng, unused, 50));
      tree.insertDownsampled(randomBatch(rng, unused, 20), 0.4f);
      if (round % 10 == 0) tree.deleteBox(randomBox(rng, 3.0f));
    }
  };
  IncrementalKdTree first, second;
  run(first);
  run(second);
  std::vector<Vec3f> a, b;
  first.collectPoints(a);
  second.collectPoints(b);
  EXPECT_TRUE(samePoints(a, b));  // same points in the same tree order
  EXPECT_EQ(first.height(), second.height());
  EXPECT_EQ(first.nodeCount(), second.nodeCount());
  EXPECT_EQ(first.rebuildCount(), second.rebuildCount());
  EXPECT_NO_THROW(first.validate());
}

}  // namespace
}  // namespace slopenav::kdtree
