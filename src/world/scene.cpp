#include "slopenav/world/scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/distance.hpp"

namespace slopenav::world {

namespace {

// Embree geometry ids: all solid triangles, all partial-occluder triangles (with a filter), all
// curve segments. Merging objects into three geometries keeps the scene flat and fast; per
// primitive tables map a hit back to its object.
constexpr unsigned kSolidGeometry = 0;
constexpr unsigned kPartialGeometry = 1;
constexpr unsigned kCurveGeometry = 2;

// Longest piece of a curve segment in the Embree scene (see Impl::piecesOf). Measured on
// mavic-bench (docs/world.md): 0.5 m gives +5 % rays/s, 0.25 m +8 %, 0.12 m no more.
constexpr double kMaxCurvePiece_m = 0.25;

// Embree 3.13's acceleration structure for curves: a 4-wide BVH of oriented boxes over curve4i
// leaves instead of the default 8-wide one over curve8v, +5 % rays/s on mavic-bench with the
// pieces above. Embree then uses its plain (not watertight) curve intersector; the robust scene
// flag below is kept for the triangles, where it matters. An Embree without this structure stops
// the scene build with an error (never a silent fallback).
constexpr const char* kEmbreeDeviceConfig = "hair_accel=bvh4obb.virtualcurve4i";

// The intersect context handed to Embree, extended with the batch's rays so that the
// pass-through filter can read each ray's 64-bit id (Embree's own ray id field is 32-bit and
// carries the ray's index in the batch).
struct RayContext {
  RTCIntersectContext embree;
  const RayQuery* rays = nullptr;
};

void requireFinite(const Vec3& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string("Scene: ") + what + " is not finite");
}

}  // namespace

