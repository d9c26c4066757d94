#pragma once
// The planner's frontend, one 10 Hz tick: joystick -> local goal -> reference path (Algorithm 1)
// -> safe flight corridor. Each stage reports its own status; a stage runs only when the one
// before it produced something usable, so the caller can tell exactly what failed and count it.

#include "slopenav/mapping/map_query.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/planning/corridor_generator.hpp"
#include "slopenav/planning/joystick_mapping.hpp"
#include "slopenav/planning/planner_config.hpp"
#include "slopenav/planning/reference_path_search.hpp"

namespace slopenav::planning {

struct FrontendOutput {
  LocalGoal local_goal;
  PathSearchResult path;    ///< status NotRun when the joystick input was invalid
  CorridorResult corridor;  ///< status NotRun when no usable path was found

  /// A path and a corridor the backend can fly; otherwise the caller brakes.
  bool ok() const { return local_goal.valid() && path.usable() && corridor.ok(); }
};

class Frontend {
 public:
  explicit Frontend(const PlannerConfig& config = {});

  /// One tick at `odometry.stamp`. `output` is overwritten; its buffers are reused.
  void plan(const mapping::MapQuery& map, const msgs::Odometry& odometry,
            const msgs::JoystickCommand& joystick, FrontendOutput& output);

 private:
  JoystickMapping joystick_;
  ReferencePathSearch path_search_;
  CorridorGenerator corridor_;
};

}  // namespace slopenav::planning
