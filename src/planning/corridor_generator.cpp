#include "slopenav/planning/corridor_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace slopenav::planning {

using mapping::ObstacleCells;
using mapping::Occupancy;

CorridorParams CorridorParams::fromYaml(const ConfigNode& node) {
  CorridorParams p;
  node.read("drone_radius", p.drone_radius, Range{0.0, 2.0, true, false});
  node.read("seed_clearance", p.seed_clearance, Range{0.0, 1.0, true, false});
  node.read("box_margin", p.box_margin, Range{0.0, 10.0, true, false});
  if (p.box_margin.minCoeff() <= p.drone_radius + p.seed_clearance) {
    node.fail("box_margin", "every margin must exceed drone_radius + seed_clearance, or the seed's ball cannot fit "
                            "in the box");
  }
  node.read("max_faces", p.max_faces, 6, 64);
  std::string cells = p.obstacle_cells == ObstacleCells::OccupiedAndFrontier ? "occupied_and_frontier"
                                                                             : "occupied_and_unknown";
  node.read("obstacle_cells", cells, {"occupied_and_frontier", "occupied_and_unknown"});
  p.obstacle_cells =
      cells == "occupied_and_frontier" ? ObstacleCells::OccupiedAndFrontier : ObstacleCells::OccupiedAndUnknown;
  return p;
}

const char* toString(CorridorStatus status) {
  switch (status) {
    case CorridorStatus::NotRun: return "not_run";
    case CorridorStatus::Ok: return "ok";
    case CorridorStatus::InvalidInput: return "invalid_input";
    case CorridorStatus::SeedOutsideWindow: return "seed_outside_window";
    case CorridorStatus::SeedNotFree: return "seed_not_free";
    case CorridorStatus::SeedNearBoundary: return "seed_near_boundary";
    case CorridorStatus::SeedTooCloseToObstacle: return "seed_too_close_to_obstacle";
    case CorridorStatus::FaceBudgetExceeded: return "face_budget_exceeded";
  }
  return "unknown";
}

