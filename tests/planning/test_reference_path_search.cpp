#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "slopenav/planning/reference_path_search.hpp"
#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using namespace slopenav::planning::testing;
using mapping::Inflation;
using mapping::Occupancy;

namespace {

constexpr double kRes = 0.1;

/// A 6 x 6 x 3 m Known Free window centred on the origin (x, y) from z = 0.
DenseGridMap freeWindow() {
  DenseGridMap map(Vec3i(-30, -30, 0), Vec3i(60, 60, 30), kRes);
  map.fill(Occupancy::Free);
  return map;
}

/// A thin Occupied wall across the x axis at x in [x0, x0 + 0.1), |y| <= half_width.
void addWall(DenseGridMap& map, double x0, double half_width) {
  for (int z = 0; z < 30; ++z)
    for (int y = -static_cast<int>(half_width / kRes); y < static_cast<int>(half_width / kRes); ++y) {
      map.set(Vec3i(static_cast<int>(std::floor(x0 / kRes)), y, z), Occupancy::Occupied);
    }
}

LocalGoal goalAt(const Vec3& p, double speed = 1.0) {
  LocalGoal g;
  g.goal = p;
  g.reference_speed = speed;
  g.yaw_reference = 0.25;
  return g;
}

/// The free window with an Unknown ball (unscanned space), inflated by 0.3 m.
DenseGridMap windowWithUnknownBall(const Vec3& center, double radius) {
  DenseGridMap map = freeWindow();
  map.setBall(center, radius, Occupancy::Unknown);
  map.updateDerived(0.3, 0.3);
  return map;
}

PathSearchResult searchOnce(const DenseGridMap& map, const Vec3& from, const LocalGoal& goal,
                            const PathSearchParams& params = {}) {
  ReferencePathSearch search(params);
  PathSearchResult r;
  search.search(map, from, goal, 0, r);
  return r;
}

/// Every cell along a -> b (sampled finely) is No Inflation.
bool segmentIsFree(const DenseGridMap& map, const Vec3& a, const Vec3& b) {
  const int n = static_cast<int>((b - a).norm() / 1e-4) + 1;
  for (int i = 0; i <= n; ++i) {
    if (map.inflation(map.indexOf(a + (b - a) * (static_cast<double>(i) / n))) != Inflation::None)
      return false;
  }
  return true;
}

/// Structural properties of every usable result.
void expectWellFormed(const DenseGridMap& map, const Vec3& position, const PathSearchResult& r) {
  ASSERT_TRUE(r.usable());
  const auto& pts = r.path.points;
  ASSERT_EQ(pts.size(), r.path.no_inflation_begin + 2);  // P_inf, then the segment p_s -> p_g
  EXPECT_EQ(pts.front(), position);
  EXPECT_EQ(r.path.no_inflation_begin > 0, r.start_inflated);
  const Vec3 p_s = pts[r.path.no_inflation_begin];
  EXPECT_EQ(map.inflation(map.indexOf(p_s)), Inflation::None);
  EXPECT_TRUE(segmentIsFree(map, p_s, pts.back()));
  EXPECT_EQ(r.path.goal, pts.back());
}

}  // namespace

TEST(ReferencePathSearch, NeitherInflatedGivesTheStraightSegment) {
  DenseGridMap map = freeWindow();
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const Vec3 p(0.02, 0.03, 1.5), g(1.5, 0.4, 1.6);
  search.search(map, p, goalAt(g, 1.3), 42, r);
  EXPECT_EQ(r.status, PathSearchStatus::Ok);
  expectWellFormed(map, p, r);
  EXPECT_FALSE(r.start_inflated);
  EXPECT_FALSE(r.goal_inflated);
  EXPECT_FALSE(r.goal_truncated);
  EXPECT_EQ(r.path.points.size(), 2u);
  EXPECT_EQ(r.path.points.back(), g);
  EXPECT_EQ(r.path.stamp, 42);
  EXPECT_DOUBLE_EQ(r.path.reference_speed, 1.3);
  EXPECT_DOUBLE_EQ(r.path.yaw_reference, 0.25);
}

TEST(ReferencePathSearch, OccludedGoalIsCutAtTheFarthestVisibleCell) {
  DenseGridMap map = freeWindow();
  addWall(map, 0.8, 1.0);
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const Vec3 p(0.02, 0.03, 1.5), g(2.0, 0.0, 1.5);
  ASSERT_EQ(map.inflation(map.indexOf(g)), Inflation::None);  // the goal itself is free, behind the wall
  search.search(map, p, goalAt(g), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::Ok);
  expectWellFormed(map, p, r);
  EXPECT_FALSE(r.goal_inflated);
  EXPECT_TRUE(r.goal_truncated);
  // Inflation starts 0.3 m before the wall (cell centres within 0.3 m of x = 0.85).
  EXPECT_LT(r.path.goal.x(), 0.55);
  EXPECT_GT(r.path.goal.x(), 0.4);
}

