#include <gtest/gtest.h>

#include <vector>

#include "slopenav/planning/farthest_free_cell.hpp"
#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using namespace slopenav::planning::testing;
using mapping::Inflation;
using mapping::Occupancy;

namespace {

/// Reference: the distinct cells met when sampling the segment every 10 micrometres, in order.
std::vector<Vec3i> sampledCells(const Vec3& a, const Vec3& b, double res) {
  std::vector<Vec3i> cells;
  const int samples = static_cast<int>((b - a).norm() / 1e-5) + 1;
  for (int i = 0; i <= samples; ++i) {
    const Vec3i c = cellIndexOf(a + (b - a) * (static_cast<double>(i) / samples), res);
    if (cells.empty() || cells.back() != c) cells.push_back(c);
  }
  return cells;
}

}  // namespace

TEST(FindFarthestFreeCell, ReturnsTheFarthestVisibleCellOnRandomMaps) {
  Rng rng(5);
  const double res = 0.1;
  int blocked = 0, clear = 0;
  for (int trial = 0; trial < 40; ++trial) {
    DenseGridMap map = randomObstacleMap(rng, Vec3i(40, 40, 20), res, 12, 3, 3);
    map.updateDerived(0.2, 0.2);
    for (int k = 0; k < 5; ++k) {
      const Vec3 start(rng.uniform(-1.8, 1.8), rng.uniform(-1.8, 1.8), rng.uniform(0.2, 1.8));
      if (map.inflation(map.indexOf(start)) != Inflation::None) continue;
      const Vec3 target = start + Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-1, 1));
      const FarthestFreeCell result = findFarthestFreeCell(map, start, target);

      const std::vector<Vec3i> cells = sampledCells(start, target, res);
      std::size_t first_inflated = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (map.inflation(cells[i]) != Inflation::None) {
          first_inflated = i;
          break;
        }
      }
      ASSERT_GE(first_inflated, 1u);
      EXPECT_EQ(result.reached_target, first_inflated == cells.size());
      EXPECT_FALSE(result.start_inflated);
      EXPECT_EQ(result.cell, cells[first_inflated - 1]);
      if (result.reached_target) {
        ++clear;
        EXPECT_EQ(result.end, target);
      } else {
        ++blocked;
        // The end lies on the segment, inside the farthest cell ...
        EXPECT_EQ(map.indexOf(result.end), result.cell);
        const Vec3 d = target - start;
        const double t = (result.end - start).dot(d) / d.squaredNorm();
        EXPECT_NEAR((start + t * d - result.end).norm(), 0.0, 1e-9);
        // ... and everything from the start to it is No Inflation.
        for (const Vec3i& c : sampledCells(start, result.end, res))
          EXPECT_EQ(map.inflation(c), Inflation::None);
      }
    }
  }
  // Both outcomes occurred often enough to mean something.
  EXPECT_GT(blocked, 25);
  EXPECT_GT(clear, 10);
}

TEST(FindFarthestFreeCell, StartInInflationSeesNothing) {
  DenseGridMap map(Vec3i(-10, -10, 0), Vec3i(20, 20, 20), 0.1);
  map.fill(Occupancy::Free);
  map.set(Vec3i(0, 0, 10), Occupancy::Occupied);
  map.updateDerived(0.2, 0.2);
  const Vec3 start(0.05, 0.05, 1.05);
  const FarthestFreeCell r = findFarthestFreeCell(map, start, Vec3(0.6, 0.0, 1.0));
  EXPECT_TRUE(r.start_inflated);
  EXPECT_FALSE(r.reached_target);
  EXPECT_EQ(r.end, start);
}
