#pragma once
// The narrow, read-only interface through which the planner reads the maps.
//
// Cells are addressed by world index: cell i along an axis covers [i * res, (i + 1) * res)
// (see common/voxel_traversal.hpp). The maps only hold a robot-centred window; everything
// outside it is Unknown, hence Unknown Inflation, and never aliases a cell inside.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/common/voxel_traversal.hpp"

namespace slopenav::mapping {

/// State of a cell of the probability map (the paper's Occupied / Unknown / Known Free).
enum class Occupancy : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// State of a cell of the inflated map (the paper's Table of inflated-map states).
enum class Inflation : std::uint8_t {
  None = 0,      ///< No Inflation: N_occ = 0 and N_unk = 0
  Unknown = 1,   ///< Unknown Inflation: N_occ = 0 and N_unk > 0
  Occupied = 2,  ///< Occupied Inflation: N_occ > 0
};

/// Which cells a corridor generator treats as obstacles.
enum class ObstacleCells : std::uint8_t {
  OccupiedAndFrontier,  ///< the paper's choice
  OccupiedAndUnknown,   ///< every Unknown cell: the costly alternative, for comparison
};

using Box = Eigen::AlignedBox3d;

class MapQuery {
 public:
  virtual ~MapQuery() = default;

  virtual double resolution() const = 0;
  Vec3i indexOf(const Vec3& p) const { return cellIndexOf(p, resolution()); }
  Vec3 centerOf(const Vec3i& idx) const { return cellCenterOf(idx, resolution()); }

  /// World-frame box covered by the current window.
  virtual Box windowBounds() const = 0;
  virtual bool inWindow(const Vec3i& idx) const = 0;

  /// Probability-map state; Unknown outside the window.
  virtual Occupancy occupancy(const Vec3i& idx) const = 0;
  /// Inflated-map state; Unknown inflation outside the window.
  virtual Inflation inflation(const Vec3i& idx) const = 0;
  /// An Unknown cell with at least one, but not all 27, Known Free cells among itself and its
  /// 26 neighbours. False outside the window.
  virtual bool isFrontier(const Vec3i& idx) const = 0;

  /// Appends the centres of the obstacle cells (per `which`) inside `box`, clipped to the window.
  virtual void collectObstacleCells(const Box& box, ObstacleCells which, std::vector<Vec3>& out) const = 0;

  /// First cell along the segment a -> b (exact traversal, a's cell included) whose inflated
  /// state is not None; nullopt when the whole segment is No Inflation.
  virtual std::optional<Vec3i> firstInflatedOnSegment(const Vec3& a, const Vec3& b) const = 0;

  /// Time of the frame that last changed the map (0 before any); for staleness checks.
  virtual TimeNs lastUpdateStamp() const = 0;
};

}  // namespace slopenav::mapping