struct Scene::Impl {
  struct TriangleSet {
    const float* vertices = nullptr;  // xyz per vertex, in Embree's buffer
    const std::uint32_t* indices = nullptr;
    std::vector<std::uint32_t> object;  // per triangle
  };

  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // Embree's point queries do not visit curve primitives, so the curve segments also live, as
  // user primitives bounded by their segment boxes, in a second scene used for nearest() only.
  RTCScene curve_query_scene = nullptr;
  std::vector<ObjectInfo> objects;
  std::vector<Actor> actors;
  std::uint32_t first_actor_id = 0;
  TriangleSet solid, partial;
  const float* curve_vertices = nullptr;  // xyzr per vertex
  const std::uint32_t* curve_index = nullptr;
  std::vector<std::uint32_t> curve_object;  // per segment
  Aabb bounds;
  float max_reflectivity = 0.0f;
  std::size_t triangle_count = 0;
  std::size_t curve_segment_count = 0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (curve_query_scene) rtcReleaseScene(curve_query_scene);
    if (device) rtcReleaseDevice(device);
  }

  void checkDevice(const char* step) const {
    const RTCError err = rtcGetDeviceError(device);
    if (err != RTC_ERROR_NONE) {
      throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(err)) +
                               " while " + step);
    }
  }

  void buildTriangles(const World& world, bool partial_occluders) {
    TriangleSet& set = partial_occluders ? partial : solid;
    std::size_t n_vertices = 0, n_triangles = 0;
    for (const auto& m : world.meshes) {
      if ((m.return_probability < 1.0f) != partial_occluders) continue;
      n_vertices += m.vertices.size();
      n_triangles += m.triangles.size();
    }
    if (n_triangles == 0) return;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), n_vertices));
    auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), n_triangles));
    checkDevice("allocating triangle buffers");
    set.object.reserve(n_triangles);
    std::size_t vbase = 0, tri = 0;
    for (std::size_t mi = 0; mi < world.meshes.size(); ++mi) {
      const TriangleMesh& m = world.meshes[mi];
      if ((m.return_probability < 1.0f) != partial_occluders) continue;
      for (const Vec3f& p : m.vertices) {
        if (!p.allFinite())
          throw std::invalid_argument("Scene: mesh " + std::to_string(mi) + " has a non-finite vertex");
        v[3 * vbase] = p.x();
        v[3 * vbase + 1] = p.y();
        v[3 * vbase + 2] = p.z();
        ++vbase;
      }
      const std::size_t first = vbase - m.vertices.size();
      for (const auto& t : m.triangles) {
        for (int k = 0; k < 3; ++k) {
          if (t[static_cast<std::size_t>(k)] >= m.vertices.size()) {
            throw std::invalid_argument("Scene: mesh " + std::to_string(mi) + " indexes a missing vertex");
          }
          idx[3 * tri + static_cast<std::size_t>(k)] =
              static_cast<std::uint32_t>(first + t[static_cast<std::size_t>(k)]);
        }
        set.object.push_back(static_cast<std::uint32_t>(mi));
        ++tri;
      }
    }
    set.vertices = v;
    set.indices = idx;
    if (partial_occluders) {
      rtcSetGeometryUserData(geom, this);
      rtcSetGeometryIntersectFilterFunction(geom, &Impl::passThroughFilter);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene, geom, partial_occluders ? kPartialGeometry : kSolidGeometry);
    rtcReleaseGeometry(geom);
    triangle_count += n_triangles;
  }

  // Embree segments of one world segment: pieces of at most kMaxCurvePiece_m. A round cone split
  // at a point of its axis, with the radius interpolated linearly there, is exactly the union of
  // its two pieces (the sphere of the interpolated radius touches the same tangent cone), so
  // this changes no shape; it only gives the BVH tighter boxes around long diagonal segments.
  static int piecesOf(const CurvePoint& a, const CurvePoint& b) {
    const double length = (b.position - a.position).cast<double>().norm();
    return std::max(1, static_cast<int>(std::ceil(length / kMaxCurvePiece_m)));
  }

  void buildCurves(const World& world) {
    std::size_t n_vertices = 0, n_segments = 0, n_world_segments = 0;
    for (std::size_t ci = 0; ci < world.curves.size(); ++ci) {
      const Curve& c = world.curves[ci];
      if (c.points.size() < 2) continue;
      for (const CurvePoint& p : c.points) {
        if (!p.position.allFinite() || !std::isfinite(p.radius) || p.radius <= 0.0f) {
          throw std::invalid_argument("Scene: curve " + std::to_string(ci) +
                                      " has a non-finite point or a radius that is not positive");
        }
      }
      std::size_t pieces = 0;
      for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
        pieces += static_cast<std::size_t>(piecesOf(c.points[k], c.points[k + 1]));
      }
      n_segments += pieces;
      n_vertices += pieces + 1;
      n_world_segments += c.points.size() - 1;
    }
    if (n_segments == 0) return;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), n_vertices));
    auto* idx = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(std::uint32_t), n_segments));
    // Neighbour flags make consecutive segments one smooth tube (no caps inside the joints).
    auto* flags = static_cast<std::uint8_t*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, 1, n_segments));
    checkDevice("allocating curve buffers");
    curve_object.reserve(n_segments);
    std::size_t vi = 0, si = 0;
    const auto first_curve = world.firstCurveId();
    auto addVertex = [&](const Vec3f& position, float radius) {
      v[4 * vi] = position.x();
      v[4 * vi + 1] = position.y();
      v[4 * vi + 2] = position.z();
      v[4 * vi + 3] = radius;
      ++vi;
    };
    for (std::size_t ci = 0; ci < world.curves.size(); ++ci) {
      const Curve& c = world.curves[ci];
      if (c.points.size() < 2) continue;
      const std::size_t first_vertex = vi;
      for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
        const CurvePoint& a = c.points[k];
        const CurvePoint& b = c.points[k + 1];
        const int pieces = piecesOf(a, b);
        for (int j = 0; j < pieces; ++j) {
          const float u = static_cast<float>(j) / static_cast<float>(pieces);
          addVertex(a.position + u * (b.position - a.position), a.radius + u * (b.radius - a.radius));
        }
      }
      addVertex(c.points.back().position, c.points.back().radius);
      const std::size_t last_vertex = vi - 1;
      for (std::size_t s = first_vertex; s < last_vertex; ++s) {
        idx[si] = static_cast<std::uint32_t>(s);
        std::uint8_t f = 0;
        if (s > first_vertex) f |= RTC_CURVE_FLAG_NEIGHBOR_LEFT;
        if (s + 1 < last_vertex) f |= RTC_CURVE_FLAG_NEIGHBOR_RIGHT;
        flags[si] = f;
        curve_object.push_back(first_curve + static_cast<std::uint32_t>(ci));
        ++si;
      }
    }
    curve_vertices = v;
    curve_index = idx;
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene, geom, kCurveGeometry);
    rtcReleaseGeometry(geom);
    curve_segment_count = n_world_segments;

    curve_query_scene = rtcNewScene(device);
    RTCGeometry proxy = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(proxy, static_cast<unsigned>(n_segments));
    rtcSetGeometryUserData(proxy, this);
    rtcSetGeometryBoundsFunction(proxy, &Impl::segmentBounds, this);
    rtcSetGeometryIntersectFunction(proxy, &Impl::neverIntersects);
    rtcSetGeometryOccludedFunction(proxy, &Impl::neverOccludes);
    rtcCommitGeometry(proxy);
    rtcAttachGeometry(curve_query_scene, proxy);
    rtcReleaseGeometry(proxy);
    rtcCommitScene(curve_query_scene);
  }

  static void segmentBounds(const RTCBoundsFunctionArguments* args) {
    const auto* self = static_cast<const Impl*>(args->geometryUserPtr);
    const float* a = self->curve_vertices + 4 * static_cast<std::size_t>(self->curve_index[args->primID]);
    const float* b = a + 4;
    args->bounds_o->lower_x = std::min(a[0] - a[3], b[0] - b[3]);
    args->bounds_o->lower_y = std::min(a[1] - a[3], b[1] - b[3]);
    args->bounds_o->lower_z = std::min(a[2] - a[3], b[2] - b[3]);
    args->bounds_o->upper_x = std::max(a[0] + a[3], b[0] + b[3]);
    args->bounds_o->upper_y = std::max(a[1] + a[3], b[1] + b[3]);
    args->bounds_o->upper_z = std::max(a[2] + a[3], b[2] + b[3]);
  }
  static void neverIntersects(const RTCIntersectFunctionNArguments*) {}
  static void neverOccludes(const RTCOccludedFunctionNArguments*) {}

  // Beams pass through a partial occluder's triangle when a hash of (ray, object, triangle)
  // exceeds its return probability: deterministic, and independent of traversal order.
  static void passThroughFilter(const RTCFilterFunctionNArguments* args) {
    const auto* self = static_cast<const Impl*>(args->geometryUserPtr);
    const auto* ctx = reinterpret_cast<const RayContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] != -1) continue;
      const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
      const unsigned lane = RTCRayN_id(args->ray, args->N, i);
      if (ctx->rays[lane].opaque_partial_occluders) continue;
      const std::uint32_t object = self->partial.object[prim];
      const double u = unitFromHash(hashOf(ctx->rays[lane].id, object, prim));
      if (u >= self->objects[object].return_probability) args->valid[i] = 0;
    }
  }

  RayHit hitOf(unsigned geom, unsigned prim, float u, float t) const {
    RayHit h;
    h.distance = t;
    if (geom == kCurveGeometry) {
      h.object_id = curve_object[prim];
      const std::uint32_t v0 = curve_index[prim];
      const float r0 = curve_vertices[4 * v0 + 3], r1 = curve_vertices[4 * (v0 + 1) + 3];
      h.thickness_m = 2.0f * (r0 + std::clamp(u, 0.0f, 1.0f) * (r1 - r0));
    } else {
      h.object_id = (geom == kPartialGeometry ? partial : solid).object[prim];
    }
    const ObjectInfo& info = objects[h.object_id];
    h.kind = info.kind;
    h.reflectivity = info.reflectivity;
    return h;
  }

  void hitActors(const Vec3& origin, const Vec3& dir, std::uint32_t object_id, const ActorShape& shape,
                 double max_range, std::optional<RayHit>& best) const {
    double t_max = best ? best->distance : max_range;
    if (!intersectRaySphere(origin, dir, shape.bound_center, shape.bound_radius, t_max)) return;
    for (int i = 0; i < shape.capsule_count; ++i) {
      const Capsule& c = shape.capsules[static_cast<std::size_t>(i)];
      const auto t = intersectRayCapsule(origin, dir, c, t_max);
      if (!t) continue;
      t_max = *t;
      RayHit h;
      h.distance = *t;
      h.kind = shape.kind;
      h.reflectivity = shape.reflectivity;
      h.thickness_m = static_cast<float>(2.0 * c.radius);
      h.object_id = object_id;
      best = h;
    }
  }

  struct NearestState {
    const Impl* self;
    Vec3 p;
    double search_radius;
    std::span<const std::uint32_t> ignored;
    NearestObstacle best;

    bool ignores(std::uint32_t object) const {
      return std::find(ignored.begin(), ignored.end(), object) != ignored.end();
    }
  };

  bool offer(NearestState& st, const SurfacePoint& sp, std::uint32_t object, RTCPointQuery* query) const {
    if (sp.distance > st.search_radius || sp.distance >= st.best.distance || st.ignores(object)) return false;
    st.best = {sp.distance, sp.point, objects[object].kind, object};
    // Shrink the query (rounded up, so that float rounding never culls an equal primitive).
    query->radius = std::nextafter(static_cast<float>(std::max(0.0, sp.distance)), INFINITY);
    return true;
  }

  static bool closestTriangle(RTCPointQueryFunctionArguments* args) {
    auto* st = static_cast<NearestState*>(args->userPtr);
    const Impl& s = *st->self;
    if (args->geomID != kSolidGeometry && args->geomID != kPartialGeometry) return false;
    const TriangleSet& set = args->geomID == kPartialGeometry ? s.partial : s.solid;
    const std::uint32_t* tri = set.indices + 3 * static_cast<std::size_t>(args->primID);
    auto vertex = [&](int k) {
      const float* q = set.vertices + 3 * static_cast<std::size_t>(tri[k]);
      return Vec3(q[0], q[1], q[2]);
    };
    SurfacePoint sp;
    sp.point = closestPointOnTriangle(st->p, vertex(0), vertex(1), vertex(2));
    sp.distance = (sp.point - st->p).norm();
    return s.offer(*st, sp, set.object[args->primID], args->query);
  }

  static bool closestSegment(RTCPointQueryFunctionArguments* args) {
    auto* st = static_cast<NearestState*>(args->userPtr);
    const Impl& s = *st->self;
    const float* a = s.curve_vertices + 4 * static_cast<std::size_t>(s.curve_index[args->primID]);
    const float* b = a + 4;
    const SurfacePoint sp =
        closestOnRoundCone(st->p, Vec3(a[0], a[1], a[2]), a[3], Vec3(b[0], b[1], b[2]), b[3]);
    return s.offer(*st, sp, s.curve_object[args->primID], args->query);
  }
};

