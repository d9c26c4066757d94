#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <thread>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/distance.hpp"
#include "slopenav/world/scene.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

TriangleMesh quad(ObjectKind kind, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                  float p = 1.0f) {
  TriangleMesh m;
  m.kind = kind;
  m.reflectivity = 0.5f;
  m.return_probability = p;
  for (const Vec3* v : {&a, &b, &c, &d}) m.vertices.push_back(v->cast<float>());
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Curve wire(const Vec3& a, const Vec3& b, double radius, ObjectKind kind = ObjectKind::WireRope) {
  Curve c;
  c.kind = kind;
  c.reflectivity = 0.4f;
  c.points = {{a.cast<float>(), static_cast<float>(radius)}, {b.cast<float>(), static_cast<float>(radius)}};
  return c;
}

// A world of random triangles and random tapered curves, for brute-force comparisons.
World randomWorld(std::uint64_t seed) {
  Rng rng(seed);
  World w;
  auto point = [&](double e) { return Vec3(rng.uniform(-e, e), rng.uniform(-e, e), rng.uniform(-e, e)); };
  for (int i = 0; i < 40; ++i) {
    TriangleMesh m;
    m.kind = i % 2 ? ObjectKind::Box : ObjectKind::Net;
    m.return_probability = i % 2 ? 1.0f : 0.5f;
    const Vec3 center = point(5.0);
    for (int k = 0; k < 3; ++k) m.vertices.push_back((center + point(0.8)).cast<float>());
    m.triangles = {{0, 1, 2}};
    w.meshes.push_back(m);
  }
  for (int i = 0; i < 40; ++i) {
    Curve c;
    c.kind = ObjectKind::Branch;
    Vec3 p = point(5.0);
    for (int k = 0; k < 4; ++k) {
      c.points.push_back({p.cast<float>(), static_cast<float>(rng.uniform(0.005, 0.1))});
      p += point(0.6);
    }
    w.curves.push_back(c);
  }
  w.updateBounds();
  return w;
}

// The nearest of the static objects but the ignored ones.
NearestObstacle bruteForceNearest(const World& w, const Vec3& p,
                                  const std::set<std::uint32_t>& ignored = {}) {
  NearestObstacle best;
  for (std::size_t i = 0; i < w.meshes.size(); ++i) {
    if (ignored.contains(static_cast<std::uint32_t>(i))) continue;
    const auto& m = w.meshes[i];
    for (const auto& t : m.triangles) {
      const Vec3 q = closestPointOnTriangle(p, m.vertices[t[0]].cast<double>(),
                                            m.vertices[t[1]].cast<double>(), m.vertices[t[2]].cast<double>());
      if ((q - p).norm() < best.distance) best = {(q - p).norm(), q, m.kind, static_cast<std::uint32_t>(i)};
    }
  }
  for (std::size_t i = 0; i < w.curves.size(); ++i) {
    if (ignored.contains(w.firstCurveId() + static_cast<std::uint32_t>(i))) continue;
    const auto& c = w.curves[i];
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
      const SurfacePoint sp =
          closestOnRoundCone(p, c.points[k].position.cast<double>(), c.points[k].radius,
                             c.points[k + 1].position.cast<double>(), c.points[k + 1].radius);
      if (sp.distance < best.distance)
        best = {sp.distance, sp.point, c.kind, w.firstCurveId() + static_cast<std::uint32_t>(i)};
    }
  }
  return best;
}

}  // namespace

TEST(Scene, NearestMatchesBruteForceOnTrianglesAndCurves) {
  const World w = randomWorld(3);
  const Scene scene(w);
  Rng rng(4);
  int curve_answers = 0, mesh_answers = 0;
  for (int i = 0; i < 400; ++i) {
    const Vec3 p(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6));
    const NearestObstacle expected = bruteForceNearest(w, p);
    const NearestObstacle got = scene.nearest(p, 50.0, 0);
    ASSERT_NEAR(got.distance, expected.distance, 2e-6) << "at point " << i;
    EXPECT_NEAR((got.point - p).norm(), std::fabs(got.distance), 1e-5);
    (got.object_id >= w.firstCurveId() ? curve_answers : mesh_answers)++;
  }
  // Both kinds of primitive were the answer often enough for the comparison to mean something.
  EXPECT_GT(curve_answers, 50);
  EXPECT_GT(mesh_answers, 50);
}

