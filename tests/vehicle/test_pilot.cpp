#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "closed_loop.hpp"
#include "slopenav/vehicle/pilot_emulator.hpp"

namespace slopenav::vehicle {
namespace {

using testing::ClosedLoopVehicle;

PilotObservation observe(const Quadrotor& quad) {
  return {quad.state().position, quad.state().velocity, yawOf(quad.state().orientation)};
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

struct Flight {
  std::vector<Vec3> positions;  // at every transmitter tick
  std::vector<msgs::JoystickCommand> commands;
  std::vector<double> yaws;
  std::vector<PilotActivity> activity;
  std::vector<std::size_t> waypoint;
  bool finished = false;
};

// The pilot flies the manual flight mode (truth feedback) for `seconds`.
Flight fly(const PilotScript& script, std::uint64_t seed, const QuadrotorState& start, double seconds) {
  ClosedLoopVehicle loop(start);
  PilotEmulator pilot(script, seed, 0);
  msgs::JoystickCommand joystick = pilot.lastCommand();
  Flight f;
  while (loop.quadrotor().time() < fromSeconds(seconds)) {
    if (auto cmd = pilot.update(loop.quadrotor().time(), observe(loop.quadrotor()))) {
      joystick = *cmd;
      f.commands.push_back(*cmd);
      f.positions.push_back(loop.quadrotor().state().position);
      f.yaws.push_back(yawOf(loop.quadrotor().state().orientation));
      f.activity.push_back(pilot.activity());
      f.waypoint.push_back(pilot.waypointIndex());
    }
    loop.tick(joystick);
  }
  f.finished = pilot.routeFinished();
  return f;
}

PilotScript squareScript() {
  PilotScript s;
  s.speed_mps = 1.1;
  s.waypoints = {{Vec3(6, 0, 2), 0.0}, {Vec3(6, 6, 2), 3.0}, {Vec3(0, 6, 2.5), 0.0}, {Vec3(0, 0, 2), 0.0}};
  return s;
}

TEST(PilotEmulator, FollowsASquareOfWaypointsInClosedLoop) {
  const PilotScript script = squareScript();
  const QuadrotorParams p;
  const Flight f = fly(script, 1, QuadrotorState::hovering(p, Vec3(0, 0, 2), 0.0), 40.0);
  ASSERT_TRUE(f.finished);
  // Cross-track error against the route polyline (start, then the waypoints): a person flying
  // by sight cuts the pass-through corners a little. Bounds: 0.35 m worst, 0.12 m RMS (measured 0.23 m and
  // 0.10 m with the defaults).
  std::vector<Vec3> route{Vec3(0, 0, 2)};
  for (const auto& w : script.waypoints) route.push_back(w.position);
  double worst = 0.0, sum_sq = 0.0;
  for (const Vec3& x : f.positions) {
    double d = 1e9;
    for (std::size_t k = 0; k + 1 < route.size(); ++k)
      d = std::min(d, distanceToSegment(x, route[k], route[k + 1]));
    worst = std::max(worst, d);
    sum_sq += d * d;
  }
  EXPECT_LT(worst, 0.35);
  EXPECT_LT(std::sqrt(sum_sq / f.positions.size()), 0.12);
  // Ends holding at the last waypoint.
  EXPECT_LT((f.positions.back() - route.back()).norm(), 0.2);
  EXPECT_EQ(f.activity.back(), PilotActivity::Finished);
  // Cruises at about the script's speed on the long legs, faces the direction of travel.
  double cruise_speed = 0.0;
  int cruise_n = 0;
  for (std::size_t k = 1; k < f.positions.size(); ++k) {
    const Vec3& x = f.positions[k];
    if (f.waypoint[k] == 0 && x.x() > 1.5 && x.x() < 4.5) {
      cruise_speed += (f.positions[k] - f.positions[k - 1]).norm() * script.rate_hz;
      ++cruise_n;
      EXPECT_NEAR(f.yaws[k], 0.0, degToRad(10.0));
    }
    if (f.waypoint[k] == 1 && x.y() > 1.5 && x.y() < 4.5) {
      EXPECT_NEAR(f.yaws[k], kPi / 2, degToRad(10.0));
    }
  }
  ASSERT_GT(cruise_n, 10);
  EXPECT_NEAR(cruise_speed / cruise_n, script.speed_mps, 0.1);
}

TEST(PilotEmulator, HoldsAtAWaypointForHoldSeconds) {
  const PilotScript script = squareScript();
  const QuadrotorParams p;
  const Flight f = fly(script, 1, QuadrotorState::hovering(p, Vec3(0, 0, 2), 0.0), 40.0);
  double held = 0.0;
  for (std::size_t k = 0; k < f.positions.size(); ++k) {
    if (f.activity[k] == PilotActivity::Holding && f.waypoint[k] == 1) {
      held += 1.0 / script.rate_hz;
      EXPECT_LT((f.positions[k] - script.waypoints[1].position).norm(), 0.35);
    }
  }
  EXPECT_NEAR(held, 3.0, 0.15);
}

TEST(PilotEmulator, AppliesAPushSegmentWhateverTheRoute) {
  PilotScript script;
  script.waypoints = {{Vec3(0, 0, 2), 0.0}};  // hover at the start...
  PilotSegment push;
  push.start_s = 2.0;
  push.duration_s = 3.0;
  push.push_toward = Vec3(0, -20, 2);  // ...but push toward a "net" to the right
  script.segments = {push};
  const QuadrotorParams p;
  const Flight f = fly(script, 1, QuadrotorState::hovering(p, Vec3(0, 0, 2), 0.0), 15.0);
  double pushed_to = 0.0;
  for (std::size_t k = 0; k < f.commands.size(); ++k) {
    const double t = toSeconds(f.commands[k].stamp);
    if (t > 2.0 && t < 5.0) {
      EXPECT_EQ(f.activity[k], PilotActivity::Pushing);
    }
    if (t > 2.6 && t < 5.0) {
      EXPECT_LT(f.commands[k].left, -0.9);  // full right stick after the reaction lag
    }
    if (std::abs(t - 5.0) < 0.05) pushed_to = f.positions[k].y();
  }
  EXPECT_LT(pushed_to, -3.0);                                   // the drone went toward the push
  EXPECT_LT((f.positions.back() - Vec3(0, 0, 2)).norm(), 0.3);  // and was flown back afterwards
}

TEST(PilotEmulator, TimedStickSegmentsOverrideTheRoute) {
  PilotScript script;
  PilotSegment segment;
  segment.start_s = 1.0;
  segment.duration_s = 2.0;
  segment.forward = 0.8;
  segment.yaw = -0.5;
  script.segments = {segment};
  PilotEmulator pilot(script, 3, 0);
  for (TimeNs t = 0; t <= fromSeconds(4.0); t += fromSeconds(0.1)) {
    const auto cmd = pilot.update(t, PilotObservation{});
    ASSERT_TRUE(cmd.has_value());
    if (std::abs(toSeconds(t) - 2.9) < 1e-6) {
      EXPECT_NEAR(cmd->forward, 0.8, 0.01);
      EXPECT_NEAR(cmd->yaw, -0.5, 0.01);
    }
    if (std::abs(toSeconds(t) - 4.0) < 1e-6) {
      EXPECT_NEAR(cmd->forward, 0.0, 0.01);
    }
  }
}

TEST(PilotEmulator, TransmitsAtTheScriptRateWithItsSwitches) {
  PilotScript script;
  script.rate_hz = 10.0;
  script.gain_level = 2;
  script.mode = msgs::FlightMode::Manual;
  script.gimbal = -0.5;
  PilotEmulator pilot(script, 3, fromSeconds(1.0));
  int sent = 0;
  for (TimeNs t = 0; t < fromSeconds(3.0); t += 1'000'000) {
    if (auto cmd = pilot.update(t, PilotObservation{})) {
      ++sent;
      EXPECT_EQ(cmd->stamp % 100'000'000, 0);
      EXPECT_EQ(cmd->gain_level, 2);
      EXPECT_EQ(cmd->mode, msgs::FlightMode::Manual);
      EXPECT_EQ(cmd->gimbal_pitch, -0.5);
    }
  }
  EXPECT_EQ(sent, 20);  // from t = 1 s to 3 s at 10 Hz
}

TEST(PilotEmulator, ErraticNoiseHasTheScriptAmplitudeAndJerks) {
  PilotScript script;
  script.noise = 0.1;
  script.jerk_rate_hz = 0.0;
  PilotEmulator calm_hands(script, 9, 0);
  std::vector<double> values;
  for (TimeNs t = 0; t < fromSeconds(2000.0); t += fromSeconds(0.1)) {
    values.push_back(calm_hands.update(t, PilotObservation{})->forward);
  }
  double mean = 0.0, var = 0.0;
  for (double v : values) mean += v;
  mean /= values.size();
  for (double v : values) var += (v - mean) * (v - mean);
  EXPECT_NEAR(std::sqrt(var / values.size()) / script.noise, 1.0, 0.1);

  script.jerk_rate_hz = 0.2;
  script.jerk_amplitude = 0.6;
  PilotEmulator jerky(script, 9, 0);
  int flicks = 0;
  for (TimeNs t = 0; t < fromSeconds(500.0); t += fromSeconds(0.1)) {
    const auto cmd = jerky.update(t, PilotObservation{});
    flicks += std::abs(cmd->forward) > 0.45 || std::abs(cmd->left) > 0.45 || std::abs(cmd->up) > 0.45 ||
              std::abs(cmd->yaw) > 0.45;
  }
  // ~100 flicks of 3 ticks in 500 s; noise alone almost never exceeds 4.5 sigma.
  EXPECT_GT(flicks, 150);
  EXPECT_LT(flicks, 450);
}

TEST(PilotEmulator, DeterministicGivenTheSeed) {
  PilotScript script = squareScript();
  script.noise = 0.1;
  script.jerk_rate_hz = 0.2;
  const QuadrotorParams p;
  const QuadrotorState start = QuadrotorState::hovering(p, Vec3(0, 0, 2), 0.0);
  const Flight a = fly(script, 77, start, 12.0), b = fly(script, 77, start, 12.0),
               c = fly(script, 78, start, 12.0);
  ASSERT_EQ(a.commands.size(), b.commands.size());
  bool differs = false;
  for (std::size_t k = 0; k < a.commands.size(); ++k) {
    EXPECT_EQ(a.commands[k].forward, b.commands[k].forward);
    EXPECT_EQ(a.commands[k].yaw, b.commands[k].yaw);
    EXPECT_EQ(a.positions[k], b.positions[k]);
    differs |= a.commands[k].forward != c.commands[k].forward;
  }
  EXPECT_TRUE(differs);
}

PilotScript parse(const std::string& yaml) {
  const ConfigNode root = ConfigNode::fromString(yaml, "scenarios/test.yaml");
  PilotScript s = PilotScript::fromYaml(root.child("pilot"));
  root.finish();
  return s;
}

void expectError(const std::string& yaml, const std::string& part) {
  try {
    parse(yaml);
    FAIL() << "expected a ConfigError for: " << yaml;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(PilotScript, ParsesTheScenarioSchema) {
  const PilotScript s = parse(R"(
pilot:
  rate_hz: 10
  speed_mps: 1.1
  full_stick_speed_mps: 2.0
  gain_level: 1
  noise: 0.05
  mode: manual
  waypoints:
    - {p: [1, 2, 3], hold_s: 4}
    - {p: [5, 6, 7]}
  segments:
    - {start_s: 10, duration_s: 3, forward: 1.0, left: 0.0, up: 0.0, yaw: 0.0}
    - {start_s: 20, duration_s: 5, push_toward: [8, 9, 10], strength: 0.7}
)");
  EXPECT_EQ(s.gain_level, 1);
  EXPECT_EQ(s.mode, msgs::FlightMode::Manual);
  ASSERT_EQ(s.waypoints.size(), 2u);
  EXPECT_EQ(s.waypoints[0].position, Vec3(1, 2, 3));
  EXPECT_EQ(s.waypoints[0].hold_s, 4.0);
  EXPECT_EQ(s.waypoints[1].hold_s, 0.0);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_FALSE(s.segments[0].push_toward.has_value());
  EXPECT_EQ(s.segments[0].forward, 1.0);
  EXPECT_EQ(*s.segments[1].push_toward, Vec3(8, 9, 10));
  EXPECT_EQ(s.segments[1].strength, 0.7);
}

TEST(PilotScript, ValidationErrors) {
  expectError("pilot: {rate_hz: 0}", "pilot.rate_hz");
  expectError("pilot: {speed_mps: -1}", "pilot.speed_mps");
  expectError("pilot: {gain_level: 3}", "pilot.gain_level");
  expectError("pilot: {noise: 2}", "pilot.noise");
  expectError("pilot: {mode: auto}", "pilot.mode");
  expectError("pilot: {speed: 1}", "unknown key");
  expectError("pilot: {waypoints: [{hold_s: 1}]}", "pilot.waypoints[0].p");
  expectError("pilot: {waypoints: [{p: [1, 2]}]}", "pilot.waypoints[0].p");
  expectError("pilot: {waypoints: [{p: [1, 2, 3], hold: 1}]}", "unknown key");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, forward: 1, push_toward: [0, 0, 0]}]}",
              "either sticks");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, forward: 1, strength: 1}]}", "strength");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, forward: 1.5}]}", "segments[0].forward");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 0}]}", "duration_s");
  expectError("pilot: {segments: [{duration_s: 1}]}", "start_s");
  expectError("pilot: {segments: [{start_s: 5, duration_s: 3}, {start_s: 1, duration_s: 5}]}", "overlaps");
}

}  // namespace
}  // namespace slopenav::vehicle
