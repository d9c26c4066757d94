#pragma once
// Shared helpers of the mapping tests: frames built by hand or by scanning an analytic scene
// with the Mid-360 pattern, and the brute-force reference of the counters.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <tuple>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/mapping/occupancy_map.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/msgs/registered_frame.hpp"

namespace slopenav::mapping::test {

inline constexpr TimeNs kFramePeriod = 33'333'333;

/// A cell as an ordered key (sets and dictionaries of reference computations).
using Key = std::tuple<int, int, int>;
inline Key keyOf(const Vec3i& c) { return {c.x(), c.y(), c.z()}; }

/// A frame from a sensor at rest at `pose` over [timebase, timebase + period].
inline msgs::RegisteredFrame restingFrame(const Pose& pose, TimeNs timebase) {
  msgs::RegisteredFrame f;
  f.timebase_ns = timebase;
  f.stamp = timebase + kFramePeriod;
  f.sensor_trajectory = {{timebase, pose}, {f.stamp, pose}};
  return f;
}

inline Pose poseAt(const Vec3& position) {
  Pose p;
  p.position = position;
  return p;
}

inline void addPoint(msgs::RegisteredFrame& f, const Vec3& world, std::uint32_t offset = 0) {
  f.points.push_back({world.cast<float>(), offset});
}

/// Scans a scene for one frame from a sensor at rest: `rangeOf(origin, direction)` gives the
/// distance to the surface a beam hits, or nullopt for no return; `lost(range, firing)` says
/// whether a return is lost to the near-range blind effect. Lost and missing returns become
/// invalid returns, as the Mid-360 reports them.
template <typename RangeOf, typename Lost>
msgs::RegisteredFrame scanFrame(const msgs::Mid360Pattern& pattern, const Pose& pose, TimeNs timebase,
                                RangeOf&& rangeOf, Lost&& lost) {
  msgs::RegisteredFrame f = restingFrame(pose, timebase);
  for (std::uint64_t j = pattern.firstFiringAtOrAfter(timebase); pattern.firingTime(j) < f.stamp; ++j) {
    const TimeNs t = pattern.firingTime(j);
    const int line = pattern.firingLine(j);
    const Vec3 d = pose.orientation * pattern.direction(t, line);
    const auto offset = static_cast<std::uint32_t>(t - timebase);
    const std::optional<double> range = rangeOf(pose.position, d);
    if (!range || lost(*range, j)) {
      f.invalid.push_back({offset, static_cast<std::uint8_t>(line)});
    } else {
      addPoint(f, pose.position + d * *range, offset);
    }
  }
  return f;
}

template <typename RangeOf>
msgs::RegisteredFrame scanFrame(const msgs::Mid360Pattern& pattern, const Pose& pose, TimeNs timebase,
                                RangeOf&& rangeOf) {
  return scanFrame(pattern, pose, timebase, rangeOf, [](double, std::uint64_t) { return false; });
}

/// Distance to the plane z = height along a beam, if it goes down to it.
inline std::optional<double> groundRange(const Vec3& o, const Vec3& d, double height = 0.0) {
  if (d.z() >= -1e-9) return std::nullopt;
  return (height - o.z()) / d.z();
}

/// The offset sets by their definition: the cell itself and every cell whose centre is
/// strictly closer than r.
inline std::vector<Vec3i> ballByDefinition(double r, double resolution) {
  std::vector<Vec3i> out;
  const int n = static_cast<int>(std::ceil(r / resolution)) + 1;
  for (int z = -n; z <= n; ++z)
    for (int y = -n; y <= n; ++y)
      for (int x = -n; x <= n; ++x) {
        const double d = std::sqrt(static_cast<double>(x * x + y * y + z * z)) * resolution;
        if ((x == 0 && y == 0 && z == 0) || d < r - 1e-9) out.emplace_back(x, y, z);
      }
  return out;
}

/// Every counter of every window cell against a recomputation from the probability map, where
/// occupancy() answers Unknown outside the window. Returns the number of mismatching cells.
inline int countCounterMismatches(const OccupancyMap& map) {
  const MapConfig& c = map.config();
  const auto occ_ball = ballByDefinition(c.inflation.r_occ, c.resolution);
  const auto unk_ball = ballByDefinition(c.inflation.r_unk, c.resolution);
  const RingWindow& w = map.window();
  int mismatches = 0;
  Vec3i idx;
  for (idx.z() = w.origin().z(); idx.z() < w.origin().z() + w.size().z(); ++idx.z())
    for (idx.y() = w.origin().y(); idx.y() < w.origin().y() + w.size().y(); ++idx.y())
      for (idx.x() = w.origin().x(); idx.x() < w.origin().x() + w.size().x(); ++idx.x()) {
        CellCounters expected;
        for (const Vec3i& d : occ_ball)
          expected.n_occ += map.occupancy(idx + d) == Occupancy::Occupied ? 1 : 0;
        if (c.inflation.unknown_inflation) {
          for (const Vec3i& d : unk_ball)
            expected.n_unk += map.occupancy(idx + d) == Occupancy::Unknown ? 1 : 0;
        }
        if (c.frontiers.enabled) {
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                expected.n_f += map.occupancy(idx + Vec3i(dx, dy, dz)) == Occupancy::Free ? 1 : 0;
              }
        }
        const auto got = map.countersOf(idx);
        if (!got || !(*got == expected)) {
          if (mismatches < 5) {
            ADD_FAILURE() << "cell " << idx.transpose() << ": n_occ " << (got ? got->n_occ : -1) << " vs "
                          << expected.n_occ << ", n_unk " << (got ? got->n_unk : -1) << " vs "
                          << expected.n_unk << ", n_f " << (got ? int(got->n_f) : -1) << " vs "
                          << int(expected.n_f);
          }
          ++mismatches;
        }
      }
  return mismatches;
}