TEST(Scene, NearestAmongTheOthersMatchesBruteForceWithoutTheIgnoredObjects) {
  World w = randomWorld(5);
  WalkingPersonSpec person;
  person.path = {Vec3(0, 0, -1), Vec3(0, 0.5, -1)};
  w.actors.push_back(WalkingPerson(person));
  const Scene scene(w);
  // Every third mesh and curve, and the person.
  std::vector<std::uint32_t> ignored;
  for (std::uint32_t id = 0; id < w.firstActorId(); id += 3) ignored.push_back(id);
  ignored.push_back(w.firstActorId());
  const std::set<std::uint32_t> ignored_set(ignored.begin(), ignored.end());
  Rng rng(6);
  int changed = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6));
    const NearestObstacle expected = bruteForceNearest(w, p, ignored_set);
    const NearestObstacle got = scene.nearest(p, 50.0, 0, ignored);
    ASSERT_NEAR(got.distance, expected.distance, 2e-6) << "at point " << i;
    EXPECT_FALSE(ignored_set.contains(got.object_id));
    if (scene.nearest(p, 50.0, 0).object_id != got.object_id) ++changed;
  }
  EXPECT_GT(changed, 50);  // the ignored objects were often the nearest
  // Next to the person: with it ignored, the answer is the static world's.
  const Vec3 at_person(0, 0, 0.2);
  EXPECT_EQ(scene.nearest(at_person, 50.0, 0).kind, ObjectKind::Person);
  EXPECT_NEAR(scene.nearest(at_person, 50.0, 0, std::vector<std::uint32_t>{w.firstActorId()}).distance,
              bruteForceNearest(w, at_person).distance, 2e-6);
}

TEST(Scene, NearestRespectsTheSearchRadius) {
  World w;
  w.curves.push_back(wire(Vec3(0, 0, 0), Vec3(0, 0, 1), 0.1));
  const Scene scene(w);
  EXPECT_NEAR(scene.nearest(Vec3(1.1, 0, 0.5), 2.0, 0).distance, 1.0, 1e-6);
  EXPECT_TRUE(std::isinf(scene.nearest(Vec3(1.1, 0, 0.5), 0.9, 0).distance));
  EXPECT_THROW(scene.nearest(Vec3(NAN, 0, 0), 1.0, 0), std::invalid_argument);
}

TEST(Scene, OneCentimetreWireAtTenMetresIsHitExactlyWithinItsRadius) {
  // A vertical 1 cm wire 10 m ahead; beams aimed to pass its axis at chosen offsets.
  const double radius = 0.005;
  World w;
  w.curves.push_back(wire(Vec3(10, 0, -5), Vec3(10, 0, 5), radius));
  const Scene scene(w);
  auto beamPassingAt = [&](double offset) {
    // The beam's closest approach to the wire axis (the z line at x = 10, y = 0) is `offset`.
    const Vec3 dir = Vec3(10.0, 10.0 * offset / std::sqrt(100.0 - offset * offset), 0.0).normalized();
    return scene.intersect(Vec3::Zero(), dir, 50.0, 1, 0);
  };
  for (const double k : {0.0, 0.5, 0.9, 0.98}) {
    const auto hit = beamPassingAt(k * radius);
    ASSERT_TRUE(hit.has_value()) << "offset " << k << " radii";
    EXPECT_EQ(hit->kind, ObjectKind::WireRope);
    EXPECT_NEAR(hit->thickness_m, 2 * radius, 1e-6);
    // The surface point where a beam at offset k*r meets the cylinder.
    const double expected = std::sqrt(100.0 - std::pow(k * radius, 2)) - radius * std::sqrt(1.0 - k * k);
    EXPECT_NEAR(hit->distance, expected, 1e-3);  // float precision of a grazing hit
  }
  for (const double k : {1.02, 1.5, 3.0})
    EXPECT_FALSE(beamPassingAt(k * radius).has_value()) << "offset " << k << " radii";
}

