#include "slopenav/eval/voxel_cloud.hpp"

#include <cmath>

namespace slopenav::eval {

void VoxelCloud::add(const Vec3f& p) {
  if (!p.allFinite()) return;
  // 21 bits per axis: +-104 km at 0.1 m voxels, far beyond any flight.
  auto axis = [this](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel_)) + (1 << 20)) &
           0x1FFFFF;
  };
  const std::uint64_t key = (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
  if (occupied_.insert(key).second) points_.push_back(p);
}

}  // namespace slopenav::eval
