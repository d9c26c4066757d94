#pragma once
// Inside or outside: the closed meshes of a world (boxes, stones, stair steps) are solids, so a
// point can lie inside one. Scene::nearest answers an unsigned distance to a mesh's surface,
// which cannot tell a point 0.5 m inside a box from one 0.5 m beside it; this can.

#include <cstdint>
#include <optional>

#include "slopenav/common/types.hpp"
#include "slopenav/world/world.hpp"

namespace slopenav::world {

/// Whether the meshes of this kind are closed solids (box, stone, stairs). Terrain is a height
/// field (below it is "underground", TerrainField::height tells), nets and foliage are sheets.
bool isClosedSolid(ObjectKind kind);

/// Whether p lies inside the closed mesh: the solid angle its triangles subtend at p, summed and
/// divided by 4 pi (the winding number), is about 1 inside and 0 outside, whichever way the
/// triangles are consistently wound. Points on the surface may go either way.
bool insideClosedMesh(const TriangleMesh& mesh, const Vec3& p);

/// The object id of a closed-solid mesh of the world that contains p, if any.
std::optional<std::uint32_t> solidContaining(const World& world, const Vec3& p);

}  // namespace slopenav::world
