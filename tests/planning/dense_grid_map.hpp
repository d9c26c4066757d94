#pragma once
// A dense-grid implementation of the planner's map query interface, for the planner's tests and
// benchmarks. It holds one window of cells with an occupancy state each; inflation and frontiers
// are derived from the occupancy by brute force in updateDerived():
//   - Occupied Inflation: an Occupied cell's centre lies within r_occ of the cell's centre;
//   - else Unknown Inflation: an Unknown cell's centre (cells outside the window are Unknown)
//     lies within r_unk;
//   - a frontier is an Unknown cell with at least one Known Free cell among itself and its 26
//     neighbours.
// Inflation is scattered from the sources rather than gathered per cell, which is exact and much
// faster: the Unknown cell nearest to a known cell always borders a known cell (one step from it
// towards the known cell is nearer, hence known), so only Unknown cells with a known neighbour
// need to scatter.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "slopenav/common/voxel_traversal.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::planning::testing {

class DenseGridMap final : public mapping::MapQuery {
 public:
  /// Window of `size` cells starting at world index `min_index`; every cell starts Unknown.
  DenseGridMap(const Vec3i& min_index, const Vec3i& size, double resolution)
      : min_(min_index), size_(size), res_(resolution) {
    if ((size.array() <= 0).any() || !(resolution > 0.0))
      throw std::invalid_argument("bad DenseGridMap window");
    const std::size_t n = static_cast<std::size_t>(size.x()) * size.y() * size.z();
    occupancy_.assign(n, mapping::Occupancy::Unknown);
    inflation_.assign(n, mapping::Inflation::Unknown);
    frontier_.assign(n, 0);
  }

  const Vec3i& minIndex() const { return min_; }
  const Vec3i& size() const { return size_; }
  Vec3i maxIndex() const { return min_ + size_ - Vec3i::Ones(); }