/// A small-window configuration for brute-force tests.
inline MapConfig smallMapConfig() {
  MapConfig c;
  c.window.size_cells = Vec3i(32, 32, 16);
  c.window.slide_threshold = 0.2;
  c.inflation.r_occ = 0.2;
  c.inflation.r_unk = 0.3;
  c.rays.range_max = 3.0;
  return c;
}

// A random scene: a few solid boxes (so cells are hit, missed and hit again, and go through
// every state change) plus stray points, seen from a sensor that wanders, slides the window in
// every direction and every 40 frames jumps out of it.
class RandomFlight {
 public:
  explicit RandomFlight(std::uint64_t seed) : rng_(seed) {
    for (int i = 0; i < 6; ++i) {
      const Vec3 c(rng_.uniform(-1.5, 1.5), rng_.uniform(-1.5, 1.5), rng_.uniform(-0.6, 0.6));
      boxes_.push_back({c, c + Vec3(rng_.uniform(0.1, 0.6), rng_.uniform(0.1, 0.6), rng_.uniform(0.1, 0.4))});
    }
  }

  msgs::RegisteredFrame next(const msgs::Mid360Pattern& pattern) {
    const double u = rng_.uniform();
    if (++frame_ % 40 == 0) {
      position_ += Vec3(rng_.uniform(4.0, 8.0), rng_.uniform(-8.0, 8.0), 0.0);  // out of the window
    } else if (u < 0.5) {
      position_ += Vec3(rng_.normal(0.0, 0.25), rng_.normal(0.0, 0.25), rng_.normal(0.0, 0.12));
    }
    const Vec3 start = position_;
    const Vec3 end = position_ + Vec3(rng_.normal(0.0, 0.05), rng_.normal(0.0, 0.05), 0.0);
    msgs::RegisteredFrame f;
    f.timebase_ns = time_;
    f.stamp = time_ + kFramePeriod;
    f.sensor_trajectory = {{f.timebase_ns, poseAt(start)}, {f.stamp, poseAt(end)}};
    const int n = static_cast<int>(rng_.uniformIndex(300));
    for (int i = 0; i < n; ++i) {
      const auto offset = static_cast<std::uint32_t>(rng_.uniformIndex(kFramePeriod));
      Vec3 p;
      if (rng_.uniform() < 0.7) {
        const Box& b = boxes_[rng_.uniformIndex(boxes_.size())];
        p = b.min() + (b.max() - b.min()).cwiseProduct(Vec3(rng_.uniform(), rng_.uniform(), rng_.uniform()));
        p += Vec3(std::floor(position_.x() / 4.0) * 4.0, std::floor(position_.y() / 4.0) * 4.0, 0.0);
      } else {
        p = start + Vec3(rng_.normal(0.0, 1.5), rng_.normal(0.0, 1.5), rng_.normal(0.0, 0.7)) *
                        rng_.uniform(0.2, 2.5);
      }
      addPoint(f, p, offset);
    }
    const int invalid = static_cast<int>(rng_.uniformIndex(200));
    for (int i = 0; i < invalid; ++i) {
      f.invalid.push_back({static_cast<std::uint32_t>(rng_.uniformIndex(kFramePeriod)),
                           static_cast<std::uint8_t>(rng_.uniformIndex(pattern.config().lines))});
    }
    time_ += kFramePeriod;
    return f;
  }

 private:
  Rng rng_;
  std::vector<Box> boxes_;
  Vec3 position_ = Vec3(0.05, 0.05, 0.05);
  TimeNs time_ = 0;
  int frame_ = 0;
};

}  // namespace slopenav::mapping::test
