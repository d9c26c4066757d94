// Bad input is skipped and counted, never a crash and never silent garbage.

#include <gtest/gtest.h>

#include <limits>

#include "map_test_support.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

bool sameMap(const OccupancyMap& a, const OccupancyMap& b) {
  const RingWindow& w = a.window();
  if (w.origin() != b.window().origin()) return false;
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    if (a.logOdds(idx) != b.logOdds(idx) || !(*a.countersOf(idx) == *b.countersOf(idx))) return false;
  }
  return true;
}

}  // namespace

TEST(BadInput, BadPointsAreSkippedAndCounted) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();
  const Pose pose = poseAt(Vec3(0.05, 0.05, 0.05));
  msgs::RegisteredFrame good = restingFrame(pose, 0);
  addPoint(good, Vec3(1.05, 0.35, 0.05));
  addPoint(good, Vec3(-0.75, 0.05, -0.25));
  good.invalid.push_back({1000, 2});
  msgs::RegisteredFrame bad = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  bad.points.push_back({Vec3f(nan, 0.0f, 0.0f), 0});
  bad.points.push_back({Vec3f(1.0f, inf, 0.0f), 0});
  bad.points.push_back({Vec3f(-inf, 0.0f, nan), 0});
  bad.points.push_back({Vec3f(5e3f, 0.0f, 0.0f), 0});    // 5 km: absurd
  bad.points.push_back({Vec3f(1e30f, 0.0f, 0.0f), 0});   // finite but absurd
  bad.points.push_back({Vec3f(0.1f, 0.05f, 0.05f), 0});  // 5 cm from the sensor: too close
  bad.invalid.push_back({2000, 9});                      // no such line
  OccupancyMap clean(config), dirty(config);
  clean.insertFrame(good, pattern);
  const FrameStats s = dirty.insertFrame(bad, pattern);
  EXPECT_EQ(s.rejection, FrameRejection::None);
  EXPECT_EQ(s.points_received, 8u);
  EXPECT_EQ(s.points_used, 2u);
  EXPECT_EQ(s.skipped_non_finite, 3u);
  EXPECT_EQ(s.skipped_absurd, 2u);
  EXPECT_EQ(s.skipped_too_close, 1u);
  EXPECT_EQ(s.invalid_received, 2u);
  EXPECT_EQ(s.invalid_bad_line, 1u);
  EXPECT_EQ(s.infinite_points + s.blind_points, 1u);
  EXPECT_TRUE(sameMap(clean, dirty));
  EXPECT_EQ(countCounterMismatches(dirty), 0);
}

TEST(BadInput, FramesWithoutAUsableTrajectoryAreRejectedAndChangeNothing) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();
  OccupancyMap map(config), reference(config);
  msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
  addPoint(f, Vec3(1.05, 0.05, 0.05));
  map.insertFrame(f, pattern);
  reference.insertFrame(f, pattern);

  auto rejectionOf = [&](msgs::RegisteredFrame g) {
    addPoint(g, Vec3(0.55, 0.55, 0.05));
    g.invalid.push_back({0, 0});
    return map.insertFrame(g, pattern).rejection;
  };
  msgs::RegisteredFrame empty = f;
  empty.sensor_trajectory.clear();
  EXPECT_EQ(rejectionOf(empty), FrameRejection::EmptyTrajectory);
  msgs::RegisteredFrame nan_pose = f;
  nan_pose.sensor_trajectory[1].pose.position.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejectionOf(nan_pose), FrameRejection::InvalidPose);
  msgs::RegisteredFrame zero_quat = f;
  zero_quat.sensor_trajectory[0].pose.orientation = Quat(0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(rejectionOf(zero_quat), FrameRejection::InvalidPose);
  msgs::RegisteredFrame far = f;
  far.sensor_trajectory[0].pose.position.x() = 1e9;
  EXPECT_EQ(rejectionOf(far), FrameRejection::AbsurdTrajectory);
  msgs::RegisteredFrame unsorted = f;
  std::swap(unsorted.sensor_trajectory[0].stamp, unsorted.sensor_trajectory[1].stamp);
  EXPECT_EQ(rejectionOf(unsorted), FrameRejection::UnsortedTrajectory);
  EXPECT_FALSE(toString(FrameRejection::UnsortedTrajectory).empty());
  EXPECT_TRUE(sameMap(map, reference));
  EXPECT_EQ(map.lastUpdateStamp(), f.stamp);
}

TEST(BadInput, APoseFarOutsideTheWindowResetsTheMapAroundIt) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config = smallMapConfig();
  OccupancyMap map(config);
  msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
  addPoint(f, Vec3(1.05, 0.05, 0.05));
  map.insertFrame(f, pattern);
  const FrameStats s = map.insertFrame(restingFrame(poseAt(Vec3(500.05, 0.05, 0.05)), kFramePeriod), pattern);
  EXPECT_TRUE(s.map_reset);
  EXPECT_TRUE(map.inWindow(map.indexOf(Vec3(500.05, 0.05, 0.05))));
  EXPECT_EQ(map.occupancy(cellIndexOf(Vec3(1.05, 0.05, 0.05), 0.1)), Occupancy::Unknown);
  EXPECT_EQ(countCounterMismatches(map), 0);
}
