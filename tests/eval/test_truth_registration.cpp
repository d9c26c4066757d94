#include <gtest/gtest.h>

#include "slopenav/eval/truth_registration.hpp"

using namespace slopenav;

TEST(TruthRegistration, PlacesPointsWithThePoseAtTheirFiringTime) {
  const Pose lidar_in_body{Vec3(0, 0, 0.1), Quat::Identity()};
  eval::TruthRegistration registration(lidar_in_body);
  // The body moves along x at 2 m/s.
  for (TimeNs t = 0; t <= fromSeconds(0.1); t += fromSeconds(0.005)) {
    msgs::Odometry truth;
    truth.stamp = t;
    truth.position = Vec3(2.0 * toSeconds(t), 0, 1);
    registration.addTruth(truth);
    if (t == fromSeconds(0.02)) {
      msgs::LidarFrame frame;
      frame.timebase_ns = fromSeconds(0.01);
      frame.points.push_back({1.0f, 0.0f, 0.0f, 0, 10, 0, 0});
      frame.points.push_back({0.0f, 0.0f, 0.0f, 10'000'000, 0, 0, 2});  // an invalid return
      frame.points.push_back({1.0f, 0.0f, 0.0f, 30'000'000, 10, 0, 1});
      registration.addFrame(frame);
      EXPECT_FALSE(registration.takeRegistered().has_value());  // the truth does not cover it yet
    }
  }
  const auto frame = registration.takeRegistered();
  ASSERT_TRUE(frame.has_value());
  EXPECT_EQ(frame->source, msgs::OdometrySource::GroundTruth);
  ASSERT_EQ(frame->points.size(), 2u);
  ASSERT_EQ(frame->invalid.size(), 1u);
  EXPECT_EQ(frame->invalid[0].line, 2);
  // Fired at 0.01 s (body at x = 0.02) and at 0.04 s (x = 0.08); 1 m ahead, 0.1 m above the body.
  EXPECT_NEAR(frame->points[0].position.x(), 1.02f, 1e-5);
  EXPECT_NEAR(frame->points[1].position.x(), 1.08f, 1e-5);
  EXPECT_NEAR(frame->points[1].position.z(), 1.1f, 1e-5);
  EXPECT_FALSE(registration.takeRegistered().has_value());
}
