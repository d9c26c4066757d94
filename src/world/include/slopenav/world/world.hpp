#pragma once
// A simulated world: static meshes and curves, moving actors, and the bounds of the static
// geometry.
//
// Object ids: every object of a world has one id, used in ray hits, nearest-obstacle answers
// and collision reports: meshes are 0 .. M-1, curves M .. M+C-1, actors M+C .. M+C+A-1.

#include <cstdint>
#include <vector>

#include "slopenav/world/actors.hpp"
#include "slopenav/world/geometry.hpp"

namespace slopenav::world {

struct World {
  std::vector<TriangleMesh> meshes;
  std::vector<Curve> curves;
  std::vector<Actor> actors;
  Aabb bounds;  ///< of the static geometry

  std::size_t triangleCount() const;
  std::size_t curveSegmentCount() const;
  std::uint32_t firstCurveId() const { return static_cast<std::uint32_t>(meshes.size()); }
  std::uint32_t firstActorId() const { return static_cast<std::uint32_t>(meshes.size() + curves.size()); }
  /// Recomputes `bounds` from the meshes and curves.
  void updateBounds();
};

}  // namespace slopenav::world
