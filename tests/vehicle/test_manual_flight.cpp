#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

using testing::ClosedLoopVehicle;

msgs::JoystickCommand sticks(double forward, double left, double up, double yaw) {
  msgs::JoystickCommand j;
  j.mode = msgs::FlightMode::Manual;
  j.forward = forward;
  j.left = left;
  j.up = up;
  j.yaw = yaw;
  return j;
}

double tiltOf(const Quat& q) { return std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)); }

TEST(ManualFlightController, ReachesTheCommandedVelocityInTheYawFrameAndReturnsToHover) {
  const QuadrotorParams p;
  const double yaw = degToRad(30.0);
  ClosedLoopVehicle loop(QuadrotorState::hovering(p, Vec3(0, 0, 5), yaw));
  // Forward 0.5 and left -0.3 of full stick (2 m/s, deadband 0.05 rescaled) in the yaw frame.
  const ManualFlightParams mp;
  const auto shaped = [&](double s) {
    return std::copysign((std::abs(s) - mp.deadband) / (1 - mp.deadband), s);
  };
  loop.run(4.0, sticks(0.5, -0.3, 0.0, 0.0));
  const Vec3 expected = yawRotation(yaw) * Vec3(shaped(0.5) * 2.0, shaped(-0.3) * 2.0, 0.0);
  EXPECT_LT((loop.quadrotor().state().velocity - expected).norm(), 0.03 * expected.norm());
  EXPECT_NEAR(loop.quadrotor().state().position.z(), 5.0, 0.05);

  loop.run(3.0, sticks(0.0, 0.0, 0.0, 0.0));
  EXPECT_LT(loop.quadrotor().state().velocity.norm(), 0.05);
  EXPECT_LT(tiltOf(loop.quadrotor().state().orientation), degToRad(1.0));
  EXPECT_NEAR(yawOf(loop.quadrotor().state().orientation), yaw, degToRad(1.0));
}

TEST(ManualFlightController, ClimbsAndYawsAtTheStickRates) {
  const QuadrotorParams p;
  ClosedLoopVehicle loop(QuadrotorState::hovering(p, Vec3(0, 0, 5), 0.0));
  loop.run(3.0, sticks(0.0, 0.0, 1.0, 0.0));
  EXPECT_NEAR(loop.quadrotor().state().velocity.z(), 1.0, 0.03);  // full stick: 1 m/s
  loop.run(2.0, sticks(0.0, 0.0, 0.0, 0.0));
  const double yaw0 = yawOf(loop.quadrotor().state().orientation);
  loop.run(1.0, sticks(0.0, 0.0, 0.0, 0.25));
  const double yaw1 = yawOf(loop.quadrotor().state().orientation);
  loop.run(1.0, sticks(0.0, 0.0, 0.0, 0.25));
  const double rate = wrapAngle(yawOf(loop.quadrotor().state().orientation) - yaw1) / 1.0;
  const double expected_rate = (0.25 - 0.05) / 0.95 * 2.0;  // after the deadband, 2 rad/s full stick
  EXPECT_NEAR(rate, expected_rate, 0.05 * expected_rate);
  EXPECT_GT(wrapAngle(yaw1 - yaw0), 0.0);
}

TEST(ManualFlightController, GainSwitchScalesTheSpeed) {
  const QuadrotorParams p;
  ClosedLoopVehicle loop(QuadrotorState::hovering(p, Vec3(0, 0, 5), 0.0));
  msgs::JoystickCommand j = sticks(1.0, 0.0, 0.0, 0.0);
  j.gain_level = 2;
  loop.run(5.0, j);
  EXPECT_NEAR(loop.quadrotor().state().velocity.x(), 4.0, 0.1);  // 2 m/s x 2
}

TEST(ManualFlightController, HoldsPositionAgainstA7mpsWind) {
  const QuadrotorParams p;
  ClosedLoopVehicle loop(QuadrotorState::hovering(p, Vec3(0, 0, 5), 0.0));
  const Vec3 wind(7.0, 0.0, 0.0);
  loop.run(10.0, sticks(0.0, 0.0, 0.0, 0.0), wind);
  EXPECT_LT(loop.quadrotor().state().velocity.norm(), 0.05);
  // Leaning into the wind.
  EXPECT_LT((loop.quadrotor().state().orientation * Vec3::UnitZ()).x(), -0.1);
}

TEST(ManualFlightController, StaleOrInvalidSticksBrakeToHover) {
  const QuadrotorParams p;
  ClosedLoopVehicle loop(QuadrotorState::hovering(p, Vec3(0, 0, 5), 0.0));
  loop.run(3.0, sticks(1.0, 0.0, 0.0, 0.0));
  ASSERT_GT(loop.quadrotor().state().velocity.x(), 1.5);
  // The transmitter goes silent: the last command keeps its stamp.
  msgs::JoystickCommand last = sticks(1.0, 0.0, 0.0, 0.0);
  last.stamp = loop.quadrotor().time();
  for (int i = 0; i < 4000; ++i) loop.tick(last);
  EXPECT_LT(loop.quadrotor().state().velocity.norm(), 0.1);
  EXPECT_GT(loop.manual().staleJoystick(), 0u);

  ManualFlightController controller{ManualFlightParams{}};
  msgs::Odometry odom;
  odom.position = Vec3(0, 0, 1);
  msgs::JoystickCommand nan_sticks = sticks(NAN, 0.0, 0.0, 0.0);
  const msgs::BodyRateThrust out = controller.update(0, odom, nan_sticks);
  EXPECT_EQ(controller.rejectedJoystick(), 1u);
  EXPECT_NEAR(out.throttle, ManualFlightParams{}.hover_throttle, 1e-9);
  EXPECT_LT(out.body_rate.norm(), 1e-9);
  odom.velocity.x() = NAN;
  const msgs::BodyRateThrust safe = controller.update(10'000'000, odom, sticks(0, 0, 0, 0));
  EXPECT_EQ(controller.rejectedOdometry(), 1u);
  EXPECT_TRUE(safe.body_rate.allFinite());
  EXPECT_NEAR(safe.throttle, ManualFlightParams{}.hover_throttle, 1e-9);
}

TEST(ManualFlightParams, ConfigErrors) {
  const auto load = [](const std::string& text) {
    testing::loadStrict<ManualFlightParams>(text, "vehicle.yaml");
  };
  EXPECT_THROW(load("hover_throttle: 0.95"), ConfigError);  // above max_throttle
  EXPECT_THROW(load("gain_factors: [1, 2]"), ConfigError);
  EXPECT_THROW(load("max_tilt_deg: 80"), ConfigError);
  EXPECT_THROW(load("deadband: 0.5"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
