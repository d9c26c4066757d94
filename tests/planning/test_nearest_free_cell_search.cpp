#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "slopenav/planning/nearest_free_cell_search.hpp"
#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using namespace slopenav::planning::testing;
using mapping::Inflation;
using mapping::Occupancy;

namespace {

/// Shortest step counts from `start` over the same graph as the search (window cells within the
/// radius, not Occupied except the start; a No Inflation cell ends a walk), by relaxing every
/// cell against its neighbours until nothing changes (Bellman-Ford). Indexed by offset from the
/// start in a cube of side 2 * radius + 1; unreachable or excluded cells keep `kUnreached`.
constexpr int kUnreached = std::numeric_limits<int>::max() / 2;

std::vector<int> bruteForceSteps(const DenseGridMap& map, const Vec3i& start, int radius_cells,
                                 int connectivity) {
  const int side = 2 * radius_cells + 1;
  const auto index = [&](const Vec3i& o) {
    return ((o.z() + radius_cells) * side + (o.y() + radius_cells)) * side + o.x() + radius_cells;
  };
  const auto allowed = [&](const Vec3i& o) {
    if ((o.cwiseAbs().array() > radius_cells).any() || o.squaredNorm() > radius_cells * radius_cells)
      return false;
    return map.inWindow(start + o) && (o == Vec3i::Zero() || map.occupancy(start + o) != Occupancy::Occupied);
  };
  std::vector<int> steps(static_cast<std::size_t>(side * side * side), kUnreached);
  steps[index(Vec3i::Zero())] = 0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int z = -radius_cells; z <= radius_cells; ++z)
      for (int y = -radius_cells; y <= radius_cells; ++y)
        for (int x = -radius_cells; x <= radius_cells; ++x) {
          const Vec3i o(x, y, z);
          if (!allowed(o)) continue;
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const Vec3i p = o + Vec3i(dx, dy, dz);
                const int norm1 = std::abs(dx) + std::abs(dy) + std::abs(dz);
                if (norm1 == 0 || (connectivity == 6 && norm1 > 1) || !allowed(p)) continue;
                if (map.inflation(start + p) == Inflation::None) continue;
                const int via = steps[index(p)] + 1;
                if (via < steps[index(o)]) {
                  steps[index(o)] = via;
                  changed = true;
                }
              }
        }
  }
  return steps;
}

}  // namespace

