#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "slopenav/planning/corridor_generator.hpp"
#include "test_maps.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using namespace slopenav::planning::testing;
using mapping::ObstacleCells;
using mapping::Occupancy;

namespace {

constexpr double kRes = 0.1;

msgs::ReferencePath segmentPath(const Vec3& a, const Vec3& b) {
  msgs::ReferencePath p;
  p.points = {a, b};
  return p;
}

/// Vertices of {x : n_i . x <= d_i}, by brute force over every triple of faces.
std::vector<Vec3> vertices(const msgs::Corridor& c) {
  std::vector<Vec3> out;
  const auto& f = c.faces;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j)
      for (std::size_t k = j + 1; k < f.size(); ++k) {
        Mat3 m;
        m.row(0) = f[i].normal.transpose();
        m.row(1) = f[j].normal.transpose();
        m.row(2) = f[k].normal.transpose();
        if (std::fabs(m.determinant()) < 1e-9) continue;
        const Vec3 x = m.inverse() * Vec3(f[i].offset, f[j].offset, f[k].offset);
        bool inside = true;
        for (const auto& face : f) inside = inside && face.signedDistance(x) <= 1e-7;
        if (inside) out.push_back(x);
      }
  return out;
}

/// The drone's ball at p touches only Known Free cells.
bool ballTouchesOnlyFree(const DenseGridMap& map, const Vec3& p, double radius) {
  const Vec3i lo = map.indexOf(p - Vec3::Constant(radius)), hi = map.indexOf(p + Vec3::Constant(radius));
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i idx(x, y, z);
        if (map.occupancy(idx) != Occupancy::Free && distanceToCell(p, idx, kRes) < radius - 1e-9) return false;
      }
  return true;
}

/// Checks every promise of an Ok corridor; returns the number of interior samples checked.
int expectSafeCorridor(const DenseGridMap& map, const CorridorParams& params, const CorridorResult& r, Rng& rng) {
  const msgs::Corridor& c = r.corridor;
  const double h = 0.5 * kRes;
  EXPECT_LE(static_cast<int>(c.faces.size()), params.max_faces);
  for (const auto& f : c.faces) EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
  // The seed and its clearance ball are inside.
  EXPECT_TRUE(c.contains(r.seed, params.seed_clearance - 1e-9));
  EXPECT_GE(r.seed_margin, params.seed_clearance - 1e-9);
  // Every obstacle cell of the window (not only of the local box) lies beyond some face by the
  // drone's radius plus its cube's extent along that face's normal.
  std::vector<Vec3> obstacles;
  map.collectObstacleCells(map.windowBounds(), params.obstacle_cells, obstacles);
  for (const Vec3& q : obstacles) {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& f : c.faces) best = std::max(best, f.signedDistance(q) - h * f.normal.cwiseAbs().sum());
    EXPECT_GE(best, params.drone_radius - 1e-9) << "obstacle point inside: " << q.transpose();
  }
  // Every vertex is inside the window shrunk by the drone's radius.
  const std::vector<Vec3> corners = vertices(c);
  EXPECT_GE(corners.size(), 4u);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const mapping::Box w = map.windowBounds();
  for (const Vec3& v : corners) {
    EXPECT_TRUE(((v - w.min()).array() >= params.drone_radius - 1e-7).all()) << v.transpose();
    EXPECT_TRUE(((w.max() - v).array() >= params.drone_radius - 1e-7).all()) << v.transpose();
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Anywhere inside, the drone's ball touches only Known Free cells (frontiers suffice).
  int checked = 0;
  for (int attempt = 0; attempt < 400 && checked < 30; ++attempt) {
    const Vec3 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
    if (!c.contains(p)) continue;
    ++checked;
    EXPECT_TRUE(ballTouchesOnlyFree(map, p, params.drone_radius)) << "at " << p.transpose();
  }
  return checked;
}

struct Outcomes {
  int ok = 0, too_close = 0, other = 0, tightened = 0, rotated = 0;
};