namespace {

/// Closest point to p on the polyline points[begin, end).
Vec3 closestOnPolyline(const std::vector<Vec3>& points, std::size_t begin, const Vec3& p) {
  Vec3 best = points[begin];
  double best_d2 = (best - p).squaredNorm();
  for (std::size_t i = begin + 1; i < points.size(); ++i) {
    const Vec3 a = points[i - 1], d = points[i] - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Vec3 c = a + t * d;
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

/// The ball the seed keeps on the inner side of a plane with unit normal n, before the shrink:
/// the clearance, the drone's radius and the extent of a cell's cube along n.
struct SeedBall {
  Vec3 seed;
  double radius;     ///< seed_clearance + drone_radius
  double half_cell;  ///< h

  double requiredGap(const Vec3& n) const { return radius + half_cell * n.cwiseAbs().sum(); }
  bool separates(const Vec3& n, const Vec3& q) const { return n.dot(q - seed) >= requiredGap(n); }
};

/// The plane through obstacle point q for the cut: the ellipsoid's tangent plane when it keeps
/// the seed's ball inside, else that plane turned towards the normal q - s just enough (20
/// bisection steps on the blend). nullopt when even the normal q - s cannot.
std::optional<msgs::Halfspace> separatingPlane(const Ellipsoid& ellipsoid, const SeedBall& ball, const Vec3& q,
                                               bool& rotated) {
  rotated = false;
  const Vec3 tangent = ellipsoid.outwardNormal(q);
  if (allFinite(tangent) && ball.separates(tangent, q)) return msgs::Halfspace{tangent, tangent.dot(q)};
  const Vec3 towards = (q - ball.seed).normalized();
  if (!allFinite(towards) || !ball.separates(towards, q)) return std::nullopt;
  rotated = true;
  if (!allFinite(tangent)) return msgs::Halfspace{towards, towards.dot(q)};
  double lo = 0.0, hi = 1.0;  // invariant: the blend at hi separates
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (ball.separates(((1.0 - mid) * tangent + mid * towards).normalized(), q)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  const Vec3 n = ((1.0 - hi) * tangent + hi * towards).normalized();
  return msgs::Halfspace{n, n.dot(q)};
}

/// One face of the axis-aligned local box.
struct BoxFace {
  int axis;
  bool upper;  ///< the face at the box's maximum along `axis`
};

/// The box face to move onto q when no plane may be added: among the faces that can take q
/// without entering the seed's ball (`axis_gap` along the axis), the one that leaves the segment
/// the most room. nullopt when none can.
std::optional<BoxFace> boxFaceFor(const Vec3& q, const Vec3& seed, const Vec3& end, double axis_gap) {
  std::optional<BoxFace> best;
  double best_room = -std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    for (const bool upper : {true, false}) {
      const double gap = upper ? q[axis] - seed[axis] : seed[axis] - q[axis];
      if (gap < axis_gap) continue;
      const double room = upper ? q[axis] - std::max(seed[axis], end[axis]) : std::min(seed[axis], end[axis]) - q[axis];
      if (room > best_room) {
        best_room = room;
        best = BoxFace{axis, upper};
      }
    }
  }
  return best;
}

}  // namespace

CorridorGenerator::CorridorGenerator(const CorridorParams& params) : params_(params) {
  // The same rules as fromYaml, for parameters set in code.
  if (!(params.drone_radius > 0.0) || !(params.seed_clearance > 0.0) || params.max_faces < 6 ||
      !(params.box_margin.minCoeff() > params.drone_radius + params.seed_clearance)) {
    throw std::invalid_argument(
        "corridor parameters: need drone_radius > 0, seed_clearance > 0, max_faces >= 6 and every box_margin > "
        "drone_radius + seed_clearance");
  }
}

void CorridorGenerator::generate(const mapping::MapQuery& map, const msgs::ReferencePath& path,
                                 const Vec3& drone_position, TimeNs stamp, CorridorResult& result) {
  generate(map, path, drone_position, stamp, params_.obstacle_cells, result);
}

void CorridorGenerator::generate(const mapping::MapQuery& map, const msgs::ReferencePath& path,
                                 const Vec3& drone_position, TimeNs stamp, ObstacleCells which,
                                 CorridorResult& result) {
  result.status = CorridorStatus::NotRun;
  result.corridor.stamp = stamp;
  result.corridor.faces.clear();
  result.obstacle_points = result.obstacle_planes = result.rotated_planes = result.box_tightenings = 0;
  result.seed_margin = 0.0;
  result.drone_inside = false;
  result.blocking_point = Vec3::Zero();
  result.blocking_distance = 0.0;
  const auto fail = [&result](CorridorStatus status) {
    result.status = status;
    result.corridor.faces.clear();
  };

  const std::size_t begin = path.no_inflation_begin;
  bool finite = begin < path.points.size() && allFinite(drone_position);
  for (std::size_t i = begin; finite && i < path.points.size(); ++i) finite = allFinite(path.points[i]);
  if (!finite) return fail(CorridorStatus::InvalidInput);

  // 1. Seed and segment.
  const Vec3 seed = closestOnPolyline(path.points, begin, drone_position);
  const Vec3 end = path.points.back();
  result.seed = result.corridor.seed = seed;
  result.segment_end = end;
  const Vec3i seed_cell = map.indexOf(seed);
  if (!map.inWindow(seed_cell)) return fail(CorridorStatus::SeedOutsideWindow);
  if (map.occupancy(seed_cell) != Occupancy::Free) return fail(CorridorStatus::SeedNotFree);

  // 2. Local box, within the window, with room for the seed's ball.
  const SeedBall ball{seed, params_.seed_clearance + params_.drone_radius, 0.5 * map.resolution()};
  const mapping::Box window = map.windowBounds();
  Vec3 lo = (seed.cwiseMin(end) - params_.box_margin).cwiseMax(window.min());
  Vec3 hi = (seed.cwiseMax(end) + params_.box_margin).cwiseMin(window.max());
  const double axis_gap = ball.radius + ball.half_cell;
  if ((seed - lo).minCoeff() < axis_gap || (hi - seed).minCoeff() < axis_gap) {
    return fail(CorridorStatus::SeedNearBoundary);
  }
  points_.clear();
  map.collectObstacleCells(mapping::Box(lo, hi), which, points_);
  result.obstacle_points = static_cast<int>(points_.size());

  // 3. Ellipsoid; candidates are the points strictly inside the box (the others are cut by it).
  result.ellipsoid = fitSegmentEllipsoid(seed, end, points_);
  candidates_.clear();
  for (const Vec3& p : points_) {
    if ((p - lo).minCoeff() > 0.0 && (hi - p).minCoeff() > 0.0) {
      candidates_.push_back({p, result.ellipsoid.metric(p)});
    }
  }

  // 4-5. Cut, nearest point first in the ellipsoid metric.
  auto& faces = result.corridor.faces;
  faces.resize(6);  // the box faces, filled once the box is final
  const std::size_t max_planes = static_cast<std::size_t>(params_.max_faces) - 6;
  while (!candidates_.empty()) {
    const auto nearest = std::min_element(candidates_.begin(), candidates_.end(),
                                          [](const Candidate& x, const Candidate& y) { return x.metric < y.metric; });
    const Vec3 q = nearest->point;
    if (faces.size() - 6 < max_planes) {
      bool rotated = false;
      const auto plane = separatingPlane(result.ellipsoid, ball, q, rotated);
      if (!plane) {
        result.blocking_point = q;
        result.blocking_distance = (q - seed).norm();
        return fail(CorridorStatus::SeedTooCloseToObstacle);
      }
      faces.push_back(*plane);
      result.rotated_planes += rotated ? 1 : 0;
      std::erase_if(candidates_, [&](const Candidate& c) { return plane->normal.dot(c.point) >= plane->offset; });
      continue;
    }
    // Face budget reached: move a box face onto q.
    const std::optional<BoxFace> face = boxFaceFor(q, seed, end, axis_gap);
    if (!face) {
      // Name the root cause: a remaining point that no plane could cut either (nothing can
      // exclude it, so it is still here) means no corridor exists at any face budget.
      const auto too_close = std::find_if(candidates_.begin(), candidates_.end(), [&](const Candidate& c) {
        return !ball.separates((c.point - seed).normalized(), c.point);
      });
      const bool budget_only = too_close == candidates_.end();
      result.blocking_point = budget_only ? q : too_close->point;
      result.blocking_distance = (result.blocking_point - seed).norm();
      return fail(budget_only ? CorridorStatus::FaceBudgetExceeded : CorridorStatus::SeedTooCloseToObstacle);
    }
    ++result.box_tightenings;
    const int axis = face->axis;
    if (face->upper) {
      hi[axis] = q[axis];
      std::erase_if(candidates_, [&](const Candidate& c) { return c.point[axis] >= hi[axis]; });
    } else {
      lo[axis] = q[axis];
      std::erase_if(candidates_, [&](const Candidate& c) { return c.point[axis] <= lo[axis]; });
    }
  }
  result.obstacle_planes = static_cast<int>(faces.size()) - 6;
  for (int axis = 0; axis < 3; ++axis) {
    faces[2 * axis] = {Vec3::Unit(axis), hi[axis]};
    faces[2 * axis + 1] = {-Vec3::Unit(axis), -lo[axis]};
  }

  // 6. Shrink by the drone and the cells' extent.
  result.seed_margin = std::numeric_limits<double>::infinity();
  for (auto& face : faces) {
    face.offset -= params_.drone_radius + ball.half_cell * face.normal.cwiseAbs().sum();
    result.seed_margin = std::min(result.seed_margin, -face.signedDistance(seed));
  }
  result.drone_inside = result.corridor.contains(drone_position);
  result.status = CorridorStatus::Ok;
}

}  // namespace slopenav::planning
