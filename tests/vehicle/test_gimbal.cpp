#include <gtest/gtest.h>

#include "slopenav/vehicle/gimbal.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

TEST(Gimbal, ChannelSelectsPitchReachedAtTheRateLimit) {
  const GimbalParams p;  // [-90, 30] deg at 90 deg/s
  Gimbal gimbal(p);
  gimbal.step(-1.0, 0.5);
  EXPECT_NEAR(radToDeg(gimbal.targetPitch()), -90.0, 1e-9);
  EXPECT_NEAR(radToDeg(gimbal.pitch()), -45.0, 1e-9);  // half a second at 90 deg/s
  gimbal.step(-1.0, 1.0);
  EXPECT_NEAR(radToDeg(gimbal.pitch()), -90.0, 1e-9);  // arrived, no overshoot
  gimbal.step(1.0, 10.0);
  EXPECT_NEAR(radToDeg(gimbal.pitch()), 30.0, 1e-9);
  gimbal.step(0.0, 10.0);
  EXPECT_NEAR(radToDeg(gimbal.pitch()), -30.0, 1e-9);  // centre of the range
  gimbal.step(5.0, 10.0);                              // out of range: clamped to full channel
  EXPECT_NEAR(radToDeg(gimbal.pitch()), 30.0, 1e-9);
}

TEST(Gimbal, LookingDownTurnsTheOpticalAxisDown) {
  Gimbal gimbal(GimbalParams{});
  gimbal.step(-1.0, 5.0);
  const Vec3 axis = gimbal.cameraInBody() * Vec3::UnitX();
  EXPECT_NEAR((axis - Vec3(0, 0, -1)).norm(), 0.0, 1e-9);
}

TEST(Gimbal, NonFiniteChannelHoldsAndIsCounted) {
  Gimbal gimbal(GimbalParams{});
  gimbal.step(1.0, 0.1);
  const double target = gimbal.targetPitch();
  gimbal.step(NAN, 0.1);
  EXPECT_EQ(gimbal.targetPitch(), target);
  EXPECT_EQ(gimbal.rejectedChannels(), 1u);
}

TEST(GimbalParams, ConfigErrors) {
  const auto load = [](const std::string& text) { testing::loadStrict<GimbalParams>(text, "vehicle.yaml"); };
  EXPECT_THROW(load("min_pitch_deg: 40"), ConfigError);  // above max
  EXPECT_THROW(load("max_rate_deg_s: 0"), ConfigError);
  EXPECT_THROW(load("initial_pitch_deg: 45"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
