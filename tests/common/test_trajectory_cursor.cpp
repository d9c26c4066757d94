// The forward cursor along a stamped trajectory against slopenav::poseAt.

#include <gtest/gtest.h>

#include <vector>

#include "slopenav/common/pose.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/trajectory_cursor.hpp"

namespace slopenav {
namespace {

TEST(TrajectoryCursor, MatchesPoseAtBitForBit) {
  Rng rng(9);
  std::vector<StampedPose> trajectory;
  TimeNs t = 1000;
  for (int i = 0; i < 12; ++i) {
    Pose p;
    p.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    p.orientation = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    if (i == 8) p.orientation = trajectory.back().pose.orientation;  // slerp's linear case
    trajectory.push_back({t, p});
    if (i != 4) t += static_cast<TimeNs>(rng.uniformIndex(5'000'000));  // one repeated stamp
  }
  TrajectoryCursor cursor(trajectory);
  // Increasing times (the usual firing order), then random ones, including both ends.
  std::vector<TimeNs> times;
  for (TimeNs s = 0; s < t + 3'000'000; s += 170'001) times.push_back(s);
  for (int i = 0; i < 300; ++i)
    times.push_back(static_cast<TimeNs>(rng.uniformIndex(static_cast<std::uint64_t>(t + 2'000'000))));
  for (const TimeNs s : times) {
    const Pose expected = poseAt(trajectory, s);
    const Pose got = cursor.poseAt(s);
    // Bit for bit: brute-force references elsewhere interpolate with poseAt.
    ASSERT_EQ(cursor.positionAt(s), expected.position) << s;
    ASSERT_EQ(got.position, expected.position) << s;
    ASSERT_EQ(got.orientation.coeffs(), expected.orientation.coeffs()) << s;
  }
}

}  // namespace
}  // namespace slopenav
