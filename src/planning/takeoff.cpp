#include "slopenav/planning/takeoff.hpp"

#include <algorithm>

namespace slopenav::planning {

namespace {

// The column's floor lies this far below the point the drone stood on (the estimate of a drone at
// rest may sit a little low), its roof this far above the hover point (room to settle).
constexpr double kFloorMargin = 0.1;
constexpr double kRoofMargin = 0.3;

}  // namespace

TakeoffPlan planTakeoff(const Vec3& ground, const Vec3& position, double yaw, const TakeoffParams& params,
                        TimeNs now) {
  TakeoffPlan plan;
  const Vec3 top = ground + Vec3(0.0, 0.0, params.height_m);
  plan.path.stamp = now;
  plan.path.points = {Vec3(ground.x(), ground.y(), std::min(position.z(), top.z())), top};
  plan.path.no_inflation_begin = 0;
  plan.path.goal = top;
  plan.path.yaw_reference = yaw;
  plan.path.reference_speed = params.speed_mps;

  plan.corridor.stamp = now;
  plan.corridor.seed = top;
  const double w = params.half_width_m;
  const double floor = ground.z() - kFloorMargin;
  const double roof = top.z() + kRoofMargin;
  plan.corridor.faces = {{Vec3::UnitX(), ground.x() + w}, {-Vec3::UnitX(), -(ground.x() - w)},
                         {Vec3::UnitY(), ground.y() + w}, {-Vec3::UnitY(), -(ground.y() - w)},
                         {Vec3::UnitZ(), roof},           {-Vec3::UnitZ(), -floor}};
  return plan;
}

bool takeoffBlocked(const mapping::MapQuery& map, const Vec3& ground, const TakeoffParams& params) {
  const double reach = params.half_width_m + params.clearance_m;
  const Vec3i lo = map.indexOf(ground - Vec3(reach, reach, kFloorMargin));
  const Vec3i hi =
      map.indexOf(ground + Vec3(reach, reach, params.height_m + kRoofMargin + params.clearance_m));
  for (int x = lo.x(); x <= hi.x(); ++x) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int z = lo.z(); z <= hi.z(); ++z) {
        if (map.occupancy(Vec3i(x, y, z)) == mapping::Occupancy::Occupied) return true;
      }
    }
  }
  return false;
}

}  // namespace slopenav::planning
