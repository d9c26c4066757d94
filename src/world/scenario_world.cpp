#include "slopenav/world/scenario_world.hpp"

#include <limits>

#include "slopenav/common/config.hpp"
#include "slopenav/world/world_generator.hpp"

namespace slopenav::world {

ScenarioWorldSpec readScenarioWorld(const ConfigNode& root) {
  ScenarioWorldSpec s;
  int seed = 1;
  root.read("seed", seed, 0, std::numeric_limits<int>::max());
  s.seed = static_cast<std::uint64_t>(seed);
  const ConfigNode start = root.child("start");
  start.require("position");
  start.read("position", s.start_position, Range::closed(-1e4, 1e4));
  start.readDegrees("yaw_deg", s.start_yaw, Range::closed(-360.0, 360.0));
  start.read("on_ground", s.start_on_ground);
  const ConfigNode world = root.child("world");
  s.world = WorldSpec::fromYaml(world);
  const std::vector<ConfigNode> actors = root.childList("actors");
  s.actors = actorsFromYaml(actors);
  if (s.start_on_ground) s.world.takeoff_point = s.start_position;
  s.world.route.push_back(s.start_position);
  if (auto pilot = root.optionalChild("pilot")) {
    for (const ConfigNode& w : pilot->childList("waypoints")) {
      w.require("p");
      Vec3 p = Vec3::Zero();
      w.read("p", p, Range::closed(-1e4, 1e4));
      s.world.route.push_back(p);
    }
  }
  return s;
}

World buildScenarioWorld(const ScenarioWorldSpec& spec) {
  World w = generateWorld(spec.world, spec.seed);
  w.actors = spec.actors;
  return w;
}

double polylineLength(const std::vector<Vec3>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace slopenav::world
