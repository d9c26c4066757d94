#pragma once
// The world half of a scenario file (config/scenarios/<name>.yaml): its seed, `world:`,
// `actors:`, the drone's start and the pilot's route, which the generator keeps clear.
//
// Only the world's sections are read here; the other sections (pilot script, planner
// overrides) stay with their owners, and whoever reads the whole file calls finish() on it,
// which then validates `world:` and `actors:` completely (unknown keys, types and ranges).

#include <cstdint>
#include <filesystem>
#include <vector>

#include "slopenav/common/config.hpp"
#include "slopenav/world/world.hpp"
#include "slopenav/world/world_spec.hpp"

namespace slopenav::world {

struct ScenarioWorldSpec {
  std::uint64_t seed = 1;
  WorldSpec world;  ///< world.route = start position followed by the pilot's waypoints
  std::vector<Actor> actors;
  /// Where the pilot takes off to (with start_on_ground) or where the drone hovers at the start.
  Vec3 start_position = Vec3::Zero();
  double start_yaw = 0.0;
  /// The drone stands on the ground (or whatever surface is) below start_position, and takes
  /// off; false spawns it hovering there (for tests of other things than the start).
  bool start_on_ground = true;
};

ScenarioWorldSpec readScenarioWorld(const ConfigNode& scenario_root);

/// generateWorld(spec.world, spec.seed) with the scenario's actors.
World buildScenarioWorld(const ScenarioWorldSpec& spec);

/// Length of a polyline (e.g. a route), m.
double polylineLength(const std::vector<Vec3>& points);

}  // namespace slopenav::world
