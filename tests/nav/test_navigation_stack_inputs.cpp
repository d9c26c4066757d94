#include <gtest/gtest.h>

#include <memory>

#include "sim_fixture.hpp"
#include "slopenav/msgs/mid360_pattern.hpp"
#include "slopenav/nav/navigation_stack.hpp"

using namespace slopenav;

namespace {

nav::NavigationStack stackWith(nav::Localization localization) {
  nav::NavConfig config = nav::NavConfig::load(sim::fixture::configDir());
  config.settings.localization = localization;
  return nav::NavigationStack(config, std::make_shared<msgs::Mid360Pattern>());
}

msgs::Odometry odometryAt(TimeNs stamp) {
  msgs::Odometry o;
  o.stamp = stamp;
  o.position = Vec3(1.0, 2.0, 3.0);
  o.source = msgs::OdometrySource::GroundTruth;
  return o;
}

}  // namespace

TEST(NavigationStackInputs, WithoutAScanPatternTheStackRefusesToBuild) {
  const nav::NavConfig config = nav::NavConfig::load(sim::fixture::configDir());
  EXPECT_THROW(nav::NavigationStack(config, nullptr), ConfigError);
}

TEST(NavigationStackInputs, ExternalLocalizationFliesTheGivenOdometryAndSkipsLidarFramesWithACount) {
  nav::NavigationStack stack = stackWith(nav::Localization::External);
  msgs::LidarFrame frame;
  frame.points.resize(10);
  stack.onLidarFrame(frame);
  EXPECT_EQ(stack.skippedInputs().lidar_frames, 1u);
  EXPECT_FALSE(stack.odometry());
  stack.onOdometry(odometryAt(fromSeconds(1.0)));
  ASSERT_TRUE(stack.odometry());
  EXPECT_EQ(stack.odometry()->position, Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(stack.odometry()->source, msgs::OdometrySource::GroundTruth);
  EXPECT_EQ(stack.skippedInputs().odometry, 0u);
}

TEST(NavigationStackInputs, ItsOwnLioSkipsExternalOdometryAndFramesWithACount) {
  nav::NavigationStack stack = stackWith(nav::Localization::Lio);
  stack.onOdometry(odometryAt(fromSeconds(1.0)));
  stack.onRegisteredFrame(msgs::RegisteredFrame{});
  EXPECT_FALSE(stack.odometry());
  EXPECT_EQ(stack.skippedInputs().odometry, 1u);
  EXPECT_EQ(stack.skippedInputs().registered_frames, 1u);
  // Without any estimate, standing on the ground, it idles the motors and says why.
  const auto command = stack.tick(fromSeconds(1.0));
  ASSERT_TRUE(command);
  EXPECT_EQ(command->cause, nav::FallbackCause::LioNotReady);
  EXPECT_EQ(command->mode, control::CommandMode::OnGround);
  EXPECT_EQ(command->phase, nav::FlightPhase::OnGround);
}
