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
  Vec3i cell = cellIndexOf(a, resolution);
  const Vec3i last = cellIndexOf(b, resolution);
  const Vec3 d = b - a;
  int step[3];
  double t_max[3], t_delta[3];
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] > 0.0) {
      step[axis] = 1;
      t_delta[axis] = resolution / d[axis];
      t_max[axis] = ((cell[axis] + 1) * resolution - a[axis]) / d[axis];
    } else if (d[axis] < 0.0) {
      step[axis] = -1;
      t_delta[axis] = -resolution / d[axis];
      t_max[axis] = (cell[axis] * resolution - a[axis]) / d[axis];
    } else {
      step[axis] = 0;
      t_delta[axis] = std::numeric_limits<double>::infinity();
      t_max[axis] = std::numeric_limits<double>::infinity();
    }
  }
  const int budget = std::abs(last.x() - cell.x()) + std::abs(last.y() - cell.y()) + std::abs(last.z() - cell.z()) + 1;
  int visited = 0;
  while (visited < budget) {
    ++visited;
    if (!visit(static_cast<const Vec3i&>(cell))) break;
    if (cell == last) break;
    // Step along the axis whose next boundary comes first; only axes that still have cells to
    // cross are eligible, which keeps the walk inside the segment's box despite rounding.
    int axis = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (cell[k] != last[k] && t_max[k] < best) {
        best = t_max[k];
        axis = k;
      }
    }
    if (axis < 0) {
      for (int k = 0; k < 3; ++k) {
        if (cell[k] != last[k]) axis = k;
      }
    }
    cell[axis] += step[axis] != 0 ? step[axis] : (last[axis] > cell[axis] ? 1 : -1);
    t_max[axis] += t_delta[axis];
  }
  return visited;
}

}  // namespace slopenav
