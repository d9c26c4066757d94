#include "slopenav/world/world_generator.hpp"

#include <cmath>

#include "generation.hpp"

namespace slopenav::world {

namespace {

// Sub-streams of the world seed, one per randomised element.
constexpr std::uint64_t kVegetationStream = 1;
constexpr std::uint64_t kStonesStream = 2;

detail::KeepOut keepOutOf(const WorldSpec& spec, const TerrainField& terrain) {
  detail::KeepOut k;
  for (const auto& b : spec.barriers) {
    k.add(b.from, b.to, 1.5);
    if (b.inclined_ropes) {
      const Vec2 up = terrain.uphill() * b.anchor_distance_m;
      k.add(b.from, b.from + up, 0.8);
      k.add(b.to, b.to + up, 0.8);
      k.add(b.from + up, b.to + up, 0.8);
    }
  }
  for (const auto& s : spec.stairs) k.add(s.from, s.to, 0.5 * s.width_m + 0.8);
  for (const auto& s : spec.scaffolds) {
    const Vec2 ex(std::cos(s.yaw), std::sin(s.yaw)), ey(-std::sin(s.yaw), std::cos(s.yaw));
    const Vec2 center = s.position + 0.5 * (ex * s.size_m.x() + ey * s.size_m.y());
    k.add(center, center, 0.5 * s.size_m.head<2>().norm() + 0.8);
  }
  for (const auto& b : spec.boxes) k.add(b.position, b.position, 0.5 * b.size_m.head<2>().norm() + 0.5);
  return k;
}

}  // namespace

World generateWorld(const WorldSpec& spec, std::uint64_t seed) {
  World world;
  const TerrainField terrain(spec.terrain, seed);
  world.meshes.push_back(terrain.mesh());
  const detail::RouteClearance route(spec.route, spec.takeoff_point);
  const detail::KeepOut keep_out = keepOutOf(spec, terrain);
  const detail::GenerationContext ctx{spec, terrain, route, keep_out, world};
  for (const auto& b : spec.barriers) detail::addBarrier(ctx, b);
  for (const auto& n : spec.nets) detail::addNetPanel(ctx, n);
  for (const auto& r : spec.ropes) detail::addRope(ctx, r);
  for (const auto& s : spec.scaffolds) detail::addScaffold(ctx, s);
  for (const auto& b : spec.boxes) detail::addBox(ctx, b);
  for (const auto& s : spec.stairs) detail::addStairs(ctx, s);
  const Rng root(seed);
  detail::addVegetation(ctx, root.fork(kVegetationStream));
  detail::addStones(ctx, root.fork(kStonesStream));
  world.updateBounds();
  return world;
}

}  // namespace slopenav::world
