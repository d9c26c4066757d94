#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "slopenav/planning/joystick_mapping.hpp"

using namespace slopenav;
using namespace slopenav::planning;

namespace {

msgs::JoystickCommand stick(double forward, double left, double up, double yaw, int gain = 0) {
  msgs::JoystickCommand c;
  c.forward = forward;
  c.left = left;
  c.up = up;
  c.yaw = yaw;
  c.gain_level = gain;
  return c;
}

}  // namespace

TEST(JoystickMapping, DeadbandZeroesSmallSticksAndStaysContinuous) {
  const JoystickMapping mapping;
  EXPECT_EQ(mapping.shapeStick(0.0), 0.0);
  EXPECT_EQ(mapping.shapeStick(0.1), 0.0);
  EXPECT_EQ(mapping.shapeStick(-0.1), 0.0);
  EXPECT_NEAR(mapping.shapeStick(0.1 + 1e-9), 0.0, 1e-8);  // no jump at the deadband's edge
  EXPECT_DOUBLE_EQ(mapping.shapeStick(1.0), 1.0);
  EXPECT_DOUBLE_EQ(mapping.shapeStick(-1.0), -1.0);
  EXPECT_DOUBLE_EQ(mapping.shapeStick(0.55), 0.5);
  // Monotonic over the whole travel.
  double previous = -2.0;
  for (double s = -1.0; s <= 1.0; s += 0.01) {
    const double v = mapping.shapeStick(s);
    EXPECT_GE(v, previous);
    previous = v;
  }
  // A stick inside the deadband commands a pure hover.
  const LocalGoal g = mapping.map(stick(0.05, -0.08, 0.09, 0.1), Vec3(1, 2, 3), 0.4);
  ASSERT_TRUE(g.valid());
  EXPECT_EQ(g.goal, Vec3(1, 2, 3));
  EXPECT_EQ(g.reference_speed, 0.0);
  EXPECT_DOUBLE_EQ(g.yaw_reference, 0.4);
}

TEST(JoystickMapping, GainSwitchScalesSpeedByItsLevels) {
  const JoystickMapping mapping;
  const auto& p = mapping.params();
  for (int level = 0; level < 3; ++level) {
    const LocalGoal g = mapping.map(stick(1.0, 0.0, 0.0, 0.0, level), Vec3::Zero(), 0.0);
    ASSERT_TRUE(g.valid());
    EXPECT_NEAR(g.reference_speed, p.full_stick_speed.x() * p.gain_levels[level], 1e-12);
    EXPECT_NEAR(g.goal.x(), p.full_stick_speed.x() * p.gain_levels[level] * p.goal_lookahead, 1e-12);
  }
  EXPECT_DOUBLE_EQ(p.gain_levels[1] / p.gain_levels[0], 1.5);
  EXPECT_DOUBLE_EQ(p.gain_levels[2] / p.gain_levels[0], 2.0);
  // The yaw rate does not depend on the gain switch.
  EXPECT_DOUBLE_EQ(mapping.map(stick(0, 0, 0, 1.0, 0), Vec3::Zero(), 0.0).yaw_rate,
                   mapping.map(stick(0, 0, 0, 1.0, 2), Vec3::Zero(), 0.0).yaw_rate);
}

