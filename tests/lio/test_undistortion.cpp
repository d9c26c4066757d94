// Undistortion: a frame taken while spinning and moving, brought to the scan-end frame.

#include <gtest/gtest.h>

#include <algorithm>

#include "slopenav/common/stats.hpp"
#include "slopenav/lio/scan_points.hpp"
#include "slopenav/lio/scan_undistortion.hpp"
#include "synthetic_world.hpp"

using namespace slopenav;
using namespace slopenav::lio;
using namespace slopenav::lio::synthetic;

namespace {

// Spinning at ~3 rad/s (172 deg/s) about z while translating at 2 m/s and wobbling in roll.
Trajectory fastSpin() {
  Trajectory t;
  t.x = {0.0, 2.0, {}};
  t.y = {0.0, 0.0, {{0.3, 2.0, 0.0}}};
  t.z.base = 1.5;
  t.yaw = {0.0, 3.0, {}};
  t.roll = {0.0, 0.0, {{0.1, 4.0, 0.0}}};
  t.static_duration = 0.0;
  t.ramp_duration = 0.01;
  return t;
}

ImuReading exactReading(const Trajectory& trajectory, TimeNs t) {
  Rng unused(0);
  const msgs::ImuSample s = imuSampleAt(trajectory, t, ImuErrors{}, unused);
  return {t, s.angular_velocity, s.linear_acceleration};
}

}  // namespace

TEST(Undistortion, RemovesTheMotionBlurOfASpinningSensor) {
  const Scene scene = makeCourtyard();
  const Trajectory spin = fastSpin();
  const Rig rig;
  const msgs::Mid360Pattern pattern;
  Rng rng(2);
  const int k = 30;  // a frame one second into the motion
  const msgs::LidarFrame frame = lidarFrame(scene, spin, rig, pattern, k, 30.0, 0.0, rng);
  const TimeNs end = frameEndTime(frame);

  // Propagate exact IMU readings from the true state at the IMU sample before the frame.
  const TimeNs period = periodOf(200.0);
  const TimeNs first = (frame.timebase_ns / period) * period;
  const MotionSample start = spin.at(first);
  NavigationState state;
  state.position = start.pose.position;
  state.attitude = start.pose.orientation;
  state.velocity = start.velocity;
  ScanTrajectory trajectory;
  ImuReading previous = exactReading(spin, first);
  for (TimeNs t = first + period; previous.stamp < end; t += period) {
    ImuReading next = exactReading(spin, t);
    if (t > end) next = interpolateReading(previous, next, end);
    trajectory.append(integrate(state, previous, next));
    previous = next;
  }
  ASSERT_EQ(trajectory.end(), end);

  FrameSplit split;
  splitFrame(frame, split);
  std::vector<Vec3> undistorted;
  undistortToScanEnd(trajectory, rig.lidarInImu(), split.valid, undistorted);

  // Truth: each hit point in the true LiDAR frame at the frame's end.
  const Pose end_inverse = spin.at(end).pose.compose(rig.lidarInImu()).inverse();
  std::vector<double> before, after;
  const std::uint64_t first_firing = pattern.firstFiringAtOrAfter(frame.timebase_ns);
  std::size_t valid = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const auto hit = worldHit(scene, spin, rig, pattern, first_firing + i);
    if (!hit) continue;
    const Vec3 truth = end_inverse.apply(*hit);
    const auto& raw = frame.points[i];
    before.push_back((Vec3(raw.x, raw.y, raw.z) - truth).norm());
    after.push_back((undistorted[valid] - truth).norm());
    ++valid;
  }
  ASSERT_EQ(valid, split.valid.size());
  ASSERT_GT(valid, 2000u);
  std::printf("blur: median %.3f m, max %.3f m; undistorted: median %.5f m, max %.5f m\n", median(before),
              *std::max_element(before.begin(), before.end()), median(after),
              *std::max_element(after.begin(), after.end()));
  // The blur is tens of centimetres (0.1 rad of yaw over the frame at ranges of metres); the
  // undistorted points are within a few millimetres (float storage of the points and the
  // second-order integration).
  EXPECT_GT(median(before), 0.2);
  EXPECT_LT(*std::max_element(after.begin(), after.end()), 0.005);
}