Scene::Scene(const World& world) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.device = rtcNewDevice(kEmbreeDeviceConfig);
  if (!s.device) throw std::runtime_error("Embree: cannot create a device");
  s.scene = rtcNewScene(s.device);
  // Robust (watertight) traversal of the triangles: without it a beam exactly along a shared edge
  // leaks through (a closed room loses beams: Mid360Sensor.OneSecondCaptureHasTheFieldOfView...
  // fails). It costs 9 % rays/s on mavic-bench, and is kept.
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  auto requireReflectivity = [](float r) {
    if (!(r >= 0.0f && r <= 1.0f)) throw std::invalid_argument("Scene: a reflectivity must be in [0, 1]");
  };
  for (const auto& m : world.meshes) {
    if (!(m.return_probability > 0.0f && m.return_probability <= 1.0f)) {
      throw std::invalid_argument("Scene: a mesh's return probability must be in (0, 1]");
    }
    requireReflectivity(m.reflectivity);
    s.objects.push_back({m.kind, m.reflectivity, m.return_probability});
  }
  for (const auto& c : world.curves) {
    requireReflectivity(c.reflectivity);
    s.objects.push_back({c.kind, c.reflectivity, 1.0f});
  }
  s.first_actor_id = world.firstActorId();
  s.actors = world.actors;
  for (const auto& a : world.actors) {
    const ActorShape shape = shapeAt(a, 0);
    s.objects.push_back({shape.kind, shape.reflectivity, 1.0f});
  }
  for (const auto& info : s.objects) s.max_reflectivity = std::max(s.max_reflectivity, info.reflectivity);
  s.buildTriangles(world, false);
  s.buildTriangles(world, true);
  s.buildCurves(world);
  rtcCommitScene(s.scene);
  s.checkDevice("building the scene");
  s.bounds = world.bounds;
  if (s.bounds.empty()) {
    for (const auto& m : world.meshes) s.bounds.add(boundsOf(m));
    for (const auto& c : world.curves) s.bounds.add(boundsOf(c));
  }
}

Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

