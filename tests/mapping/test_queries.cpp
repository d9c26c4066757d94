// The planner's queries: window edges, sliding, box and segment queries, frontiers, PLY export.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>

#include "map_test_support.hpp"
#include "slopenav/mapping/ply_export.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

// A map with some structure: a wall and a post seen from a few places.
OccupancyMap structuredMap(const MapConfig& config, const Vec3& center = Vec3(0.05, 0.05, 0.05)) {
  const msgs::Mid360Pattern pattern;
  OccupancyMap map(config);
  for (int k = 0; k < 4; ++k) {
    const Pose pose = poseAt(center + Vec3(0.1 * k, 0.0, 0.0));
    const auto frame =
        scanFrame(pattern, pose, k * kFramePeriod, [](const Vec3& o, const Vec3& d) -> std::optional<double> {
          std::optional<double> best;
          if (d.x() > 1e-9) {
            const double s = (o.x() < 1.2 ? 1.25 - o.x() : 1e9) / d.x();
            const Vec3 p = o + s * d;
            if (std::fabs(p.y() - 0.2) < 0.6 && p.z() > -0.6 && p.z() < 0.6) best = s;
          }
          if (auto g = groundRange(o, d, -0.55); g && (!best || *g < *best)) best = g;
          return best;
        });
    map.insertFrame(frame, pattern);
  }
  return map;
}

using PointKey = std::tuple<double, double, double>;
std::multiset<PointKey> keysOf(const std::vector<Vec3>& v) {
  std::multiset<PointKey> out;
  for (const Vec3& c : v) out.emplace(c.x(), c.y(), c.z());
  return out;
}

}  // namespace

TEST(Queries, OutOfWindowIsUnknownAndNeverAliases) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();  // 32 x 32 x 16 cells
  OccupancyMap map(config);
  msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
  addPoint(f, Vec3(1.05, 0.05, 0.05));
  map.insertFrame(f, pattern);
  const Vec3i hit = cellIndexOf(Vec3(1.05, 0.05, 0.05), 0.1);
  ASSERT_EQ(map.occupancy(hit), Occupancy::Occupied);
  // The cells one window side away share the hit cell's slot: they must not see it.
  for (int axis = 0; axis < 3; ++axis) {
    for (const int sign : {-1, 1}) {
      Vec3i alias = hit;
      alias[axis] += sign * map.window().size()[axis];
      ASSERT_EQ(map.window().slotOf(alias), map.window().slotOf(hit));
      EXPECT_FALSE(map.inWindow(alias));
      EXPECT_EQ(map.occupancy(alias), Occupancy::Unknown);
      EXPECT_EQ(map.inflation(alias), Inflation::Unknown);
      EXPECT_FALSE(map.isFrontier(alias));
      EXPECT_EQ(map.logOdds(alias), 0);
      EXPECT_FALSE(map.countersOf(alias));
    }
  }
  // After the window slid past the hit cell, its slot holds another cell, which is Unknown.
  msgs::RegisteredFrame away = restingFrame(poseAt(Vec3(-1.45, 0.05, 0.05)), kFramePeriod);
  map.insertFrame(away, pattern);
  EXPECT_FALSE(map.inWindow(hit));
  EXPECT_EQ(map.occupancy(hit), Occupancy::Unknown);
  EXPECT_EQ(map.inflation(hit), Inflation::Unknown);
  const Vec3i reuser = map.window().indexOfSlot(map.window().slotOf(hit));
  EXPECT_NE(reuser, hit);
  EXPECT_EQ(map.occupancy(reuser), Occupancy::Unknown);
}

TEST(Queries, SlidingKeepsTheOverlappingCells) {
  const MapConfig config = smallMapConfig();
  OccupancyMap map = structuredMap(config);
  const msgs::Mid360Pattern pattern;
  Rng rng(4);
  for (int step = 0; step < 20; ++step) {
    // Record the whole window, move the sensor (no points, no invalid returns), compare.
    const RingWindow& w = map.window();
    const RingWindow old_window = w;
    std::vector<std::pair<Vec3i, LogOdds>> before;
    for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
      const Vec3i idx = w.indexOfSlot(slot);
      before.emplace_back(idx, map.logOdds(idx));
    }
    const Vec3 to = map.centerOf(w.center()) +
                    Vec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-0.5, 0.5));
    const FrameStats s = map.insertFrame(restingFrame(poseAt(to), (step + 10) * kFramePeriod), pattern);
    ASSERT_FALSE(s.map_reset);
    int kept = 0;
    for (const auto& [idx, value] : before) {
      if (!map.inWindow(idx)) continue;
      ASSERT_EQ(map.logOdds(idx), value) << idx.transpose();
      ++kept;
    }
    // Cells that entered are Unknown.
    for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
      const Vec3i idx = w.indexOfSlot(slot);
      if (!old_window.contains(idx)) {
        ASSERT_EQ(map.logOdds(idx), 0) << idx.transpose();
      }
    }
    EXPECT_GT(kept, 0);
    ASSERT_EQ(countCounterMismatches(map), 0);
  }
}

