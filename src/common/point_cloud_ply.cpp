#include "slopenav/common/point_cloud_ply.hpp"

#include <fmt/format.h>

#include <bit>
#include <fstream>
#include <stdexcept>

namespace slopenav {

static_assert(std::endian::native == std::endian::little, "PLY is written as binary_little_endian");

void writePointCloudPly(std::ostream& out, std::span<const Vec3f> points) {
  out << "ply\nformat binary_little_endian 1.0\ncomment slopenav point cloud, world frame (ENU), metres\n"
      << "element vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Vec3f& p : points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
}

void writePointCloudPly(const std::filesystem::path& file, std::span<const Vec3f> points) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  writePointCloudPly(out, points);
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", file.string()));
}

}  // namespace slopenav
