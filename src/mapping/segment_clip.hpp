#pragma once
// Clipping of a segment to an axis-aligned box (Liang-Barsky).

#include <algorithm>
#include <utility>

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::mapping {

/// The parameter range [t0, t1] within [0, 1] of the part of a + t (b - a) inside `box`
/// (closed); false when the segment misses the box. Both ends must be finite.
inline bool clipParameters(const Vec3& a, const Vec3& b, const Box& box, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec3 d = b - a;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = box.min()[axis] - a[axis];
    const double hi = box.max()[axis] - a[axis];
    if (d[axis] == 0.0) {
      if (lo > 0.0 || hi < 0.0) return false;
      continue;
    }
    double ta = lo / d[axis], tb = hi / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// Shrinks the segment a -> b to its part inside `box`. Returns false, leaving a and b
/// unchanged, when the segment misses the box. Unclipped ends stay bit-exact, so the cell of a
/// point is the cell its ray ends in.
inline bool clipSegmentToBox(Vec3& a, Vec3& b, const Box& box) {
  double t0, t1;
  if (!clipParameters(a, b, box, t0, t1)) return false;
  const Vec3 start = a;
  if (t0 > 0.0) a = start + t0 * (b - start);
  if (t1 < 1.0) b = start + t1 * (b - start);
  return true;
}

}  // namespace slopenav::mapping
