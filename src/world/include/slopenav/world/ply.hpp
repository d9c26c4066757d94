#pragma once
// Export of a world as a binary little-endian PLY mesh (MeshLab, CloudCompare, Blender open
// it): meshes as they are, curves tessellated as hexagonal tubes, actors at a chosen time,
// and a colour per face by object kind.

#include <array>
#include <cstdint>
#include <filesystem>

#include "slopenav/common/time.hpp"
#include "slopenav/world/world.hpp"

namespace slopenav::world {

/// Display colour (RGB) of a kind.
std::array<std::uint8_t, 3> colorOf(ObjectKind kind);

/// Writes the world; throws std::runtime_error when the file cannot be written.
void writePly(const World& world, const std::filesystem::path& file, TimeNs actors_at = 0);

}  // namespace slopenav::world