TEST(ReferencePathSearch, InflatedGoalIsMovedToTheNearestFreeCell) {
  const DenseGridMap map = windowWithUnknownBall(Vec3(1.5, 0.0, 1.5), 0.3);
  const Vec3 p(0.02, 0.03, 1.5), g(1.5, 0.0, 1.5);
  const PathSearchResult r = searchOnce(map, p, goalAt(g));
  EXPECT_EQ(r.status, PathSearchStatus::Ok);
  expectWellFormed(map, p, r);
  EXPECT_FALSE(r.start_inflated);
  EXPECT_TRUE(r.goal_inflated);
  ASSERT_TRUE(r.goal_escape.found());
  const Vec3 p_gn = map.centerOf(r.goal_escape.cells.back());
  // The relocated goal is just outside the blob's inflation: about 0.3 + 0.3 m from its centre.
  EXPECT_NEAR((p_gn - g).norm(), 0.65, 0.1);
  // The end is p_gn when visible, otherwise the farthest visible point towards it.
  if (!r.goal_truncated) {
    EXPECT_EQ(r.path.goal, p_gn);
  } else {
    EXPECT_LT((r.path.goal - p).norm(), (p_gn - p).norm());
  }
  EXPECT_GT((r.path.goal - p).norm(), 0.5);  // the pilot still gets somewhere towards the goal
}

TEST(ReferencePathSearch, InflatedStartEscapesFirst) {
  DenseGridMap map = freeWindow();
  map.set(map.indexOf(Vec3(0.2, 0.0, 1.5)), Occupancy::Occupied);
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const Vec3 p(0.02, 0.03, 1.5);
  ASSERT_NE(map.inflation(map.indexOf(p)), Inflation::None);
  // Released sticks: the goal is the current position, v_r = 0.
  search.search(map, p, goalAt(p, 0.0), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::Ok);
  expectWellFormed(map, p, r);
  EXPECT_TRUE(r.start_inflated);
  ASSERT_TRUE(r.start_escape.found());
  EXPECT_GE(r.path.no_inflation_begin, 1u);
  // Away from the obstacle, and v_r high enough for the MPC to follow P_inf out.
  EXPECT_LT(r.path.points[r.path.no_inflation_begin].x(), p.x());
  EXPECT_DOUBLE_EQ(r.path.reference_speed, search.params().escape_speed);
}

TEST(ReferencePathSearch, BothInflated) {
  DenseGridMap map = freeWindow();
  map.set(map.indexOf(Vec3(0.0, 0.2, 1.5)), Occupancy::Occupied);
  map.setBall(Vec3(1.5, 0.0, 1.5), 0.3, Occupancy::Unknown);
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const Vec3 p(0.02, 0.03, 1.5);
  search.search(map, p, goalAt(Vec3(1.5, 0.0, 1.5), 2.0), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::Ok);
  expectWellFormed(map, p, r);
  EXPECT_TRUE(r.start_inflated);
  EXPECT_TRUE(r.goal_inflated);
  EXPECT_TRUE(r.start_escape.found());
  EXPECT_TRUE(r.goal_escape.found());
  EXPECT_DOUBLE_EQ(r.path.reference_speed, 2.0);  // the stick's speed when above the escape speed
}

TEST(ReferencePathSearch, BudgetExhaustedStartGivesNoPath) {
  PathSearchParams params;
  params.node_budget = 200;
  const PathSearchResult r = searchOnce(windowWithUnknownBall(Vec3(0.0, 0.0, 1.5), 0.8),
                                        Vec3(0.02, 0.03, 1.5), goalAt(Vec3(1, 0, 1.5)), params);
  EXPECT_EQ(r.status, PathSearchStatus::StartEscapeFailed);
  EXPECT_EQ(r.start_escape.outcome, EscapeOutcome::BudgetExhausted);
  EXPECT_FALSE(r.usable());
  EXPECT_TRUE(r.path.points.empty());
}

TEST(ReferencePathSearch, UnrelocatableGoalStillHeadsForItSafely) {
  const DenseGridMap map = windowWithUnknownBall(Vec3(2.0, 0.0, 1.5), 1.0);
  PathSearchParams params;
  params.max_search_radius = 0.5;
  const Vec3 p(0.02, 0.03, 1.5);
  const PathSearchResult r = searchOnce(map, p, goalAt(Vec3(2.0, 0.0, 1.5)), params);
  EXPECT_EQ(r.status, PathSearchStatus::GoalRelocationFailed);
  EXPECT_EQ(r.goal_escape.outcome, EscapeOutcome::RadiusExhausted);
  expectWellFormed(map, p, r);
  EXPECT_TRUE(r.goal_truncated);
  EXPECT_GT(r.path.goal.x(), 0.5);  // up to the blob's inflation, 1.0 + 0.3 m before its centre
  EXPECT_LT(r.path.goal.x(), 0.75);
}

