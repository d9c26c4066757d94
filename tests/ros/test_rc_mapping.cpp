#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/ros/rc_mapping.hpp"

using namespace slopenav;

namespace {

ros::RcConfig loadRc() { return ros::RosConfig::load(SLOPENAV_CONFIG_DIR).rc; }

}  // namespace

TEST(RcMapping, SticksSurviveTheRoundTripThroughPwmWithinOneMicrosecond) {
  const ros::RcConfig rc = loadRc();
  for (double x : {-1.0, -0.61, -0.2, 0.0, 0.35, 0.8, 1.0}) {
    msgs::JoystickCommand j;
    j.forward = x;
    j.left = -x;
    j.up = 0.5 * x;
    j.yaw = x;
    j.gimbal_pitch = 0.3;
    for (int gain : {0, 1, 2}) {
      for (auto mode : {msgs::FlightMode::Assisted, msgs::FlightMode::Manual}) {
        j.gain_level = gain;
        j.mode = mode;
        const auto back = ros::sticksFromPwm(ros::pwmFromSticks(j, rc), 42, rc);
        ASSERT_TRUE(back);
        const double tolerance = 1.0 / rc.pwm_half_range;
        for (auto [got, want] : {std::pair{back->forward, j.forward},
                                 {back->left, j.left},
                                 {back->up, j.up},
                                 {back->yaw, j.yaw},
                                 {back->gimbal_pitch, j.gimbal_pitch}}) {
          if (std::fabs(want) < rc.deadband)
            EXPECT_EQ(got, 0.0);
          else
            EXPECT_NEAR(got, want, tolerance);
        }
        EXPECT_EQ(back->gain_level, gain);
        EXPECT_EQ(back->mode, mode);
        EXPECT_EQ(back->stamp, 42);
      }
    }
  }
}

TEST(RcMapping, ReversedChannelsAndTheDeadbandActAsConfigured) {
  ros::RcConfig rc = loadRc();
  rc.deadband = 0.1;
  std::vector<std::uint16_t> channels(static_cast<std::size_t>(rc.channelsNeeded()), 1500);
  channels[static_cast<std::size_t>(rc.left_channel - 1)] = 2000;     // roll stick full right
  channels[static_cast<std::size_t>(rc.forward_channel - 1)] = 1540;  // 0.08: inside the deadband
  const auto j = ros::sticksFromPwm(channels, 0, rc);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->left, rc.left_reversed ? -1.0 : 1.0);
  EXPECT_EQ(j->forward, 0.0);
}

TEST(RcMapping, AFailsafePwmIsNoStickPositionAndAMissingModeSwitchIsManual) {
  const ros::RcConfig rc = loadRc();
  std::vector<std::uint16_t> channels(static_cast<std::size_t>(rc.channelsNeeded()), 1500);
  channels[static_cast<std::size_t>(rc.up_channel - 1)] = 0;    // a receiver's failsafe value
  channels[static_cast<std::size_t>(rc.mode_channel - 1)] = 0;  // the switch reads nothing
  const auto j = ros::sticksFromPwm(channels, 0, rc);
  ASSERT_TRUE(j);
  EXPECT_TRUE(std::isnan(j->up));  // the stack's invalid-joystick fallback brakes and holds
  EXPECT_EQ(j->mode, msgs::FlightMode::Manual);
}

TEST(RcMapping, TooFewChannelsGiveNoSticks) {
  const ros::RcConfig rc = loadRc();
  const std::vector<std::uint16_t> channels(static_cast<std::size_t>(rc.channelsNeeded() - 1), 1500);
  EXPECT_FALSE(ros::sticksFromPwm(channels, 0, rc));
  EXPECT_FALSE(ros::sticksFromAxes(std::vector<float>(3, 0.0f), 0, rc));
}

TEST(RcMapping, JoystickAxesMapLikeNormalizedChannels) {
  const ros::RcConfig rc = loadRc();
  std::vector<float> axes(static_cast<std::size_t>(rc.channelsNeeded()), 0.0f);
  axes[static_cast<std::size_t>(rc.forward_channel - 1)] = 0.5f;
  axes[static_cast<std::size_t>(rc.mode_channel - 1)] = 1.0f;
  axes[static_cast<std::size_t>(rc.gain_channel - 1)] = 0.0f;
  const auto j = ros::sticksFromAxes(axes, 0, rc);
  ASSERT_TRUE(j);
  EXPECT_NEAR(j->forward, rc.forward_reversed ? -0.5 : 0.5, 1e-6);
  EXPECT_EQ(j->mode, msgs::FlightMode::Assisted);
  EXPECT_EQ(j->gain_level, 1);
}
