#include "slopenav/lio/voxel_downsampler.hpp"

#include <bit>
#include <stdexcept>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/voxel_traversal.hpp"

namespace slopenav::lio {

void VoxelDownsampler::downsample(const std::vector<Vec3>& points, double voxel, std::vector<Vec3>& out) {
  if (!(voxel > 0.0)) throw std::invalid_argument("VoxelDownsampler: voxel size must be positive");
  out.clear();
  // A load factor of at most 1/2 keeps probe sequences short.
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * points.size()));
  if (table_.size() < capacity) table_.resize(capacity);
  for (auto& slot : table_) slot.kept = -1;
  const std::size_t mask = table_.size() - 1;
  kept_by_order_.clear();

  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3i cell = cellIndexOf(points[i], voxel);
    const std::uint64_t key =
        hashOf(static_cast<std::uint32_t>(cell.x()), static_cast<std::uint32_t>(cell.y()),
               static_cast<std::uint32_t>(cell.z()));
    std::size_t s = key & mask;
    while (table_[s].kept >= 0 && table_[s].cell != cell) s = (s + 1) & mask;
    Slot& slot = table_[s];
    if (slot.kept < 0) {
      slot.cell = cell;
      slot.kept = static_cast<std::int32_t>(i);
      slot.order = static_cast<std::int32_t>(kept_by_order_.size());
      kept_by_order_.push_back(slot.kept);
      continue;
    }
    const Vec3 centre = cellCenterOf(cell, voxel);
    if ((points[i] - centre).squaredNorm() < (points[slot.kept] - centre).squaredNorm()) {
      slot.kept = static_cast<std::int32_t>(i);
      kept_by_order_[slot.order] = slot.kept;
    }
  }
  out.reserve(kept_by_order_.size());
  for (const std::int32_t k : kept_by_order_) out.push_back(points[k]);
}

}  // namespace slopenav::lio
