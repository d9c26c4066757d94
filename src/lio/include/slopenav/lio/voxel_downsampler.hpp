#pragma once
// Voxel-grid downsampling of a scan: one point per occupied voxel, the one nearest the voxel's
// centre. Keeping a measured point rather than the voxel's centroid keeps every point on a real
// surface (a centroid across a corner or a branch lies in the air), and matches how the map
// itself is downsampled. Voxel i along an axis covers [i * size, (i + 1) * size).
//
// An open-addressing hash table that keeps its storage between calls makes this O(n) without
// allocating once warmed up. The output follows the order in which voxels are first seen, so the
// result is deterministic.

#include <cstdint>
#include <vector>

#include "slopenav/common/types.hpp"

namespace slopenav::lio {

class VoxelDownsampler {
 public:
  /// Writes the kept points of `points` into `out` (replacing its content). `voxel` > 0, m.
  void downsample(const std::vector<Vec3>& points, double voxel, std::vector<Vec3>& out);

 private:
  struct Slot {
    Vec3i cell;
    std::int32_t kept = -1;  // index into `points` of the kept point; -1 marks an empty slot
    std::int32_t order = 0;  // rank of the voxel in first-seen order
  };
  std::vector<Slot> table_;
  std::vector<std::int32_t> kept_by_order_;
};

}  // namespace slopenav::lio
