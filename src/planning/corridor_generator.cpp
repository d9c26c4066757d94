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
  node.read("min_shrink", p.min_shrink, Range{0.0, 2.0, true, false});
  if (p.min_shrink > p.drone_radius) node.fail("min_shrink", "must not exceed drone_radius");
  node.read("box_margin", p.box_margin, Range{0.0, 10.0, true, false});
  if (p.box_margin.minCoeff() <= p.drone_radius + p.seed_clearance) {
    node.fail("box_margin",
              "every margin must exceed drone_radius + seed_clearance, or the seed's ball cannot fit "
              "in the box");
  }
  node.read("max_faces", p.max_faces, 6, 64);
  std::string cells = p.obstacle_cells == ObstacleCells::OccupiedAndFrontier ? "occupied_and_frontier"
                                                                             : "occupied_and_unknown";
  node.read("obstacle_cells", cells, {"occupied_and_frontier", "occupied_and_unknown"});
  p.obstacle_cells = cells == "occupied_and_frontier" ? ObstacleCells::OccupiedAndFrontier
                                                      : ObstacleCells::OccupiedAndUnknown;
  return p;
}

const char* toString(CorridorStatus status) {
  switch (status) {
    case CorridorStatus::NotRun:
      return "not_run";
    case CorridorStatus::Ok:
      return "ok";
    case CorridorStatus::InvalidInput:
      return "invalid_input";
    case CorridorStatus::SeedOutsideWindow:
      return "seed_outside_window";
    case CorridorStatus::SeedNotFree:
      return "seed_not_free";
    case CorridorStatus::SeedNearBoundary:
      return "seed_near_boundary";
    case CorridorStatus::SeedTooCloseToObstacle:
      return "seed_too_close_to_obstacle";
    case CorridorStatus::FaceBudgetExceeded:
      return "face_budget_exceeded";
  }
  return "unknown";
}

namespace {

/// The point of segment a -> b closest to p.
Vec3 closestOnSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double len2 = d.squaredNorm();
  return len2 > 0.0 ? Vec3(a + std::clamp((p - a).dot(d) / len2, 0.0, 1.0) * d) : a;
}

