#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/common/rng.hpp"
#include "slopenav/world/distance.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

Vec3 randomPoint(Rng& rng, double extent) {
  return {rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-extent, extent)};
}

// Brute force: the closest of a dense barycentric sampling of the triangle.
double sampledTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  constexpr int n = 300;
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const Vec3 q = a + (b - a) * (static_cast<double>(i) / n) + (c - a) * (static_cast<double>(j) / n);
      best = std::min(best, (q - p).norm());
    }
  }
  return best;
}

// Brute force: distance to the union of spheres swept along the axis with a linear radius
// (the convex hull of the end spheres equals that union).
double sampledRoundConeDistance(const Vec3& p, const Vec3& a, double ra, const Vec3& b, double rb) {
  constexpr int n = 20000;
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    best = std::min(best, (a + u * (b - a) - p).norm() - (ra + u * (rb - ra)));
  }
  return best;
}

}  // namespace

TEST(Distance, ClosestPointOnTriangleMatchesDenseSampling) {
  Rng rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a = randomPoint(rng, 1.0), b = randomPoint(rng, 1.0), c = randomPoint(rng, 1.0);
    const Vec3 p = randomPoint(rng, 2.0);
    const Vec3 q = closestPointOnTriangle(p, a, b, c);
    const double exact = (q - p).norm();
    // The sampled minimum can only be larger, by at most about the sampling step.
    const double sampled = sampledTriangleDistance(p, a, b, c);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 0.01);
  }
}

TEST(Distance, DegenerateTriangleFallsBackToItsEdges) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  const Vec3 q = closestPointOnTriangle(Vec3(1.5, 1.0, 0.0), a, b, c);
  EXPECT_NEAR((q - Vec3(1.5, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((closestPointOnTriangle(Vec3(0, 0, 3), a, a, a) - a).norm(), 0.0, 1e-12);
}

TEST(Distance, RoundConeMatchesSweptSpheres) {
  Rng rng(12);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a = randomPoint(rng, 1.0), b = randomPoint(rng, 1.0);
    const double ra = rng.uniform(0.005, 0.3), rb = rng.uniform(0.005, 0.3);
    const Vec3 p = randomPoint(rng, 1.5);
    const SurfacePoint sp = closestOnRoundCone(p, a, ra, b, rb);
    const double sampled = sampledRoundConeDistance(p, a, ra, b, rb);
    if (sampled > 0.0) {
      EXPECT_NEAR(sp.distance, sampled, 2e-4) << "trial " << trial;
      // The reported point is on the surface and at the reported distance.
      EXPECT_NEAR((sp.point - p).norm(), sp.distance, 1e-9);
      EXPECT_NEAR(sampledRoundConeDistance(sp.point, a, ra, b, rb), 0.0, 2e-4);
    } else {
      EXPECT_LT(sp.distance, 1e-4) << "inside must be negative, trial " << trial;
    }
  }
}

TEST(Distance, SegmentDistanceMatchesSampling) {
  Rng rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 a0 = randomPoint(rng, 1.0), a1 = randomPoint(rng, 1.0), b0 = randomPoint(rng, 1.0),
               b1 = randomPoint(rng, 1.0);
    double sampled = 1e300;
    constexpr int n = 400;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        sampled = std::min(sampled,
                           ((a0 + (a1 - a0) * (double(i) / n)) - (b0 + (b1 - b0) * (double(j) / n))).norm());
      }
    }
    const double exact = segmentDistance(a0, a1, b0, b1);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_NEAR(exact, sampled, 0.01);
  }
  // Parallel and degenerate segments.
  EXPECT_NEAR(segmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(2, 1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(segmentDistance(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0)), 5.0, 1e-12);
}

TEST(Distance, RayCapsuleMatchesRayMarching) {
  Rng rng(14);
  int hits = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Capsule c{randomPoint(rng, 1.0), randomPoint(rng, 1.0), rng.uniform(0.05, 0.4)};
    const Vec3 origin = randomPoint(rng, 3.0);
    const Vec3 target = randomPoint(rng, 0.8);
    const Vec3 dir = (target - origin).normalized();
    const auto t = intersectRayCapsule(origin, dir, c, 10.0);
    // March the signed distance: the first t where it reaches zero.
    std::optional<double> marched;
    for (double s = 0.0; s <= 10.0; s += 1e-4) {
      if (closestOnCapsule(origin + s * dir, c).distance <= 0.0) {
        marched = s;
        break;
      }
    }
    ASSERT_EQ(t.has_value(), marched.has_value()) << "trial " << trial;
    if (t) {
      ++hits;
      EXPECT_NEAR(*t, *marched, 2e-4);
    }
  }
  EXPECT_GT(hits, 25);
}

TEST(Distance, RaySphereFromInsideHitsAtZero) {
  EXPECT_EQ(intersectRaySphere(Vec3::Zero(), Vec3::UnitX(), Vec3(0.1, 0, 0), 0.5, 10.0).value(), 0.0);
  EXPECT_NEAR(intersectRaySphere(Vec3::Zero(), Vec3::UnitX(), Vec3(5, 0, 0), 1.0, 10.0).value(), 4.0, 1e-12);
  EXPECT_FALSE(intersectRaySphere(Vec3::Zero(), Vec3::UnitX(), Vec3(-5, 0, 0), 1.0, 10.0).has_value());
  EXPECT_FALSE(intersectRaySphere(Vec3::Zero(), Vec3::UnitX(), Vec3(5, 0, 0), 1.0, 3.0).has_value());
}
