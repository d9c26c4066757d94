#include <gtest/gtest.h>

#include <string>

#include "sim_fixture.hpp"
#include "slopenav/sim/scenario_geometry.hpp"

using namespace slopenav;
using namespace slopenav::sim;

namespace {

// The rope scenario's flat 20 x 20 m ground with the start, the world's extra elements and the
// waypoints replaced (each a YAML line, without the leading dash).
std::string scenarioText(const std::string& start, const std::string& world_extra,
                         const std::vector<std::string>& waypoints = {"{p: [0, 0, 1.5], hold_s: 1}"},
                         const std::string& actors = "") {
  std::string yaml =
      "description: \"test: geometry\"\nseed: 5\nduration_s: 10\nstart: {position: " + start +
      ", yaw_deg: 0}\nworld:\n  terrain: {min_xy: [-10, -10], max_xy: [10, 10], inclination_deg: 0, "
      "roughness_m: 0.0, cell_m: 1.0}\n" +
      world_extra + "pilot:\n  waypoints:\n";
  for (const auto& w : waypoints) yaml += "    - " + w + "\n";
  return yaml + actors;
}

// The scenario file of the running test (tests may run side by side in separate processes).
std::string fileName() {
  return std::string("sim_geometry_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// The message the Simulator's constructor stops with ("" when the scenario is accepted).
std::string problemOf(const std::string& yaml) {
  const Scenario scenario = fixture::scenarioFromText(fileName(), yaml);
  try {
    const Simulator sim(scenario, fixture::config(), 1);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

void expectProblem(const std::string& yaml, std::initializer_list<std::string> parts) {
  const std::string problem = problemOf(yaml);
  ASSERT_NE(problem, "") << "accepted:\n" << yaml;
  EXPECT_NE(problem.find(fileName() + ".yaml: key '"), std::string::npos) << problem;
  for (const auto& part : parts) EXPECT_NE(problem.find(part), std::string::npos) << problem;
}

const char* kBox = "  boxes: [{position: [0, 0], size_m: [1, 1, 2]}]\n";
const char* kNet = "  nets: [{origin: [0.2, -2, 0], edge_u: [0, 4, 0], edge_v: [0, 0, 3]}]\n";

}  // namespace

TEST(ScenarioGeometry, AFreeStartAndRouteAreAccepted) {
  EXPECT_EQ(problemOf(scenarioText("[0, 0, 1.5]", "", {"{p: [3, 3, 2]}", "{p: [-3, 2, 1]}"})), "");
  // The drone may take off from a box's top (it rests there and climbs).
  EXPECT_EQ(problemOf(scenarioText("[0, 0, 3]", kBox, {"{p: [0, 0, 3]}"})), "");
}

TEST(ScenarioGeometry, AStartInsideABoxUndergroundOnTheFloorOrOffTheTerrainIsRefused) {
  expectProblem(scenarioText("[0, 0, 1.5]", kBox), {"'start.position' = (0.00, 0.00, 1.50)", "inside a box"});
  expectProblem(scenarioText("[0, 0, -0.5]", ""), {"start.position", "0.50 m under the ground"});
  expectProblem(scenarioText("[0, 0, 0.2]", ""),
                {"start.position", "only 0.20 m above the ground, less than the drone's size (0.30 m)"});
  expectProblem(scenarioText("[15, 0, 1.5]", ""), {"start.position", "off the terrain", "x [-10, 10] m"});
  expectProblem(scenarioText("[0, 0, 1.5]", kNet),
                {"start.position", "0.20 m from a net", "drone's size (0.30 m)"});
}

TEST(ScenarioGeometry, TheTakeOffColumnBelowTheStartMustBeFree) {
  // A rope under the start: the drone would rest on it.
  expectProblem(
      scenarioText("[0, 0, 1.5]", "  ropes: [{from: [0, -5, 0.8], to: [0, 5, 0.8], diameter_m: 0.02}]\n"),
      {"start.position", "a wire_rope", "below it, in the take-off column"});
  // A rope 0.2 m beside the climb, 0.7 m below the start (clear of the start itself).
  expectProblem(
      scenarioText("[0, 0, 1.5]", "  ropes: [{from: [0.2, -5, 0.8], to: [0.2, 5, 0.8], diameter_m: 0.02}]\n"),
      {"start.position", "the take-off column from the terrain", "0.19 m from a wire_rope"});
}

TEST(ScenarioGeometry, WaypointsInsideObstaclesOrUndergroundAreRefusedByIndex) {
  const std::vector<std::string> into_the_box = {"{p: [3, 3, 1.5]}", "{p: [0, 0, 1]}"};
  expectProblem(scenarioText("[3, 3, 1.5]", kBox, into_the_box),
                {"'pilot.waypoints[1].p' = (0.00, 0.00, 1.00)", "inside a box"});
  expectProblem(scenarioText("[3, 3, 1.5]", "", {"{p: [2, 2, -1]}"}),
                {"pilot.waypoints[0].p", "1.00 m under the ground"});
  expectProblem(scenarioText("[3, 3, 1.5]", kNet, {"{p: [0.1, 0, 1]}"}),
                {"pilot.waypoints[0].p", "from a net"});
}

TEST(ScenarioGeometry, ActorsCountAtTheStartButNotOnTheRouteTheyCross) {
  const std::string person =
      "actors:\n  - {type: person, path: [{p: [0.2, 0, 0]}, {p: [0.2, 8, 0]}], speed_mps: 1}\n";
  expectProblem(scenarioText("[0, 0, 1.5]", "", {"{p: [3, 3, 1.5]}"}, person), {"start.position", "person"});
  EXPECT_EQ(problemOf(scenarioText("[3, 3, 1.5]", "", {"{p: [0, 0, 1.5]}"}, person)), "");
}

TEST(ScenarioGeometry, EveryBuiltInScenarioPasses) {
  for (const auto& listed : listScenarios(fixture::configDir() / "scenarios")) {
    SCOPED_TRACE(listed.name);
    const Scenario scenario = Scenario::load(listed.file);
    try {
      const Simulator sim(scenario, fixture::config(), scenario.world.seed);
    } catch (const ConfigError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}
