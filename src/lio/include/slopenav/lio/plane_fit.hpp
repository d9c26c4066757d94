#pragma once
// Local planes of the map, the geometry of the point-to-plane residual.

#include <optional>

#include "slopenav/common/types.hpp"

namespace slopenav::lio {

/// The plane {x : normal . x + offset = 0}, with a unit normal.
struct Plane {
  Vec3 normal = Vec3::UnitZ();
  double offset = 0.0;
  double signedDistance(const Vec3& p) const { return normal.dot(p) + offset; }
};

/// The least-squares plane through `count` points (through their centroid, normal along the
/// direction of least spread). None when the points do not span a plane (collinear or
/// coincident) or when any of them lies farther than `max_distance` from it: then they are not
/// a plane but an edge, a branch or clutter, and a residual against them would mislead.
std::optional<Plane> fitPlane(const Vec3f* points, int count, double max_distance);

}  // namespace slopenav::lio