TEST(Scene, LongTaperedBentBranchIsHitWhereSphereTracingMeetsItsSurface) {
  // Segments of about 1 m, longer than the scene's internal pieces: the tube Embree traces must
  // be the world's (the union of the round cones), joints and taper included.
  Curve branch;
  branch.kind = ObjectKind::Branch;
  branch.reflectivity = 0.3f;
  branch.points = {{Vec3f(0, 0, 0), 0.04f},
                   {Vec3f(0.6f, 0.1f, 0.9f), 0.03f},
                   {Vec3f(0.8f, 0.5f, 1.8f), 0.02f},
                   {Vec3f(0.5f, 0.9f, 2.6f), 0.01f}};
  World w;
  w.curves.push_back(branch);
  w.updateBounds();
  const Scene scene(w);
  auto signedDistance = [&](const Vec3& p) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < branch.points.size(); ++k) {
      const auto& a = branch.points[k];
      const auto& b = branch.points[k + 1];
      d = std::min(
          d, closestOnRoundCone(p, a.position.cast<double>(), a.radius, b.position.cast<double>(), b.radius)
                 .distance);
    }
    return d;
  };
  const Vec3 origin(3.0, -4.0, 1.2);
  Rng rng(7);
  int hits = 0, compared = 0;
  for (int i = 0; i < 2000; ++i) {
    // Aim at a random point of the axis, offset by up to 1.5 times the local radius.
    const std::size_t k = rng.uniformIndex(branch.points.size() - 1);
    const double u = rng.uniform();
    const Vec3 a = branch.points[k].position.cast<double>(), b = branch.points[k + 1].position.cast<double>();
    const double r = branch.points[k].radius + u * (branch.points[k + 1].radius - branch.points[k].radius);
    const Vec3 target =
        a + u * (b - a) + 1.5 * r * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec3 dir = (target - origin).normalized();
    // Sphere tracing on the exact signed distance; `closest` is the ray's closest approach.
    double t = 0.0, closest = std::numeric_limits<double>::infinity();
    bool traced_hit = false;
    for (int step = 0; step < 20000 && t < 10.0; ++step) {
      const double d = signedDistance(origin + t * dir);
      closest = std::min(closest, d);
      if (d < 1e-7) {
        traced_hit = true;
        break;
      }
      t += d;
    }
    const auto hit = scene.intersect(origin, dir, 10.0, static_cast<std::uint64_t>(i), 0);
    if (!traced_hit && closest < 1e-4) continue;  // grazing within float precision: either answer
    ASSERT_EQ(hit.has_value(), traced_hit) << "ray " << i;
    ++compared;
    if (!traced_hit) continue;
    ++hits;
    EXPECT_NEAR(hit->distance, t, 2e-4) << "ray " << i;
    EXPECT_EQ(hit->kind, ObjectKind::Branch);
  }
  EXPECT_GT(compared, 1900);
  EXPECT_GT(hits, 500);
}

TEST(Scene, HitDistanceOnAPlaneIsExact) {
  World w;
  w.meshes.push_back(
      quad(ObjectKind::Box, Vec3(5, -10, -10), Vec3(5, 10, -10), Vec3(5, 10, 10), Vec3(5, -10, 10)));
  const Scene scene(w);
  Rng rng(5);
  for (int i = 0; i < 100; ++i) {
    const Vec3 dir = Vec3(1.0, rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const auto hit = scene.intersect(Vec3::Zero(), dir, 100.0, static_cast<std::uint64_t>(i), 0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 5.0 / dir.x(), 1e-5);
    EXPECT_EQ(hit->object_id, 0u);
  }
  EXPECT_FALSE(scene.intersect(Vec3::Zero(), Vec3::UnitX(), 4.9, 0, 0).has_value()) << "beyond max range";
  EXPECT_FALSE(scene.intersect(Vec3::Zero(), -Vec3::UnitX(), 100.0, 0, 0).has_value())
      << "the sky returns nothing";
}

TEST(Scene, PartialOccluderLetsThroughTheConfiguredShareDeterministically) {
  // A net (p = 0.6) in front of a solid wall: beams echo from the net or pass to the wall.
  World w;
  w.meshes.push_back(
      quad(ObjectKind::Net, Vec3(2, -5, -5), Vec3(2, 5, -5), Vec3(2, 5, 5), Vec3(2, -5, 5), 0.6f));
  w.meshes.push_back(quad(ObjectKind::Box, Vec3(4, -5, -5), Vec3(4, 5, -5), Vec3(4, 5, 5), Vec3(4, -5, 5)));
  const Scene scene(w);
  Rng rng(6);
  int net = 0, wall = 0;
  constexpr int n = 20000;
  std::vector<RayQuery> rays;
  for (int i = 0; i < n; ++i) {
    const Vec3 dir = Vec3(1.0, rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)).normalized();
    rays.push_back({Vec3::Zero(), dir, 100.0, static_cast<std::uint64_t>(i)});
  }
  std::vector<std::optional<RayHit>> batch(rays.size());
  scene.intersect(rays, {}, batch);
  for (int i = 0; i < n; ++i) {
    const auto single = scene.intersect(rays[i].origin, rays[i].direction, 100.0, rays[i].id, 0);
    ASSERT_TRUE(single && batch[i]);
    EXPECT_EQ(single->kind, batch[i]->kind) << "batch and single-ray answers agree";
    (single->kind == ObjectKind::Net ? net : wall)++;
  }
  // Binomial: sd = sqrt(0.24 / 20000) = 0.0035.
  EXPECT_NEAR(static_cast<double>(net) / n, 0.6, 0.015);
  EXPECT_EQ(net + wall, n);
  // A camera's ray sees the occluder as a surface: every one stops on it, at its distance.
  for (RayQuery ray : rays) {
    ray.opaque_partial_occluders = true;
    const auto hit = scene.intersect(ray, 0);
    ASSERT_TRUE(hit);
    ASSERT_EQ(hit->kind, ObjectKind::Net);
    ASSERT_NEAR(hit->distance * ray.direction.x(), 2.0, 1e-4);
  }
}

