#pragma once
// A point cloud accumulated over a flight, keeping the first point of each voxel (so that a long
// flight's registered clouds fit in memory and in a file).

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "slopenav/common/types.hpp"

namespace slopenav::eval {

class VoxelCloud {
 public:
  explicit VoxelCloud(double voxel) : voxel_(voxel) {}
  void add(const Vec3f& p);
  const std::vector<Vec3f>& points() const { return points_; }
  double voxel() const { return voxel_; }

 private:
  double voxel_;
  std::unordered_set<std::uint64_t> occupied_;
  std::vector<Vec3f> points_;
};

}  // namespace slopenav::eval
