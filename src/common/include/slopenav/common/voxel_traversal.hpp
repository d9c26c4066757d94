#pragma once
// Exact traversal of the cells of a uniform grid crossed by a segment (Amanatides & Woo 1987).
//
// Cell i along an axis covers [i * resolution, (i + 1) * resolution). The traversal visits, in
// order from a to b, every cell the segment passes through, starting with a's cell and ending
// with b's. It always terminates: it makes at most |di| + |dj| + |dk| + 1 visits, whatever the
// rounding, so a degenerate or huge segment cannot loop forever.

#include <algorithm>
#include <cmath>
#include <cstdint>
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
  // The walk runs on the boundary parameters in fixed point (units of 2^-54 of the segment):
  // integer comparisons and selects compile to conditional moves, where doubles would branch on
  // every step (the step axis of a slanted ray is unpredictable), and integer sums accumulate no
  // rounding. The visits are those of the same walk in doubles except where two boundaries are
  // crossed within 2^-54 of the segment of each other (a corner), whose order is then the lowest
  // axis first.
  constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
  constexpr double kUnitsPerSegment = static_cast<double>(std::int64_t{1} << 54);
  constexpr double kLimit = 256.0;  // parameters below it fit 2^62 units, their sums too
  constexpr std::int64_t kFar = std::int64_t{1} << 62;
  // Per axis: the cells still to cross towards b's cell, the direction of the steps, the
  // parameter of the next boundary and the increment to the one after. Only axes with cells left
  // to cross are eligible (their next boundary is kNever otherwise), which keeps the walk inside
  // the segment's box despite rounding and bounds it at |di| + |dj| + |dk| steps.
  int remaining[3], step[3];
  std::int64_t next[3], increment[3];
  int steps_left = 0;
  for (int axis = 0; axis < 3; ++axis) {
    remaining[axis] = std::abs(last[axis] - cell[axis]);
    step[axis] = last[axis] > cell[axis] ? 1 : -1;
    steps_left += remaining[axis];
    next[axis] = kNever;
    increment[axis] = 0;
    // (d == 0 along an axis always has no cell left: both ends are in the same slab.)
    if (remaining[axis] == 0) continue;
    const double t_delta = (d[axis] > 0.0 ? resolution : -resolution) / d[axis];
    const double t_first = ((d[axis] > 0.0 ? cell[axis] + 1 : cell[axis]) * resolution - a[axis]) / d[axis];
    // Every parameter the axis reaches lies in [t_first, t_last], within [0, 1] up to rounding.
    // Overflowed parameters (t_last not below the limit, or not a number) walk on kFar with no
    // increment: the axis then steps after every axis with a finite boundary, and the walk
    // still ends after |di| + |dj| + |dk| steps.
    const double t_last = remaining[axis] == 1 ? t_first : t_first + (remaining[axis] - 1) * t_delta;
    if (!(t_last < kLimit)) {
      next[axis] = kFar;
      continue;
    }
    next[axis] = t_first <= 0.0 ? 0 : static_cast<std::int64_t>(t_first * kUnitsPerSegment);
    if (remaining[axis] > 1) increment[axis] = static_cast<std::int64_t>(t_delta * kUnitsPerSegment);
  }
  int visited = 1;
  if (!visit(static_cast<const Vec3i&>(cell))) return visited;
  std::int64_t tx = next[0], ty = next[1], tz = next[2];
  const std::int64_t dx = increment[0], dy = increment[1], dz = increment[2];
  int rx = remaining[0], ry = remaining[1], rz = remaining[2];
  for (; steps_left > 0; --steps_left) {
    // Step along the axis whose next boundary comes first (the lowest axis on a tie). An axis
    // with no boundary left is at kNever, above every eligible one.
    const std::int64_t first = std::min(tx, std::min(ty, tz));
    const bool take_x = tx == first;
    const bool take_y = !take_x && ty == first;
    const bool take_z = !take_x && !take_y;
    cell.x() += take_x ? step[0] : 0;
    cell.y() += take_y ? step[1] : 0;
    cell.z() += take_z ? step[2] : 0;
    rx -= take_x;
    ry -= take_y;
    rz -= take_z;
    tx = take_x ? (rx > 0 ? tx + dx : kNever) : tx;
    ty = take_y ? (ry > 0 ? ty + dy : kNever) : ty;
    tz = take_z ? (rz > 0 ? tz + dz : kNever) : tz;
    ++visited;
    if (!visit(static_cast<const Vec3i&>(cell))) break;
  }
  return visited;
}

}  // namespace slopenav