TEST(Queries, ObstacleBoxQueryMatchesPerCellStates) {
  const MapConfig config = smallMapConfig();
  const OccupancyMap map = structuredMap(config);
  // A box partly outside the window, with bounds off the cell grid.
  const Box box(Vec3(0.33, -0.71, -0.62), Vec3(2.5, 0.87, 0.29));
  for (const ObstacleCells which : {ObstacleCells::OccupiedAndFrontier, ObstacleCells::OccupiedAndUnknown}) {
    std::vector<Vec3> got;
    map.collectObstacleCells(box, which, got);
    std::vector<Vec3> expected;
    const Vec3i lo = cellIndexOf(box.min(), 0.1), hi = cellIndexOf(box.max(), 0.1);
    int frontiers = 0;
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3i idx(x, y, z);
          if (!map.inWindow(idx)) continue;
          const Occupancy s = map.occupancy(idx);
          const bool keep = which == ObstacleCells::OccupiedAndFrontier
                                ? (s == Occupancy::Occupied || map.isFrontier(idx))
                                : s != Occupancy::Free;
          frontiers += map.isFrontier(idx) ? 1 : 0;
          if (keep) expected.push_back(map.centerOf(idx));
        }
    EXPECT_EQ(keysOf(got), keysOf(expected));
    EXPECT_GT(frontiers, 0);
  }
  std::vector<Vec3> frontier_cells, unknown_cells;
  map.collectObstacleCells(box, ObstacleCells::OccupiedAndFrontier, frontier_cells);
  map.collectObstacleCells(box, ObstacleCells::OccupiedAndUnknown, unknown_cells);
  EXPECT_LT(frontier_cells.size() * 2, unknown_cells.size()) << "frontiers are what makes the corridor cheap";
  EXPECT_THROW(map.collectObstacleCells(Box(Vec3::Constant(NAN), Vec3::Ones()),
                                        ObstacleCells::OccupiedAndUnknown, unknown_cells),
               std::invalid_argument);
}

TEST(Queries, FrontierIsUnknownNextToKnownFree) {
  const OccupancyMap map = structuredMap(smallMapConfig());
  const RingWindow& w = map.window();
  int frontiers = 0;
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    int free_around = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          free_around += map.occupancy(idx + Vec3i(dx, dy, dz)) == Occupancy::Free;
    const bool expected = map.occupancy(idx) == Occupancy::Unknown && free_around > 0 && free_around < 27;
    ASSERT_EQ(map.isFrontier(idx), expected) << idx.transpose();
    frontiers += expected;
  }
  EXPECT_GT(frontiers, 100);
}

TEST(Queries, FrontiersOffAnswersAllUnknownCells) {
  MapConfig config = smallMapConfig();
  config.frontiers.enabled = false;
  const OccupancyMap map = structuredMap(config);
  std::vector<Vec3> a, b;
  map.collectObstacleCells(map.windowBounds(), ObstacleCells::OccupiedAndFrontier, a);
  map.collectObstacleCells(map.windowBounds(), ObstacleCells::OccupiedAndUnknown, b);
  EXPECT_EQ(keysOf(a), keysOf(b));
  EXPECT_FALSE(map.isFrontier(map.window().center()));
}

TEST(Queries, FirstInflatedCellOnSegmentMatchesTraversal) {
  const OccupancyMap map = structuredMap(smallMapConfig());
  Rng rng(8);
  int found = 0, clear = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 a = map.centerOf(map.window().center()) +
                   Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3));
    const Vec3 b = a + Vec3(rng.normal(), rng.normal(), 0.5 * rng.normal()) * rng.uniform(0.1, 3.0);
    std::optional<Vec3i> expected;
    traverseSegment(a, b, 0.1, [&](const Vec3i& c) {
      if (map.inflation(c) != Inflation::None) expected = c;
      return !expected;
    });
    const auto got = map.firstInflatedOnSegment(a, b);
    ASSERT_EQ(got.has_value(), expected.has_value());
    if (got) {
      ASSERT_EQ(*got, *expected);
      ++found;
    } else {
      ++clear;
    }
  }
  EXPECT_GT(found, 0);
  EXPECT_GT(clear, 0);
  // Outside the window is Unknown Inflation.
  const Vec3 outside = map.windowBounds().max() + Vec3(0.5, 0.5, 0.5);
  EXPECT_EQ(map.firstInflatedOnSegment(outside, map.centerOf(map.window().center())), map.indexOf(outside));
  const Vec3 nan(NAN, 0.0, 0.0);
  EXPECT_THROW(map.firstInflatedOnSegment(nan, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(map.firstInflatedOnSegment(Vec3::Zero(), Vec3(1e9, 0.0, 0.0)), std::invalid_argument);
}

TEST(Queries, PlyExportHoldsTheOccupiedCells) {
  const OccupancyMap map = structuredMap(smallMapConfig());
  std::vector<Vec3> occupied;
  map.collectOccupiedCells(map.windowBounds(), occupied);
  ASSERT_GT(occupied.size(), 10u);
  std::stringstream ply;
  EXPECT_EQ(writeOccupiedCellsPly(map, ply), occupied.size());
  std::string line;
  std::getline(ply, line);
  EXPECT_EQ(line, "ply");
  std::size_t vertices = 0;
  while (std::getline(ply, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
  }
  EXPECT_EQ(vertices, occupied.size());
  std::vector<Vec3> read;
  double x, y, z;
  while (ply >> x >> y >> z) read.emplace_back(x, y, z);
  ASSERT_EQ(read.size(), occupied.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_LT((read[i] - occupied[i]).norm(), 1e-3);
    EXPECT_EQ(map.occupancy(map.indexOf(read[i])), Occupancy::Occupied);
  }
  EXPECT_THROW(writeOccupiedCellsPly(map, std::filesystem::path("/nonexistent-dir/x.ply")),
               std::runtime_error);
}
