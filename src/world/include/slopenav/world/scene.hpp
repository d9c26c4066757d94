#pragma once
// Ray casting and exact distances against a world: static geometry in an Embree 3 scene
// (triangles, and round linear curves so that a 1 cm wire is hit exactly when a beam passes
// within its radius), moving actors evaluated analytically at the query time.
//
// Every const method is thread-safe: a campaign may query several scenes, or one scene, from
// several threads. Each Scene owns its Embree device; there is no global state.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/world/world.hpp"

namespace slopenav::world {

struct RayHit {
  double distance = 0.0;  ///< along the unit direction, m
  ObjectKind kind = ObjectKind::Terrain;
  float reflectivity = 0.0f;
  float thickness_m = 0.0f;  ///< curve or actor-capsule diameter at the hit; 0 for meshes
  std::uint32_t object_id = 0;
};

struct NearestObstacle {
  /// Distance from the query point to the closest surface; negative inside a curve or an
  /// actor's capsule (penetration depth); +inf when nothing lies within the search radius.
  double distance = std::numeric_limits<double>::infinity();
  Vec3 point = Vec3::Zero();  ///< closest surface point
  ObjectKind kind = ObjectKind::Terrain;
  std::uint32_t object_id = 0;
};

struct BodyContact {
  /// Smallest (distance - radius) over the spheres: <= 0 is contact. +inf when nothing lies
  /// within the search radius of any sphere.
  double clearance = std::numeric_limits<double>::infinity();
  Vec3 point = Vec3::Zero();  ///< closest surface point to that sphere
  ObjectKind kind = ObjectKind::Terrain;
  std::uint32_t object_id = 0;
  int sphere_index = -1;
};

/// One ray of a batch. `id` keys the deterministic pass-through decisions of partial
/// occluders (nets, foliage): the same id always passes through the same leaves.
struct RayQuery {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  ///< unit
  double max_range = 100.0;
  std::uint64_t id = 0;
  /// A camera's view rather than a LiDAR beam's: partial occluders (foliage) are surfaces that
  /// stop the ray, never passed through.
  bool opaque_partial_occluders = false;
};

/// What a world object is, by object id.
struct ObjectInfo {
  ObjectKind kind = ObjectKind::Terrain;
  float reflectivity = 0.0f;
  float return_probability = 1.0f;
};

class Scene {
 public:
  /// Builds the Embree scene once; copies what it needs (the world may be discarded after).
  explicit Scene(const World& world);
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Nearest hit, within max_range, among static geometry and actors at time t. Beams pass
  /// through a partial occluder's triangle when unitFromHash(hashOf(ray_id, object, triangle))
  /// >= its return probability.
  std::optional<RayHit> intersect(const Vec3& origin, const Vec3& unit_dir, double max_range,
                                  std::uint64_t ray_id, TimeNs t) const;
  /// The same for any ray query (e.g. one with opaque partial occluders), actors at time t.
  std::optional<RayHit> intersect(const RayQuery& ray, TimeNs t) const;

  /// The shapes of all actors at time t (to freeze them for a batch of rays).
  void actorShapesAt(TimeNs t, std::vector<ActorShape>& shapes) const;

  /// A batch of rays against the static geometry and the given frozen actor shapes (from
  /// actorShapesAt; an empty span means static geometry only); hits[i] answers rays[i]. The
  /// same answers as the single-ray intersect() at the time the shapes were taken, without
  /// evaluating the actors for every ray.
  void intersect(std::span<const RayQuery> rays, std::span<const ActorShape> actors,
                 std::span<std::optional<RayHit>> hits) const;

  /// Exact closest surface within search_radius (triangles and round curves exactly, actors at
  /// time t included). Nets and foliage count as solid here: touching a net is a collision.
  NearestObstacle nearest(const Vec3& p, double search_radius, TimeNs t) const;
  /// The same among all objects but the `ignored` ones (e.g. the ground a drone rests on, or the
  /// actors when only the static world counts).
  NearestObstacle nearest(const Vec3& p, double search_radius, TimeNs t,
                          std::span<const std::uint32_t> ignored) const;

  /// Smallest (distance - radius) over world-frame spheres approximating a body.
  BodyContact bodyClearance(const std::vector<Sphere>& body_spheres, TimeNs t,
                            double search_radius = 10.0) const;

  const ObjectInfo& object(std::uint32_t object_id) const;
  std::size_t objectCount() const;
  std::size_t triangleCount() const;
  std::size_t curveSegmentCount() const;
  std::size_t actorCount() const;
  const Aabb& bounds() const;
  /// Highest reflectivity of any object (bounds the useful ray length of a sensor).
  float maxReflectivity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slopenav::world
