#include <gtest/gtest.h>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"

using namespace slopenav;

TEST(Types, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-2 * kPi - 0.5), -0.5, 1e-12);
}

TEST(Types, YawOfTiltedBodyIsItsHeading) {
  const Quat q = yawRotation(1.0) * Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  EXPECT_NEAR(yawOf(q), 1.0, 1e-12);
}

TEST(Types, PoseComposeAndInverse) {
  const Pose a{Vec3(1, 2, 3), yawRotation(0.7)};
  const Pose b{Vec3(-1, 0.5, 0), Quat(Eigen::AngleAxisd(0.2, Vec3::UnitX()))};
  const Vec3 p(0.3, -0.4, 2.0);
  EXPECT_TRUE(a.compose(b).apply(p).isApprox(a.apply(b.apply(p)), 1e-12));
  EXPECT_TRUE(a.inverse().apply(a.apply(p)).isApprox(p, 1e-12));
  const Pose mid = interpolate(a, b, 0.5);
  EXPECT_TRUE(mid.position.isApprox(0.5 * (a.position + b.position)));
}

TEST(Types, TimeConversionsRound) {
  EXPECT_EQ(fromSeconds(1.5), 1'500'000'000);
  EXPECT_EQ(periodOf(200.0), 5'000'000);
  EXPECT_EQ(periodOf(30.0), 33'333'333);
  EXPECT_DOUBLE_EQ(toSeconds(250'000'000), 0.25);
}

// The arc set up once gives Eigen's slerp bit for bit: random pairs, each also against its
// negation (the shorter way round), an equal pair (the linear case) and nearly equal ones.
TEST(Types, SlerpArcIsEigensSlerpBitForBit) {
  Rng rng(4);
  for (int i = 0; i < 500; ++i) {
    const Quat a = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    Quat b = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    if (i % 5 == 1) b = a;
    if (i % 5 == 2) b = (a * Quat(Eigen::AngleAxisd(rng.uniform(1e-9, 1e-3), Vec3::UnitZ()))).normalized();
    for (const Quat& to : {b, Quat(-b.coeffs())}) {
      const SlerpArc arc = SlerpArc::between(a, to);
      for (const double s : {0.0, 0.25, rng.uniform(), 1.0}) {
        ASSERT_EQ(arc.at(a, to, s).coeffs(), a.slerp(s, to).coeffs()) << i << " at " << s;
      }
    }
  }
}
