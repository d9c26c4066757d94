#pragma once
// The take-off: a vertical climb from where the drone stands to a hover above it, inside a column
// corridor, planned without the frontend. Standing on the ground the sensor sees neither the
// ground under the drone nor the sky straight above it (the Mid-360's field of view ends at
// -7 and +52 degrees), so the column is Unknown to the map: it is flown only when no cell of it
// is known to be Occupied. Choosing a clear spot to take off from is the pilot's job, as with any
// drone; the simulator's scenarios are checked for it.

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"
#include "slopenav/msgs/corridor.hpp"
#include "slopenav/msgs/reference_path.hpp"

namespace slopenav::planning {

struct TakeoffParams {
  double height_m = 1.0;      ///< climb above the point the drone stood on
  double speed_mps = 0.5;     ///< climb speed
  double half_width_m = 0.3;  ///< the column corridor: this far from its axis on each side
  double clearance_m = 0.3;   ///< known obstacles this close to the column block the take-off
};

struct TakeoffPlan {
  msgs::ReferencePath path;
  msgs::Corridor corridor;
};

/// The climb from `position` to `ground + (0, 0, height)`, with yaw held at `yaw`.
TakeoffPlan planTakeoff(const Vec3& ground, const Vec3& position, double yaw, const TakeoffParams& params,
                        TimeNs now);

/// True when the map knows an Occupied cell within clearance_m of the column above `ground`.
bool takeoffBlocked(const mapping::MapQuery& map, const Vec3& ground, const TakeoffParams& params);

}  // namespace slopenav::planning
