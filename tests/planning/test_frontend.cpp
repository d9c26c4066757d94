#include <gtest/gtest.h>

#include <limits>

#include "slopenav/planning/frontend.hpp"
#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using namespace slopenav::planning::testing;
using mapping::Occupancy;

namespace {

DenseGridMap wallAhead() {
  // 8 x 8 x 4 m of Known Free space with an Occupied wall 1.5 m ahead (+x) of the origin.
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), 0.1);
  map.fill(Occupancy::Free);
  for (int z = 0; z < 40; ++z)
    for (int y = -20; y <= 20; ++y) map.set(Vec3i(15, y, z), Occupancy::Occupied);
  map.updateDerived(0.9, 0.9);
  return map;
}

msgs::Odometry odometryAt(const Vec3& p, double yaw) {
  msgs::Odometry o;
  o.stamp = 1'000'000;
  o.position = p;
  o.orientation = yawRotation(yaw);
  return o;
}

}  // namespace

TEST(Frontend, StopsShortOfAWallThePilotFliesAt) {
  const DenseGridMap map = wallAhead();
  Frontend frontend;
  FrontendOutput out;
  msgs::JoystickCommand full_forward;
  full_forward.forward = 1.0;
  full_forward.gain_level = 2;
  frontend.plan(map, odometryAt(Vec3(0.05, 0.05, 2.05), 0.0), full_forward, out);
  ASSERT_TRUE(out.ok()) << toString(out.path.status) << " " << toString(out.corridor.status);
  EXPECT_TRUE(out.path.goal_truncated);
  // Stops before the wall's 0.9 m inflation; the corridor keeps the drone 0.3 m off the wall.
  EXPECT_LT(out.path.path.goal.x(), 1.5 - 0.9 + 0.1);
  EXPECT_FALSE(out.corridor.corridor.contains(Vec3(1.5 - 0.3 + 1e-6, 0.05, 2.05)));
  EXPECT_TRUE(out.corridor.drone_inside);
  EXPECT_EQ(out.corridor.corridor.stamp, 1'000'000);
  EXPECT_DOUBLE_EQ(out.path.path.reference_speed, 2.8);
}

TEST(Frontend, EachStageReportsWhatStoppedIt) {
  const DenseGridMap map = wallAhead();
  Frontend frontend;
  FrontendOutput out;
  msgs::JoystickCommand bad;
  bad.forward = std::numeric_limits<double>::quiet_NaN();
  frontend.plan(map, odometryAt(Vec3(0.05, 0.05, 2.05), 0.0), bad, out);
  EXPECT_FALSE(out.ok());
  EXPECT_EQ(out.local_goal.status, JoystickStatus::NonFiniteStick);
  EXPECT_EQ(out.path.status, PathSearchStatus::NotRun);
  EXPECT_EQ(out.corridor.status, CorridorStatus::NotRun);

  frontend.plan(map, odometryAt(Vec3(9.0, 0.0, 2.0), 0.0), msgs::JoystickCommand{}, out);
  EXPECT_FALSE(out.ok());
  EXPECT_EQ(out.path.status, PathSearchStatus::StartOutsideWindow);
  EXPECT_EQ(out.corridor.status, CorridorStatus::NotRun);
}
