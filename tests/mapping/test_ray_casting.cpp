// Ray casting of the valid points: exact traversal from each point's own origin, one update
// per cell per frame with hit priority, range limits.

#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "map_test_support.hpp"
#include "slopenav/common/voxel_traversal.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

std::set<Key> cellsWithLogOdds(const OccupancyMap& map, LogOdds value) {
  std::set<Key> out;
  const RingWindow& w = map.window();
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    if (map.logOdds(idx) == value) out.insert(keyOf(idx));
  }
  return out;
}

}  // namespace

// The cells a ray frees are exactly the cells of the exact traversal (checked against a
// brute-force reference in common's tests), minus the cell it ends in, which is hit.
TEST(RayCasting, FreesExactlyTheTraversedCellsOnRandomRays) {
  const msgs::Mid360Pattern pattern;
  Rng rng(5);
  MapConfig config = smallMapConfig();
  config.rays.range_max = 10.0;
  for (int trial = 0; trial < 200; ++trial) {
    OccupancyMap map(config);
    const Vec3 origin(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2));
    // Within the window, which follows the sensor to within slide_threshold.
    const Vec3 end = origin + Vec3(rng.uniform(-1.2, 1.2), rng.uniform(-1.2, 1.2), rng.uniform(-0.5, 0.5));
    if ((end - origin).norm() < config.rays.range_min) continue;
    msgs::RegisteredFrame f = restingFrame(poseAt(origin), 0);
    addPoint(f, end);
    map.insertFrame(f, pattern);
    std::set<Key> expected_free;
    const Vec3 end_f = end.cast<float>().cast<double>();
    traverseSegment(origin, end_f, config.resolution, [&](const Vec3i& c) {
      expected_free.insert(keyOf(c));
      return true;
    });
    const Key hit = keyOf(cellIndexOf(end_f, config.resolution));
    expected_free.erase(hit);
    ASSERT_EQ(cellsWithLogOdds(map, map.model().missIncrement()), expected_free) << "trial " << trial;
    ASSERT_EQ(cellsWithLogOdds(map, map.model().hitIncrement()), std::set<Key>{hit}) << "trial " << trial;
  }
}

TEST(RayCasting, EachCellChangesOncePerFrameWithHitPriority) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();
  const Vec3 target(1.05, 0.05, 0.05);
  auto frameWith = [&](int copies) {
    msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
    for (int i = 0; i < copies; ++i) addPoint(f, target);
    // A ray that passes through the target's cell and ends beyond it.
    addPoint(f, Vec3(1.55, 0.05, 0.05));
    return f;
  };
  OccupancyMap once(config), many(config);
  once.insertFrame(frameWith(1), pattern);
  many.insertFrame(frameWith(50), pattern);
  const Vec3i cell = cellIndexOf(target, config.resolution);
  const Vec3i crossed = cellIndexOf(Vec3(0.55, 0.05, 0.05), config.resolution);
  // One hit despite the ray through it, and the same value for 1 or 50 points: the update
  // does not depend on point density.
  EXPECT_EQ(once.logOdds(cell), once.model().hitIncrement());
  EXPECT_EQ(many.logOdds(cell), once.logOdds(cell));
  EXPECT_EQ(once.logOdds(crossed), once.model().missIncrement());
  EXPECT_EQ(many.logOdds(crossed), once.logOdds(crossed));
}

TEST(RayCasting, PointsBeyondRangeClearUpToRangeAndNeverHit) {
  const msgs::Mid360Pattern pattern;
  MapConfig config = smallMapConfig();
  config.rays.range_max = 1.0;
  OccupancyMap map(config);
  msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
  addPoint(f, Vec3(1.45, 0.05, 0.05));
  const FrameStats s = map.insertFrame(f, pattern);
  EXPECT_EQ(s.points_beyond_range, 1u);
  EXPECT_EQ(s.cells_hit, 0u);
  for (int i = 0; i <= 10; ++i) EXPECT_EQ(map.occupancy(Vec3i(i, 0, 0)), Occupancy::Free) << i;
  for (int i = 11; i <= 15; ++i) EXPECT_EQ(map.occupancy(Vec3i(i, 0, 0)), Occupancy::Unknown) << i;
}

TEST(RayCasting, EachRayStartsAtTheSensorPositionAtItsFiringTime) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();
  OccupancyMap map(config);
  // The sensor moves 1 m along y during the frame; two points fired at the start and the end
  // lie 1 m in front (x) of where the sensor was at their firing times.
  msgs::RegisteredFrame f;
  f.timebase_ns = 0;
  f.stamp = kFramePeriod;
  f.sensor_trajectory = {{0, poseAt(Vec3(0.05, -0.45, 0.05))},
                         {kFramePeriod, poseAt(Vec3(0.05, 0.55, 0.05))}};
  addPoint(f, Vec3(1.05, -0.45, 0.05), 0);
  addPoint(f, Vec3(1.05, 0.55, 0.05), static_cast<std::uint32_t>(kFramePeriod));
  addPoint(f, Vec3(1.05, 0.05, 0.05), static_cast<std::uint32_t>(kFramePeriod / 2));
  map.insertFrame(f, pattern);
  for (const double y : {-0.45, 0.05, 0.55}) {
    for (int i = 0; i < 10; ++i) {
      EXPECT_EQ(map.occupancy(cellIndexOf(Vec3(0.05 + 0.1 * i, y, 0.05), 0.1)), Occupancy::Free)
          << y << " " << i;
    }
    EXPECT_EQ(map.occupancy(cellIndexOf(Vec3(1.05, y, 0.05), 0.1)), Occupancy::Occupied) << y;
  }
  // Rays from the frame-end position to the first point, or from the frame-start position to
  // the second one, would have crossed these cells.
  EXPECT_EQ(map.occupancy(cellIndexOf(Vec3(0.35, 0.25, 0.05), 0.1)), Occupancy::Unknown);
  EXPECT_EQ(map.occupancy(cellIndexOf(Vec3(0.35, -0.15, 0.05), 0.1)), Occupancy::Unknown);
}
