#include "slopenav/mapping/cell_offsets.hpp"

#include <algorithm>
#include <cmath>

namespace slopenav::mapping {

CellOffsets CellOffsets::ball(double radius_cells, const RingWindow& window) {
  const int reach = static_cast<int>(std::ceil(std::max(radius_cells, 0.0)));
  // Strictly inside; the tolerance keeps a centre exactly at distance r out despite rounding
  // of r / resolution.
  const double limit = radius_cells * radius_cells - 1e-6;
  std::vector<Vec3i> offsets;
  for (int z = -reach; z <= reach; ++z)
    for (int y = -reach; y <= reach; ++y)
      for (int x = -reach; x <= reach; ++x) {
        const int d2 = x * x + y * y + z * z;
        if (d2 == 0 || d2 < limit) offsets.emplace_back(x, y, z);
      }
  return CellOffsets(std::move(offsets), window);
}

CellOffsets CellOffsets::block27(const RingWindow& window) {
  std::vector<Vec3i> offsets;
  for (int z = -1; z <= 1; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x) offsets.emplace_back(x, y, z);
  return CellOffsets(std::move(offsets), window);
}

CellOffsets::CellOffsets(std::vector<Vec3i> offsets, const RingWindow& window)
    : offsets_(std::move(offsets)) {
  for (const Vec3i& d : offsets_) {
    reach_ = std::max(reach_, d.cwiseAbs().maxCoeff());
    lower_ = lower_.cwiseMin(d);
    upper_ = upper_.cwiseMax(d);
  }
  // Sorted by linear offset, so that a scatter walks memory forward.
  auto linearOf = [&window](const Vec3i& d) {
    return d.x() * window.stride(0) + d.y() * window.stride(1) + d.z() * window.stride(2);
  };
  std::sort(offsets_.begin(), offsets_.end(),
            [&](const Vec3i& a, const Vec3i& b) { return linearOf(a) < linearOf(b); });
  linear_.reserve(offsets_.size());
  for (const Vec3i& d : offsets_) linear_.push_back(linearOf(d));
  // Chunks, per phase of the centre along the row axis: per row (the offsets that differ only
  // along that axis), the aligned 8-cell blocks it touches.
  constexpr int kRow = RingWindow::kRowAxis;
  constexpr int kMiddle = RingWindow::kMiddleAxis;
  constexpr int kSlow = RingWindow::kSlowAxis;
  for (int slow = lower_[kSlow]; slow <= upper_[kSlow]; ++slow)
    for (int middle = lower_[kMiddle]; middle <= upper_[kMiddle]; ++middle) {
      const std::int32_t row = middle * window.stride(kMiddle) + slow * window.stride(kSlow);
      bool row_used = false;
      for (std::uint32_t phase = 0; phase < 8; ++phase) {
        const int p = static_cast<int>(phase);
        for (int block = (lower_[kRow] + p - 7) / 8 - 1; block * 8 <= upper_[kRow] + p; ++block) {
          RowChunk chunk{block * 8 + row, slow, {}};
          bool any = false;
          for (const Vec3i& d : offsets_) {
            const int lane = d[kRow] + p - block * 8;
            if (d[kMiddle] == middle && d[kSlow] == slow && lane >= 0 && lane < 8) {
              chunk.mask[static_cast<std::size_t>(lane)] = 1;
              any = true;
            }
          }
          if (any) chunks_[phase].push_back(chunk);
          row_used = row_used || any;
        }
      }
      if (row_used) row_starts_.push_back({lower_[kRow] + row, slow});
    }
  const int values = 2 * reach_ + 1;
  by_component_.resize(static_cast<std::size_t>(3 * values));
  for (int axis = 0; axis < 3; ++axis) {
    for (const Vec3i& d : offsets_) {
      by_component_[static_cast<std::size_t>(axis * values + d[axis] + reach_)].push_back(d);
    }
  }
}

}  // namespace slopenav::mapping