/// Random seeds and segments in random obstacle fields; checks each result against what the
/// seed's distance to the obstacles allows.
Outcomes runRandomCases(const CorridorParams& params, std::uint64_t seed, int maps, int per_map) {
  Rng rng(seed);
  CorridorGenerator generator(params);
  CorridorResult r;
  Outcomes out;
  const double h = 0.5 * kRes;
  const double min_gap = params.seed_clearance + params.drone_radius + h;  // along an axis
  for (int m = 0; m < maps; ++m) {
    DenseGridMap map = randomObstacleMap(rng, Vec3i(60, 60, 30), kRes, 25, 6, 6);
    map.updateDerived(0.3, 0.3);
    std::vector<Vec3> obstacles;
    map.collectObstacleCells(map.windowBounds(), params.obstacle_cells, obstacles);
    for (int k = 0; k < per_map; ++k) {
      Vec3 seed_point(rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4), rng.uniform(0.6, 2.4));
      if (map.occupancy(map.indexOf(seed_point)) != Occupancy::Free) continue;
      Vec3 end = seed_point + Vec3(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), rng.uniform(-1, 1));
      end = end.cwiseMax(Vec3(-2.9, -2.9, 0.1)).cwiseMin(Vec3(2.9, 2.9, 2.9));
      if (k % 7 == 0) end = seed_point;  // degenerate segments too
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3& q : obstacles) nearest = std::min(nearest, (q - seed_point).norm());

      generator.generate(map, segmentPath(seed_point, end), seed_point, 7, r);
      EXPECT_EQ(r.seed, seed_point);
      if (nearest < min_gap) {
        EXPECT_EQ(r.status, CorridorStatus::SeedTooCloseToObstacle) << nearest;
      } else if (nearest >= std::sqrt(3.0) * min_gap) {
        EXPECT_EQ(r.status, CorridorStatus::Ok) << toString(r.status) << " nearest " << nearest;
      }
      if (r.ok()) {
        ++out.ok;
        out.tightened += r.box_tightenings > 0;
        out.rotated += r.rotated_planes > 0;
        EXPECT_EQ(r.corridor.stamp, 7);
        EXPECT_TRUE(r.drone_inside);
        EXPECT_GT(expectSafeCorridor(map, params, r, rng), 0);
      } else if (r.status == CorridorStatus::SeedTooCloseToObstacle) {
        ++out.too_close;
        EXPECT_TRUE(r.corridor.faces.empty());
        EXPECT_LT(r.blocking_distance, params.seed_clearance + params.drone_radius + h * std::sqrt(3.0) + 1e-9);
      } else {
        ++out.other;
        EXPECT_EQ(r.status, CorridorStatus::FaceBudgetExceeded) << toString(r.status);
        EXPECT_TRUE(r.corridor.faces.empty());
      }
    }
  }
  return out;
}

}  // namespace

TEST(CorridorGenerator, RandomFieldsKeepTheSeedClearAndEveryObstacleOut) {
  const CorridorParams params;
  const Outcomes out = runRandomCases(params, 101, 30, 14);
  EXPECT_GT(out.ok, 250);
  EXPECT_GT(out.too_close, 10);
  EXPECT_GT(out.rotated, 10);  // the restrictive variant really turned planes
}

TEST(CorridorGenerator, AllUnknownCellsGiveASafeCorridorToo) {
  CorridorParams params;
  params.obstacle_cells = ObstacleCells::OccupiedAndUnknown;
  const Outcomes out = runRandomCases(params, 202, 8, 12);
  EXPECT_GT(out.ok, 50);
}

TEST(CorridorGenerator, MaxFacesReductionKeepsEveryPointOut) {
  for (const int max_faces : {6, 8, 10}) {
    CorridorParams params;
    params.max_faces = max_faces;
    const Outcomes out = runRandomCases(params, 300 + max_faces, 10, 12);
    EXPECT_GT(out.ok, 40) << max_faces;
    EXPECT_GT(out.tightened, 50) << max_faces;  // the reduction was really exercised
  }
}

TEST(CorridorGenerator, EmptySurroundingsGiveTheShrunkBoxContainingTheSegment) {
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), kRes);
  map.fill(Occupancy::Free);
  map.updateDerived(0.3, 0.3);
  const CorridorParams params;
  CorridorGenerator generator(params);
  CorridorResult r;
  const Vec3 a(-0.5, 0.2, 2.0), b(1.5, 0.7, 1.6);
  generator.generate(map, segmentPath(a, b), a, 0, r);
  ASSERT_TRUE(r.ok()) << toString(r.status);
  EXPECT_EQ(r.obstacle_points, 0);  // no points is not a failure: the whole box is Known Free
  ASSERT_EQ(r.corridor.faces.size(), 6u);
  const double shrink = params.drone_radius + 0.5 * kRes;
  EXPECT_NEAR(r.corridor.faces[0].offset, b.x() + params.box_margin.x() - shrink, 1e-12);  // +x
  EXPECT_NEAR(-r.corridor.faces[5].offset, b.z() - params.box_margin.z() + shrink, 1e-12);  // -z
  EXPECT_TRUE(r.corridor.contains(a) && r.corridor.contains(b));
}

