#pragma once
// Exact traversal of the cells of a uniform grid crossed by a segment (Amanatides & Woo 1987).
//
// Cell i along an axis covers [i * resolution, (i + 1) * resolution). The traversal visits, in
// order from a to b, every cell the segment passes through, starting with a's cell and ending
// with b's. It always terminates: it makes at most |di| + |dj| + |dk| + 1 visits, whatever the
// rounding, so a degenerate or huge segment cannot loop forever.

#include <cmath>
#include <cstdlib>
#include <limits>

#include "slopenav/common/types.hpp"

namespace slopenav {

/// Index of the cell containing p.
inline Vec3i cellIndexOf(const Vec3& p, double resolution) {
  return {static_cast<int>(std::floor(p.x() / resolution)), static_cast<int>(std::floor(p.y() / resolution)),
          static_cast<int>(std::floor(p.z() / resolution))};
}

/// Centre of a cell.
inline Vec3 cellCenterOf(const Vec3i& idx, double resolution) {
  return (idx.cast<double>() + Vec3::Constant(0.5)) * resolution;
}

/// Calls visit(cell) for each crossed cell; visit returns false to stop early. Returns the
/// number of cells visited. Both ends must be finite.
template <typename Visitor>
int traverseSegment(const Vec3& a, const Vec3& b, double resolution, Visitor&& visit) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  Vec3i cell = cellIndexOf(a, resolution);
  const Vec3i last = cellIndexOf(b, resolution);
  const Vec3 d = b - a;
  // Per axis: the cells still to cross towards b's cell, the direction of the steps, and the
  // ray parameter of the next boundary. Only axes with cells left to cross are eligible (their
  // t_max is kNever otherwise), which keeps the walk inside the segment's box despite rounding
  // and bounds it at |di| + |dj| + |dk| steps.
  int remaining[3], step[3];
  double t_max[3], t_delta[3];
  int steps_left = 0;
  for (int axis = 0; axis < 3; ++axis) {
    remaining[axis] = std::abs(last[axis] - cell[axis]);
    step[axis] = last[axis] > cell[axis] ? 1 : -1;
    steps_left += remaining[axis];
    if (remaining[axis] == 0) {
      // (d == 0 along an axis always lands here: both ends are in the same slab.)
      t_delta[axis] = kNever;
      t_max[axis] = kNever;
    } else if (d[axis] > 0.0) {
      t_delta[axis] = resolution / d[axis];
      t_max[axis] = ((cell[axis] + 1) * resolution - a[axis]) / d[axis];
    } else {
      t_delta[axis] = -resolution / d[axis];
      t_max[axis] = (cell[axis] * resolution - a[axis]) / d[axis];
    }
  }
  int visited = 1;
  if (!visit(static_cast<const Vec3i&>(cell))) return visited;
  for (; steps_left > 0; --steps_left) {
    // Step along the axis whose next boundary comes first (the lowest axis on a tie); when no
    // eligible boundary is finite (overflowed parameters), along the last eligible axis.
    int axis = t_max[0] <= t_max[1] && t_max[0] <= t_max[2] ? 0 : (t_max[1] <= t_max[2] ? 1 : 2);
    if (t_max[axis] == kNever) axis = remaining[2] > 0 ? 2 : (remaining[1] > 0 ? 1 : 0);
    cell[axis] += step[axis];
    t_max[axis] = --remaining[axis] > 0 ? t_max[axis] + t_delta[axis] : kNever;
    ++visited;
    if (!visit(static_cast<const Vec3i&>(cell))) break;
  }
  return visited;
}

}  // namespace slopenav