std::optional<RayHit> Scene::intersect(const Vec3& origin, const Vec3& unit_dir, double max_range,
                                       std::uint64_t ray_id, TimeNs t) const {
  return intersect(RayQuery{origin, unit_dir, max_range, ray_id}, t);
}

std::optional<RayHit> Scene::intersect(const RayQuery& ray, TimeNs t) const {
  std::optional<RayHit> hit;
  const Impl& s = *impl_;
  intersect(std::span<const RayQuery>(&ray, 1), std::span<const ActorShape>(),
            std::span<std::optional<RayHit>>(&hit, 1));
  for (std::size_t i = 0; i < s.actors.size(); ++i) {
    s.hitActors(ray.origin, ray.direction, s.first_actor_id + static_cast<std::uint32_t>(i),
                shapeAt(s.actors[i], t), ray.max_range, hit);
  }
  return hit;
}

void Scene::actorShapesAt(TimeNs t, std::vector<ActorShape>& shapes) const {
  shapes.clear();
  for (const auto& a : impl_->actors) shapes.push_back(shapeAt(a, t));
}

void Scene::intersect(std::span<const RayQuery> rays, std::span<const ActorShape> actors,
                      std::span<std::optional<RayHit>> hits) const {
  if (hits.size() < rays.size()) throw std::invalid_argument("Scene::intersect: fewer hit slots than rays");
  if (!actors.empty() && actors.size() != impl_->actors.size()) {
    throw std::invalid_argument("Scene::intersect: actor shapes do not match the scene's actors");
  }
  const Impl& s = *impl_;
  RayContext ctx;
  rtcInitIntersectContext(&ctx.embree);
  ctx.rays = rays.data();
  // One ray at a time. 8-wide packets of consecutive firings were only 2-3 % faster (they scatter
  // through foliage and thin branches after a few metres), and a packet's answer in an exact tie
  // could depend on its other rays; a single ray's answer depends on that ray alone.
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayQuery& q = rays[i];
    requireFinite(q.origin, "ray origin");
    requireFinite(q.direction, "ray direction");
    if (!(q.max_range > 0.0)) throw std::invalid_argument("Scene: ray max_range must be positive");
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(q.origin.x());
    rh.ray.org_y = static_cast<float>(q.origin.y());
    rh.ray.org_z = static_cast<float>(q.origin.z());
    rh.ray.dir_x = static_cast<float>(q.direction.x());
    rh.ray.dir_y = static_cast<float>(q.direction.y());
    rh.ray.dir_z = static_cast<float>(q.direction.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = static_cast<float>(q.max_range);
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = static_cast<unsigned>(i);
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(s.scene, &ctx.embree, &rh);
    std::optional<RayHit>& hit = hits[i];
    hit.reset();
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
      hit = s.hitOf(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.ray.tfar);
    for (std::size_t a = 0; a < actors.size(); ++a) {
      s.hitActors(q.origin, q.direction, s.first_actor_id + static_cast<std::uint32_t>(a), actors[a],
                  q.max_range, hit);
    }
  }
}