/// Closest point to p on the polyline points[begin, end).
Vec3 closestOnPolyline(const std::vector<Vec3>& points, std::size_t begin, const Vec3& p) {
  Vec3 best = points[begin];
  double best_d2 = (best - p).squaredNorm();
  for (std::size_t i = begin + 1; i < points.size(); ++i) {
    const Vec3 c = closestOnSegment(points[i - 1], points[i], p);
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

/// What a plane leaves the seed. The room of the plane n.p = n.q through obstacle point q is
/// n.(q - s) - h|n|_1 - seed_clearance: the gap between the seed's clearance ball and q's cube
/// (h|n|_1 is the cube's extent along n), which is what the face's shrink beyond the cube may use.
struct SeedRoom {
  Vec3 seed;
  double clearance;     ///< seed_clearance
  double drone_radius;  ///< the room a face should have: the full shrink
  double min_shrink;    ///< the least room a face may have
  double half_cell;     ///< h

  double extent(const Vec3& n) const { return half_cell * n.cwiseAbs().sum(); }
  /// Room of a plane with unit normal n and offset d.
  double planeRoom(const Vec3& n, double offset) const {
    return offset - n.dot(seed) - extent(n) - clearance;
  }
  double roomThrough(const Vec3& n, const Vec3& q) const { return planeRoom(n, n.dot(q)); }
  bool roomForDrone(const Vec3& n, const Vec3& q) const { return roomThrough(n, q) >= drone_radius; }
  /// The shrink of a face beyond the cells' extent: the drone's radius where there is room.
  double keptShrink(const msgs::Halfspace& face) const {
    return std::min(drone_radius, planeRoom(face.normal, face.offset));
  }

  /// The unit normal of the plane through q with the most room: from the seed towards the
  /// nearest point of q's cube. With w = max(|q - s| - h, 0) per axis, n = sign(q - s) w / |w|
  /// gives n.(q - s) - h|n|_1 = |w|, the seed's distance to the cube, the most any unit n gives.
  /// Zero when the seed is on or inside the cube.
  Vec3 roomiestNormal(const Vec3& q) const {
    const Vec3 v = q - seed;
    const Vec3 w = (v.cwiseAbs().array() - half_cell).max(0.0).matrix().cwiseProduct(v.cwiseSign());
    const double norm = w.norm();
    return norm > 0.0 ? Vec3(w / norm) : Vec3::Zero();
  }
  /// Distance from the seed to q's cube: the roomiest plane's room plus the clearance.
  double distanceToCube(const Vec3& q) const {
    return ((q - seed).cwiseAbs().array() - half_cell).max(0.0).matrix().norm();
  }
  bool admissible(const Vec3& q) const { return distanceToCube(q) - clearance >= min_shrink; }
};

/// The unit normal blended from `from` towards `to` just enough (20 bisection steps) that the
/// plane through q leaves `wanted` room; `to` must leave it (the invariant at hi).
Vec3 turnUntilRoom(const SeedRoom& room, const Vec3& from, const Vec3& to, const Vec3& q, double wanted) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (room.roomThrough(((1.0 - mid) * from + mid * to).normalized(), q) >= wanted) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return ((1.0 - hi) * from + hi * to).normalized();
}

/// The plane through obstacle point q for the cut, or nullopt when the seed is too close to q's
/// cube for any plane (room below min_shrink even for the roomiest plane, whose normal points
/// from the seed towards the nearest point of q's cube).
///   - The ellipsoid's tangent plane when it has room for the drone.
///   - Otherwise (`rotated`) the plane normal to q - c, c the segment's point nearest to q. It
///     keeps the whole segment at least |q - c| from the plane (parallel to the segment when c is
///     inside it), so the path ahead stays in the corridor; its face gets the full shrink when
///     the seed's room allows, else a reduced one. A plane with room for the drone that exists
///     only by tilting against the path (when the path passes q closer than the seed does) is
///     not taken: its shrunk face would cut the path a few decimetres ahead and stop the drone
///     short of a passage its No Inflation path legitimately takes.
///   - When the room of that plane is below min_shrink, it is turned towards the roomiest plane
///     just enough (20 bisection steps on the blend, deterministic) to have min_shrink.
std::optional<msgs::Halfspace> separatingPlane(const Ellipsoid& ellipsoid, const SeedRoom& room,
                                               const Vec3& end, const Vec3& q, bool& rotated) {
  rotated = false;
  const auto through = [&q](const Vec3& n) { return msgs::Halfspace{n, n.dot(q)}; };
  const Vec3 tangent = ellipsoid.outwardNormal(q);
  if (allFinite(tangent) && room.roomForDrone(tangent, q)) return through(tangent);
  if (!room.admissible(q)) return std::nullopt;
  rotated = true;
  const Vec3 roomiest = room.roomiestNormal(q);
  const Vec3 from_path = q - closestOnSegment(room.seed, end, q);
  if (!(from_path.norm() > 0.0)) return through(roomiest);  // q on the segment itself
  const Vec3 along = from_path.normalized();
  if (room.roomThrough(along, q) >= room.min_shrink) return through(along);
  return through(turnUntilRoom(room, along, roomiest, q, room.min_shrink));
}

/// One face of the axis-aligned local box.
struct BoxFace {
  int axis;
  bool upper;  ///< the face at the box's maximum along `axis`
};

/// The box face to move onto q when no plane may be added: among the faces whose room (along
/// their axis) is at least min_shrink, one with room for the drone if any, then the one that
/// leaves the segment the most room. nullopt when none can take q.
std::optional<BoxFace> boxFaceFor(const Vec3& q, const SeedRoom& room, const Vec3& end) {
  std::optional<BoxFace> best;
  bool best_full = false;
  double best_segment_room = -std::numeric_limits<double>::infinity();
  const Vec3& seed = room.seed;
  for (int axis = 0; axis < 3; ++axis) {
    for (const bool upper : {true, false}) {
      const double face_room =
          (upper ? q[axis] - seed[axis] : seed[axis] - q[axis]) - room.half_cell - room.clearance;
      if (face_room < room.min_shrink) continue;
      const bool full = face_room >= room.drone_radius;
      const double segment_room =
          upper ? q[axis] - std::max(seed[axis], end[axis]) : std::min(seed[axis], end[axis]) - q[axis];
      if (full > best_full || (full == best_full && segment_room > best_segment_room)) {
        best_full = full;
        best_segment_room = segment_room;
        best = BoxFace{axis, upper};
      }
    }
  }
  return best;
}

}  // namespace

