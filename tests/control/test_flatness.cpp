#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/common/rng.hpp"
#include "slopenav/control/flatness.hpp"

namespace slopenav::control {
namespace {

const FlatnessConfig kConfig;

TEST(Flatness, HoverGivesZeroRatesAndTheHoverThrottle) {
  for (double yaw : {0.0, 1.0, -2.5}) {
    const FlatnessCommand c =
        bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3::Zero(), yaw, yawRotation(yaw), kConfig, 7);
    EXPECT_LT(c.command.body_rate.norm(), 1e-15);
    EXPECT_DOUBLE_EQ(c.command.throttle, kConfig.hover_throttle);
    EXPECT_EQ(c.command.stamp, 7);
  }
}

// The attitude the flatness map implies for an acceleration and a yaw: columns x_B, y_B, z_B.
Mat3 attitudeOf(const Vec3& a, double yaw) {
  const Vec3 z = (a + Vec3(0, 0, kGravity)).normalized();
  const Vec3 y = z.cross(Vec3(std::cos(yaw), std::sin(yaw), 0)).normalized();
  Mat3 R;
  R << y.cross(z), y, z;
  return R;
}

TEST(Flatness, ThrottleIsProportionalToTheThrustAcceleration) {
  // T = C_T ||a + g||, C_T = hover / g, when the vehicle is in the attitude the plan implies:
  // climbing at 0.5 g asks 1.5 x the hover throttle.
  const FlatnessCommand c =
      bodyRatesFromFlatOutputs(Vec3(0, 0, 0.5 * kGravity), Vec3::Zero(), 0.0, Quat::Identity(), kConfig, 0);
  EXPECT_NEAR(c.command.throttle, 1.5 * kConfig.hover_throttle, 1e-12);
  const Vec3 a(3, 4, 0);
  const FlatnessCommand tilted =
      bodyRatesFromFlatOutputs(a, Vec3::Zero(), 0.0, Quat(attitudeOf(a, 0.0)), kConfig, 0);
  EXPECT_NEAR(tilted.command.throttle, kConfig.throttleCoefficient() * std::sqrt(25.0 + kGravity * kGravity),
              1e-12);
}

TEST(Flatness, ThrottleGivesThePlannedVerticalAccelerationAtTheActualAttitude) {
  // The vehicle still level while the plan already tilts: the thrust acts along the body z axis,
  // so the planned vertical part of t (g here), not ||t||, is what holds the altitude.
  const Vec3 a(3, 4, 1.0);
  const FlatnessCommand level = bodyRatesFromFlatOutputs(a, Vec3::Zero(), 0.0, Quat::Identity(), kConfig, 0);
  EXPECT_NEAR(level.command.throttle, kConfig.throttleCoefficient() * (kGravity + 1.0), 1e-12);
  // Tilted 30 degrees while the plan is level: more collective, so that the vertical part holds.
  const Quat rolled(Eigen::AngleAxisd(degToRad(30.0), Vec3::UnitX()));
  const FlatnessCommand tilted =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3::Zero(), 0.0, rolled, kConfig, 0);
  EXPECT_NEAR(tilted.command.throttle * std::cos(degToRad(30.0)), kConfig.hover_throttle, 1e-12);
  // Beyond max_tilt (an upset) the compensation stops growing: at most 1 / cos(max_tilt).
  const Quat upset(Eigen::AngleAxisd(degToRad(85.0), Vec3::UnitY()));
  const FlatnessCommand capped = bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3::Zero(), 0.0, upset, kConfig, 0);
  EXPECT_NEAR(capped.command.throttle, kConfig.hover_throttle / std::cos(kConfig.max_tilt), 1e-12);
}

TEST(Flatness, AKnownJerkAtHoverGivesTheAnalyticRates) {
  // At hover z_B = e_z, t = g: a forward jerk j_x pitches at q = j_x / g, a leftward jerk rolls at
  // p = -j_y / g (FLU: a negative roll rate tilts the thrust to the left).
  const FlatnessCommand fwd =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3(2.0, 0, 0), 0.0, Quat::Identity(), kConfig, 0);
  EXPECT_NEAR(fwd.command.body_rate.x(), 0.0, 1e-12);
  EXPECT_NEAR(fwd.command.body_rate.y(), 2.0 / kGravity, 1e-12);
  const FlatnessCommand left =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3(0, 3.0, 0), 0.0, Quat::Identity(), kConfig, 0);
  EXPECT_NEAR(left.command.body_rate.x(), -3.0 / kGravity, 1e-12);
  EXPECT_NEAR(left.command.body_rate.y(), 0.0, 1e-12);
  // Facing +y (yaw 90 deg) the world x axis points to the body's right: a world-x jerk rolls right.
  const FlatnessCommand side =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3(2.0, 0, 0), kPi / 2, yawRotation(kPi / 2), kConfig, 0);
  EXPECT_NEAR(side.command.body_rate.x(), 2.0 / kGravity, 1e-12);
  EXPECT_NEAR(side.command.body_rate.y(), 0.0, 1e-12);
  // A jerk along the thrust changes only the throttle.
  const FlatnessCommand up =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3(0, 0, 5.0), 0.0, Quat::Identity(), kConfig, 0);
  EXPECT_LT(up.command.body_rate.head<2>().norm(), 1e-12);
}

