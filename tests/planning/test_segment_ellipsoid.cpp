#include <gtest/gtest.h>

#include <vector>

#include "slopenav/common/rng.hpp"
#include "slopenav/planning/segment_ellipsoid.hpp"

using namespace slopenav;
using namespace slopenav::planning;

namespace {

Vec3 randomVec(Rng& rng, double half) {
  return Vec3(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
}

bool anyStrictlyInside(const Ellipsoid& e, const std::vector<Vec3>& points) {
  for (const Vec3& p : points) {
    if (e.metric(p) < 1.0 - 1e-12) return true;
  }
  return false;
}

}  // namespace

TEST(SegmentEllipsoid, LargestInscribedAxesLeaveNoPointInside) {
  Rng rng(17);
  int shrunk_b = 0, shrunk_c = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 a = randomVec(rng, 1.0);
    const Vec3 b = a + randomVec(rng, 1.5);
    std::vector<Vec3> points;
    const int n = static_cast<int>(rng.uniformIndex(40));
    for (int i = 0; i < n; ++i) points.push_back(0.5 * (a + b) + randomVec(rng, 1.5));
    const Ellipsoid e = fitSegmentEllipsoid(a, b, points);

    // The frame is orthonormal, right-handed, its first axis along the segment.
    EXPECT_NEAR((e.frame.transpose() * e.frame - Mat3::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(e.frame.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(e.frame.col(0).dot((b - a).normalized()), 1.0, 1e-12);
    // The segment's ends are on the surface, its semi-axes ordered a >= c >= b.
    EXPECT_NEAR(e.metric(a), 1.0, 1e-9);
    EXPECT_NEAR(e.metric(b), 1.0, 1e-9);
    EXPECT_NEAR(e.semi_axes.x(), 0.5 * (b - a).norm(), 1e-12);
    EXPECT_GE(e.semi_axes.x() + 1e-12, e.semi_axes.z());
    EXPECT_GE(e.semi_axes.z() + 1e-9, e.semi_axes.y());
    // No point strictly inside ...
    EXPECT_FALSE(anyStrictlyInside(e, points));
    // ... and each shrunk axis as large as that allows: growing it lets a point in.
    if (e.semi_axes.y() < e.semi_axes.x() - 1e-9) {
      ++shrunk_b;
      Ellipsoid grown = e;
      grown.semi_axes.y() *= 1.0 + 1e-6;
      EXPECT_TRUE(anyStrictlyInside(grown, points));
    }
    if (e.semi_axes.z() < e.semi_axes.x() - 1e-9) {
      ++shrunk_c;
      Ellipsoid grown = e;
      grown.semi_axes.z() *= 1.0 + 1e-6;
      EXPECT_TRUE(anyStrictlyInside(grown, points));
    }
  }
  EXPECT_GT(shrunk_b, 150);
  EXPECT_GT(shrunk_c, 50);
}

TEST(SegmentEllipsoid, WithoutPointsItIsTheBallOnTheSegment) {
  const Ellipsoid e = fitSegmentEllipsoid(Vec3(0, 0, 0), Vec3(2, 0, 0), {});
  EXPECT_EQ(e.semi_axes, Vec3::Constant(1.0));
  EXPECT_EQ(e.center, Vec3(1, 0, 0));
  EXPECT_NEAR(e.metric(Vec3(1, 1, 0)), 1.0, 1e-12);
}

TEST(SegmentEllipsoid, DegenerateSegmentOrdersPointsByDistance) {
  const Vec3 s(0.3, -0.2, 1.0);
  const std::vector<Vec3> points{Vec3(1.3, -0.2, 1.0), Vec3(0.3, 0.4, 1.0), Vec3(0.3, -0.2, 0.1)};
  const Ellipsoid e = fitSegmentEllipsoid(s, s, points);
  EXPECT_FALSE(anyStrictlyInside(e, points));
  EXPECT_LT(e.metric(points[1]), e.metric(points[2]));
  EXPECT_LT(e.metric(points[2]), e.metric(points[0]));
  // The tangent plane of a ball is normal to the direction of the point.
  EXPECT_NEAR(e.outwardNormal(points[0]).dot(Vec3::UnitX()), 1.0, 1e-9);
}

TEST(SegmentEllipsoid, OutwardNormalIsTheMetricGradient) {
  Rng rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<Vec3> points{randomVec(rng, 1.0), randomVec(rng, 1.0)};
    const Ellipsoid e = fitSegmentEllipsoid(Vec3::Zero(), randomVec(rng, 2.0), points);
    const Vec3 p = randomVec(rng, 2.0);
    Vec3 gradient;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      gradient[k] = (e.metric(p + h * Vec3::Unit(k)) - e.metric(p - h * Vec3::Unit(k))) / (2 * h);
    }
    EXPECT_NEAR(e.outwardNormal(p).dot(gradient.normalized()), 1.0, 1e-6);
  }
}