NearestObstacle Scene::nearest(const Vec3& p, double search_radius, TimeNs t) const {
  return nearest(p, search_radius, t, {});
}

NearestObstacle Scene::nearest(const Vec3& p, double search_radius, TimeNs t,
                               std::span<const std::uint32_t> ignored) const {
  requireFinite(p, "query point");
  if (!(search_radius >= 0.0)) throw std::invalid_argument("Scene::nearest: search radius must be >= 0");
  const Impl& s = *impl_;
  Impl::NearestState st{&s, p, search_radius, ignored, {}};
  RTCPointQuery query;
  query.x = static_cast<float>(p.x());
  query.y = static_cast<float>(p.y());
  query.z = static_cast<float>(p.z());
  query.time = 0.0f;
  query.radius = std::nextafter(static_cast<float>(std::min(search_radius, 1e7)), INFINITY);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(s.scene, &query, &context, &Impl::closestTriangle, &st);
  if (s.curve_query_scene) {
    rtcInitPointQueryContext(&context);
    rtcPointQuery(s.curve_query_scene, &query, &context, &Impl::closestSegment, &st);
  }
  for (std::size_t i = 0; i < s.actors.size(); ++i) {
    if (st.ignores(s.first_actor_id + static_cast<std::uint32_t>(i))) continue;
    const ActorShape shape = shapeAt(s.actors[i], t);
    for (int k = 0; k < shape.capsule_count; ++k) {
      const SurfacePoint sp = closestOnCapsule(p, shape.capsules[static_cast<std::size_t>(k)]);
      if (sp.distance <= search_radius && sp.distance < st.best.distance) {
        st.best = {sp.distance, sp.point, shape.kind, s.first_actor_id + static_cast<std::uint32_t>(i)};
      }
    }
  }
  return st.best;
}