TEST(Flatness, RollAndPitchRatesMatchTheDifferentiatedAttitude) {
  // Brute-force reference: differentiate the attitude along a(t) = a + j t numerically and read
  // the body rates from R' R'(t); at constant yaw, p and q must match eq. 13.
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-3, 5));
    const Vec3 j(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10));
    const double yaw = rng.uniform(-kPi, kPi);
    const double h = 1e-6;
    const Mat3 R = attitudeOf(a, yaw);
    const Mat3 R_dot = (attitudeOf(a + h * j, yaw) - attitudeOf(a - h * j, yaw)) / (2 * h);
    const Mat3 omega = R.transpose() * R_dot;  // skew(body rates)
    const FlatnessCommand c = bodyRatesFromFlatOutputs(a, j, yaw, yawRotation(yaw), kConfig, 0);
    ASSERT_FALSE(c.rate_clamped || c.tilt_clamped);
    EXPECT_NEAR(c.command.body_rate.x(), omega(2, 1), 1e-6) << "trial " << trial;
    EXPECT_NEAR(c.command.body_rate.y(), omega(0, 2), 1e-6) << "trial " << trial;
  }
}

TEST(Flatness, YawErrorGivesTheEq13YawRate) {
  // r = k (psi_r - psi) (z_B . e_z), with the error wrapped to (-pi, pi].
  const Vec3 a(4.0, 0.0, 0.0);
  const double zb_z = kGravity / std::hypot(4.0, kGravity);
  const FlatnessCommand c = bodyRatesFromFlatOutputs(a, Vec3::Zero(), 0.8, yawRotation(0.3), kConfig, 0);
  EXPECT_NEAR(c.command.body_rate.z(), 0.5 * zb_z, 1e-12);
  const FlatnessCommand wrapped =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3::Zero(), kPi - 0.1, yawRotation(-kPi + 0.1), kConfig, 0);
  EXPECT_NEAR(wrapped.command.body_rate.z(), -0.2, 1e-12);
  FlatnessConfig gain2 = kConfig;
  gain2.yaw_gain = 2.0;
  EXPECT_NEAR(bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3::Zero(), 0.5, Quat::Identity(), gain2, 0)
                  .command.body_rate.z(),
              1.0, 1e-12);
}

TEST(Flatness, ClampsTiltRatesAndThrottle) {
  // 30 m/s^2 sideways would tilt 72 degrees: clamped to max_tilt.
  const FlatnessCommand tilt =
      bodyRatesFromFlatOutputs(Vec3(30, 0, 0), Vec3::Zero(), 0, Quat::Identity(), kConfig, 0);
  EXPECT_TRUE(tilt.tilt_clamped);
  EXPECT_NEAR(std::acos(tilt.thrust_direction.z()), kConfig.max_tilt, 1e-9);
  // Free fall asked: the thrust still points up, with at least the minimum throttle.
  const FlatnessCommand fall =
      bodyRatesFromFlatOutputs(Vec3(0, 0, -2 * kGravity), Vec3::Zero(), 0, Quat::Identity(), kConfig, 0);
  EXPECT_GT(fall.thrust_direction.z(), 0.99);
  EXPECT_GE(fall.command.throttle, kConfig.throttle_min);
  // Huge jerk: the roll/pitch rate vector is scaled down, keeping its direction.
  const FlatnessCommand fast =
      bodyRatesFromFlatOutputs(Vec3::Zero(), Vec3(300, 300, 0), 0, Quat::Identity(), kConfig, 0);
  EXPECT_TRUE(fast.rate_clamped);
  EXPECT_NEAR(fast.command.body_rate.head<2>().norm(), kConfig.max_roll_pitch_rate, 1e-9);
  EXPECT_NEAR(fast.command.body_rate.y(), -fast.command.body_rate.x(), 1e-9);
  const FlatnessCommand climb =
      bodyRatesFromFlatOutputs(Vec3(0, 0, 30), Vec3::Zero(), 0, Quat::Identity(), kConfig, 0);
  EXPECT_TRUE(climb.throttle_clamped);
  EXPECT_DOUBLE_EQ(climb.command.throttle, kConfig.throttle_max);
  const FlatnessCommand spin = bodyRatesFromFlatOutputs(
      Vec3::Zero(), Vec3::Zero(), 3.0, Quat::Identity(),
      [] {
        FlatnessConfig c;
        c.yaw_gain = 10.0;
        return c;
      }(),
      0);
  EXPECT_NEAR(spin.command.body_rate.z(), kConfig.max_yaw_rate, 1e-12);
}

}  // namespace
}  // namespace slopenav::control
