#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "slopenav/planning/corridor_generator.hpp"
#include "slopenav/planning/farthest_free_cell.hpp"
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
        if (map.occupancy(idx) != Occupancy::Free && distanceToCell(p, idx, kRes) < radius - 1e-9)
          return false;
      }
  return true;
}

/// A 6 x 6 x 3 m Known Free window with one Occupied cell, the one containing p.
DenseGridMap freeWithOneOccupiedCell(const Vec3& p) {
  DenseGridMap map(Vec3i(-30, -30, 0), Vec3i(60, 60, 30), kRes);
  map.fill(Occupancy::Free);
  map.set(map.indexOf(p), Occupancy::Occupied);
  map.updateDerived(0.3, 0.3);
  return map;
}

/// Distance from p to the nearest cube of the cells centred at `centres`.
double distanceToNearestCube(const std::vector<Vec3>& centres, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& q : centres) {
    best = std::min(best, ((q - p).cwiseAbs() - Vec3::Constant(0.5 * kRes)).cwiseMax(0.0).norm());
  }
  return best;
}

/// Distance from the segment a -> b to the nearest of `points`.
double distanceToSegment(const std::vector<Vec3>& points, const Vec3& a, const Vec3& b) {
  double best = std::numeric_limits<double>::infinity();
  const Vec3 d = b - a;
  for (const Vec3& q : points) {
    const double t = d.squaredNorm() > 0.0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - q).norm());
  }
  return best;
}

