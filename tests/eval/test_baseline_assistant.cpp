#include <gtest/gtest.h>

#include <sstream>

#include "sim_fixture.hpp"
#include "slopenav/eval/flight.hpp"

using namespace slopenav;

namespace {

const std::filesystem::path kConfig = SLOPENAV_CONFIG_DIR;

// Open flat ground, the drone hovering at 1.5 m facing +x, the pilot pushing forward from 2 s on;
// `obstacles` adds world entries (a net ahead, a box beside the path).
sim::Scenario pushForward(const std::string& name, const std::string& obstacles) {
  std::ostringstream yaml;
  yaml << R"(
description: "test: the pilot pushes forward"
seed: 5
duration_s: 12
start: {position: [0, 0, 1.5], yaw_deg: 0}
world:
  terrain: {min_xy: [-30, -30], max_xy: [30, 30], inclination_deg: 0, roughness_m: 0.02, cell_m: 1.0}
)" << obstacles
       << R"(pilot:
  noise: 0.0
  waypoints: [{p: [0, 0, 1.5], hold_s: 100}]
  segments:
    - {start_s: 2, duration_s: 10, forward: 0.8, left: 0, up: 0, yaw: 0}
)";
  return sim::fixture::scenarioFromText("baseline_test_" + name, yaml.str());
}

eval::FlightResult flyWith(const sim::Scenario& scenario, eval::BaselineMode mode) {
  eval::FlightOptions options;
  options.seed = 3;
  return eval::flyBaseline(scenario, sim::SimulatorConfig::load(kConfig), eval::BaselineParams::forMode(mode),
                           options, {});
}

}  // namespace

TEST(BaselineAssistant, EveryModeFliesIntoAFineNetItCannotSee) {
  // The paper's Mavic 3 hit fine nets even in Brake mode: cameras do not see them.
  const sim::Scenario scenario =
      pushForward("net", "  nets:\n    - {origin: [5, -5, 0], edge_u: [0, 10, 0], edge_v: [0, 0, 4]}\n");
  for (const auto mode :
       {eval::BaselineMode::Brake, eval::BaselineMode::NormalBypass, eval::BaselineMode::NiftyBypass}) {
    const eval::FlightResult r = flyWith(scenario, mode);
    ASSERT_FALSE(r.record.contacts.empty()) << eval::toString(mode);
    EXPECT_EQ(r.record.contacts.front().kind, world::ObjectKind::Net) << eval::toString(mode);
  }
}

TEST(BaselineAssistant, BrakeHoldsWhereOnlyItsLargeClearanceIsBlockedNiftyFliesOn) {
  // A wall of boxes 0.75 m beside the path: the body fits past it with room to spare (the
  // "clear corridor"), but not with Brake's 1 m clearance. Brake hovers against the clear
  // corridor, as the paper's Mavic 3 did in dense vegetation; Nifty Bypass (0.35 m) flies past.
  const sim::Scenario scenario =
      pushForward("beside", "  boxes:\n    - {position: [6, 1.25], size_m: [6, 1.0, 3]}\n");
  const eval::FlightResult brake = flyWith(scenario, eval::BaselineMode::Brake);
  const eval::FlightResult nifty = flyWith(scenario, eval::BaselineMode::NiftyBypass);
  EXPECT_TRUE(brake.record.contacts.empty());
  EXPECT_TRUE(nifty.record.contacts.empty());
  EXPECT_GT(brake.summary["time_stuck_against_clear_corridor_s"].get<double>(), 3.0);
  EXPECT_LT(brake.record.truth_trajectory.back().pose.position.x(), 3.5);
  EXPECT_LT(nifty.summary["time_stuck_against_clear_corridor_s"].get<double>(), 1.0);
  EXPECT_GT(nifty.record.truth_trajectory.back().pose.position.x(), 9.0);
}

TEST(BaselineAssistant, BrakeSeesANarrowPostAnywhereInItsClearance) {
  // A 0.25 m post 0.6 m beside the path: inside Brake's clearance (the drone's size + 1 m), and
  // between the depth rays of any sampling coarser than the post. The body would pass it (the
  // corridor is clear); Brake stops short of it and hovers.
  const sim::Scenario scenario =
      pushForward("post", "  boxes:\n    - {position: [6, 0.6], size_m: [0.25, 0.25, 3]}\n");
  const eval::FlightResult brake = flyWith(scenario, eval::BaselineMode::Brake);
  EXPECT_TRUE(brake.record.contacts.empty());
  EXPECT_LT(brake.record.truth_trajectory.back().pose.position.x(), 6.0 - 0.125 - 0.3);
  EXPECT_GT(brake.summary["time_stuck_against_clear_corridor_s"].get<double>(), 3.0);
}

TEST(BaselineAssistant, APersonWalksIntoTheHoveringBrakeMode) {
  // The paper's Mavic 3 saw the approaching person and hovered until it was hit: the camera
  // drone stops for what is in its way but never retreats from what comes toward it.
  const sim::Scenario scenario = pushForward("person", R"(actors:
  - type: person
    path: [{p: [12, 0, 0]}, {p: [-8, 0, 0]}]
    speed_mps: 0.8
    height_m: 1.75
)");
  const eval::FlightResult brake = flyWith(scenario, eval::BaselineMode::Brake);
  ASSERT_FALSE(brake.record.contacts.empty());
  EXPECT_EQ(brake.record.contacts.front().kind, world::ObjectKind::Person);
  // It had stopped before the person reached it: hit while hovering, not by flying into it.
  const double hit_s = toSeconds(brake.record.contacts.front().time);
  for (const auto& s : brake.record.series) {
    if (s.t > hit_s - 1.0 && s.t < hit_s) {
      EXPECT_LT(s.velocity.norm(), 0.3) << "at t = " << s.t;
    }
  }
}