TEST(CorridorGenerator, ObstaclesOneToOneAndAHalfMetresAwayAreCut) {
  // The released code gathers obstacles only within (1.0, 1.0, 0.8) m of the drone but lets its
  // polyhedron reach 1.5 m: an obstacle 1.3 m ahead ended up inside. Here it must not.
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), kRes);
  map.fill(Occupancy::Free);
  const Vec3 obstacle_centre(1.35, 0.05, 2.05);
  map.set(map.indexOf(obstacle_centre), Occupancy::Occupied);
  map.updateDerived(0.3, 0.3);
  const CorridorParams params;
  CorridorGenerator generator(params);
  CorridorResult r;
  const Vec3 drone(0.05, 0.05, 2.05);
  generator.generate(map, segmentPath(drone, drone + Vec3(0.5, 0, 0)), drone, 0, r);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.obstacle_points, 1);
  EXPECT_EQ(r.obstacle_planes, 1);
  // The drone's ball never reaches the cell's cube.
  const Vec3 cell_near_face = obstacle_centre - Vec3(0.05, 0, 0);
  EXPECT_FALSE(r.corridor.contains(cell_near_face - Vec3(params.drone_radius - 1e-6, 0, 0)));
  EXPECT_TRUE(r.corridor.contains(drone + Vec3(0.5, 0, 0)));
}

TEST(CorridorGenerator, ALateralObstacleLeavesTheWholeSegmentInside) {
  // The ellipsoid's tangent plane at a point beside the segment runs along the segment.
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), kRes);
  map.fill(Occupancy::Free);
  for (int x = -5; x <= 25; ++x) map.set(Vec3i(x, 10, 20), Occupancy::Occupied);  // y = 1.05 m
  map.updateDerived(0.3, 0.3);
  const CorridorParams params;
  CorridorGenerator generator(params);
  CorridorResult r;
  const Vec3 a(0.0, 0.0, 2.05), b(2.0, 0.0, 2.05);
  generator.generate(map, segmentPath(a, b), a, 0, r);
  ASSERT_TRUE(r.ok());
  for (double t = 0.0; t <= 1.0; t += 0.05) EXPECT_TRUE(r.corridor.contains(a + t * (b - a), 0.2)) << t;
}

