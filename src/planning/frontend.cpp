#include "slopenav/planning/frontend.hpp"

namespace slopenav::planning {

Frontend::Frontend(const PlannerConfig& config)
    : joystick_(config.joystick), path_search_(config.path_search), corridor_(config.corridor) {}

void Frontend::plan(const mapping::MapQuery& map, const msgs::Odometry& odometry,
                    const msgs::JoystickCommand& joystick, FrontendOutput& output) {
  output.path.status = PathSearchStatus::NotRun;
  output.path.path.points.clear();
  output.corridor.status = CorridorStatus::NotRun;
  output.corridor.corridor.faces.clear();

  output.local_goal = joystick_.map(joystick, odometry.position, yawOf(odometry.orientation));
  if (!output.local_goal.valid()) return;
  path_search_.search(map, odometry.position, output.local_goal, odometry.stamp, output.path);
  if (!output.path.usable()) return;
  corridor_.generate(map, output.path.path, odometry.position, odometry.stamp, output.corridor);
}

}  // namespace slopenav::planning
