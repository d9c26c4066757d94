#include <gtest/gtest.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

#include "slopenav/ros/conversions.hpp"

using namespace slopenav;

TEST(Conversions, GeneratedMessagesCarryTheRealPackagesMd5s) {
  using ::ros::message_traits::MD5Sum;
  EXPECT_STREQ(MD5Sum<livox_ros_driver2::CustomMsg>::value(), "e4d6829bdfe657cb6c21a746c86b21a6");
  EXPECT_STREQ(MD5Sum<livox_ros_driver2::CustomPoint>::value(), "109a3cc548bb1f96626be89a5008bd6d");
  EXPECT_STREQ(MD5Sum<mavros_msgs::AttitudeTarget>::value(), "456f3af666b22ccd0222ea053a86b548");
}

TEST(Conversions, ACustomMsgRoundTripKeepsEveryFieldAndTheNoReturns) {
  msgs::LidarFrame frame;
  frame.timebase_ns = fromSeconds(1000.5);
  frame.lidar_id = 3;
  frame.points = {{1.5f, -2.0f, 0.25f, 0, 10, 0, 0},
                  {0.0f, 0.0f, 0.0f, 5000, 0, 0, 3},
                  {4.0f, 5.0f, 6.0f, 33'000'000, 200, 1, 2}};
  const msgs::LidarFrame back =
      slopenav::ros::fromCustomMsg(slopenav::ros::toCustomMsg(frame, "livox_frame"));
  EXPECT_EQ(back.timebase_ns, frame.timebase_ns);
  EXPECT_EQ(back.lidar_id, frame.lidar_id);
  ASSERT_EQ(back.points.size(), frame.points.size());
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const auto &a = back.points[i], &b = frame.points[i];
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.z, b.z);
    EXPECT_EQ(a.offset_time_ns, b.offset_time_ns);
    EXPECT_EQ(a.reflectivity, b.reflectivity);
    EXPECT_EQ(a.tag, b.tag);
    EXPECT_EQ(a.line, b.line);
  }
  EXPECT_TRUE(msgs::isInvalidReturn(back.points[1]));
}

TEST(Conversions, TheThrustMappingSendsTheStacksHoverToTheAutopilotsHoverAndBack) {
  msgs::BodyRateThrust command;
  command.stamp = fromSeconds(1000.0);
  command.body_rate = Vec3(0.1, -0.2, 0.3);
  const double stack_hover = 1.0 / 3.0, px4_hover = 0.42;
  command.throttle = stack_hover;
  const auto msg = slopenav::ros::toAttitudeTarget(command, stack_hover, px4_hover);
  EXPECT_EQ(msg.type_mask, mavros_msgs::AttitudeTarget::IGNORE_ATTITUDE);
  EXPECT_NEAR(msg.thrust, px4_hover, 1e-6);
  command.throttle = 1.5 * stack_hover;  // 1.5 g of collective thrust
  const auto more = slopenav::ros::toAttitudeTarget(command, stack_hover, px4_hover);
  EXPECT_NEAR(more.thrust, 1.5 * px4_hover, 1e-6);
  const auto back = slopenav::ros::fromAttitudeTarget(more, stack_hover, px4_hover);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->throttle, command.throttle, 1e-6);
  EXPECT_TRUE(back->body_rate.isApprox(command.body_rate));
  EXPECT_EQ(back->stamp, command.stamp);
  // A setpoint that asks for an attitude instead of rates is none the simulated autopilot flies.
  auto attitude = more;
  attitude.type_mask = mavros_msgs::AttitudeTarget::IGNORE_ROLL_RATE;
  EXPECT_FALSE(slopenav::ros::fromAttitudeTarget(attitude, stack_hover, px4_hover));
}

TEST(Conversions, APointCloud2WithSphericalAnglesGivesTheNoReturnsTheirBeams) {
  // x y z, offset_time, line, theta, phi: a Livox unit's spherical-coordinate output.
  sensor_msgs::PointCloud2 msg;
  msg.header.stamp.fromNSec(5'000'000'000ULL);
  sensor_msgs::PointCloud2Modifier m(msg);
  m.setPointCloud2Fields(7, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1,
                         sensor_msgs::PointField::FLOAT32, "z", 1, sensor_msgs::PointField::FLOAT32,
                         "offset_time", 1, sensor_msgs::PointField::UINT32, "line", 1,
                         sensor_msgs::PointField::UINT8, "theta", 1, sensor_msgs::PointField::FLOAT32, "phi",
                         1, sensor_msgs::PointField::FLOAT32);
  m.resize(2);
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), theta(msg, "theta"), phi(msg, "phi");
  sensor_msgs::PointCloud2Iterator<std::uint32_t> offset(msg, "offset_time");
  *x = 2.0f;  // a return; the second point stays at the origin: no return
  ++x, ++theta, ++phi, ++offset;
  *theta = static_cast<float>(kPi / 2.0);
  *phi = static_cast<float>(kPi / 2.0);  // straight along +y
  *offset = 1234;
  const auto frame = slopenav::ros::fromPointCloud2(msg, true);
  ASSERT_TRUE(std::holds_alternative<msgs::LidarFrame>(frame));
  const auto& f = std::get<msgs::LidarFrame>(frame);
  EXPECT_EQ(f.timebase_ns, 5'000'000'000);
  ASSERT_EQ(f.invalid_directions.size(), 1u);
  EXPECT_NEAR((f.invalid_directions[0] - Vec3f::UnitY()).norm(), 0.0f, 1e-6f);
  EXPECT_EQ(f.points[1].offset_time_ns, 1234u);
  // Without the angles it cannot serve the spherical path, and says what is missing.
  msg.fields.resize(5);
  const auto refused = slopenav::ros::fromPointCloud2(msg, true);
  ASSERT_TRUE(std::holds_alternative<slopenav::ros::CloudError>(refused));
  EXPECT_NE(std::get<slopenav::ros::CloudError>(refused).what.find("theta"), std::string::npos);
}