TEST(CorridorGenerator, SeedIsThePathPointClosestToTheDrone) {
  DenseGridMap map(Vec3i(-40, -40, 0), Vec3i(80, 80, 40), kRes);
  map.fill(Occupancy::Free);
  map.updateDerived(0.3, 0.3);
  CorridorGenerator generator;
  CorridorResult r;
  msgs::ReferencePath path;
  path.points = {Vec3(-1.0, -1.0, 2.0), Vec3(0.0, 0.0, 2.0), Vec3(2.0, 0.0, 2.0)};  // P_inf, then P_no_inf
  path.no_inflation_begin = 1;
  generator.generate(map, path, Vec3(0.7, 0.4, 2.1), 0, r);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR((r.seed - Vec3(0.7, 0.0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.segment_end, Vec3(2.0, 0.0, 2.0));
  EXPECT_TRUE(r.drone_inside);
  // A drone far off the path is reported outside.
  generator.generate(map, path, Vec3(0.7, 3.5, 2.1), 0, r);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.drone_inside);
}

TEST(CorridorGenerator, FailuresReportTheirReason) {
  DenseGridMap map(Vec3i(-30, -30, 0), Vec3i(60, 60, 30), kRes);
  map.fill(Occupancy::Free);
  map.set(map.indexOf(Vec3(0.35, 0.05, 1.55)), Occupancy::Occupied);
  map.set(map.indexOf(Vec3(-1.05, 1.45, 1.55)), Occupancy::Unknown);
  map.updateDerived(0.3, 0.3);
  CorridorGenerator generator;
  CorridorResult r;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // An obstacle cell 0.3 m from the seed: closer than clearance + radius + half a cell.
  const Vec3 seed(0.05, 0.05, 1.55);
  generator.generate(map, segmentPath(seed, seed + Vec3(-1, 0, 0)), seed, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::SeedTooCloseToObstacle);
  EXPECT_NEAR((r.blocking_point - Vec3(0.35, 0.05, 1.55)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.blocking_distance, 0.3, 1e-12);
  EXPECT_TRUE(r.corridor.faces.empty());

  generator.generate(map, segmentPath(Vec3(nan, 0, 1), Vec3(1, 0, 1)), Vec3(0, 0, 1), 0, r);
  EXPECT_EQ(r.status, CorridorStatus::InvalidInput);
  generator.generate(map, segmentPath(Vec3(-1, -1, 1), Vec3(1, 0, 1)), Vec3(0, nan, 1), 0, r);
  EXPECT_EQ(r.status, CorridorStatus::InvalidInput);
  msgs::ReferencePath only_escape = segmentPath(Vec3(-1, -1, 1), Vec3(1, 0, 1));
  only_escape.no_inflation_begin = 2;  // no P_no_inf at all
  generator.generate(map, only_escape, Vec3(-1, -1, 1), 0, r);
  EXPECT_EQ(r.status, CorridorStatus::InvalidInput);
  generator.generate(map, msgs::ReferencePath{}, Vec3(-1, -1, 1), 0, r);
  EXPECT_EQ(r.status, CorridorStatus::InvalidInput);

  generator.generate(map, segmentPath(Vec3(5, 0, 1), Vec3(6, 0, 1)), Vec3(5, 0, 1), 0, r);
  EXPECT_EQ(r.status, CorridorStatus::SeedOutsideWindow);
  const Vec3 unknown_seed(-1.05, 1.45, 1.55);
  generator.generate(map, segmentPath(unknown_seed, unknown_seed + Vec3(1, 0, 0)), unknown_seed, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::SeedNotFree);
  const Vec3 edge_seed(-1.0, -2.8, 1.5);  // 0.2 m from the window's -y face
  generator.generate(map, segmentPath(edge_seed, edge_seed + Vec3(1, 0, 0)), edge_seed, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::SeedNearBoundary);

  // No face left for a point diagonal to the seed, closer along every axis than the seed's ball.
  CorridorParams box_only;
  box_only.max_faces = 6;
  CorridorGenerator boxes(box_only);
  const Vec3 s(-1.55, -1.55, 1.55);
  DenseGridMap corner(Vec3i(-30, -30, 0), Vec3i(60, 60, 30), kRes);
  corner.fill(Occupancy::Free);
  corner.set(corner.indexOf(s + Vec3(0.4, 0.4, 0.4)), Occupancy::Occupied);
  corner.updateDerived(0.3, 0.3);
  boxes.generate(corner, segmentPath(s, s + Vec3(1, 0, 0)), s, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::FaceBudgetExceeded);
  // With one plane allowed the same point is cut.
  CorridorParams one_plane;
  one_plane.max_faces = 7;
  CorridorGenerator planes(one_plane);
  planes.generate(corner, segmentPath(s, s + Vec3(1, 0, 0)), s, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::Ok);
}

TEST(CorridorGenerator, IsDeterministic) {
  Rng rng(9);
  DenseGridMap map = randomObstacleMap(rng, Vec3i(60, 60, 30), kRes, 30, 6, 6);
  map.updateDerived(0.3, 0.3);
  CorridorGenerator first, second;
  CorridorResult a, b;
  int compared = 0;
  for (int k = 0; k < 40; ++k) {
    const Vec3 s(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0.6, 2.4));
    const Vec3 e = s + Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.5, 0.5));
    first.generate(map, segmentPath(s, e), s, 0, a);
    first.generate(map, segmentPath(s, e), s, 0, a);  // a reused generator gives the same again
    second.generate(map, segmentPath(s, e), s, 0, b);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.corridor.faces.size(), b.corridor.faces.size());
    for (std::size_t i = 0; i < a.corridor.faces.size(); ++i) {
      EXPECT_EQ(a.corridor.faces[i].normal, b.corridor.faces[i].normal);
      EXPECT_EQ(a.corridor.faces[i].offset, b.corridor.faces[i].offset);
    }
    compared += a.ok();
  }
  EXPECT_GT(compared, 10);
}

TEST(CorridorGenerator, RejectsParametersThatCannotWork) {
  CorridorParams p;
  p.max_faces = 5;
  EXPECT_THROW(CorridorGenerator{p}, std::invalid_argument);
  p = {};
  p.box_margin = Vec3(1.5, 0.35, 1.0);  // the seed's ball (0.3 + 0.1 m) would not fit
  EXPECT_THROW(CorridorGenerator{p}, std::invalid_argument);
  p = {};
  p.seed_clearance = 0.0;
  EXPECT_THROW(CorridorGenerator{p}, std::invalid_argument);
}