BodyContact Scene::bodyClearance(const std::vector<Sphere>& body_spheres, TimeNs t,
                                 double search_radius) const {
  BodyContact contact;
  for (std::size_t i = 0; i < body_spheres.size(); ++i) {
    const Sphere& sphere = body_spheres[i];
    if (!(sphere.radius >= 0.0))
      throw std::invalid_argument("Scene::bodyClearance: sphere radius must be >= 0");
    // Only an obstacle nearer than (best clearance + radius) can improve the answer.
    const double radius = std::max(0.0, std::min(search_radius, contact.clearance + sphere.radius));
    const NearestObstacle n = nearest(sphere.center, radius, t);
    if (!std::isfinite(n.distance)) continue;
    const double clearance = n.distance - sphere.radius;
    if (clearance < contact.clearance)
      contact = {clearance, n.point, n.kind, n.object_id, static_cast<int>(i)};
  }
  return contact;
}

const ObjectInfo& Scene::object(std::uint32_t object_id) const {
  if (object_id >= impl_->objects.size()) throw std::out_of_range("Scene::object: no such object id");
  return impl_->objects[object_id];
}
std::size_t Scene::objectCount() const { return impl_->objects.size(); }
std::size_t Scene::triangleCount() const { return impl_->triangle_count; }
std::size_t Scene::curveSegmentCount() const { return impl_->curve_segment_count; }
std::size_t Scene::actorCount() const { return impl_->actors.size(); }
const Aabb& Scene::bounds() const { return impl_->bounds; }
float Scene::maxReflectivity() const { return impl_->max_reflectivity; }

}  // namespace slopenav::world
