#pragma once
// Random maps and small geometric references shared by the planner's tests.

#include <algorithm>
#include <cmath>
#include <limits>

#include "dense_grid_map.hpp"
#include "slopenav/common/rng.hpp"

namespace slopenav::planning::testing {

/// A Known Free window with random obstacles: solid Occupied balls, Occupied shells with an
/// Unknown inside (what a LiDAR sees of a trunk), and Unknown blobs (unscanned space, whose
/// borders are frontiers).
inline DenseGridMap randomObstacleMap(Rng& rng, const Vec3i& size, double res, int solids, int shells,
                                      int unknowns) {
  DenseGridMap map(Vec3i(-size.x() / 2, -size.y() / 2, 0), size, res);
  map.fill(mapping::Occupancy::Free);
  const mapping::Box w = map.windowBounds();
  const auto randomPoint = [&] {
    return Vec3(rng.uniform(w.min().x(), w.max().x()), rng.uniform(w.min().y(), w.max().y()),
                rng.uniform(w.min().z(), w.max().z()));
  };
  for (int i = 0; i < solids; ++i)
    map.setBall(randomPoint(), rng.uniform(0.03, 0.3), mapping::Occupancy::Occupied);
  for (int i = 0; i < shells; ++i) {
    const Vec3 c = randomPoint();
    const double r = rng.uniform(0.2, 0.5);
    map.setBall(c, r, mapping::Occupancy::Occupied);
    map.setBall(c, r - 1.5 * res, mapping::Occupancy::Unknown);
  }
  for (int i = 0; i < unknowns; ++i)
    map.setBall(randomPoint(), rng.uniform(0.15, 0.6), mapping::Occupancy::Unknown);
  return map;
}

/// Euclidean distance from p to the closed cube of cell idx.
inline double distanceToCell(const Vec3& p, const Vec3i& idx, double res) {
  const Vec3 c = cellCenterOf(idx, res);
  return ((p - c).cwiseAbs() - Vec3::Constant(0.5 * res)).cwiseMax(0.0).norm();
}

/// Euclidean distance from p to the nearest cell centre that is not Known Free (within `reach`).
inline double distanceToNonFreeCentre(const DenseGridMap& map, const Vec3& p, double reach) {
  double best = std::numeric_limits<double>::infinity();
  const Vec3i lo = map.indexOf(p - Vec3::Constant(reach)), hi = map.indexOf(p + Vec3::Constant(reach));
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Vec3i idx(x, y, z);
        if (map.occupancy(idx) != mapping::Occupancy::Free)
          best = std::min(best, (map.centerOf(idx) - p).norm());
      }
  return best;
}

}  // namespace slopenav::planning::testing
