#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

#include "closed_loop.hpp"
#include "slopenav/vehicle/pilot_emulator.hpp"

namespace slopenav::vehicle {
namespace {

using testing::ClosedLoopVehicle;

PilotObservation observe(const Quadrotor& quad) {
  return {quad.state().position, quad.state().velocity, yawOf(quad.state().orientation), {}};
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

TEST(PilotEmulator, SwitchEventsFlipFromTheirTimeOnAndLatch) {
  PilotScript script;
  script.noise = 0.1;  // the flips must not disturb the sticks, erratic input included
  script.gain_level = 1;
  script.gimbal = 0.25;
  PilotSwitchEvent manual;
  manual.at_s = 1.0;  // on a tick
  manual.mode = msgs::FlightMode::Manual;
  PilotSwitchEvent gain_and_gimbal;
  gain_and_gimbal.at_s = 2.05;  // between ticks: from the next one
  gain_and_gimbal.gain_level = 2;
  gain_and_gimbal.gimbal = -0.5;
  PilotSwitchEvent assisted;
  assisted.at_s = 3.0;
  assisted.mode = msgs::FlightMode::Assisted;
  PilotScript switching = script;
  switching.switches = {manual, gain_and_gimbal, assisted};

  PilotEmulator plain(script, 4, fromSeconds(0.5)), pilot(switching, 4, fromSeconds(0.5));
  for (TimeNs t = fromSeconds(0.5); t <= fromSeconds(6.0); t += fromSeconds(0.1)) {
    const double elapsed = toSeconds(t) - 0.5;
    SCOPED_TRACE(elapsed);
    const auto a = plain.update(t, PilotObservation{}), b = pilot.update(t, PilotObservation{});
    ASSERT_TRUE(a && b);
    EXPECT_EQ(b->mode, elapsed >= 1.0 - 1e-9 && elapsed < 3.0 - 1e-9 ? msgs::FlightMode::Manual
                                                                     : msgs::FlightMode::Assisted);
    EXPECT_EQ(b->gain_level, elapsed > 2.05 ? 2 : 1);
    EXPECT_EQ(b->gimbal_pitch, elapsed > 2.05 ? -0.5 : 0.25);
    EXPECT_EQ(b->forward, a->forward);
    EXPECT_EQ(b->left, a->left);
    EXPECT_EQ(b->up, a->up);
    EXPECT_EQ(b->yaw, a->yaw);
  }
}

TEST(PilotEmulator, AScriptWithoutTheNewKeysSendsTheSameCommandsAsBefore) {
  // Commands of this flight (route, noise and jerks, a stick segment, a push toward a point) as
  // sent before the switch events and the pushes toward actors existed: without the new keys,
  // nothing changes.
  PilotScript script = squareScript();
  script.noise = 0.08;
  script.jerk_rate_hz = 0.3;
  PilotSegment sticks;
  sticks.start_s = 4.0;
  sticks.duration_s = 1.5;
  sticks.forward = -0.6;
  sticks.yaw = 0.4;
  PilotSegment push;
  push.start_s = 9.0;
  push.duration_s = 2.0;
  push.push_toward = Vec3(3, -8, 4);
  push.strength = 0.7;
  script.segments = {sticks, push};
  const QuadrotorParams p;
  const Flight f = fly(script, 2024, QuadrotorState::hovering(p, Vec3(0, 0, 2), 0.0), 14.0);
  struct Sent {
    std::size_t tick;
    double forward, left, up, yaw;
  };
  // Printed with %.17g by the code before the change; ticks 47 and 100 are in the segments.
  const Sent before[] = {
      {0, 0.40402458487561943, 0.0027145197973952808, 0.01830090352248287, 0.0012646117689951929},
      {35, 0.54145646441646011, 0.12496387388116593, -0.027949883249478745, 0.024420005485131499},
      {47, -0.51022984322937659, 0.13908038651680701, -0.043187174580714319, 0.45746168369606943},
      {80, 0.65355116848179795, -0.19272228584652165, 0.018276721530919273, -0.51350937698469035},
      {100, -0.69893036861384361, 0.24494037303383948, 0.070419569308960761, 0.099292946714534591},
      {139, 0.58693941572207653, 0.095084859106648878, -0.06199427949649039, 0.14900147678690936},
  };
  ASSERT_EQ(f.commands.size(), 140u);
  for (const Sent& s : before) {
    SCOPED_TRACE(s.tick);
    const msgs::JoystickCommand& c = f.commands[s.tick];
    EXPECT_DOUBLE_EQ(c.forward, s.forward);
    EXPECT_DOUBLE_EQ(c.left, s.left);
    EXPECT_DOUBLE_EQ(c.up, s.up);
    EXPECT_DOUBLE_EQ(c.yaw, s.yaw);
    EXPECT_EQ(c.mode, msgs::FlightMode::Assisted);
    EXPECT_EQ(c.gain_level, 0);
    EXPECT_EQ(c.gimbal_pitch, 0.0);
  }
}

// Observations of a drone hovering at `position` with `yaw`, seeing the given actors.
PilotObservation hoveringAt(const Vec3& position, double yaw, std::span<const Vec3> actors) {
  return {position, Vec3::Zero(), yaw, actors};
}

// A script whose only segment pushes toward actor 1 over [start_s, start_s + duration_s).
PilotScript pushingTowardActorOne(double start_s, double duration_s) {
  PilotScript script;
  PilotSegment push;
  push.start_s = start_s;
  push.duration_s = duration_s;
  push.push_toward_actor = 1;
  script.segments = {push};
  return script;
}

TEST(PilotEmulator, APushTowardAnActorFollowsItWhereItIsAtEachTick) {
  PilotScript script = pushingTowardActorOne(0.0, 10.0);
  script.skill.reaction_time_s = 0.0;  // the sticks are the aim itself
  PilotEmulator pilot(script, 5, 0);
  const Vec3 drone(0, 0, 2);
  const double yaw = 0.3;
  for (TimeNs t = 0; t < fromSeconds(10.0); t += fromSeconds(0.1)) {
    // Actor 1 walks sideways across the drone's view, 6 m ahead; actor 0 stands behind it.
    const std::array<Vec3, 2> actors{Vec3(-4, 0, 1), Vec3(6, -5 + toSeconds(t), 1)};
    const auto cmd = pilot.update(t, hoveringAt(drone, yaw, actors));
    ASSERT_TRUE(cmd.has_value());
    EXPECT_EQ(pilot.activity(), PilotActivity::Pushing);
    const Vec3 aim = (yawRotation(yaw).conjugate() * (actors[1] - drone)).normalized();
    EXPECT_NEAR(cmd->forward, aim.x(), 1e-12);
    EXPECT_NEAR(cmd->left, aim.y(), 1e-12);
    EXPECT_NEAR(cmd->up, aim.z(), 1e-12);
    // Right stick toward where the actor starts, left stick once it has walked past the nose:
    // the aim follows the actor, not its starting point.
    if (toSeconds(t) < 1.0) {
      EXPECT_LT(cmd->left, -0.5);
    }
    if (toSeconds(t) > 8.0) {
      EXPECT_GT(cmd->left, 0.1);
    }
  }
}

TEST(PilotEmulator, APushTowardAnActorItDoesNotSeeIsAnError) {
  PilotEmulator pilot(pushingTowardActorOne(1.0, 1.0), 5, 0);
  const std::array<Vec3, 1> one_actor{Vec3(1, 0, 0)};
  EXPECT_TRUE(pilot.update(0, hoveringAt(Vec3::Zero(), 0.0, one_actor)).has_value());  // before the push
  EXPECT_THROW(pilot.update(fromSeconds(1.0), hoveringAt(Vec3::Zero(), 0.0, one_actor)),
               std::invalid_argument);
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

TEST(PilotScript, ParsesSwitchEvents) {
  const PilotScript s = parse(R"(
pilot:
  gain_level: 1
  gimbal: 0.5
  switches:
    - {at_s: 0, mode: manual}
    - {at_s: 12.5, gain_level: 2, gimbal: -0.5}
)");
  // The top level stays the start positions.
  EXPECT_EQ(s.gain_level, 1);
  EXPECT_EQ(s.mode, msgs::FlightMode::Assisted);
  EXPECT_EQ(s.gimbal, 0.5);
  ASSERT_EQ(s.switches.size(), 2u);
  EXPECT_EQ(s.switches[0].at_s, 0.0);
  EXPECT_EQ(s.switches[0].mode, msgs::FlightMode::Manual);
  EXPECT_FALSE(s.switches[0].gain_level.has_value());
  EXPECT_FALSE(s.switches[0].gimbal.has_value());
  EXPECT_EQ(s.switches[1].at_s, 12.5);
  EXPECT_FALSE(s.switches[1].mode.has_value());
  EXPECT_EQ(s.switches[1].gain_level, 2);
  EXPECT_EQ(s.switches[1].gimbal, -0.5);
}

TEST(PilotScript, SwitchEventValidationErrors) {
  expectError("pilot: {switches: [{mode: manual}]}", "pilot.switches[0].at_s");
  expectError("pilot: {switches: [{at_s: -1, mode: manual}]}", "pilot.switches[0].at_s");
  expectError("pilot: {switches: [{at_s: 3, mode: manual}, {at_s: 3, gain_level: 1}]}",
              "pilot.switches[1].at_s': must be later than the previous event's 3 s");
  expectError("pilot: {switches: [{at_s: 3, mode: manual}, {at_s: 1, gain_level: 1}]}",
              "pilot.switches[1].at_s");
  expectError("pilot: {switches: [{at_s: 1, mode: manual}, {at_s: 2}]}",
              "pilot.switches[1]': flips no switch");
  expectError("pilot: {switches: [{at_s: 1, mode: manual, gian_level: 1}]}", "pilot.switches[0].gian_level");
  expectError("pilot: {switches: [{at_s: 1, mode: manual, gian_level: 1}]}",
              "unknown key (allowed here: at_s, gain_level, gimbal, mode)");
  expectError("pilot: {switches: [{at_s: 1, gain_level: 3}]}", "pilot.switches[0].gain_level");
  expectError("pilot: {switches: [{at_s: 1, mode: auto}]}", "pilot.switches[0].mode");
  expectError("pilot: {switches: [{at_s: 1, gimbal: 1.5}]}", "pilot.switches[0].gimbal");
  expectError("pilot: {switches: {at_s: 1, mode: manual}}", "pilot.switches");
}

TEST(PilotScript, ParsesAPushTowardAnActor) {
  const PilotScript s = parse(R"(
pilot:
  segments:
    - {start_s: 10, duration_s: 3, push_toward_actor: 2, strength: 0.8}
)");
  ASSERT_EQ(s.segments.size(), 1u);
  EXPECT_FALSE(s.segments[0].push_toward.has_value());
  EXPECT_EQ(s.segments[0].push_toward_actor, std::optional<std::size_t>(2));
  EXPECT_EQ(s.segments[0].strength, 0.8);
}

TEST(PilotScript, PushTowardAnActorValidationErrors) {
  expectError(
      "pilot: {segments: [{start_s: 1, duration_s: 2, push_toward: [0, 0, 0], push_toward_actor: 0}]}",
      "pilot.segments[0].push_toward_actor': a segment pushes toward either a point");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, yaw: 1, push_toward_actor: 0}]}",
              "either sticks");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, push_toward_actor: -1}]}",
              "pilot.segments[0].push_toward_actor");
  expectError("pilot: {segments: [{start_s: 1, duration_s: 2, push_toward_actor: 0.5}]}",
              "pilot.segments[0].push_toward_actor");
}

}  // namespace
}  // namespace slopenav::vehicle
