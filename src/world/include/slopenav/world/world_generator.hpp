#pragma once
// Procedural, seeded worlds from a WorldSpec. The same spec and seed give a bit-identical
// world; another seed gives another arrangement of trees, vines, stones and bumps.

#include <cstdint>
#include <vector>

#include "slopenav/world/world.hpp"
#include "slopenav/world/world_spec.hpp"

namespace slopenav::world {

/// The ground of a world: an inclined plane plus smooth value-noise bumps, sampled on a grid
/// and triangulated. height() is the height of the triangulated surface itself, so objects
/// placed with it sit exactly on the mesh.
class TerrainField {
 public:
  TerrainField(const TerrainSpec& spec, std::uint64_t seed);

  /// Height of the terrain mesh at (x, y); clamped to the terrain's edge outside it.
  double height(double x, double y) const;
  double height(const Vec2& xy) const { return height(xy.x(), xy.y()); }
  /// Unit horizontal uphill direction.
  Vec2 uphill() const { return uphill_; }
  bool contains(const Vec2& xy) const;
  TriangleMesh mesh() const;

 private:
  double surface(double x, double y) const;  // the continuous field sampled at the grid nodes
  TerrainSpec spec_;
  std::uint64_t seed_;
  Vec2 uphill_;
  int nx_ = 1, ny_ = 1;  // cells
  double dx_ = 1.0, dy_ = 1.0;
  std::vector<float> heights_;  // (nx + 1) * (ny + 1), row-major in y
};

/// Builds the world of `spec`; trunks, thick branches, canopy and stones keep
/// spec.route_margin_m from spec.route, thin branches and vines spec.thin_margin_m.
/// Throws std::invalid_argument when an element lies outside the terrain.
World generateWorld(const WorldSpec& spec, std::uint64_t seed);

}  // namespace slopenav::world
