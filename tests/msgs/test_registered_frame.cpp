#include <gtest/gtest.h>

#include "slopenav/msgs/registered_frame.hpp"

using namespace slopenav;

TEST(RegisteredFrame, SensorPoseInterpolatesAndClamps) {
  msgs::RegisteredFrame f;
  f.sensor_trajectory = {{100, {Vec3(0, 0, 0), Quat::Identity()}},
                         {200, {Vec3(1, 0, 0), yawRotation(0.2)}},
                         {300, {Vec3(1, 2, 0), yawRotation(0.4)}}};
  EXPECT_TRUE(f.sensorPoseAt(150).position.isApprox(Vec3(0.5, 0, 0)));
  EXPECT_NEAR(yawOf(f.sensorPoseAt(250).orientation), 0.3, 1e-9);
  EXPECT_TRUE(f.sensorPoseAt(0).position.isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(f.sensorPoseAt(1000).position.isApprox(Vec3(1, 2, 0)));
}
