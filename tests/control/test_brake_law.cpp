#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "slopenav/common/config.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/control/brake_law.hpp"
#include "slopenav/control/braking_profile.hpp"

namespace slopenav::control {
namespace {

const MpcLimits kLimits;
const BrakeLawConfig kConfig;
constexpr double kTick = 0.01;

double horizontalJerkLimit() { return std::min(kLimits.jerk.x(), kLimits.jerk.y()); }

bool withinAccelerationLimits(const Vec3& a) {
  for (int axis = 0; axis < 3; ++axis) {
    if (a[axis] > kLimits.accelerationMax(axis) + 1e-9 || a[axis] < kLimits.accelerationMin(axis) - 1e-9)
      return false;
  }
  return true;
}

TEST(BrakeLaw, NeverLeavesTheLimitsAndComesToRestWhereItPredicts) {
  // Random starts within the limits, flown at the controller's tick for 6 s: the jerk (its
  // horizontal vector within the smaller x/y limit) and the acceleration stay within the limits at
  // every tick, the motion comes to rest, and it rests where stopPoint() said it would.
  const BrakeLaw law(kConfig, kLimits);
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    KinematicState s;
    s.position = Vec3(rng.normal(), rng.normal(), rng.normal());
    s.velocity = Vec3(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-3, 3));
    s.acceleration = Vec3(rng.uniform(-kLimits.acceleration_x, kLimits.acceleration_x),
                          rng.uniform(-kLimits.acceleration_y, kLimits.acceleration_y),
                          rng.uniform(kLimits.acceleration_z_min, kLimits.acceleration_z_max));
    const Vec3 predicted_stop = law.stopPoint(s);
    for (double t = 0.0; t < 6.0; t += kTick) {
      const Vec3 j = law.jerk(s, nullptr);
      ASSERT_LE(j.head<2>().norm(), horizontalJerkLimit() + 1e-9) << "trial " << trial;
      ASSERT_LE(std::abs(j.z()), kLimits.jerk.z() + 1e-9);
      s = law.advance(s, nullptr, kTick);
      ASSERT_TRUE(withinAccelerationLimits(s.acceleration)) << "trial " << trial;
    }
    EXPECT_LT(s.velocity.norm(), 1e-3) << "trial " << trial;
    EXPECT_LT(s.acceleration.norm(), 1e-2) << "trial " << trial;
    EXPECT_LT((s.position - predicted_stop).norm(), 1e-3) << "trial " << trial;
  }
}

TEST(BrakeLaw, SettlesWithoutOvershootNearRest) {
  // Critically damped (tau_v = 4 tau_a): from a small velocity, and from a small acceleration at
  // rest, the velocity never changes sign.
  const BrakeLaw law(kConfig, kLimits);
  KinematicState moving;
  moving.velocity = Vec3(0.05, -0.03, 0.02);
  for (double t = 0.0; t < 5.0; t += kTick) {
    moving = law.advance(moving, nullptr, kTick);
    EXPECT_GE(moving.velocity.x(), -1e-9);
    EXPECT_LE(moving.velocity.y(), 1e-9);
    EXPECT_GE(moving.velocity.z(), -1e-9);
  }
}

TEST(BrakeLaw, NoiseReachesTheJerkThroughItsRestGains) {
  // At rest the law is linear: an acceleration error e asks -e / tau_a, a velocity error e asks
  // -e / (tau_v tau_a). These are the gains through which estimation noise reaches the rates.
  const BrakeLaw law(kConfig, kLimits);
  KinematicState s;
  s.acceleration = Vec3(0.3, -0.2, 0.1);
  const Vec3 from_acceleration = law.jerk(s, nullptr);
  EXPECT_LT((from_acceleration + s.acceleration / kConfig.acceleration_time_constant).norm(), 1e-12);
  KinematicState v;
  v.velocity = Vec3(1e-4, 0, 0);
  const double gain = 1.0 / (kConfig.velocity_time_constant * kConfig.acceleration_time_constant);
  EXPECT_NEAR(law.jerk(v, nullptr).x(), -gain * 1e-4, 1e-3 * gain * 1e-4);  // the speed factor: 1e-4
}

