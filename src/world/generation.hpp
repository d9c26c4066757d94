#pragma once
// Internal building blocks of the world generator.

#include <optional>
#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/world.hpp"
#include "slopenav/world/world_generator.hpp"
#include "slopenav/world/world_spec.hpp"

namespace slopenav::world::detail {

/// Distances to the inspection route (a polyline), with a per-segment box test so that far
/// geometry costs almost nothing.
class RouteClearance {
 public:
  /// The route's legs, and the vertical column below the take-off point when there is one.
  RouteClearance(const std::vector<Vec3>& route, const std::optional<Vec3>& takeoff_point);
  /// Distance from the segment [a, b] to the route; any value >= limit means "at least limit".
  double distance(const Vec3& a, const Vec3& b, double limit) const;
  double distance(const Vec3& p, double limit) const { return distance(p, p, limit); }
  /// True when the segment keeps at least `clearance` from the route.
  bool clear(const Vec3& a, const Vec3& b, double clearance) const {
    return distance(a, b, clearance) >= clearance;
  }

 private:
  struct Leg {
    Vec3 a, b;
    Aabb box;
  };
  std::vector<Leg> legs_;
};

/// Ground areas reserved for structures (barrier, stairs, scaffolds, boxes), as 2-D capsules,
/// where no tree or stone is placed.
class KeepOut {
 public:
  void add(const Vec2& a, const Vec2& b, double radius) { zones_.push_back({a, b, radius}); }
  bool blocks(const Vec2& p, double radius) const;

 private:
  struct Zone {
    Vec2 a, b;
    double radius;
  };
  std::vector<Zone> zones_;
};

/// What every element builder needs.
struct GenerationContext {
  const WorldSpec& spec;
  const TerrainField& terrain;
  const RouteClearance& route;
  const KeepOut& keep_out;
  World& world;
};

// Geometry helpers.
void appendBox(TriangleMesh& mesh, const Vec3& center, const Vec3& half_size, double yaw);
void appendQuad(TriangleMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
Curve rod(ObjectKind kind, double reflectivity, const Vec3& a, const Vec3& b, double radius);
Vec3 randomUnitVector(Rng& rng);
Vec3 randomInUnitBall(Rng& rng);
Vec3 lift(const Vec2& xy, double z);

// Element builders (each appends to ctx.world).
/// Trees (trunks, branches, foliage) and the vines hanging from their branches.
void addVegetation(const GenerationContext& ctx, Rng rng);
void addStones(const GenerationContext& ctx, Rng rng);
void addBarrier(const GenerationContext& ctx, const BarrierSpec& barrier);
void addNetPanel(const GenerationContext& ctx, const NetPanelSpec& panel);
void addRope(const GenerationContext& ctx, const RopeSpec& rope);
void addScaffold(const GenerationContext& ctx, const ScaffoldSpec& scaffold);
void addBox(const GenerationContext& ctx, const BoxSpec& box);
void addStairs(const GenerationContext& ctx, const StairsSpec& stairs);

}  // namespace slopenav::world::detail
