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
  // The walk itself runs on the boundary parameters in fixed point (units of 2^-54 of the
  // segment; every parameter of a crossed boundary is in [0, 1]): integer comparisons and
  // selects compile to conditional moves, where doubles would branch on every step (the step
  // axis of a slanted ray is unpredictable), and integer sums accumulate no rounding. The visits
  // are those of the same walk in doubles except where two boundaries are crossed within
  // 2^-54 of the segment of each other (a corner), whose order is then the lowest axis first.
  constexpr std::int64_t kNeverI = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t kFar = std::int64_t{1} << 62;  // parameters >= 256: never reached in practice
  constexpr double kUnitsPerSegment = static_cast<double>(std::int64_t{1} << 54);
  auto fixed = [&](double t) -> std::int64_t {
    if (t == kNever) return kNeverI;
    return t <= 0.0 ? 0 : (t < 256.0 ? static_cast<std::int64_t>(t * kUnitsPerSegment) : kFar);
  };
  std::int64_t tx = fixed(t_max[0]), ty = fixed(t_max[1]), tz = fixed(t_max[2]);
  // An increment is only added while the axis has boundaries left, which needs |d| >= one cell
  // and so a t_delta <= 1; kFar keeps even a pathological sum below the int64 limit.
  const std::int64_t dx = std::min(fixed(t_delta[0]), kFar), dy = std::min(fixed(t_delta[1]), kFar),
                     dz = std::min(fixed(t_delta[2]), kFar);
  int rx = remaining[0], ry = remaining[1], rz = remaining[2];
  for (; steps_left > 0; --steps_left) {
    // Step along the axis whose next boundary comes first (the lowest axis on a tie); when no
    // eligible boundary is left (overflowed parameters), along the last eligible axis.
    const std::int64_t first = std::min(tx, std::min(ty, tz));
    if (first == kNeverI) [[unlikely]] {
      // Every parameter stays kNeverI (adding to it would overflow).
      if (rz > 0) {
        cell.z() += step[2];
        --rz;
      } else if (ry > 0) {
        cell.y() += step[1];
        --ry;
      } else {
        cell.x() += step[0];
        --rx;
      }
      ++visited;
      if (!visit(static_cast<const Vec3i&>(cell))) break;
      continue;
    }
    const bool take_x = tx == first;
    const bool take_y = !take_x && ty == first;
    const bool take_z = !take_x && !take_y;
    cell.x() += take_x ? step[0] : 0;
    cell.y() += take_y ? step[1] : 0;
    cell.z() += take_z ? step[2] : 0;
    rx -= take_x;
    ry -= take_y;
    rz -= take_z;
    tx = take_x ? (rx > 0 ? tx + dx : kNeverI) : tx;
    ty = take_y ? (ry > 0 ? ty + dy : kNeverI) : ty;
    tz = take_z ? (rz > 0 ? tz + dz : kNeverI) : tz;
    ++visited;
    if (!visit(static_cast<const Vec3i&>(cell))) break;
  }
  return visited;
}

}  // namespace slopenav
