#include "slopenav/planning/planner_config.hpp"

namespace slopenav::planning {

PlannerConfig PlannerConfig::fromYaml(const ConfigNode& root) {
  PlannerConfig c;
  if (const auto node = root.optionalChild("joystick")) c.joystick = JoystickMappingParams::fromYaml(*node);
  if (const auto node = root.optionalChild("path_search")) c.path_search = PathSearchParams::fromYaml(*node);
  if (const auto node = root.optionalChild("corridor")) c.corridor = CorridorParams::fromYaml(*node);
  return c;
}

PlannerConfig PlannerConfig::load(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  PlannerConfig c = fromYaml(root);
  root.finish();
  return c;
}

}  // namespace slopenav::planning
