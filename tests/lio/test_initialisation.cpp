// Static initialisation: gravity direction, gyro bias and accelerometer unit.

#include <gtest/gtest.h>

#include "slopenav/lio/lidar_inertial_odometry.hpp"
#include "slopenav/lio/so3.hpp"
#include "slopenav/lio/static_initializer.hpp"
#include "synthetic_world.hpp"

using namespace slopenav;
using namespace slopenav::lio;
using namespace slopenav::lio::synthetic;

namespace {

Trajectory tiltedStill(double roll, double pitch, double yaw) {
  Trajectory t;
  t.z.base = 0.5;
  t.roll.base = roll;
  t.pitch.base = pitch;
  t.yaw.base = yaw;
  t.static_duration = 100.0;  // never moves
  return t;
}

// Feeds IMU samples until the odometry initialises; returns the first odometry.
msgs::Odometry initialise(LidarInertialOdometry& lio, const Trajectory& trajectory, const ImuErrors& errors) {
  Rng rng(5);
  for (TimeNs t = 0; t < fromSeconds(5.0); t += periodOf(200.0)) {
    if (auto odom = lio.addImu(imuSampleAt(trajectory, t, errors, rng))) return *odom;
  }
  ADD_FAILURE() << "never initialised";
  return {};
}

class StaticStart : public ::testing::TestWithParam<bool> {};

}  // namespace

TEST_P(StaticStart, RecoversTiltGyroBiasAndUnit) {
  const bool in_g = GetParam();
  const Rig rig;
  const Trajectory still = tiltedStill(degToRad(10.0), degToRad(-15.0), degToRad(40.0));
  ImuErrors errors;
  errors.gyro_std = 0.003;
  errors.accel_std = 0.03;
  errors.gyro_bias = Vec3(0.01, -0.02, 0.015);
  errors.report_in_g = in_g;
  LidarInertialOdometry lio(configMatchingTruth(still, rig));
  const msgs::Odometry odom = initialise(lio, still, errors);

  EXPECT_EQ(lio.initStatus(), InitStatus::Initialised);
  EXPECT_EQ(lio.accelUnit(), in_g ? AccelUnit::StandardGravity : AccelUnit::MetresPerSecondSquared);
  // 100 samples of 0.003 rad/s noise: the mean is good to ~0.0003 rad/s.
  EXPECT_LT((lio.state().gyro_bias - errors.gyro_bias).norm(), 0.0015);
  // Roll and pitch from gravity (accel noise 0.03 m/s^2 averaged: ~0.01 degree); yaw as configured.
  const Pose truth = trueBodyPose(still, rig, odom.stamp);
  EXPECT_LT(logSO3(truth.orientation.conjugate() * odom.orientation).norm(), degToRad(0.1));
  EXPECT_LT((odom.position - truth.position).norm(), 1e-6);
  // At rest: no velocity (but for the gyro noise times the IMU-to-body lever arm), no
  // acceleration once gravity is removed (but for one sample's accelerometer noise).
  EXPECT_LT(odom.velocity.norm(), 1e-3);
  EXPECT_LT(odom.acceleration.norm(), 0.15);
  EXPECT_LT(odom.angular_velocity.norm(), 0.02);
}

INSTANTIATE_TEST_SUITE_P(BothUnits, StaticStart, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "AccelInG" : "AccelInMps2"; });

TEST(StaticInitializer, WaitsForAFullStaticWindow) {
  StaticInitializer init;
  msgs::ImuSample s;
  s.linear_acceleration = Vec3(0.0, 0.0, 1.0);
  for (int i = 0; i < 99; ++i) {
    s.stamp = i * periodOf(200.0);
    EXPECT_FALSE(init.add(s).has_value());
  }
  s.stamp += periodOf(200.0);
  const auto result = init.add(s);
  ASSERT_TRUE(result.has_value());
  EXPECT_NEAR(result->accel_scale, kGravity, 1e-12);
  EXPECT_EQ(init.rejectedWindows(), 0u);
}

TEST(StaticInitializer, AMovingStartIsRefusedForAsLongAsItMoves) {
  // Rotating at 0.5 rad/s from the start: no window is static, so the odometry never starts
  // (a start from a moving window would tilt the whole estimate) and counts what it turned down.
  Trajectory spinning;
  spinning.z.base = 0.5;
  spinning.yaw.rate = 0.5;
  spinning.static_duration = 0.0;
  spinning.ramp_duration = 0.01;
  const Rig rig;
  LidarInertialOdometry lio(configMatchingTruth(spinning, rig));
  Rng rng(5);
  for (TimeNs t = 0; t < fromSeconds(5.0); t += periodOf(200.0)) {
    EXPECT_FALSE(lio.addImu(imuSampleAt(spinning, t, ImuErrors{}, rng)).has_value());
  }
  EXPECT_EQ(lio.initStatus(), InitStatus::WaitingForStaticImu);
  EXPECT_GT(lio.stats().init_windows_rejected, 800u);
}

TEST(StaticInitializer, ASteadilyAcceleratingStartIsRefusedByTheNormOfItsSpecificForce) {
  // A quiet window (no vibration, no rotation) whose specific force is tilted and stretched by a
  // steady 3 m/s^2 push: every variance test passes, the norm is 4.6 % above one g.
  StaticInitializer init;
  msgs::ImuSample s;
  s.linear_acceleration = Vec3(3.0, 0.0, kGravity);
  for (int i = 0; i < 400; ++i) {
    s.stamp = i * periodOf(200.0);
    EXPECT_FALSE(init.add(s).has_value());
  }
  EXPECT_GT(init.rejectedWindows(), 0u);
  // The same window at rest (only a scale error of half a percent) initialises at once.
  StaticInitializer at_rest;
  s.linear_acceleration = Vec3(0.0, 0.0, 1.005 * kGravity);
  std::optional<ImuInitialisation> result;
  for (int i = 0; i < 100 && !result; ++i) {
    s.stamp = i * periodOf(200.0);
    result = at_rest.add(s);
  }
  ASSERT_TRUE(result.has_value());
  EXPECT_NEAR(result->accel_scale, 1.0 / 1.005, 1e-12);
}

TEST(StaticInitializer, ImplausibleAccelerationNeverInitialises) {
  // Free fall reads ~0: neither unit fits, so the odometry keeps waiting.
  StaticInitializer init;
  msgs::ImuSample s;
  s.linear_acceleration = Vec3(0.0, 0.0, 0.05);
  for (int i = 0; i < 1000; ++i) {
    s.stamp = i * periodOf(200.0);
    EXPECT_FALSE(init.add(s).has_value());
  }
}
