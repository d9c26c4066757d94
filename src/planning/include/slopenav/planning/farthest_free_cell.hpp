#pragma once
// FindFarestGrid of the paper's Algorithm 1: the farthest No Inflation cell visible from a start
// point along the straight segment to a target.
//
// The segment is walked with the exact cell traversal (common/voxel_traversal.hpp) from the
// start; the answer is the last No Inflation cell before the first inflated one, or the target
// itself when the whole segment is No Inflation. The end point returned lies on the segment, so
// the segment from the start to it crosses only the No Inflation cells walked before it: it is
// the midpoint of the segment's chord through the farthest cell (at most half a chord short of
// the cell's far side, and never on a cell boundary where rounding could flip the cell).

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::planning {

struct FarthestFreeCell {
  Vec3i cell = Vec3i::Zero();   ///< the farthest visible No Inflation cell
  Vec3 end = Vec3::Zero();      ///< end of the visible part of the segment
  bool reached_target = false;  ///< the whole segment is No Inflation (then end == target)
  bool start_inflated = false;  ///< the start cell itself is inflated: end == start, nothing visible
  int cells_walked = 0;
};

/// Both points finite. The start cell should be No Inflation (Algorithm 1 guarantees it).
FarthestFreeCell findFarthestFreeCell(const mapping::MapQuery& map, const Vec3& start, const Vec3& target);

}  // namespace slopenav::planning
