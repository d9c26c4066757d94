#include "slopenav/sim/scenario_geometry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "slopenav/world/solids.hpp"
#include "slopenav/world/world_generator.hpp"

namespace slopenav::sim {

namespace {

std::string at(const Vec3& p) { return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z()); }

// Spacing of the points checked along the take-off column, m.
constexpr double kColumnStep_m = 0.05;

bool canCarryTheDrone(world::ObjectKind kind) {
  using world::ObjectKind;
  return kind == ObjectKind::Terrain || kind == ObjectKind::Box || kind == ObjectKind::Stone ||
         kind == ObjectKind::Stairs;
}

class GeometryCheck {
 public:
  GeometryCheck(const Scenario& scenario, const world::World& world, const world::Scene& scene, double size)
      : scenario_(scenario),
        world_(world),
        scene_(scene),
        terrain_(scenario.world.world.terrain, scenario.world.seed),
        size_(size) {
    for (std::uint32_t id = world.firstActorId(); id < scene.objectCount(); ++id) actors_.push_back(id);
    for (std::uint32_t id = 0; id < world.meshes.size(); ++id) {
      if (world.meshes[id].kind == world::ObjectKind::Terrain) terrain_ids_.push_back(id);
    }
  }

  // Free space around one point the drone hovers at.
  void point(const std::string& key, const Vec3& p, bool with_actors) const {
    const world::TerrainSpec& t = scenario_.world.world.terrain;
    if (!terrain_.contains(p.head<2>())) {
      fail(key, p,
           fmt::format("off the terrain, which spans x [{:g}, {:g}] m and y [{:g}, {:g}] m", t.min_xy.x(),
                       t.max_xy.x(), t.min_xy.y(), t.max_xy.y()));
    }
    const double height = p.z() - terrain_.height(p.head<2>());
    if (height < 0.0) fail(key, p, fmt::format("{:.2f} m under the ground", -height));
    if (height < size_) {
      fail(key, p,
           fmt::format("only {:.2f} m above the ground, less than the drone's size ({:.2f} m)", height,
                       size_));
    }
    if (const auto solid = world::solidContaining(world_, p)) fail(key, p, "inside a " + name(*solid));
    const world::NearestObstacle n =
        scene_.nearest(p, size_, 0, with_actors ? std::span<const std::uint32_t>() : actors_);
    if (n.distance <= 0.0) fail(key, p, "inside a " + name(n.object_id));
    if (n.distance <= size_) {
      fail(key, p,
           fmt::format("{:.2f} m from a {} at {}, within the drone's size ({:.2f} m)", n.distance,
                       name(n.object_id), at(n.point), size_));
    }
  }

  // The vertical climb from what the drone rests on below the start up to the start.
  void takeOffColumn(const std::string& key, const Vec3& start) const {
    const double ground_z = terrain_.height(start.head<2>());
    world::RayQuery down{start, -Vec3::UnitZ(), start.z() - ground_z + 1.0, 0, true};
    const std::optional<world::RayHit> below = scene_.intersect(down, 0);
    if (!below) fail(key, start, "nothing below it to take off from");
    if (!canCarryTheDrone(below->kind)) {
      fail(key, start,
           fmt::format("a {} lies {:.2f} m below it, in the take-off column (the drone rests on the ground "
                       "below the start and climbs to it)",
                       name(below->object_id), below->distance));
    }
    // Resting and climbing, the drone is near the ground it leaves: the object it rests on and the
    // terrain do not count here (the start itself is checked against them).
    std::vector<std::uint32_t> ground = terrain_ids_;
    ground.push_back(below->object_id);
    const double rest_z = start.z() - below->distance;
    const int samples = std::max(1, static_cast<int>(std::ceil(below->distance / kColumnStep_m)));
    world::NearestObstacle closest;
    for (int k = 0; k <= samples; ++k) {
      const Vec3 q(start.x(), start.y(), rest_z + below->distance * k / samples);
      const world::NearestObstacle n = scene_.nearest(q, size_, 0, ground);
      if (n.distance < closest.distance) closest = n;
    }
    if (closest.distance <= size_) {
      fail(key, start,
           fmt::format(
               "the take-off column from the {} at z = {:.2f} m up to it passes {:.2f} m from a {} at {}, "
               "within the drone's size ({:.2f} m)",
               name(below->object_id), rest_z, closest.distance, name(closest.object_id), at(closest.point),
               size_));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& key, const Vec3& p, const std::string& what) const {
    const std::string source =
        scenario_.file.empty() ? fmt::format("scenario '{}'", scenario_.name) : scenario_.file.string();
    throw ConfigError(fmt::format("{}: key '{}' = {}: {}", source, key, at(p), what));
  }
  std::string name(std::uint32_t object_id) const {
    return fmt::format("{} (object {})", world::toString(scene_.object(object_id).kind), object_id);
  }

  const Scenario& scenario_;
  const world::World& world_;
  const world::Scene& scene_;
  world::TerrainField terrain_;
  double size_;
  std::vector<std::uint32_t> actors_;
  std::vector<std::uint32_t> terrain_ids_;
};

}  // namespace

void checkScenarioGeometry(const Scenario& scenario, const world::World& world, const world::Scene& scene,
                           double drone_size_m) {
  const GeometryCheck check(scenario, world, scene, drone_size_m);
  const std::vector<Vec3>& route = scenario.world.world.route;  // the start, then the waypoints
  check.point("start.position", scenario.world.start_position, true);
  check.takeOffColumn("start.position", scenario.world.start_position);
  for (std::size_t i = 1; i < route.size(); ++i)
    check.point(fmt::format("pilot.waypoints[{}].p", i - 1), route[i], false);
}

void checkScenarioGeometry(const Scenario& scenario, double drone_size_m) {
  const world::World world = world::buildScenarioWorld(scenario.world);
  checkScenarioGeometry(scenario, world, world::Scene(world), drone_size_m);
}

}  // namespace slopenav::sim
