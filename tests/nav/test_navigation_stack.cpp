#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "sim_fixture.hpp"
#include "slopenav/eval/assistant.hpp"
#include "slopenav/eval/closed_loop.hpp"
#include "slopenav/nav/navigation_stack.hpp"
#include "slopenav/sim/simulator.hpp"

using namespace slopenav;
using nav::FallbackCause;

namespace {

// A start standing in a yard (or spawned hovering 1.5 m up), the pilot taking off and then
// holding the sticks centred, unless a segment says otherwise.
// Boxes stand on every side, turned differently, so that the LiDAR sees faces along every axis:
// over flat ground with only one face in view, LiDAR odometry has nothing to fix the other
// horizontal axis (a degenerate view, where no LIO can hold a position).
sim::Scenario boxYard(const std::string& segments = "", bool only_one_box = false,
                      const std::string& faults = "", bool spawned_hovering = false) {
  const double height = spawned_hovering ? 1.5 : 1.2;
  std::ostringstream yaml;
  yaml << R"(
description: "test: a yard of boxes"
seed: 3
duration_s: 30
start: {position: [0, 0, 1.2], yaw_deg: 0, on_ground: )"
       << (spawned_hovering ? "false" : "true") << R"(}
world:
  terrain: {min_xy: [-30, -30], max_xy: [30, 30], inclination_deg: 0, roughness_m: 0.02, cell_m: 1.0}
  boxes:
    - {position: [6, 0], size_m: [1, 4, 3]}
)" << (only_one_box ? "" : R"(    - {position: [-5, 3], size_m: [1.5, 1.5, 3], yaw_deg: 30}
    - {position: [1, 6], size_m: [3, 1, 3], yaw_deg: -15}
    - {position: [-2, -6], size_m: [2, 1, 3], yaw_deg: 50}
    - {position: [3, -5], size_m: [1, 1, 4], yaw_deg: 10}
)") << R"(pilot:
  waypoints: [{p: [0, 0, )"
       << height << R"(], hold_s: 100}]
)" << segments
       << faults;
  // One file per test: ctest runs tests in parallel processes.
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return sim::fixture::scenarioFromText("nav_test_" + name, yaml.str());
}

// Our stack in the closed loop, with every command it sends recorded.
class RecordingAssistant final : public eval::Assistant {
 public:
  RecordingAssistant(const nav::NavConfig& config, const sim::SimulatorConfig& sim_config,
                     const eval::NavAssistantOptions& options)
      : nav_(config, std::make_shared<msgs::Mid360Pattern>(sim_config.lidar.pattern), options) {}
  std::string name() const override { return nav_.name(); }
  void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) override {
    nav_.onOutputs(outputs, sim);
    if (!position_at_takeoff_end && nav_.stack().phase() == nav::FlightPhase::Flying) {
      position_at_takeoff_end = sim.truthState().position;
    }
  }
  std::optional<nav::NavCommand> tick(TimeNs now) override {
    auto command = nav_.tick(now);
    if (command) commands.push_back(command->command);
    return command;
  }
  std::optional<msgs::Odometry> odometry() const override { return nav_.odometry(); }
  const nav::NavigationStack& stack() const { return nav_.stack(); }

  std::vector<msgs::BodyRateThrust> commands;
  std::optional<Vec3> position_at_takeoff_end;  ///< truth, when the stack began the assisted flight

 private:
  eval::NavAssistant nav_;
};

// Every flight starts standing in the yard: by then the odometry is initialised, the pilot has
// asked for the take-off and the climb to 1 m is over. Times in the scenarios count from there.
constexpr double kTakeoffS = 4.0;
std::string after(double seconds) { return fmt::format("{:g}", kTakeoffS + seconds); }

// What happened in a closed-loop run (eval::flyClosedLoop) of a scenario, faults included.
struct ClosedLoopRun {
  bool ground_truth = false;
  std::function<void(nav::NavConfig&)> edit_config = [](nav::NavConfig&) {};

  double max_speed_after = 0.0;  // after `settle`
  double max_rate = 0.0;
  double min_throttle = 1.0, max_throttle = 0.0;
  Vec3 start = Vec3::Zero(), end = Vec3::Zero();  // truth, at the end of the take-off and of the flight
  double takeoff_end_s = -1.0;
  std::size_t contacts = 0;
  std::vector<msgs::BodyRateThrust> commands;
  nav::FallbackStats fallbacks;
  msgs::OdometrySource odometry_source = msgs::OdometrySource::Lio;
  std::vector<std::uint64_t> fault_hits;