TEST(JoystickMapping, LocalGoalIsYawRotatedCommandTimesLookahead) {
  JoystickMappingParams params;
  params.goal_lookahead = 1.2;
  params.yaw_lookahead = 0.8;
  const JoystickMapping mapping(params);
  const Vec3 p_odom(3.0, -2.0, 1.5);
  for (const double yaw : {0.0, 0.5 * kPi, -2.0, 3.0}) {
    const msgs::JoystickCommand c = stick(0.8, -0.6, 0.3, -0.7, 1);
    const LocalGoal g = mapping.map(c, p_odom, yaw);
    ASSERT_TRUE(g.valid());
    const double gain = params.gain_levels[1];
    const Vec3 v(gain * mapping.shapeStick(0.8) * params.full_stick_speed.x(),
                 gain * mapping.shapeStick(-0.6) * params.full_stick_speed.y(),
                 gain * mapping.shapeStick(0.3) * params.full_stick_speed.z());
    EXPECT_NEAR((g.velocity_yaw_frame - v).norm(), 0.0, 1e-12);
    // eq. (9), rotation written out by hand.
    const Vec3 world(std::cos(yaw) * v.x() - std::sin(yaw) * v.y(),
                     std::sin(yaw) * v.x() + std::cos(yaw) * v.y(), v.z());
    EXPECT_NEAR((g.goal - (p_odom + world * 1.2)).norm(), 0.0, 1e-12) << "yaw " << yaw;
    // eq. (10).
    const double w = mapping.shapeStick(-0.7) * params.max_yaw_rate;
    EXPECT_DOUBLE_EQ(g.yaw_rate, w);
    EXPECT_NEAR(wrapAngle(g.yaw_reference - (yaw + w * 0.8)), 0.0, 1e-12);
    EXPECT_GT(g.yaw_reference, -kPi);
    EXPECT_LE(g.yaw_reference, kPi);
    EXPECT_NEAR(g.reference_speed, v.norm(), 1e-12);
  }
  // Facing +y (yaw 90 degrees), a forward stick moves the goal along +y and left along -x.
  const LocalGoal forward = mapping.map(stick(1, 0, 0, 0), Vec3::Zero(), 0.5 * kPi);
  EXPECT_NEAR(forward.goal.x(), 0.0, 1e-12);
  EXPECT_GT(forward.goal.y(), 1.0);
  const LocalGoal left = mapping.map(stick(0, 1, 0, 0), Vec3::Zero(), 0.5 * kPi);
  EXPECT_LT(left.goal.x(), -1.0);
  EXPECT_NEAR(left.goal.y(), 0.0, 1e-12);
}

TEST(JoystickMapping, FullStickFliesAtTheConfiguredSpeedOverTheMpcHorizon) {
  // Default look-ahead: a full-stick goal is v * 1.5 s away, the whole MPC horizon (N = 15 steps
  // of 0.1 s) at v_r, so the MPC's reference points never bunch up at the path's end.
  const JoystickMapping mapping;
  const LocalGoal g = mapping.map(stick(1, 0, 0, 0, 2), Vec3::Zero(), 0.0);
  EXPECT_NEAR(g.reference_speed, 2.8, 1e-12);
  EXPECT_NEAR(g.goal.norm(), g.reference_speed * 15 * 0.1, 1e-12);
}

TEST(JoystickMapping, InvalidInputIsReportedAndHolds) {
  const JoystickMapping mapping;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Vec3 p(1, 1, 1);
  struct Case {
    msgs::JoystickCommand command;
    JoystickStatus expected;
  };
  const Case cases[] = {
      {stick(nan, 0, 0, 0), JoystickStatus::NonFiniteStick},
      {stick(0, inf, 0, 0), JoystickStatus::NonFiniteStick},
      {stick(0, 0, -inf, 0), JoystickStatus::NonFiniteStick},
      {stick(0, 0, 0, nan), JoystickStatus::NonFiniteStick},
      {stick(1.2, 0, 0, 0), JoystickStatus::StickOutOfRange},
      {stick(0, 0, 0, -1.06), JoystickStatus::StickOutOfRange},
      {stick(0.5, 0, 0, 0, 3), JoystickStatus::InvalidGainLevel},
      {stick(0.5, 0, 0, 0, -1), JoystickStatus::InvalidGainLevel},
  };
  for (const Case& c : cases) {
    const LocalGoal g = mapping.map(c.command, p, 0.3);
    EXPECT_EQ(g.status, c.expected) << toString(c.expected);
    EXPECT_FALSE(g.valid());
    EXPECT_EQ(g.goal, p);  // never a goal elsewhere
    EXPECT_EQ(g.reference_speed, 0.0);
  }
  EXPECT_EQ(mapping.map(stick(0, 0, 0, 0), Vec3(nan, 0, 0), 0.0).status, JoystickStatus::NonFiniteState);
  EXPECT_EQ(mapping.map(stick(0, 0, 0, 0), p, inf).status, JoystickStatus::NonFiniteState);
  // Within the tolerance a stick is clamped to full travel.
  const LocalGoal g = mapping.map(stick(1.04, 0, 0, 0), Vec3::Zero(), 0.0);
  ASSERT_TRUE(g.valid());
  EXPECT_DOUBLE_EQ(g.reference_speed, mapping.params().full_stick_speed.x());
}
