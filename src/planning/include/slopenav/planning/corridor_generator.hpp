#pragma once
// The safe flight corridor: one convex polyhedron around the No Inflation reference path, by the
// ellipsoid decomposition of Liu et al. 2017, intersected with the map window and shrunk by the
// drone's size where there is room (the paper's Sec. "SFC generation").
//
// 1. Seed s = the point of P_no_inf closest to the drone; segment s -> end of P_no_inf.
// 2. Local box = the segment's bounding box grown by `box_margin`, intersected with the map
//    window. Obstacle points = centres of the Occupied and Frontier cells (or every Unknown
//    cell, for comparison) inside that same box, so no obstacle inside the polyhedron is ever
//    left out. The box's 6 faces close the polyhedron.
// 3. Ellipsoid of the segment (segment_ellipsoid.hpp).
// 4. Repeatedly: the remaining point q closest in the ellipsoid metric gives a plane through q;
//    every point on or beyond it is dropped. The "room" of a plane n.p = n.q is
//    n.(q - s) - h*|n|_1 - seed_clearance (h = half a cell, h*|n|_1 the extent of q's cube along
//    n): what is left between the seed's clearance ball and q's cube. The plane is the
//    ellipsoid's tangent plane through q when its room is at least drone_radius; otherwise the
//    plane normal to q - c, c the segment's point nearest to q, which keeps the whole segment
//    (the path ahead) at least |q - c| from the plane; if that plane's room is below
//    `min_shrink`, it is turned (bisection on the blend, deterministic) towards the roomiest
//    plane, normal to the direction from the seed to the nearest point of q's cube, whose room
//    is that distance minus the clearance. A point whose cube is within seed_clearance +
//    min_shrink of the seed admits no plane: the seed is too close (a failure).
// 5. At most max_faces faces: once max_faces - 6 planes exist, each further point is excluded by
//    moving one box face inwards onto it (preferring a face with room for the drone, then the one
//    that leaves the segment most room; never one with less room than min_shrink). The planes
//    kept are those of the points nearest the path in the ellipsoid metric; no obstacle point is
//    ever let inside.
// 6. Shrink: every face moves inwards by h*|n|_1 + min(drone_radius, room): by the drone's size
//    beyond the cells' cubes where the seed leaves room for it, otherwise by what keeps the seed
//    seed_clearance inside (never less than min_shrink beyond the cubes).
//
// The guarantee: the seed keeps seed_clearance to every face; the centre of a drone anywhere in
// the corridor keeps min_applied_shrink (>= min_shrink; = drone_radius when every face had room)
// from every obstacle cell's whole cube, and each face keeps it its own shrink beyond the cells'
// extent from the cubes beyond it: the drone's radius wherever the seed's distance to the face
// allows, else the seed's distance to the face less the cells' extent and seed_clearance.
//
// Why frontiers suffice: the seed is Known Free, and any cell the shrunk corridor (grown by
// min_applied_shrink) touches is reached from the seed by a straight walk; the first non-free
// cell on that walk borders a free cell, so it is Occupied or a frontier and was cut away. Hence
// a ball of radius min_applied_shrink anywhere in the corridor touches only Known Free cells.
// (With no obstacle points at all the corridor is the shrunk box, which is then entirely Known
// Free: not a failure.)

#include <cstdint>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"
#include "slopenav/msgs/corridor.hpp"
#include "slopenav/msgs/reference_path.hpp"
#include "slopenav/planning/segment_ellipsoid.hpp"

namespace slopenav::planning {

struct CorridorParams {
  double drone_radius = 0.3;    ///< m, the quadrotor's half diagonal over the propellers
  double seed_clearance = 0.1;  ///< m, ball around the seed kept inside the shrunk corridor
  /// m, the least a face is shrunk beyond the cells' extent where the seed is closer to an
  /// obstacle than drone_radius + seed_clearance; a face that cannot keep it is a failure.
  double min_shrink = 0.1;
  /// m, growth of the segment's bounding box on each side (x, y, z world).
  Vec3 box_margin{1.5, 1.5, 1.0};
  int max_faces = 20;  ///< faces of the corridor including the 6 box faces
  mapping::ObstacleCells obstacle_cells = mapping::ObstacleCells::OccupiedAndFrontier;

  /// Reads the `corridor` section of planner.yaml.
  static CorridorParams fromYaml(const ConfigNode& node);
};

enum class CorridorStatus : std::uint8_t {
  NotRun,
  Ok,
  InvalidInput,            ///< no P_no_inf, or a non-finite point or drone position
  SeedOutsideWindow,       ///< the seed is outside the map window
  SeedNotFree,             ///< the seed's cell is not Known Free in the probability map
  SeedNearBoundary,        ///< the seed's ball does not fit inside the local box / map window
  SeedTooCloseToObstacle,  ///< an obstacle cell's cube is within seed_clearance + min_shrink of the seed
  FaceBudgetExceeded,      ///< a point could be excluded neither by a plane nor by a box face
};
const char* toString(CorridorStatus status);

struct CorridorResult {
  CorridorStatus status = CorridorStatus::NotRun;
  msgs::Corridor corridor;  ///< faces empty unless Ok: 6 box faces first, then the obstacle planes
  /// The same faces before the shrink: no obstacle point is strictly inside them.
  std::vector<msgs::Halfspace> cut_faces;
  Vec3 seed = Vec3::Zero();
  Vec3 segment_end = Vec3::Zero();
  Ellipsoid ellipsoid;
  int obstacle_points = 0;   ///< points collected in the local box
  int obstacle_planes = 0;   ///< faces from obstacle points
  int rotated_planes = 0;    ///< planes other than the tangent (it had no room for the drone)
  int reduced_faces = 0;     ///< faces shrunk by less than drone_radius (the seed had no room)
  int box_tightenings = 0;   ///< points excluded by moving a box face (face budget reached)
  double seed_margin = 0.0;  ///< m, distance from the seed to the nearest shrunk face
  /// m, the smallest shrink of a face beyond the cells' extent h*|n|_1: how close the corridor
  /// lets the drone's centre come to an obstacle cell's cube. drone_radius when no face was reduced.
  double min_applied_shrink = 0.0;
  bool drone_inside = false;  ///< the drone's position is inside the shrunk corridor
  /// For SeedTooCloseToObstacle and FaceBudgetExceeded: the offending obstacle point (a cell
  /// centre) and the distance from the seed to that cell's cube.
  Vec3 blocking_point = Vec3::Zero();
  double blocking_distance = 0.0;

  bool ok() const { return status == CorridorStatus::Ok; }
};

class CorridorGenerator {
 public:
  explicit CorridorGenerator(const CorridorParams& params = {});

  const CorridorParams& params() const { return params_; }

  /// Builds the corridor around the P_no_inf part of `path` for a drone at `drone_position`.
  /// `result` is overwritten; its buffers and the generator's scratch are reused across calls.
  void generate(const mapping::MapQuery& map, const msgs::ReferencePath& path, const Vec3& drone_position,
                TimeNs stamp, CorridorResult& result);

  /// The same with the obstacle cells chosen per call (e.g. to compare frontiers with all Unknown).
  void generate(const mapping::MapQuery& map, const msgs::ReferencePath& path, const Vec3& drone_position,
                TimeNs stamp, mapping::ObstacleCells which, CorridorResult& result);

 private:
  struct Candidate {
    Vec3 point;
    double metric;
  };

  CorridorParams params_;
  std::vector<Vec3> points_;
  std::vector<Candidate> candidates_;
};

}  // namespace slopenav::planning