  void fill(mapping::Occupancy state) { std::fill(occupancy_.begin(), occupancy_.end(), state); }
  /// Sets a window cell's occupancy (cells outside the window are ignored).
  void set(const Vec3i& idx, mapping::Occupancy state) {
    if (inWindow(idx)) occupancy_[linear(idx)] = state;
  }
  /// Sets every window cell whose centre is within `radius` of `center`.
  void setBall(const Vec3& center, double radius, mapping::Occupancy state) {
    const Vec3i lo = indexOf(center - Vec3::Constant(radius)), hi = indexOf(center + Vec3::Constant(radius));
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3i idx(x, y, z);
          if ((centerOf(idx) - center).norm() <= radius) set(idx, state);
        }
  }

  /// Recomputes the inflated map and the frontiers from the occupancy.
  void updateDerived(double r_occ, double r_unk) {
    std::vector<std::uint8_t> near_occupied(occupancy_.size(), 0), near_unknown(occupancy_.size(), 0);
    const auto scatter = [&](const Vec3i& source, const std::vector<Vec3i>& offsets,
                             std::vector<std::uint8_t>& mark) {
      for (const Vec3i& o : offsets) {
        const Vec3i idx = source + o;
        if (inWindow(idx)) mark[linear(idx)] = 1;
      }
    };
    const std::vector<Vec3i> occ_offsets = ballOffsets(r_occ), unk_offsets = ballOffsets(r_unk);
    // Sources: every Occupied cell; every Unknown cell (window or the ring of outside cells
    // around it) with a known window cell among its 26 neighbours.
    for (int z = min_.z() - 1; z <= maxIndex().z() + 1; ++z)
      for (int y = min_.y() - 1; y <= maxIndex().y() + 1; ++y)
        for (int x = min_.x() - 1; x <= maxIndex().x() + 1; ++x) {
          const Vec3i idx(x, y, z);
          const mapping::Occupancy s = occupancy(idx);
          if (s == mapping::Occupancy::Occupied) {
            scatter(idx, occ_offsets, near_occupied);
          } else if (s == mapping::Occupancy::Unknown && hasKnownNeighbour(idx)) {
            scatter(idx, unk_offsets, near_unknown);
          }
          if (inWindow(idx) && s == mapping::Occupancy::Unknown) near_unknown[linear(idx)] = 1;
        }
    for (std::size_t i = 0; i < occupancy_.size(); ++i) {
      inflation_[i] = near_occupied[i]  ? mapping::Inflation::Occupied
                      : near_unknown[i] ? mapping::Inflation::Unknown
                                        : mapping::Inflation::None;
    }
    for (int z = min_.z(); z <= maxIndex().z(); ++z)
      for (int y = min_.y(); y <= maxIndex().y(); ++y)
        for (int x = min_.x(); x <= maxIndex().x(); ++x) {
          const Vec3i idx(x, y, z);
          frontier_[linear(idx)] = occupancy(idx) == mapping::Occupancy::Unknown && hasFreeInBlock(idx);
        }
  }

  // MapQuery
  double resolution() const override { return res_; }
  mapping::Box windowBounds() const override {
    return {min_.cast<double>() * res_, (min_ + size_).cast<double>() * res_};
  }
  bool inWindow(const Vec3i& idx) const override {
    return (idx.array() >= min_.array()).all() && (idx.array() < (min_ + size_).array()).all();
  }
  mapping::Occupancy occupancy(const Vec3i& idx) const override {
    return inWindow(idx) ? occupancy_[linear(idx)] : mapping::Occupancy::Unknown;
  }
  mapping::Inflation inflation(const Vec3i& idx) const override {
    return inWindow(idx) ? inflation_[linear(idx)] : mapping::Inflation::Unknown;
  }
  bool isFrontier(const Vec3i& idx) const override { return inWindow(idx) && frontier_[linear(idx)]; }
  void collectObstacleCells(const mapping::Box& box, mapping::ObstacleCells which,
                            std::vector<Vec3>& out) const override {
    // Cells whose centre is inside the box: (i + 0.5) * res in [min, max].
    const Vec3i lo = ((box.min() / res_).array() - 0.5).ceil().cast<int>().max(min_.array());
    const Vec3i hi = ((box.max() / res_).array() - 0.5).floor().cast<int>().min(maxIndex().array());
    const bool all_unknown = which == mapping::ObstacleCells::OccupiedAndUnknown;
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const std::size_t i = linear(Vec3i(x, y, z));
          const bool obstacle =
              occupancy_[i] == mapping::Occupancy::Occupied ||
              (all_unknown ? occupancy_[i] == mapping::Occupancy::Unknown : frontier_[i] != 0);
          if (obstacle) out.push_back(centerOf(Vec3i(x, y, z)));
        }
  }
  std::optional<Vec3i> firstInflatedOnSegment(const Vec3& a, const Vec3& b) const override {
    std::optional<Vec3i> hit;
    traverseSegment(a, b, res_, [&](const Vec3i& c) {
      if (inflation(c) != mapping::Inflation::None) hit = c;
      return !hit;
    });
    return hit;
  }
  TimeNs lastUpdateStamp() const override { return 0; }

 private:
  std::size_t linear(const Vec3i& idx) const {
    const Vec3i l = idx - min_;
    return (static_cast<std::size_t>(l.z()) * size_.y() + l.y()) * size_.x() + l.x();
  }
  std::vector<Vec3i> ballOffsets(double radius) const {
    std::vector<Vec3i> offsets;
    const int r = static_cast<int>(std::floor(radius / res_ + 1e-9));
    for (int z = -r; z <= r; ++z)
      for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
          if (Vec3i(x, y, z).cast<double>().norm() * res_ <= radius + 1e-9) offsets.emplace_back(x, y, z);
        }
    return offsets;
  }
  bool hasKnownNeighbour(const Vec3i& idx) const {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Vec3i n = idx + Vec3i(dx, dy, dz);
          if (inWindow(n) && occupancy(n) != mapping::Occupancy::Unknown) return true;
        }
    return false;
  }
  bool hasFreeInBlock(const Vec3i& idx) const {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (occupancy(idx + Vec3i(dx, dy, dz)) == mapping::Occupancy::Free) return true;
        }
    return false;
  }

  Vec3i min_, size_;
  double res_;
  std::vector<mapping::Occupancy> occupancy_;
  std::vector<mapping::Inflation> inflation_;
  std::vector<std::uint8_t> frontier_;
};

}  // namespace slopenav::planning::testing
