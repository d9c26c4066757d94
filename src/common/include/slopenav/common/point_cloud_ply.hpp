#pragma once
// Point clouds as binary little-endian PLY (x, y, z float32), which CloudCompare, MeshLab and
// Open3D open.

#include <filesystem>
#include <ostream>
#include <span>

#include "slopenav/common/types.hpp"

namespace slopenav {

void writePointCloudPly(std::ostream& out, std::span<const Vec3f> points);
/// Throws std::runtime_error when the file cannot be written.
void writePointCloudPly(const std::filesystem::path& file, std::span<const Vec3f> points);

}  // namespace slopenav
