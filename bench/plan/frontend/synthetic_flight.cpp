// The synthetic dense-vegetation flight of the frontend benchmark.
//
// World: a forest floor sloping up along +x, trunks (vertical cylinders) with branches, shrubs
// and hanging vines, rasterised into a solid grid at the map's resolution (thin parts at least
// one cell thick). A trail along y = 0 is kept clear of trunks and most branches. The map is
// built as a LiDAR-inertial system would: the Mid-360 scan pattern (msgs/mid360_pattern.hpp),
// mounted pitched 30 degrees nose-down so that the ground ahead and the space around the drone
// get seen, cast from viewpoints along the trail; a hit marks its cell Occupied, the cells
// before it Free, a beam without a return clears up to the 10 m range. Everything else stays
// Unknown, so frontiers are real shadow boundaries.

#include <algorithm>
#include <cmath>

#include "dense_grid_map.hpp"
#include "plan_frontend_bench.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/voxel_traversal.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"

namespace slopenav::bench {

using mapping::Occupancy;
using planning::testing::DenseGridMap;

namespace {

constexpr double kResolution = 0.1;
const Vec3i kWindowMin(-80, -60, -20);  // cells: x in [-8, 8), y in [-6, 6), z in [-2, 5) m
const Vec3i kWindowSize(160, 120, 70);
constexpr double kTrailStart = -6.5, kTrailEnd = 6.5;  // m along x
constexpr double kFlightHeight = 1.2;                  // m above the floor
constexpr double kRayRange = 10.0;                     // m
constexpr int kFiringsPerViewpoint = 20'000;           // 0.1 s of the Mid-360
constexpr double kViewpointSpacing = 0.4;              // m along the trail

double floorHeight(double x, double y) { return 0.12 * x + 0.15 * std::sin(0.8 * y); }

Vec3 trailPoint(double x) { return {x, 0.0, floorHeight(x, 0.0) + kFlightHeight}; }

/// Distance from p to the trail line (approximated by the vertical offset from its height).
double distanceToTrail(const Vec3& p) { return std::hypot(p.y(), p.z() - trailPoint(p.x()).z()); }

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

/// The world's solid cells over the map window.
class SolidGrid {
 public:
  SolidGrid() : cells_(static_cast<std::size_t>(kWindowSize.prod()), 0) {}

  bool solid(const Vec3i& idx) const { return inside(idx) && cells_[linear(idx)] != 0; }

  void addFloor() {
    forEachCell(kWindowMin, kWindowMin + kWindowSize - Vec3i::Ones(), [&](const Vec3i& idx, const Vec3& c) {
      if (c.z() < floorHeight(c.x(), c.y())) cells_[linear(idx)] = 1;
    });
  }
  /// A capsule a -> b of `radius`, at least one cell thick.
  void addCapsule(const Vec3& a, const Vec3& b, double radius) {
    const double r = std::max(radius, 0.6 * kResolution);
    const Vec3i lo = cellIndexOf(a.cwiseMin(b) - Vec3::Constant(r), kResolution);
    const Vec3i hi = cellIndexOf(a.cwiseMax(b) + Vec3::Constant(r), kResolution);
    forEachCell(lo, hi, [&](const Vec3i& idx, const Vec3& c) {
      if (distanceToSegment(c, a, b) <= r) cells_[linear(idx)] = 1;
    });
  }
  void addBall(const Vec3& center, double radius) { addCapsule(center, center + Vec3(1e-9, 0, 0), radius); }

