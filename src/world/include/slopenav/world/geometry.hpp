#pragma once
// The static geometry of a world: triangle meshes (terrain, foliage, nets, boxes, stones,
// stairs) and round curves (trunks, branches, vines, posts, wire ropes, scaffold rods).
// World frame ENU, metres.

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/world/object_kind.hpp"

namespace slopenav::world {

/// An axis-aligned box; empty (min > max) until something is added.
struct Aabb {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void add(const Aabb& other) {
    if (other.empty()) return;
    add(other.min);
    add(other.max);
  }
  /// Grows the box by `margin` on every side.
  void inflate(double margin) {
    min.array() -= margin;
    max.array() += margin;
  }
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

/// A triangle mesh of one object. Beams echo from it with `return_probability`: 1 for solid
/// surfaces, less for a fine net or a cluster of leaves whose gaps let part of the beams
/// through (the pass-through decision is a pure function of the beam and the triangle).
struct TriangleMesh {
  ObjectKind kind = ObjectKind::Box;
  float reflectivity = 0.5f;        ///< diffuse reflectivity in [0, 1]
  float return_probability = 1.0f;  ///< in (0, 1]
  std::vector<Vec3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// A control point of a curve: centre and radius (m).
struct CurvePoint {
  Vec3f position = Vec3f::Zero();
  float radius = 0.0f;
};

/// A polyline of round segments: segment i is the convex hull of the spheres at points i and
/// i + 1 (a capsule, or a tapered capsule when the radii differ). Always solid.
struct Curve {
  ObjectKind kind = ObjectKind::Branch;
  float reflectivity = 0.5f;
  std::vector<CurvePoint> points;  ///< at least two for a segment to exist
};

/// A segment swept by a sphere of constant radius (the shapes of moving actors).
struct Capsule {
  Vec3 a = Vec3::Zero();
  Vec3 b = Vec3::Zero();
  double radius = 0.0;
};

Aabb boundsOf(const TriangleMesh& mesh);
Aabb boundsOf(const Curve& curve);

}  // namespace slopenav::world