  void fly(const sim::Scenario& scenario, double seconds, double settle) {
    const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(sim::fixture::configDir());
    nav::NavConfig config = nav::NavConfig::load(sim::fixture::configDir());
    edit_config(config);
    eval::NavAssistantOptions options;
    options.ground_truth_odometry = ground_truth;
    RecordingAssistant assistant(config, sim_config, options);
    sim::Simulator sim(scenario, sim_config, 11);
    eval::RunSettings settings;
    settings.duration = fromSeconds(kTakeoffS + seconds);
    const eval::FlightRecord record = eval::flyClosedLoop(sim, assistant, settings);
    for (const eval::SeriesSample& s : record.series) {
      if (s.t > kTakeoffS + settle) max_speed_after = std::max(max_speed_after, s.velocity.norm());
    }
    if (assistant.stack().takeoffEnd() >= 0) takeoff_end_s = toSeconds(assistant.stack().takeoffEnd());
    start = assistant.position_at_takeoff_end.value_or(Vec3::Constant(std::nan("")));
    hovering_start = !config.settings.takeoff.on_ground;
    if (hovering_start) start = record.truth_trajectory.front().pose.position;
    commands = assistant.commands;
    for (const msgs::BodyRateThrust& c : commands) {
      max_rate = std::max(max_rate, c.body_rate.norm());
      min_throttle = std::min(min_throttle, c.throttle);
      max_throttle = std::max(max_throttle, c.throttle);
    }
    end = sim.truthState().position;
    contacts = record.contacts.size();
    fallbacks = assistant.stack().fallbacks();
    if (assistant.odometry()) odometry_source = assistant.odometry()->source;
    fault_hits = sim.faults().hits();
  }
  bool hovering_start = false;

  void expectTookOff() const {
    EXPECT_GE(takeoff_end_s, 0.0) << "never took off";
    EXPECT_LT(takeoff_end_s, kTakeoffS) << "took off late";
  }
  std::uint64_t episodes(FallbackCause c) const { return fallbacks.episodesOf(c); }
  std::uint64_t planningFailures() const {
    std::uint64_t n = 0;
    for (const auto& [stage, count] : fallbacks.planning_failures) n += count;
    return n;
  }
  void expectBoundedCommands(const control::ControllerConfig& config) const {
    EXPECT_GE(min_throttle, config.flatness.throttle_min - 1e-9);
    EXPECT_LE(max_throttle, config.flatness.throttle_max + 1e-9);
    EXPECT_LE(max_rate, std::hypot(config.flatness.max_roll_pitch_rate, config.flatness.max_yaw_rate) + 1e-9);
  }
};

control::ControllerConfig controllerConfig() {
  return nav::NavConfig::load(sim::fixture::configDir()).controller;
}

}  // namespace

TEST(NavigationStack, HoldsAHoverWithCentredSticks) {
  ClosedLoopRun run;
  run.fly(boxYard(), 8.0, 3.0);
  EXPECT_EQ(run.contacts, 0u);
  EXPECT_LT((run.end - run.start).norm(), 0.5);
  EXPECT_LT(run.max_speed_after, 0.3);
  run.expectBoundedCommands(controllerConfig());
  run.expectTookOff();
}

TEST(NavigationStack, LidarDropoutBrakesHoldsAndRecovers) {
  ClosedLoopRun run;
  // The pilot pushes forward the whole time: the drone must stop while blind.
  run.fly(boxYard("  segments:\n    - {start_s: " + after(2) +
                      ", duration_s: 6, forward: 0.4, left: 0, up: 0, yaw: 0}\n",
                  false, "faults: [{type: lidar_dropout, start_s: " + after(4) + ", duration_s: 1.5}]\n"),
          8.0, 0.0);
  EXPECT_GT(run.fault_hits.at(0), 0u);
  EXPECT_GE(run.episodes(FallbackCause::StaleMap), 1u);
  EXPECT_EQ(run.contacts, 0u);
  run.expectBoundedCommands(controllerConfig());
  run.expectTookOff();
}

TEST(NavigationStack, InvalidAndLostJoystickBrake) {
  ClosedLoopRun run;
  run.fly(boxYard("  segments:\n    - {start_s: " + after(2) +
                      ", duration_s: 8, forward: 0.4, left: 0, up: 0, yaw: 0}\n",
                  false,
                  "faults:\n"
                  "  - {type: invalid_sticks, start_s: " +
                      after(4) +
                      ", duration_s: 0.5}\n"
                      "  - {type: joystick_loss, start_s: " +
                      after(6) + ", duration_s: 10}\n"),
          9.0, 0.0);
  EXPECT_GE(run.episodes(FallbackCause::InvalidJoystick), 1u);
  EXPECT_GE(run.episodes(FallbackCause::StaleJoystick), 1u);
  EXPECT_EQ(run.contacts, 0u);
  run.expectBoundedCommands(controllerConfig());
  run.expectTookOff();
}

