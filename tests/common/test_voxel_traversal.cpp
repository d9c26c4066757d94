#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/voxel_traversal.hpp"

using namespace slopenav;

namespace {

using Key = std::tuple<int, int, int>;

// Reference: every cell of the segment's bounding box whose box the segment intersects (slab
// test), shrunk by a tiny margin so that grazing a corner or an edge does not count.
std::set<Key> bruteForceCells(const Vec3& a, const Vec3& b, double res) {
  std::set<Key> cells;
  const Vec3i lo = cellIndexOf(a.cwiseMin(b), res), hi = cellIndexOf(a.cwiseMax(b), res);
  const double eps = 1e-9;
  for (int i = lo.x(); i <= hi.x(); ++i)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int k = lo.z(); k <= hi.z(); ++k) {
        const Vec3 bmin = Vec3(i, j, k) * res + Vec3::Constant(eps),
                   bmax = Vec3(i + 1, j + 1, k + 1) * res - Vec3::Constant(eps);
        double t0 = 0.0, t1 = 1.0;
        bool hit = true;
        for (int ax = 0; ax < 3 && hit; ++ax) {
          const double d = b[ax] - a[ax];
          if (std::fabs(d) < 1e-15) {
            hit = a[ax] >= bmin[ax] && a[ax] <= bmax[ax];
          } else {
            double ta = (bmin[ax] - a[ax]) / d, tb = (bmax[ax] - a[ax]) / d;
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            hit = t0 <= t1;
          }
        }
        if (hit) cells.emplace(i, j, k);
      }
  return cells;
}

}  // namespace

TEST(VoxelTraversal, MatchesBruteForceOnRandomSegments) {
  Rng rng(11);
  const double res = 0.1;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 a(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1));
    const Vec3 b(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1));
    std::vector<Vec3i> visited;
    traverseSegment(a, b, res, [&](const Vec3i& c) {
      visited.push_back(c);
      return true;
    });
    ASSERT_EQ(visited.front(), cellIndexOf(a, res));
    ASSERT_EQ(visited.back(), cellIndexOf(b, res));
    // Consecutive cells are face neighbours: the walk never jumps.
    for (std::size_t i = 1; i < visited.size(); ++i)
      ASSERT_EQ((visited[i] - visited[i - 1]).cwiseAbs().sum(), 1);
    std::set<Key> got;
    for (const auto& c : visited) got.emplace(c.x(), c.y(), c.z());
    ASSERT_EQ(got.size(), visited.size()) << "a cell was visited twice";
    const auto expected = bruteForceCells(a, b, res);
    // Every cell the segment truly crosses is visited; the walk may add at most the cells it
    // grazes at an edge within rounding.
    for (const auto& k : expected) ASSERT_TRUE(got.contains(k)) << "trial " << trial;
    ASSERT_LE(got.size(), expected.size() + 2) << "trial " << trial;
  }
}

TEST(VoxelTraversal, AxisAlignedAndDegenerateSegmentsTerminate) {
  int n = 0;
  traverseSegment(Vec3(0.05, 0.05, 0.05), Vec3(0.95, 0.05, 0.05), 0.1,
                  [&](const Vec3i&) { return ++n, true; });
  EXPECT_EQ(n, 10);
  n = 0;
  traverseSegment(Vec3(0.05, 0.05, 0.05), Vec3(0.05, 0.05, 0.05), 0.1,
                  [&](const Vec3i&) { return ++n, true; });
  EXPECT_EQ(n, 1);
  // A 10 km segment is bounded by its cell count, and early stop works.
  n = 0;
  traverseSegment(Vec3(0, 0, 0), Vec3(1e4, 3e3, 1), 0.1, [&](const Vec3i&) { return ++n < 50; });
  EXPECT_EQ(n, 50);
}

TEST(VoxelTraversal, ABoundaryCrossedByADenormalStepIsStillWalkedCellByCell) {
  // x crosses one boundary over 2e-310 m: its parameter increment overflows to +inf, which the
  // walk must neither add nor let stall the other axis.
  const Vec3 a(-1e-310, 0.05, 0.05), b(1e-310, 0.95, 0.05);
  std::vector<Vec3i> visited;
  const int n = traverseSegment(a, b, 0.1, [&](const Vec3i& c) {
    visited.push_back(c);
    return true;
  });
  ASSERT_EQ(n, 11);  // |di| + |dj| + |dk| + 1
  ASSERT_EQ(visited.size(), 11u);
  EXPECT_EQ(visited.front(), Vec3i(-1, 0, 0));
  EXPECT_EQ(visited.back(), Vec3i(0, 9, 0));
  for (std::size_t i = 1; i < visited.size(); ++i)
    EXPECT_EQ((visited[i] - visited[i - 1]).cwiseAbs().sum(), 1);
  // The x boundary is crossed half-way, where y crosses its boundary at 0.5 m (which of the two
  // comes first is a tie within rounding).
  const auto before_x_step =
      std::count_if(visited.begin(), visited.end(), [](const Vec3i& c) { return c.x() == -1; });
  EXPECT_GE(before_x_step, 5);
  EXPECT_LE(before_x_step, 6);
}