TEST(ReferencePathSearch, GoalOutsideWindowIsPulledIn) {
  DenseGridMap map = freeWindow();
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const Vec3 p(0.02, 0.03, 1.5);
  search.search(map, p, goalAt(Vec3(10.0, 0.03, 1.5)), 0, r);
  EXPECT_TRUE(r.usable());
  EXPECT_TRUE(r.goal_clipped_to_window);
  expectWellFormed(map, p, r);
  // The window's last 0.3 m are Unknown Inflation (outside is Unknown).
  EXPECT_NEAR(r.path.goal.x(), 2.65, 0.1);
}

TEST(ReferencePathSearch, InvalidInputsAreReported) {
  DenseGridMap map = freeWindow();
  map.updateDerived(0.3, 0.3);
  ReferencePathSearch search;
  PathSearchResult r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  search.search(map, Vec3(nan, 0, 1), goalAt(Vec3(1, 0, 1)), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::InvalidInput);
  search.search(map, Vec3(0, 0, 1), goalAt(Vec3(1, nan, 1)), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::InvalidInput);
  LocalGoal invalid = goalAt(Vec3(1, 0, 1));
  invalid.status = JoystickStatus::StickOutOfRange;
  search.search(map, Vec3(0, 0, 1), invalid, 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::InvalidInput);
  search.search(map, Vec3(9, 0, 1), goalAt(Vec3(1, 0, 1)), 0, r);
  EXPECT_EQ(r.status, PathSearchStatus::StartOutsideWindow);
  EXPECT_FALSE(r.usable());
  EXPECT_TRUE(r.path.points.empty());
}

TEST(ReferencePathSearch, RandomMapsAlwaysGiveAWellFormedSafePath) {
  Rng rng(3);
  ReferencePathSearch search;
  PathSearchResult r;
  int usable = 0, escaped = 0, relocated = 0;
  for (int trial = 0; trial < 30; ++trial) {
    DenseGridMap map = randomObstacleMap(rng, Vec3i(50, 50, 24), kRes, 14, 3, 4);
    map.updateDerived(0.3, 0.3);
    for (int k = 0; k < 10; ++k) {
      const Vec3 p(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.4, 2.0));
      if (map.occupancy(map.indexOf(p)) == Occupancy::Occupied) continue;
      const Vec3 g = p + Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-1, 1));
      search.search(map, p, goalAt(g), 0, r);
      if (!r.usable()) {
        EXPECT_TRUE(r.status == PathSearchStatus::StartEscapeFailed) << toString(r.status);
        EXPECT_TRUE(r.path.points.empty());
        continue;
      }
      ++usable;
      escaped += r.start_inflated;
      relocated += r.goal_escape.found();
      expectWellFormed(map, p, r);
    }
  }
  EXPECT_GT(usable, 200);
  EXPECT_GT(escaped, 20);
  EXPECT_GT(relocated, 20);
}

TEST(ReferencePathSearch, ADroneHoveringStillLeavesTheUnknownInflationOfItsBlindCones) {
  // A hovering Mid-360 sees only the band of elevations -7..52 degrees: the cones above and below
  // it stay Unknown. With the field's 0.9 m unknown inflation the nearest No Inflation cell lies
  // about 2 m out along the middle of the band (0.9 m / sin(29.5 deg), plus a cell), so the
  // default search radius must reach past it or the drone could never leave its start.
  const double res = 0.1, r_unk = 0.9, seen_range = 4.0;
  const Vec3 sensor(0.02, 0.03, 0.04);
  DenseGridMap map(Vec3i::Constant(-45), Vec3i::Constant(90), res);
  for (int z = -45; z < 45; ++z)
    for (int y = -45; y < 45; ++y)
      for (int x = -45; x < 45; ++x) {
        const Vec3i idx(x, y, z);
        const Vec3 d = map.centerOf(idx) - sensor;
        const double elevation = std::atan2(d.z(), std::hypot(d.x(), d.y()));
        if (d.norm() < seen_range && elevation > degToRad(-7.0) && elevation < degToRad(52.0)) {
          map.set(idx, mapping::Occupancy::Free);
        }
      }
  map.updateDerived(r_unk, r_unk);
  ASSERT_NE(map.inflation(map.indexOf(sensor)), mapping::Inflation::None);
  const PathSearchResult r = searchOnce(map, sensor, goalAt(sensor + Vec3(1.0, 0.0, 0.0)));
  EXPECT_TRUE(r.start_escape.found()) << toString(r.start_escape.outcome);
  EXPECT_TRUE(r.usable());
  // The found cell is where the geometry says, and a radius short of it finds nothing.
  const double reached = (map.centerOf(r.start_escape.cells.back()) - sensor).norm();
  EXPECT_GT(reached, r_unk / std::sin(degToRad(29.5)) - res);
  PathSearchParams short_radius;
  short_radius.max_search_radius = 1.5;
  EXPECT_EQ(searchOnce(map, sensor, goalAt(sensor + Vec3(1.0, 0.0, 0.0)), short_radius).start_escape.outcome,
            EscapeOutcome::RadiusExhausted);
}