TEST(NavigationStack, ImuGapIsSurvived) {
  ClosedLoopRun run;
  run.fly(boxYard("", false, "faults: [{type: imu_gap, start_s: " + after(4) + ", duration_s: 0.15}]\n"), 7.0,
          5.0);
  EXPECT_GT(run.fault_hits.at(0), 0u);
  EXPECT_EQ(run.contacts, 0u);
  EXPECT_LT(run.max_speed_after, 0.5);
  run.expectBoundedCommands(controllerConfig());
  run.expectTookOff();
}

TEST(NavigationStack, PushedTowardABoxStopsBeforeIt) {
  ClosedLoopRun run;
  run.fly(boxYard("  segments:\n    - {start_s: " + after(2) +
                  ", duration_s: 10, forward: 1.0, left: 0, up: 0, yaw: 0}\n"),
          12.0, 0.0);
  EXPECT_EQ(run.contacts, 0u);
  EXPECT_LT(run.end.x(), 5.5 - 0.3);  // the box's face is at x = 5.5
  EXPECT_GT(run.end.x(), 2.0);        // and it did fly toward it
  // Every failed plan is a corridor_failure fallback, and each one names its stage.
  EXPECT_EQ(run.planningFailures() > 0, run.episodes(FallbackCause::CorridorFailure) > 0);
  run.expectTookOff();
}

TEST(NavigationStack, WithoutUnknownInflationThePlanStartsInUnseenCellsAndTheDroneHolds) {
  // The Mid-360 sees nothing below -7 degrees: the cells under the sensor, the drone's own among
  // them, stay Unknown. With Unknown cells not inflated the reference path may start and run in
  // them; the corridor refuses a seed that is not Known Free or lies next to unseen cells, and the
  // drone brakes and holds.
  // Spawned hovering, so that the drone's own cell was never seen (a take-off would have seen it
  // from below).
  ClosedLoopRun run;
  run.edit_config = [](nav::NavConfig& c) {
    c.map.inflation.unknown_inflation = false;
    c.settings.takeoff.on_ground = false;
  };
  run.fly(boxYard("  segments:\n    - {start_s: " + after(2) +
                      ", duration_s: 6, forward: 0.6, left: 0, up: 0, yaw: 0}\n",
                  false, "", /*spawned_hovering=*/true),
          8.0, 0.0);
  EXPECT_EQ(run.contacts, 0u);
  EXPECT_GE(run.episodes(FallbackCause::CorridorFailure), 1u);
  EXPECT_GE(run.fallbacks.planning_failures["corridor: seed_not_free"] +
                run.fallbacks.planning_failures["corridor: seed_too_close_to_obstacle"],
            1u);
  EXPECT_LT((run.end - run.start).norm(), 0.5);
}

TEST(NavigationStack, GroundTruthSwitchIsStamped) {
  ClosedLoopRun run;
  run.ground_truth = true;
  run.fly(boxYard(), 4.0, 2.0);
  EXPECT_EQ(run.odometry_source, msgs::OdometrySource::GroundTruth);
  EXPECT_EQ(run.contacts, 0u);
  run.expectTookOff();
}

TEST(NavigationStack, SameSeedSameCommands) {
  ClosedLoopRun a, b;
  a.fly(boxYard("  segments:\n    - {start_s: " + after(1) +
                ", duration_s: 3, forward: 0.5, left: 0.2, up: 0, yaw: 0.1}\n"),
        4.0, 0.0);
  b.fly(boxYard("  segments:\n    - {start_s: " + after(1) +
                ", duration_s: 3, forward: 0.5, left: 0.2, up: 0, yaw: 0.1}\n"),
        4.0, 0.0);
  ASSERT_EQ(a.commands.size(), b.commands.size());
  for (std::size_t i = 0; i < a.commands.size(); ++i) {
    ASSERT_EQ(a.commands[i].body_rate, b.commands[i].body_rate) << i;
    ASSERT_EQ(a.commands[i].throttle, b.commands[i].throttle) << i;
  }
}

TEST(NavigationStack, ADegenerateViewIsReported) {
  // Flat ground seen beyond 12 m (the -7 degree lower edge of the field of view) and one box face:
  // nothing fixes the sideways axis, and the LIO must say so rather than fly on a guess.
  ClosedLoopRun run;
  run.fly(boxYard("", /*only_one_box=*/true), 3.0, 0.0);
  EXPECT_GE(run.episodes(FallbackCause::LioDegenerate), 1u);
}