CorridorGenerator::CorridorGenerator(const CorridorParams& params) : params_(params) {
  // The same rules as fromYaml, for parameters set in code.
  if (!(params.drone_radius > 0.0) || !(params.seed_clearance > 0.0) || !(params.min_shrink > 0.0) ||
      !(params.min_shrink <= params.drone_radius) || params.max_faces < 6 ||
      !(params.box_margin.minCoeff() > params.drone_radius + params.seed_clearance)) {
    throw std::invalid_argument(
        "corridor parameters: need drone_radius > 0, seed_clearance > 0, 0 < min_shrink <= drone_radius, "
        "max_faces >= 6 and every box_margin > drone_radius + seed_clearance");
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
  result.cut_faces.clear();
  result.obstacle_points = result.obstacle_planes = result.rotated_planes = result.reduced_faces = 0;
  result.box_tightenings = 0;
  result.seed_margin = result.min_applied_shrink = 0.0;
  result.drone_inside = false;
  result.blocking_point = Vec3::Zero();
  result.blocking_distance = 0.0;
  const auto fail = [&result](CorridorStatus status) {
    result.status = status;
    result.corridor.faces.clear();
    result.cut_faces.clear();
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

  // 2. Local box, within the window, its faces with at least min_shrink of room.
  const SeedRoom room{seed, params_.seed_clearance, params_.drone_radius, params_.min_shrink,
                      0.5 * map.resolution()};
  const mapping::Box window = map.windowBounds();
  Vec3 lo = (seed.cwiseMin(end) - params_.box_margin).cwiseMax(window.min());
  Vec3 hi = (seed.cwiseMax(end) + params_.box_margin).cwiseMin(window.max());
  const double axis_gap = room.clearance + room.min_shrink + room.half_cell;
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
    const auto nearest =
        std::min_element(candidates_.begin(), candidates_.end(),
                         [](const Candidate& x, const Candidate& y) { return x.metric < y.metric; });
    const Vec3 q = nearest->point;
    if (faces.size() - 6 < max_planes) {
      bool rotated = false;
      const auto plane = separatingPlane(result.ellipsoid, room, end, q, rotated);
      if (!plane) {
        result.blocking_point = q;
        result.blocking_distance = room.distanceToCube(q);
        return fail(CorridorStatus::SeedTooCloseToObstacle);
      }
      faces.push_back(*plane);
      result.rotated_planes += rotated ? 1 : 0;
      std::erase_if(candidates_,
                    [&](const Candidate& c) { return plane->normal.dot(c.point) >= plane->offset; });
      continue;
    }
    // Face budget reached: move a box face onto q.
    const std::optional<BoxFace> face = boxFaceFor(q, room, end);
    if (!face) {
      // Name the root cause: a remaining point that no plane could cut either (nothing can
      // exclude it, so it is still here) means no corridor exists at any face budget.
      const auto too_close = std::find_if(candidates_.begin(), candidates_.end(),
                                          [&](const Candidate& c) { return !room.admissible(c.point); });
      const bool budget_only = too_close == candidates_.end();
      result.blocking_point = budget_only ? q : too_close->point;
      result.blocking_distance = room.distanceToCube(result.blocking_point);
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

  // 6. Shrink by the cells' extent and the drone's radius where the seed leaves room for it.
  result.cut_faces.assign(faces.begin(), faces.end());
  result.seed_margin = result.min_applied_shrink = std::numeric_limits<double>::infinity();
  for (auto& face : faces) {
    const double kept = room.keptShrink(face);
    face.offset -= room.extent(face.normal) + kept;
    result.min_applied_shrink = std::min(result.min_applied_shrink, kept);
    result.reduced_faces += kept < params_.drone_radius ? 1 : 0;
    result.seed_margin = std::min(result.seed_margin, -face.signedDistance(seed));
  }
  result.drone_inside = result.corridor.contains(drone_position);
  result.status = CorridorStatus::Ok;
}

}  // namespace slopenav::planning
