#pragma once
// The ellipsoid of the ellipsoid decomposition (Liu et al. 2017) for one line segment.
//
// It starts as the ball whose diameter is the segment. Its second semi-axis is shrunk (keeping
// the body of revolution about the segment) until no obstacle point is strictly inside; the
// frame is then rolled about the segment so that the second axis points at the point that
// limited it, and the third semi-axis, restarting from the ball's radius, is shrunk against the
// points still inside. The segment's ends always stay on the surface.
//
// Each shrink is solved in closed form: a point at (x, y, z) in the ellipsoid frame is strictly
// inside iff x^2/a^2 + y^2/b^2 + z^2/c^2 < 1, so the largest admissible axis is the minimum over
// the points of the axis that puts each on the surface. This gives exactly the axes the
// iterative "shrink to the closest inside point until none is inside" loop converges to, in one
// pass over the points.

#include <span>

#include "slopenav/common/types.hpp"

namespace slopenav::planning {

struct Ellipsoid {
  Vec3 center = Vec3::Zero();
  Mat3 frame = Mat3::Identity();         ///< columns: unit principal axes (first along the segment)
  Vec3 semi_axes = Vec3::Constant(1.0);  ///< (a, b, c), m

  /// Ellipsoid metric: 1 on the surface, < 1 strictly inside.
  double metric(const Vec3& p) const;
  /// Unit outward normal at p of the scaled ellipsoid through p (p != center).
  Vec3 outwardNormal(const Vec3& p) const;
};

/// The smallest semi-axis used, m: a degenerate segment (shorter than twice this) gives a tiny
/// ball whose metric orders points by Euclidean distance.
inline constexpr double kMinSemiAxis = 1e-6;

/// Fits the ellipsoid of segment a -> b against `points` (all finite).
Ellipsoid fitSegmentEllipsoid(const Vec3& a, const Vec3& b, std::span<const Vec3> points);

}  // namespace slopenav::planning