/// Checks every promise of an Ok corridor; returns the number of interior samples checked.
int expectSafeCorridor(const DenseGridMap& map, const CorridorParams& params, const CorridorResult& r,
                       Rng& rng) {
  const msgs::Corridor& c = r.corridor;
  const double h = 0.5 * kRes;
  const auto extent = [h](const msgs::Halfspace& f) { return h * f.normal.cwiseAbs().sum(); };
  EXPECT_LE(static_cast<int>(c.faces.size()), params.max_faces);
  for (const auto& f : c.faces) EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
  // The seed and its clearance ball are inside.
  EXPECT_TRUE(c.contains(r.seed, params.seed_clearance - 1e-9));
  EXPECT_GE(r.seed_margin, params.seed_clearance - 1e-9);
  // Each face is shrunk, beyond its cells' extent, by the drone's radius where the seed's distance
  // to the cut face leaves room for it, else by what keeps the seed's clearance; never below the floor.
  EXPECT_GE(r.min_applied_shrink, params.min_shrink - 1e-9);
  EXPECT_LE(r.min_applied_shrink, params.drone_radius + 1e-12);
  EXPECT_EQ(r.cut_faces.size(), c.faces.size());
  double smallest = std::numeric_limits<double>::infinity();
  int reduced = 0;
  for (std::size_t i = 0; i < c.faces.size() && i < r.cut_faces.size(); ++i) {
    const msgs::Halfspace& cut = r.cut_faces[i];
    EXPECT_EQ(cut.normal, c.faces[i].normal);
    const double beyond_cells = cut.offset - c.faces[i].offset - extent(cut);
    const double room = -cut.signedDistance(r.seed) - extent(cut) - params.seed_clearance;
    EXPECT_NEAR(beyond_cells, std::min(params.drone_radius, room), 1e-9) << "face " << i;
    EXPECT_GE(beyond_cells, params.min_shrink - 1e-9) << "face " << i;
    smallest = std::min(smallest, beyond_cells);
    reduced += beyond_cells < params.drone_radius - 1e-9;
  }
  EXPECT_NEAR(r.min_applied_shrink, smallest, 1e-9);
  EXPECT_EQ(r.reduced_faces, reduced);
  // No obstacle cell of the window (not only of the local box) has its centre strictly inside the
  // un-shrunk polytope, and every one lies beyond a shrunk face by the face's own shrink beyond
  // the cells' extent, hence by at least min_applied_shrink plus its cube's extent.
  std::vector<Vec3> obstacles;
  map.collectObstacleCells(map.windowBounds(), params.obstacle_cells, obstacles);
  for (const Vec3& q : obstacles) {
    double beyond_cut = -std::numeric_limits<double>::infinity(), beyond_shrunk = beyond_cut;
    for (std::size_t i = 0; i < c.faces.size() && i < r.cut_faces.size(); ++i) {
      beyond_cut = std::max(beyond_cut, r.cut_faces[i].signedDistance(q));
      beyond_shrunk = std::max(beyond_shrunk, c.faces[i].signedDistance(q) - extent(c.faces[i]));
    }
    EXPECT_GE(beyond_cut, -1e-9) << "obstacle point inside the cut polytope: " << q.transpose();
    EXPECT_GE(beyond_shrunk, r.min_applied_shrink - 1e-9) << "obstacle point inside: " << q.transpose();
  }
  // Every vertex is inside the window shrunk by min_applied_shrink and half a cell.
  const std::vector<Vec3> corners = vertices(c);
  EXPECT_GE(corners.size(), 4u);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const mapping::Box w = map.windowBounds();
  const double window_shrink = r.min_applied_shrink + h - 1e-7;
  for (const Vec3& v : corners) {
    EXPECT_TRUE(((v - w.min()).array() >= window_shrink).all()) << v.transpose();
    EXPECT_TRUE(((w.max() - v).array() >= window_shrink).all()) << v.transpose();
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // Anywhere inside, a ball of radius min_applied_shrink touches only Known Free cells (frontiers
  // suffice).
  int checked = 0;
  for (int attempt = 0; attempt < 400 && checked < 30; ++attempt) {
    const Vec3 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
    if (!c.contains(p)) continue;
    ++checked;
    EXPECT_TRUE(ballTouchesOnlyFree(map, p, r.min_applied_shrink)) << "at " << p.transpose();
  }
  return checked;
}

struct Outcomes {
  int ok = 0, too_close = 0, other = 0, tightened = 0, rotated = 0, reduced = 0, full_by_rule = 0;
};

/// Random seeds and segments in random obstacle fields; checks each result against what the
/// seed's distance to the obstacle cells' cubes allows.
Outcomes runRandomCases(const CorridorParams& params, std::uint64_t seed, int maps, int per_map) {
  Rng rng(seed);
  CorridorGenerator generator(params);
  CorridorResult r;
  Outcomes out;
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
      const double nearest = distanceToNearestCube(obstacles, seed_point);

      generator.generate(map, segmentPath(seed_point, end), seed_point, 7, r);
      EXPECT_EQ(r.seed, seed_point);
      // Exact: a corridor exists iff no cube is within clearance + floor (up to the face budget).
      if (nearest < params.seed_clearance + params.min_shrink) {
        EXPECT_EQ(r.status, CorridorStatus::SeedTooCloseToObstacle) << nearest;
      } else {
        EXPECT_TRUE(r.ok() || r.status == CorridorStatus::FaceBudgetExceeded)
            << toString(r.status) << " " << nearest;
      }
      if (r.ok()) {
        ++out.ok;
        out.tightened += r.box_tightenings > 0;
        out.rotated += r.rotated_planes > 0;
        out.reduced += r.reduced_faces > 0;
        EXPECT_EQ(r.corridor.stamp, 7);
        EXPECT_TRUE(r.drone_inside);
        EXPECT_GT(expectSafeCorridor(map, params, r, rng), 0);
        // Honest reporting: a seed closer than clearance + radius to a cube gets a reduced face
        // that lets the drone come at least as close to that cube as the seed is, minus clearance.
        if (nearest < params.seed_clearance + params.drone_radius) {
          EXPECT_GT(r.reduced_faces, 0);
          EXPECT_LE(r.min_applied_shrink, nearest - params.seed_clearance + 1e-9);
        }
        // Where the path has room for the drone (every obstacle centre is clearance + radius +
        // a cube's half diagonal from the segment), every face gets the full shrink (the old rule).
        if (distanceToSegment(obstacles, seed_point, end) >=
                params.seed_clearance + params.drone_radius + 0.5 * kRes * std::sqrt(3.0) &&
            r.box_tightenings == 0) {
          ++out.full_by_rule;
          EXPECT_EQ(r.reduced_faces, 0);
          EXPECT_DOUBLE_EQ(r.min_applied_shrink, params.drone_radius);
        }
      } else if (r.status == CorridorStatus::SeedTooCloseToObstacle) {
        ++out.too_close;
        EXPECT_TRUE(r.corridor.faces.empty() && r.cut_faces.empty());
        EXPECT_LT(r.blocking_distance, params.seed_clearance + params.min_shrink);
        EXPECT_NEAR(r.blocking_distance, distanceToNearestCube({r.blocking_point}, seed_point), 1e-12);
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
  EXPECT_GT(out.reduced, 10);  // and seeds without room for the drone really got reduced faces
  EXPECT_GT(out.full_by_rule, 50);
}

TEST(CorridorGenerator, NoInflationSeedsAtTheDronesSizeGetACorridor) {
  // The paper's narrow-space setting: r_occ = r_unk = the drone's size. A No Inflation cell's
  // centre is then more than 0.3 m from every obstacle centre, i.e. at least 0.255 m from every
  // obstacle cube, short of the 0.4 m the full shrink needs but above the 0.2 m of clearance +
  // min_shrink. A seed elsewhere in the cell may be as close as 0.17 m to a cube: only a cell
  // diagonally (2, 2, 2) away can do that (any nearer cell would inflate the seed's cell), with
  // the seed in the 1.5 % of its cell's volume facing it, so such failures are rare and each
  // is printed. Seeds on the No Inflation path, with the path's visible end (FindFarestGrid) as
  // the segment.
  const CorridorParams params;
  CorridorGenerator generator(params);
  CorridorResult r;
  Rng rng(505);
  int cases = 0, ok = 0, reduced = 0, without_room = 0, centre_cases = 0, centre_ok = 0;
  std::vector<std::string> failures;
  for (int m = 0; m < 24; ++m) {
    DenseGridMap map = randomObstacleMap(rng, Vec3i(60, 60, 30), kRes, 40, 8, 8);
    map.updateDerived(0.3, 0.3);
    std::vector<Vec3> obstacles;
    map.collectObstacleCells(map.windowBounds(), params.obstacle_cells, obstacles);
    for (int k = 0; k < 120; ++k) {
      const Vec3 drone(rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4), rng.uniform(0.6, 2.4));
      const Vec3i cell = map.indexOf(drone);
      if (map.inflation(cell) != mapping::Inflation::None) continue;
      const Vec3 target = drone + Vec3(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5), rng.uniform(-1, 1));
      // A seed anywhere in its cell, and one at the cell's centre (a BFS escape's p_s).
      for (const Vec3& seed : {drone, map.centerOf(cell)}) {
        const Vec3 end = findFarthestFreeCell(map, seed, target).end;
        generator.generate(map, segmentPath(seed, end), seed, 0, r);
        const bool at_centre = seed == map.centerOf(cell);
        ++(at_centre ? centre_cases : cases);
        // Without room for the drone's full shrink: no corridor under the old, fixed shrink.
        const double nearest = distanceToNearestCube(obstacles, seed);
        without_room += nearest < params.seed_clearance + params.drone_radius;
        if (r.ok()) {
          ++(at_centre ? centre_ok : ok);
          reduced += r.reduced_faces > 0;
          EXPECT_GT(expectSafeCorridor(map, params, r, rng), 0);
          EXPECT_LE(r.min_applied_shrink, nearest - params.seed_clearance + 1e-9);
          continue;
        }
        // Every failure is the seed's cube distance, the only reason left, from a diagonal cell.
        EXPECT_EQ(r.status, CorridorStatus::SeedTooCloseToObstacle) << toString(r.status);
        EXPECT_LT(nearest, params.seed_clearance + params.min_shrink);
        EXPECT_EQ((map.indexOf(r.blocking_point) - cell).cwiseAbs(), Vec3i::Constant(2));
        const Vec3i offset = map.indexOf(r.blocking_point) - cell;
        const Vec3 in_cell = (seed - map.centerOf(cell)) / kRes;
        std::ostringstream why;
        why << toString(r.status) << ": cube " << r.blocking_distance << " m away, cell offset ("
            << offset.transpose() << "), seed at (" << in_cell.transpose()
            << ") cells from its cell's centre";
        failures.push_back(why.str());
      }
    }
  }
  for (const std::string& f : failures) std::printf("  no corridor: %s\n", f.c_str());
  std::printf(
      "  %d of %d seeds in No Inflation cells got a corridor, %d of %d at cell centres; %d of all these "
      "seeds had no "
      "room for the full shrink, %d corridors have reduced faces\n",
      ok, cases, centre_ok, centre_cases, without_room, reduced);
  ASSERT_GT(cases, 1500);
  EXPECT_GE(ok, 0.99 * cases);
  EXPECT_EQ(centre_ok, centre_cases);  // a cell centre is at least 0.255 m from any obstacle cube
  EXPECT_GT(without_room, cases / 2);  // the seeds the fixed shrink failed, really exercised
  EXPECT_GE(reduced, without_room - (cases - ok));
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
  EXPECT_NEAR(r.corridor.faces[0].offset, b.x() + params.box_margin.x() - shrink, 1e-12);   // +x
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

  // An obstacle cell whose cube is 0.15 m from the seed: closer than clearance + min_shrink.
  const Vec3 seed(0.15, 0.05, 1.55);
  generator.generate(map, segmentPath(seed, seed + Vec3(-1, 0, 0)), seed, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::SeedTooCloseToObstacle);
  EXPECT_NEAR((r.blocking_point - Vec3(0.35, 0.05, 1.55)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.blocking_distance, 0.15, 1e-12);
  EXPECT_TRUE(r.corridor.faces.empty());
  // 0.1 m further its cube is 0.25 m away: no room for the drone's 0.3 m, but a corridor whose
  // face towards it keeps the drone 0.15 m (0.25 minus the clearance) from the cube.
  const Vec3 roomier(0.05, 0.05, 1.55);
  generator.generate(map, segmentPath(roomier, roomier + Vec3(-1, 0, 0)), roomier, 0, r);
  ASSERT_EQ(r.status, CorridorStatus::Ok);
  EXPECT_EQ(r.reduced_faces, 1);
  EXPECT_NEAR(r.min_applied_shrink, 0.15, 1e-12);
  EXPECT_FALSE(r.corridor.contains(Vec3(0.3 - 0.15 + 1e-9, 0.05, 1.55)));
  EXPECT_TRUE(r.corridor.contains(Vec3(0.3 - 0.15 - 1e-9, 0.05, 1.55)));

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

  // No face left for a point diagonal to the seed, too close along every axis for a box face
  // (0.2 - 0.05 - 0.1 m of room < min_shrink) but 0.26 m from the seed: a plane could cut it.
  CorridorParams box_only;
  box_only.max_faces = 6;
  CorridorGenerator boxes(box_only);
  const Vec3 s(-1.55, -1.55, 1.55);
  const DenseGridMap corner = freeWithOneOccupiedCell(s + Vec3(0.2, 0.2, 0.2));
  boxes.generate(corner, segmentPath(s, s + Vec3(1, 0, 0)), s, 0, r);
  EXPECT_EQ(r.status, CorridorStatus::FaceBudgetExceeded);
  EXPECT_NEAR(r.blocking_distance, 0.15 * std::sqrt(3.0), 1e-12);
  // With one plane allowed the same point is cut, by the plane facing it from the segment (normal
  // (0, 1, 1) / sqrt(2)), which has 0.3 / sqrt(2) - 0.1 m of room at the seed.
  CorridorParams one_plane;
  one_plane.max_faces = 7;
  CorridorGenerator planes(one_plane);
  planes.generate(corner, segmentPath(s, s + Vec3(1, 0, 0)), s, 0, r);
  ASSERT_EQ(r.status, CorridorStatus::Ok);
  ASSERT_EQ(r.obstacle_planes, 1);
  EXPECT_NEAR((r.corridor.faces[6].normal - Vec3(0, 1, 1).normalized()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.min_applied_shrink, 0.3 / std::sqrt(2.0) - 0.1, 1e-12);
  EXPECT_TRUE(r.corridor.contains(s + Vec3(1, 0, 0), one_plane.seed_clearance - 1e-9));  // the whole segment
  // A point 0.4 m along each axis leaves a box face room (0.25 m): the face budget is kept, with
  // the face's shrink reduced to that room.
  const DenseGridMap far_corner = freeWithOneOccupiedCell(s + Vec3(0.4, 0.4, 0.4));
  boxes.generate(far_corner, segmentPath(s, s + Vec3(1, 0, 0)), s, 0, r);
  ASSERT_EQ(r.status, CorridorStatus::Ok);
  EXPECT_EQ(r.box_tightenings, 1);
  EXPECT_NEAR(r.min_applied_shrink, 0.25, 1e-12);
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
  p = {};
  p.min_shrink = 0.0;  // a face could touch the obstacle cells
  EXPECT_THROW(CorridorGenerator{p}, std::invalid_argument);
  p = {};
  p.min_shrink = 0.35;  // more than the full shrink
  EXPECT_THROW(CorridorGenerator{p}, std::invalid_argument);
}
