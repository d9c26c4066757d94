#pragma once
// Every parameter of the planner's frontend, as read from config/planner.yaml.

#include <filesystem>

#include "slopenav/common/config.hpp"
#include "slopenav/planning/corridor_generator.hpp"
#include "slopenav/planning/joystick_mapping.hpp"
#include "slopenav/planning/reference_path_search.hpp"

namespace slopenav::planning {

struct PlannerConfig {
  JoystickMappingParams joystick;
  PathSearchParams path_search;
  CorridorParams corridor;

  /// Reads the sections `joystick`, `path_search` and `corridor` (each optional: absent means
  /// defaults). The caller calls root.finish().
  static PlannerConfig fromYaml(const ConfigNode& root);
  /// Loads a whole file and rejects unknown keys.
  static PlannerConfig load(const std::filesystem::path& file);
};

}  // namespace slopenav::planning