TEST(Scene, BodyClearanceDetectsContactWithAThinRope) {
  World w;
  w.curves.push_back(wire(Vec3(-5, 0, 2), Vec3(5, 0, 2), 0.011));  // a 2.2 cm wire rope
  const Scene scene(w);
  const double body = 0.21;
  // A body of 5 spheres approaching the rope sideways.
  auto bodyAt = [&](double y) {
    std::vector<Sphere> s;
    for (const double dx : {-0.16, -0.08, 0.0, 0.08, 0.16})
      s.push_back({Vec3(dx, y, 2.0), dx == 0.0 ? body : 0.08});
    return s;
  };
  const BodyContact far = scene.bodyClearance(bodyAt(1.0), 0);
  EXPECT_NEAR(far.clearance, 1.0 - body - 0.011, 1e-5);
  EXPECT_EQ(far.kind, ObjectKind::WireRope);
  EXPECT_EQ(far.sphere_index, 2);
  EXPECT_GT(scene.bodyClearance(bodyAt(body + 0.011 + 0.002), 0).clearance, 0.0);
  const BodyContact touching = scene.bodyClearance(bodyAt(body + 0.011 - 0.002), 0);
  EXPECT_LE(touching.clearance, 0.0);
  EXPECT_EQ(touching.kind, ObjectKind::WireRope);
  EXPECT_NEAR(touching.point.y(), 0.011, 1e-4);
  // Nothing within the search radius: +inf, no contact.
  EXPECT_TRUE(std::isinf(scene.bodyClearance(bodyAt(30.0), 0, 5.0).clearance));
}

TEST(Scene, ActorsAreSeenAtTheQueryTime) {
  World w;
  WalkingPersonSpec spec;
  spec.path = {Vec3(10, 0, 0), Vec3(0, 0, 0)};  // walks toward the origin at 1 m/s
  w.actors.push_back(WalkingPerson(spec));
  const Scene scene(w);
  const std::uint32_t person = w.firstActorId();
  EXPECT_EQ(scene.object(person).kind, ObjectKind::Person);
  // A beam at chest height along +x meets the person's torso (radius 0.16) 10 m away at t=0,
  // 5 m away at t=5 s.
  for (const double t : {0.0, 5.0}) {
    const auto hit = scene.intersect(Vec3(0, 0, 1.2), Vec3::UnitX(), 50.0, 0, fromSeconds(t));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->object_id, person);
    EXPECT_NEAR(hit->distance, 10.0 - t - 0.16, 0.02);
    const NearestObstacle n = scene.nearest(Vec3(0, 0, 1.2), 20.0, fromSeconds(t));
    EXPECT_EQ(n.kind, ObjectKind::Person);
    EXPECT_NEAR(n.distance, 10.0 - t - 0.16, 0.02);
  }
  // After 10 s the person stands at the origin: a body there is in contact.
  EXPECT_LE(scene.bodyClearance({{Vec3(0.3, 0, 1.2), 0.2}}, fromSeconds(12)).clearance, 0.0);
}

TEST(Scene, ConcurrentQueriesGiveTheSameAnswers) {
  const World w = randomWorld(8);
  const Scene scene(w);
  auto run = [&](std::vector<double>& out) {
    Rng rng(9);
    for (int i = 0; i < 2000; ++i) {
      const Vec3 p(rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(-6, 6));
      const auto hit = scene.intersect(p, Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.3).normalized(),
                                       30.0, static_cast<std::uint64_t>(i), 0);
      out.push_back(hit ? hit->distance : -1.0);
      out.push_back(scene.nearest(p, 30.0, 0).distance);
    }
  };
  std::vector<double> a, b, serial;
  std::thread ta(run, std::ref(a)), tb(run, std::ref(b));
  ta.join();
  tb.join();
  run(serial);
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST(Scene, RejectsBadGeometryAndRays) {
  World bad;
  bad.curves.push_back(wire(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.0));
  EXPECT_THROW(Scene{bad}, std::invalid_argument);
  World bad_index;
  bad_index.meshes.push_back(
      quad(ObjectKind::Box, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)));
  bad_index.meshes[0].triangles.push_back({0, 1, 7});
  EXPECT_THROW(Scene{bad_index}, std::invalid_argument);
  World ok;
  const Scene scene(ok);
  EXPECT_THROW(scene.intersect(Vec3(0, INFINITY, 0), Vec3::UnitX(), 10.0, 0, 0), std::invalid_argument);
  EXPECT_THROW(scene.intersect(Vec3::Zero(), Vec3::UnitX(), -1.0, 0, 0), std::invalid_argument);
}
