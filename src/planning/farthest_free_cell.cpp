#include "slopenav/planning/farthest_free_cell.hpp"

#include <algorithm>
#include <cmath>

#include "slopenav/common/voxel_traversal.hpp"

namespace slopenav::planning {

using mapping::Inflation;

namespace {

/// Midpoint of the part of segment a -> a + d inside cell `idx` (slab method).
Vec3 chordMidpoint(const Vec3& a, const Vec3& d, const Vec3i& idx, double res) {
  double t_in = 0.0, t_out = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) continue;  // the walk never leaves the cell along this axis
    const double lo = idx[axis] * res, hi = (idx[axis] + 1) * res;
    double t0 = (lo - a[axis]) / d[axis], t1 = (hi - a[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  return a + d * (0.5 * (t_in + t_out));
}

}  // namespace

FarthestFreeCell findFarthestFreeCell(const mapping::MapQuery& map, const Vec3& start, const Vec3& target) {
  FarthestFreeCell out;
  const double res = map.resolution();
  out.cell = map.indexOf(start);
  out.end = start;
  // The last two free cells walked: if the farthest one's chord midpoint rounds into a
  // neighbour (a segment grazing a corner), the one before it is used.
  Vec3i last_free = out.cell, previous_free = out.cell;
  int free_cells = 0;
  bool blocked = false;
  out.cells_walked = traverseSegment(start, target, res, [&](const Vec3i& cell) {
    if (map.inflation(cell) != Inflation::None) {
      blocked = true;
      return false;
    }
    previous_free = last_free;
    last_free = cell;
    ++free_cells;
    return true;
  });
  if (!blocked) {
    out.reached_target = true;
    out.cell = last_free;
    out.end = target;
    return out;
  }
  if (free_cells == 0) {
    out.start_inflated = true;
    return out;
  }
  const Vec3 d = target - start;
  for (const Vec3i& candidate : {last_free, previous_free}) {
    const Vec3 mid = chordMidpoint(start, d, candidate, res);
    if (map.indexOf(mid) == candidate) {
      out.cell = candidate;
      out.end = mid;
      return out;
    }
  }
  out.cell = map.indexOf(start);  // both chords degenerate: nothing beyond the start is certain
  return out;
}

}  // namespace slopenav::planning