 private:
  template <typename Fn>
  void forEachCell(const Vec3i& lo, const Vec3i& hi, Fn&& fn) {
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) {
          const Vec3i idx(x, y, z);
          if (inside(idx)) fn(idx, cellCenterOf(idx, kResolution));
        }
  }
  static bool inside(const Vec3i& idx) {
    return (idx.array() >= kWindowMin.array()).all() &&
           (idx.array() < (kWindowMin + kWindowSize).array()).all();
  }
  static std::size_t linear(const Vec3i& idx) {
    const Vec3i l = idx - kWindowMin;
    return (static_cast<std::size_t>(l.z()) * kWindowSize.y() + l.y()) * kWindowSize.x() + l.x();
  }
  std::vector<std::uint8_t> cells_;
};

SolidGrid makeForest(Rng& rng) {
  SolidGrid world;
  world.addFloor();
  const auto groundAt = [](double x, double y) { return Vec3(x, y, floorHeight(x, y)); };
  // Trunks (about one per 6 m^2 off the trail), each with a few branches.
  for (int i = 0; i < 32; ++i) {
    const double x = rng.uniform(-8.0, 8.0), y = rng.uniform(-6.0, 6.0);
    if (std::fabs(y) < 1.3) continue;  // the trail
    const Vec3 base = groundAt(x, y) - Vec3(0, 0, 0.2);
    world.addCapsule(base, base + Vec3(0, 0, 7.0), rng.uniform(0.06, 0.22));
    const int branches = static_cast<int>(rng.uniformIndex(5));
    for (int k = 0; k < branches; ++k) {
      const Vec3 from = groundAt(x, y) + Vec3(0, 0, rng.uniform(1.0, 3.5));
      const double azimuth = rng.uniform(0.0, 2.0 * kPi), elevation = rng.uniform(-0.3, 0.6);
      const Vec3 to =
          from + rng.uniform(0.6, 1.8) * Vec3(std::cos(azimuth) * std::cos(elevation),
                                              std::sin(azimuth) * std::cos(elevation), std::sin(elevation));
      if (distanceToTrail(to) < 1.0 || distanceToTrail(0.5 * (from + to)) < 1.0) continue;
      world.addCapsule(from, to, rng.uniform(0.015, 0.05));
    }
  }
  // Shrubs, some close to the trail under the flight height.
  for (int i = 0; i < 45; ++i) {
    const double x = rng.uniform(-8.0, 8.0), y = rng.uniform(-6.0, 6.0);
    if (std::fabs(y) < 0.6) continue;
    world.addBall(groundAt(x, y) + Vec3(0, 0, rng.uniform(-0.1, 0.3)), rng.uniform(0.25, 0.6));
  }
  // Vines hanging beside the trail.
  for (int i = 0; i < 12; ++i) {
    const double x = rng.uniform(kTrailStart, kTrailEnd),
                 y = (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(1.0, 2.0);
    const Vec3 top = groundAt(x, y) + Vec3(0, 0, 3.5);
    world.addCapsule(top, top - Vec3(0, 0, rng.uniform(1.5, 3.0)), 0.015);
  }
  return world;
}

}  // namespace

struct SyntheticFlight::Maps {
  std::vector<DenseGridMap> stages;
};

SyntheticFlight::SyntheticFlight(const SyntheticFlightOptions& options) : maps_(std::make_unique<Maps>()) {
  Rng rng(options.seed);
  Rng world_rng = rng.fork(1), pilot_rng = rng.fork(2);
  const SolidGrid world = makeForest(world_rng);
  DenseGridMap scanned(kWindowMin, kWindowSize, kResolution);  // everything Unknown
  const msgs::Mid360Pattern pattern;
  const Quat mount = Quat(Eigen::AngleAxisd(degToRad(30.0), Vec3::UnitY()));  // nose-down

  std::uint64_t firing = 0;
  const auto scanFrom = [&](const Vec3& origin) {
    for (int i = 0; i < kFiringsPerViewpoint; ++i, ++firing) {
      const Vec3 d = mount * pattern.direction(pattern.firingTime(firing), pattern.firingLine(firing));
      traverseSegment(origin, origin + kRayRange * d, kResolution, [&](const Vec3i& cell) {
        if (!scanned.inWindow(cell)) return false;
        if (world.solid(cell)) {
          scanned.set(cell, Occupancy::Occupied);
          return false;
        }
        if (scanned.occupancy(cell) != Occupancy::Occupied) scanned.set(cell, Occupancy::Free);
        return true;
      });
    }
  };

  // Take-off hover at the trail's start, then the flight, one map snapshot per stage.
  for (int i = 0; i < 5; ++i) scanFrom(trailPoint(kTrailStart));
  double x = kTrailStart;
  const int stages = std::max(options.stages, 1);
  maps_->stages.reserve(static_cast<std::size_t>(stages));
  for (int s = 0; s < stages; ++s) {
    const double stage_end = kTrailStart + (kTrailEnd - kTrailStart) * (s + 1) / stages;
    for (; x <= stage_end + 1e-9; x += kViewpointSpacing) scanFrom(trailPoint(x));
    maps_->stages.push_back(scanned);
    DenseGridMap& map = maps_->stages.back();
    map.updateDerived(options.r_occ, options.r_unk);
    // The pilot near the latest viewpoint, pushing on mostly forward with every gain setting.
    for (int k = 0; k < options.problems_per_stage; ++k) {
      FrontendProblem p;
      p.map = &map;
      p.odometry.stamp = fromSeconds(10.0 * s + 0.1 * k);
      p.odometry.position = trailPoint(stage_end - pilot_rng.uniform(0.0, 0.8)) +
                            Vec3(0.0, pilot_rng.uniform(-0.4, 0.4), pilot_rng.uniform(-0.2, 0.3));
      p.odometry.orientation = yawRotation(pilot_rng.uniform(-0.3, 0.3));
      p.joystick.stamp = p.odometry.stamp;
      p.joystick.forward = pilot_rng.uniform(0.3, 1.0);
      p.joystick.left = pilot_rng.uniform(-0.5, 0.5);
      p.joystick.up = pilot_rng.uniform(-0.3, 0.3);
      p.joystick.yaw = pilot_rng.uniform(-0.3, 0.3);
      p.joystick.gain_level = static_cast<int>(pilot_rng.uniformIndex(3));
      problems_.push_back(p);
    }
  }
}

SyntheticFlight::~SyntheticFlight() = default;

nlohmann::json SyntheticFlight::describe() const {
  nlohmann::json j;
  j["resolution_m"] = kResolution;
  const mapping::Box w = maps_->stages.front().windowBounds();
  j["window_m"] = {w.sizes().x(), w.sizes().y(), w.sizes().z()};
  j["stages"] = maps_->stages.size();
  std::size_t occupied = 0, frontier = 0, unknown = 0;
  const DenseGridMap& last = maps_->stages.back();
  std::vector<Vec3> cells;
  last.collectObstacleCells(w, mapping::ObstacleCells::OccupiedAndFrontier, cells);
  frontier = cells.size();
  cells.clear();
  last.collectObstacleCells(w, mapping::ObstacleCells::OccupiedAndUnknown, cells);
  unknown = cells.size();
  for (int z = last.minIndex().z(); z <= last.maxIndex().z(); ++z)
    for (int y = last.minIndex().y(); y <= last.maxIndex().y(); ++y)
      for (int x = last.minIndex().x(); x <= last.maxIndex().x(); ++x) {
        occupied += last.occupancy(Vec3i(x, y, z)) == Occupancy::Occupied;
      }
  j["last_map_occupied_cells"] = occupied;
  j["last_map_frontier_cells"] = frontier - occupied;
  j["last_map_unknown_cells"] = unknown - occupied;
  return j;
}

}  // namespace slopenav::bench
