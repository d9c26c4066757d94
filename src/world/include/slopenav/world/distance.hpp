#pragma once
// Exact closest points and ray intersections for the primitives of a world, in double
// precision. Scene uses them for nearest-obstacle queries and for moving actors, the world
// generator for keeping obstacles off the inspection route.

#include <optional>

#include "slopenav/common/types.hpp"
#include "slopenav/world/geometry.hpp"

namespace slopenav::world {

/// A point of a surface and its distance from the query point. For solids bounded by spheres
/// (capsules, round cones) the distance is signed: negative inside.
struct SurfacePoint {
  double distance = 0.0;
  Vec3 point = Vec3::Zero();
};

/// Closest point to p on the triangle (a, b, c); works for degenerate triangles too.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Parameter s in [0, 1] of the point a + s (b - a) closest to p.
double closestParameterOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

/// Distance between the segments [a0, a1] and [b0, b1] (0 when they cross).
double segmentDistance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

/// Closest surface point of the convex hull of the spheres (a, ra) and (b, rb): the shape of a
/// round linear curve segment. Signed distance.
SurfacePoint closestOnRoundCone(const Vec3& p, const Vec3& a, double ra, const Vec3& b, double rb);

inline SurfacePoint closestOnCapsule(const Vec3& p, const Capsule& c) {
  return closestOnRoundCone(p, c.a, c.radius, c.b, c.radius);
}

/// Distance along the ray origin + t * unit_dir, t in [0, t_max], to the first point of the
/// capsule's surface; none when the ray misses it. A ray starting inside hits at t = 0.
std::optional<double> intersectRayCapsule(const Vec3& origin, const Vec3& unit_dir, const Capsule& capsule,
                                          double t_max);

/// Same for a sphere.
std::optional<double> intersectRaySphere(const Vec3& origin, const Vec3& unit_dir, const Vec3& center,
                                         double radius, double t_max);

}  // namespace slopenav::world
