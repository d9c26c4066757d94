#pragma once
// The reference for the kd-tree tests: a plain list of points, searched exhaustively, with the
// tree's documented semantics (metric, order of results, deletion and downsampling rules).

#include <algorithm>
#include <cmath>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/kdtree/incremental_kdtree.hpp"

namespace slopenav::kdtree::testing {

/// A point uniform in [lo, hi)^3, its coordinates drawn in the order x, y, z (function arguments
/// have no evaluation order).
inline Vec3f uniformPoint(Rng& rng, double lo, double hi) {
  const auto x = static_cast<float>(rng.uniform(lo, hi));
  const auto y = static_cast<float>(rng.uniform(lo, hi));
  const auto z = static_cast<float>(rng.uniform(lo, hi));
  return {x, y, z};
}

/// A vector of three independent normal samples (stddev `sigma`), drawn in the order x, y, z.
inline Vec3f normalVector(Rng& rng, double sigma) {
  const auto x = static_cast<float>(rng.normal(0.0, sigma));
  const auto y = static_cast<float>(rng.normal(0.0, sigma));
  const auto z = static_cast<float>(rng.normal(0.0, sigma));
  return {x, y, z};
}

struct Neighbours {
  std::vector<Vec3f> points;
  std::vector<float> squared_distances;
};

/// Cell of a point in a voxel grid of side `voxel` and the squared distance to that cell's centre,
/// in double, as the downsampling rule defines them.
inline Eigen::Vector3d voxelCellOf(const Vec3f& p, float voxel) {
  return (p.cast<double>() / static_cast<double>(voxel)).array().floor().matrix();
}
inline double squaredDistanceToVoxelCentre(const Vec3f& p, float voxel) {
  const Eigen::Vector3d centre = (voxelCellOf(p, voxel).array() + 0.5).matrix() * static_cast<double>(voxel);
  const double dx = static_cast<double>(p.x()) - centre.x();
  const double dy = static_cast<double>(p.y()) - centre.y();
  const double dz = static_cast<double>(p.z()) - centre.z();
  return dx * dx + dy * dy + dz * dz;
}
/// The downsampling order within one voxel: nearer the centre first, then smaller x, y, z.
inline bool nearerVoxelCentre(const Vec3f& a, const Vec3f& b, float voxel) {
  const double da = squaredDistanceToVoxelCentre(a, voxel);
  const double db = squaredDistanceToVoxelCentre(b, voxel);
  if (da != db) return da < db;
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

inline bool lexicographicallyLess(const Vec3f& a, const Vec3f& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

class BruteForceCloud {
 public:
  const std::vector<Vec3f>& points() const { return points_; }
  std::size_t size() const { return points_.size(); }

  void build(const std::vector<Vec3f>& points) { points_ = points; }
  void insert(const std::vector<Vec3f>& points) {
    points_.insert(points_.end(), points.begin(), points.end());
  }

  void insertDownsampled(const std::vector<Vec3f>& points, float voxel) {
    for (const Vec3f& p : points) {
      const Eigen::Vector3d cell = voxelCellOf(p, voxel);
      std::vector<Vec3f> in_cell;
      for (const Vec3f& q : points_) {
        if (voxelCellOf(q, voxel) == cell) in_cell.push_back(q);
      }
      if (in_cell.empty()) {
        points_.push_back(p);
        continue;
      }
      const Vec3f best_in_cell = *std::min_element(
          in_cell.begin(), in_cell.end(),
          [voxel](const Vec3f& a, const Vec3f& b) { return nearerVoxelCentre(a, b, voxel); });
      // The tree's point stays unless the new point is strictly better.
      const bool new_wins = nearerVoxelCentre(p, best_in_cell, voxel);
      const Vec3f best = new_wins ? p : best_in_cell;
      if (!new_wins && in_cell.size() == 1) continue;
      std::erase_if(points_, [&](const Vec3f& q) { return voxelCellOf(q, voxel) == cell; });
      points_.push_back(best);
    }
  }

  std::size_t deleteBox(const Eigen::AlignedBox3f& box) {
    return std::erase_if(points_, [&](const Vec3f& q) { return box.contains(q); });
  }
  std::size_t deletePoints(const std::vector<Vec3f>& points) {
    return std::erase_if(
        points_, [&](const Vec3f& q) { return std::find(points.begin(), points.end(), q) != points.end(); });
  }

  Neighbours nearest(const Vec3f& query, int k,
                     float max_distance = std::numeric_limits<float>::infinity()) const {
    const float bound = max_distance * max_distance;
    std::vector<std::pair<float, Vec3f>> all;
    for (const Vec3f& p : points_) {
      const float d = squaredDistance(p, query);
      if (d <= bound) all.emplace_back(d, p);
    }
    const std::size_t count = std::min(all.size(), static_cast<std::size_t>(k));
    std::partial_sort(
        all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count), all.end(),
        [](const auto& a, const auto& b) { return nearerThan(a.first, a.second, b.first, b.second); });
    Neighbours out;
    for (std::size_t i = 0; i < count; ++i) {
      out.squared_distances.push_back(all[i].first);
      out.points.push_back(all[i].second);
    }
    return out;
  }

  std::vector<Vec3f> radius(const Vec3f& query, float radius) const {
    Neighbours all = nearest(query, static_cast<int>(points_.size()), radius);
    return all.points;
  }

 private:
  std::vector<Vec3f> points_;
};

/// The height a tree whose every subtree of at least min_rebuild_size nodes satisfies the balance
/// criterion cannot exceed: subtree sizes shrink by balance_alpha per level down to
/// min_rebuild_size, below which a subtree may be a chain.
inline int heightBound(std::size_t nodes, const KdTreeConfig& config) {
  if (nodes < static_cast<std::size_t>(config.min_rebuild_size)) return static_cast<int>(nodes);
  const double levels =
      std::log(static_cast<double>(nodes) / config.min_rebuild_size) / std::log(1.0 / config.balance_alpha);
  return static_cast<int>(std::floor(levels)) + 1 + (config.min_rebuild_size - 1);
}

/// The points sorted lexicographically, for comparing contents as multisets.
inline std::vector<Vec3f> sortedCopy(std::vector<Vec3f> points) {
  std::sort(points.begin(), points.end(), lexicographicallyLess);
  return points;
}

}  // namespace slopenav::kdtree::testing
