#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/vehicle/mixer.hpp"
#include "slopenav/vehicle/quadrotor.hpp"
#include "slopenav/vehicle/rate_autopilot.hpp"

namespace slopenav::vehicle {
namespace {

struct StepResponse {
  double rise_time_s = NAN;       // 10 % to 90 % of the step
  double overshoot = 0.0;         // peak beyond the step, fraction of the step
  double final_error = 0.0;       // fraction of the step, mean over the last 0.2 s of 2 s
  double worst_cross_axis = 0.0;  // rad/s on the other axes
};

StepResponse stepResponse(int axis, double step) {
  const QuadrotorParams p;
  Quadrotor quad(p, QuadrotorState::hovering(p, Vec3(0, 0, 50), 0.0));
  RateAutopilot autopilot(RateAutopilotParams{}, p);
  msgs::BodyRateThrust command;
  command.throttle = p.hoverThrottle();
  command.body_rate[axis] = step;
  StepResponse r;
  double t10 = NAN, t90 = NAN, peak = 0.0, tail = 0.0;
  int tail_n = 0;
  const double duration = 2.0;
  while (quad.time() < fromSeconds(duration)) {
    quad.step(autopilot.update(command, quad.state().body_rate, toSeconds(quad.period())));
    const double t = toSeconds(quad.time());
    const double y = quad.state().body_rate[axis] / step;
    if (std::isnan(t10) && y >= 0.1) t10 = t;
    if (std::isnan(t90) && y >= 0.9) t90 = t;
    peak = std::max(peak, y);
    if (t > duration - 0.2) {
      tail += y;
      ++tail_n;
    }
    for (int other = 0; other < 3; ++other) {
      if (other != axis)
        r.worst_cross_axis = std::max(r.worst_cross_axis, std::abs(quad.state().body_rate[other]));
    }
  }
  r.rise_time_s = t90 - t10;
  r.overshoot = std::max(0.0, peak - 1.0);
  r.final_error = std::abs(tail / tail_n - 1.0);
  return r;
}

void expectStepWithin(int axis, double step, double max_rise_s, double max_overshoot,
                      double max_final_error) {
  const StepResponse r = stepResponse(axis, step);
  EXPECT_LT(r.rise_time_s, max_rise_s);
  EXPECT_LT(r.overshoot, max_overshoot);
  EXPECT_LT(r.final_error, max_final_error);
  EXPECT_LT(r.worst_cross_axis, 0.05);
}

// Bounds: a 7-inch PX4 rate loop rises in well under 0.1 s in roll and pitch; yaw, driven by
// the small propeller reaction torque, is slower. (Measured with the defaults: 0.079 s and
// 0.7 % overshoot in roll/pitch, 0.15 s and 3 % in yaw.)
TEST(RateAutopilot, FollowsAStepInRollRate) { expectStepWithin(0, 1.0, 0.10, 0.05, 0.01); }
TEST(RateAutopilot, FollowsAStepInPitchRate) { expectStepWithin(1, -1.0, 0.10, 0.05, 0.01); }
TEST(RateAutopilot, FollowsAStepInYawRate) { expectStepWithin(2, 1.0, 0.25, 0.10, 0.02); }

TEST(RateAutopilot, RejectsNonFiniteCommandsAndKeepsTheLastValidOne) {
  const QuadrotorParams p;
  RateAutopilot autopilot(RateAutopilotParams{}, p);
  msgs::BodyRateThrust good;
  good.throttle = 0.4;
  const MotorArray expected = autopilot.update(good, Vec3::Zero(), 0.001);
  msgs::BodyRateThrust bad = good;
  bad.body_rate.x() = NAN;
  const MotorArray after = autopilot.update(bad, Vec3::Zero(), 0.001);
  EXPECT_EQ(autopilot.rejectedCommands(), 1u);
  for (int i = 0; i < kMotorCount; ++i) EXPECT_DOUBLE_EQ(after[i], expected[i]);
  EXPECT_THROW(autopilot.update(good, Vec3::Zero(), 0.0), std::invalid_argument);
}

// Torque produced by motor commands, from the vehicle's own geometry (brute force).
Vec4 wrenchOf(const QuadrotorParams& p, const MotorArray& commands) {
  const auto positions = p.motorPositions();
  const auto signs = QuadrotorParams::yawTorqueSigns();
  Vec4 w = Vec4::Zero();
  for (int i = 0; i < kMotorCount; ++i) {
    const double thrust = commands[i] * p.maxMotorThrust();
    w[0] += thrust;
    w[1] += positions[i].y() * thrust;
    w[2] += -positions[i].x() * thrust;
    w[3] += signs[i] * p.yaw_torque_per_thrust_m * thrust;
  }
  return w;
}

TEST(QuadXMixer, UnsaturatedCommandsProduceExactlyTheRequestedWrench) {
  const QuadrotorParams p;
  const QuadXMixer mixer(p, 0.1);
  const Vec3 torque(0.3, -0.2, 0.05);
  const MixerOutput out = mixer.mix(0.4, torque);
  EXPECT_FALSE(out.roll_pitch_saturated || out.yaw_saturated);
  const Vec4 w = wrenchOf(p, out.commands);
  EXPECT_NEAR(w[0], 0.4 * kMotorCount * p.maxMotorThrust(), 1e-9);
  EXPECT_NEAR((w.tail<3>() - torque).norm(), 0.0, 1e-9);
}

TEST(QuadXMixer, YawYieldsToThrustAndRollPitch) {
  const QuadrotorParams p;
  const QuadXMixer mixer(p, 0.1);
  // A yaw demand far beyond the headroom at high throttle with some roll.
  const Vec3 torque(0.5, 0.0, 5.0);
  const MixerOutput out = mixer.mix(0.8, torque);
  EXPECT_TRUE(out.yaw_saturated);
  EXPECT_FALSE(out.roll_pitch_saturated);
  const Vec4 w = wrenchOf(p, out.commands);
  EXPECT_NEAR(w[0], 0.8 * kMotorCount * p.maxMotorThrust(), 1e-9);  // thrust kept
  EXPECT_NEAR(w[1], 0.5, 1e-9);                                     // roll kept
  EXPECT_GT(w[3], 0.0);                                             // some yaw, same sign
  EXPECT_LT(w[3], 5.0);
  for (double c : out.commands) EXPECT_TRUE(c >= 0.0 && c <= 1.0);
}

TEST(QuadXMixer, RollPitchKeepsPriorityOverThrustAtFullThrottle) {
  const QuadrotorParams p;
  const QuadXMixer mixer(p, 0.1);
  const Vec3 torque(1.0, 0.0, 0.0);
  const MixerOutput out = mixer.mix(1.0, torque);
  EXPECT_LT(out.thrust_shift, 0.0);  // collective lowered to make room
  const Vec4 w = wrenchOf(p, out.commands);
  EXPECT_NEAR(w[1], 1.0, 1e-9);
  // An impossible roll demand is scaled, never sign-flipped, and commands stay in range.
  const MixerOutput huge = mixer.mix(0.5, Vec3(100.0, 0.0, 0.0));
  EXPECT_TRUE(huge.roll_pitch_saturated);
  EXPECT_GT(wrenchOf(p, huge.commands)[1], 0.0);
  for (double c : huge.commands) EXPECT_TRUE(c >= 0.0 && c <= 1.0);
}

TEST(QuadXMixer, LowThrottleBoostIsBounded) {
  const QuadrotorParams p;
  const QuadXMixer mixer(p, 0.1);
  const MixerOutput out = mixer.mix(0.0, Vec3(2.0, 0.0, 0.0));
  EXPECT_NEAR(out.thrust_shift, 0.1, 1e-12);
  EXPECT_TRUE(out.roll_pitch_saturated);
  for (double c : out.commands) EXPECT_TRUE(c >= 0.0 && c <= 1.0);
}

}  // namespace
}  // namespace slopenav::vehicle
