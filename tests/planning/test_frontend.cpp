#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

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

/// A drone hovering 1 m above flat ground after its first scans: the Mid-360 sees from -7 degrees
/// of elevation upwards, so every cell whose centre lies below that cone is Unknown (the ground
/// included) and the cells just under the drone are frontiers, 0.05 to 0.15 m below it.
DenseGridMap hoverStart(const Vec3& sensor) {
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), 0.1);
  const double lowest_elevation = -7.0 * kPi / 180.0;
  for (int z = 0; z < 40; ++z)
    for (int y = -40; y < 40; ++y)
      for (int x = -40; x < 40; ++x) {
        const Vec3i idx(x, y, z);
        const Vec3 d = map.centerOf(idx) - sensor;
        const bool seen = z > 0 && std::atan2(d.z(), d.head<2>().norm()) >= lowest_elevation;
        map.set(idx, seen ? Occupancy::Free : Occupancy::Unknown);
      }
  map.updateDerived(0.3, 0.3);  // the paper's narrow-space setting: d_0 = the drone's size
  return map;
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

TEST(Frontend, HoveringStartAboveUnscannedGroundGetsAUsableCorridor) {
  // The seed can only be as far from the frontier below as the No Inflation space begins (about
  // 0.3-0.4 m above it), short of the 0.4 m the full shrink needs: the corridor's floor face is
  // reduced, and the drone flies out of the inflation through the BFS escape.
  const Vec3 drone(0.03, -0.02, 1.0);
  const DenseGridMap map = hoverStart(drone);
  ASSERT_EQ(map.inflation(map.indexOf(drone)), mapping::Inflation::Unknown);
  Frontend frontend;
  const CorridorParams params = PlannerConfig{}.corridor;
  FrontendOutput out;
  for (const double yaw : {0.0, 0.7, -2.0}) {
    for (const double forward : {0.0, 0.5, 1.0}) {
      msgs::JoystickCommand sticks;
      sticks.forward = forward;
      frontend.plan(map, odometryAt(drone, yaw), sticks, out);
      SCOPED_TRACE("yaw " + std::to_string(yaw) + " forward " + std::to_string(forward));
      ASSERT_TRUE(out.ok()) << toString(out.path.status) << " " << toString(out.corridor.status) << " cube "
                            << out.corridor.blocking_distance;
      EXPECT_TRUE(out.path.start_inflated && out.path.start_escape.found());
      const msgs::ReferencePath& path = out.path.path;
      const Vec3 p_s = path.points[path.no_inflation_begin];
      EXPECT_EQ(map.inflation(map.indexOf(out.corridor.seed)), mapping::Inflation::None);
      // Usable: the escape's end and the seed are inside with the clearance, the drone is within
      // the escape's length of the corridor (the MPC draws it in), and the corridor keeps every
      // frontier's cube at least min_shrink (here the seed's distance minus its clearance) away.
      EXPECT_TRUE(out.corridor.corridor.contains(out.corridor.seed, params.seed_clearance - 1e-9));
      EXPECT_TRUE(out.corridor.corridor.contains(p_s));
      double outside = 0.0;
      for (const auto& f : out.corridor.corridor.faces) outside = std::max(outside, f.signedDistance(drone));
      EXPECT_LE(outside, (p_s - drone).norm());
      EXPECT_GE(out.corridor.min_applied_shrink, params.min_shrink);
      EXPECT_LT(out.corridor.min_applied_shrink, params.drone_radius);  // the old rule had no corridor here
      std::vector<Vec3> frontiers;
      map.collectObstacleCells(map.windowBounds(), params.obstacle_cells, frontiers);
      for (const Vec3& q : frontiers) {
        double beyond = -1.0;
        for (const auto& f : out.corridor.corridor.faces) {
          beyond = std::max(beyond, f.signedDistance(q) - 0.05 * f.normal.cwiseAbs().sum());
        }
        ASSERT_GE(beyond, out.corridor.min_applied_shrink - 1e-9) << q.transpose();
      }
      // Room to fly: the path ahead is inside for 0.5 m, or all of it but its last 0.1 m when it is
      // shorter. (The path ends at the inflation boundary, 0.3 m from a frontier's centre: a face
      // with the full shrink there may cut its tip.) A hovering drone may set off in any
      // horizontal direction.
      const Vec3 ahead = path.points.back() - out.corridor.seed;
      const double reach = std::min(0.5, ahead.norm() - 0.1);
      for (double t = 0.05; t <= reach; t += 0.05) {
        EXPECT_TRUE(out.corridor.corridor.contains(out.corridor.seed + t * ahead.normalized())) << t;
      }
      if (forward == 0.0) {
        for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)}) {
          EXPECT_TRUE(out.corridor.corridor.contains(out.corridor.seed + 0.5 * dir)) << dir.transpose();
        }
      }
    }
  }
}