TEST(BrakeLaw, BrakesHardWhenFast) {
  // From 3 m/s: within 5 % of the acceleration limit, and at most 30 % longer than the time-optimal
  // stop at the same limits (which it cannot beat; 0.755 m against 0.600 m).
  const BrakeLaw law(kConfig, kLimits);
  KinematicState s;
  s.velocity = Vec3(3.0, 0, 0);
  const BrakingProfile optimal(s, kLimits);
  const double optimal_distance = optimal.stateAt(optimal.duration()).position.x();
  double peak_deceleration = 0.0, furthest = 0.0;
  for (double t = 0.0; t < 5.0; t += kTick) {
    s = law.advance(s, nullptr, kTick);
    peak_deceleration = std::max(peak_deceleration, -s.acceleration.x());
    furthest = std::max(furthest, s.position.x());
  }
  EXPECT_GT(peak_deceleration, 0.95 * kLimits.acceleration_x);
  EXPECT_GT(furthest, optimal_distance);
  EXPECT_LT(furthest, 1.3 * optimal_distance);
}

TEST(BrakeLaw, StopsAlongTheLineOfTheMotionWhateverItsHeading) {
  // The horizontal limits keep the direction of the vectors: from any heading the stop stays on
  // the line of the motion, and diagonally it may use the per-axis box's corner.
  const BrakeLaw law(kConfig, kLimits);
  for (double heading_deg : {0.0, 30.0, 45.0, 100.0, -160.0}) {
    const double heading = degToRad(heading_deg);
    const Vec3 direction(std::cos(heading), std::sin(heading), 0.0);
    KinematicState s;
    s.velocity = 5.0 * direction;
    double cross_track = 0.0, peak_deceleration = 0.0;
    for (double t = 0.0; t < 5.0; t += kTick) {
      s = law.advance(s, nullptr, kTick);
      cross_track = std::max(cross_track, (s.position - s.position.dot(direction) * direction).norm());
      peak_deceleration = std::max(peak_deceleration, -s.acceleration.dot(direction));
      ASSERT_TRUE(withinAccelerationLimits(s.acceleration));
    }
    EXPECT_LT(cross_track, 1e-9) << heading_deg;
    EXPECT_LT(s.velocity.norm(), 1e-3) << heading_deg;
    const double box_extent = std::min(kLimits.acceleration_x / std::max(std::abs(direction.x()), 1e-12),
                                       kLimits.acceleration_y / std::max(std::abs(direction.y()), 1e-12));
    EXPECT_GT(peak_deceleration, 0.95 * box_extent) << heading_deg;
  }
}

TEST(BrakeLaw, HoldsTowardsTheHoldPointNoFasterThanItsCap) {
  // Displaced 2 m from the hold point at rest: it returns no faster than max_hold_speed and ends
  // on the point.
  const BrakeLaw law(kConfig, kLimits);
  const Vec3 hold(1.0, -1.0, 1.0);
  KinematicState s;
  s.position = hold + Vec3(1.2, 1.2, -0.9);
  double fastest = 0.0;
  for (double t = 0.0; t < 20.0; t += kTick) {
    s = law.advance(s, &hold, kTick);
    fastest = std::max(fastest, s.velocity.norm());
  }
  EXPECT_LE(fastest, kConfig.max_hold_speed + 1e-6);
  EXPECT_GT(fastest, 0.9 * kConfig.max_hold_speed);  // the cap is what limited the return
  EXPECT_LT((s.position - hold).norm(), 0.01);
}

TEST(BrakeLaw, ConfigurationIsValidated) {
  auto load = [](const std::string& text) {
    const ConfigNode root = ConfigNode::fromString(text, "control.yaml");
    const BrakeLawConfig c = BrakeLawConfig::fromYaml(root);
    root.finish();
    return c;
  };
  EXPECT_DOUBLE_EQ(load("speed_scale_mps: 3.0\n").speed_scale, 3.0);
  EXPECT_THROW(load("acceleration_time_constant_s: 0.2\n"), ConfigError);  // tau_v = 0.4 < 4 tau_a
  EXPECT_THROW(load("position_time_constant_s: 0.5\n"), ConfigError);      // not weak against tau_v
  EXPECT_THROW(load("speed_scale_mps: 0\n"), ConfigError);
  EXPECT_THROW(load("hold_settle_speed_mps: 0\n"), ConfigError);
  EXPECT_THROW(load("max_hold_speed_mps: -1\n"), ConfigError);
  EXPECT_THROW(load("velocity_time_constant_s: .nan\n"), ConfigError);
}

}  // namespace
}  // namespace slopenav::control