TEST(NearestFreeCellSearch, LeavesInflationByTheShortestWay) {
  Rng rng(11);
  const double res = 0.1, radius = 0.6;
  const int radius_cells = 6;
  int checked = 0;
  for (const int connectivity : {26, 6}) {
    NearestFreeCellSearch search(connectivity, radius, 100000);
    for (int trial = 0; trial < 12; ++trial) {
      DenseGridMap map = randomObstacleMap(rng, Vec3i(20, 20, 14), res, 10, 3, 4);
      map.updateDerived(0.3, 0.3);
      for (int k = 0; k < 6; ++k) {
        // A start inside inflation, anywhere in the window.
        const Vec3 from(rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(0.1, 1.3));
        const Vec3i start = map.indexOf(from);
        if (map.inflation(start) == Inflation::None) continue;
        EscapeResult result;
        search.search(map, from, result);
        const std::vector<int> steps = bruteForceSteps(map, start, radius_cells, connectivity);
        const int side = 2 * radius_cells + 1;
        // Free cells with their step counts.
        std::vector<std::pair<Vec3i, int>> free_cells;
        for (int z = -radius_cells; z <= radius_cells; ++z)
          for (int y = -radius_cells; y <= radius_cells; ++y)
            for (int x = -radius_cells; x <= radius_cells; ++x) {
              const int s = steps[((z + radius_cells) * side + (y + radius_cells)) * side + x + radius_cells];
              if (s < kUnreached && map.inflation(start + Vec3i(x, y, z)) == Inflation::None) {
                free_cells.emplace_back(start + Vec3i(x, y, z), s);
              }
            }
        int best_steps = kUnreached;
        for (const auto& [cell, s] : free_cells) best_steps = std::min(best_steps, s);
        if (best_steps == kUnreached) {
          EXPECT_EQ(result.outcome, EscapeOutcome::RadiusExhausted);
          continue;
        }
        ASSERT_EQ(result.outcome, EscapeOutcome::Found);
        ++checked;
        EXPECT_EQ(result.depth, best_steps) << "connectivity " << connectivity;
        // Among the nearest free cells in steps, the one nearest to the start point.
        double best_distance = std::numeric_limits<double>::infinity();
        for (const auto& [cell, s] : free_cells) {
          if (s == best_steps) best_distance = std::min(best_distance, (map.centerOf(cell) - from).norm());
        }
        EXPECT_NEAR((map.centerOf(result.cells.back()) - from).norm(), best_distance, 1e-12);
        // The path is a walk of the graph from the start cell to a No Inflation cell.
        ASSERT_EQ(result.cells.size(), static_cast<std::size_t>(result.depth) + 1);
        EXPECT_EQ(result.cells.front(), start);
        EXPECT_EQ(map.inflation(result.cells.back()), Inflation::None);
        for (std::size_t i = 1; i < result.cells.size(); ++i) {
          const Vec3i d = (result.cells[i] - result.cells[i - 1]).cwiseAbs();
          EXPECT_TRUE(connectivity == 26 ? d.maxCoeff() == 1 : d.sum() == 1);
          EXPECT_NE(map.occupancy(result.cells[i]), Occupancy::Occupied);
          EXPECT_TRUE(map.inWindow(result.cells[i]));
          EXPECT_LE((result.cells[i] - start).squaredNorm(), radius_cells * radius_cells);
          if (i + 1 < result.cells.size()) {
            EXPECT_NE(map.inflation(result.cells[i]), Inflation::None);
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 60);  // enough starts actually escaped to make the comparison mean something
}

TEST(NearestFreeCellSearch, ReportsBudgetAndRadiusExhaustion) {
  DenseGridMap map(Vec3i(-15, -15, 0), Vec3i(30, 30, 20), 0.1);
  map.fill(Occupancy::Free);
  map.setBall(Vec3(0, 0, 1), 0.8, Occupancy::Unknown);  // deep unknown: inflated for 0.8 + 0.3 m
  map.updateDerived(0.3, 0.3);
  const Vec3 from(0.01, 0.02, 1.03);
  ASSERT_NE(map.inflation(map.indexOf(from)), Inflation::None);

  EscapeResult result;
  NearestFreeCellSearch(26, 2.0, 50).search(map, from, result);
  EXPECT_EQ(result.outcome, EscapeOutcome::BudgetExhausted);
  EXPECT_EQ(result.nodes_expanded, 50);
  EXPECT_TRUE(result.cells.empty());

  NearestFreeCellSearch(26, 0.5, 1000000).search(map, from, result);
  EXPECT_EQ(result.outcome, EscapeOutcome::RadiusExhausted);

  NearestFreeCellSearch(26, 2.0, 1000000).search(map, from, result);
  ASSERT_EQ(result.outcome, EscapeOutcome::Found);
  // 0.8 m of Unknown plus 0.3 m of inflation; with nothing in the way the BFS depth is the
  // Chebyshev distance (diagonal steps count one), so the exit found is a diagonal one.
  const Vec3i start = map.indexOf(from);
  EXPECT_EQ(result.depth, (result.cells.back() - start).cwiseAbs().maxCoeff());
  EXPECT_LE(result.depth, static_cast<int>(std::ceil(1.1 / 0.1 / std::sqrt(3.0))) + 1);
  EXPECT_GT((map.centerOf(result.cells.back()) - Vec3(0, 0, 1)).norm(), 1.1);

  // A start walled in by Occupied cells cannot get out.
  DenseGridMap walled(Vec3i(-10, -10, 0), Vec3i(20, 20, 20), 0.1);
  walled.fill(Occupancy::Free);
  walled.setBall(Vec3(0.05, 0.05, 1.05), 0.45, Occupancy::Occupied);
  walled.setBall(Vec3(0.05, 0.05, 1.05), 0.2, Occupancy::Unknown);  // a shell thick enough not to leak
  walled.updateDerived(0.2, 0.2);
  NearestFreeCellSearch(26, 1.5, 1000000).search(walled, Vec3(0.05, 0.05, 1.05), result);
  EXPECT_EQ(result.outcome, EscapeOutcome::RadiusExhausted);

  NearestFreeCellSearch(26, 1.5, 100).search(walled, Vec3(5.0, 0.0, 1.0), result);
  EXPECT_EQ(result.outcome, EscapeOutcome::StartOutsideWindow);
}

TEST(NearestFreeCellSearch, RejectsBadParameters) {
  EXPECT_THROW(NearestFreeCellSearch(8, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(NearestFreeCellSearch(26, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(NearestFreeCellSearch(26, std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(NearestFreeCellSearch(26, 1.0, 0), std::invalid_argument);
}
