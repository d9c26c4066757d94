#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "slopenav/planning/planner_config.hpp"

using namespace slopenav;
using namespace slopenav::planning;
using ::testing::AllOfArray;
using ::testing::HasSubstr;
using ::testing::Matcher;
using ::testing::ThrowsMessage;

namespace {

/// Expects `fn` to throw a ConfigError whose message contains every one of `parts`.
template <typename Fn>
void expectConfigError(Fn fn, const std::vector<std::string>& parts) {
  std::vector<Matcher<const std::string&>> all;
  for (const auto& part : parts) all.push_back(HasSubstr(part));
  EXPECT_THAT(fn, ThrowsMessage<ConfigError>(AllOfArray(all)));
}

PlannerConfig parse(const std::string& text) {
  const ConfigNode root = ConfigNode::fromString(text, "planner.yaml");
  PlannerConfig c = PlannerConfig::fromYaml(root);
  root.finish();
  return c;
}

}  // namespace

TEST(PlannerConfig, ShippedFileStatesTheDefaults) {
  const PlannerConfig file = PlannerConfig::load(std::string(SLOPENAV_CONFIG_DIR) + "/planner.yaml");
  const PlannerConfig defaults;
  EXPECT_DOUBLE_EQ(file.joystick.deadband, defaults.joystick.deadband);
  EXPECT_DOUBLE_EQ(file.joystick.stick_tolerance, defaults.joystick.stick_tolerance);
  EXPECT_EQ(file.joystick.full_stick_speed, defaults.joystick.full_stick_speed);
  EXPECT_EQ(file.joystick.gain_levels, defaults.joystick.gain_levels);
  EXPECT_NEAR(file.joystick.max_yaw_rate, defaults.joystick.max_yaw_rate, 1e-4);
  EXPECT_DOUBLE_EQ(file.joystick.goal_lookahead, defaults.joystick.goal_lookahead);
  EXPECT_DOUBLE_EQ(file.joystick.yaw_lookahead, defaults.joystick.yaw_lookahead);
  EXPECT_EQ(file.path_search.connectivity, defaults.path_search.connectivity);
  EXPECT_DOUBLE_EQ(file.path_search.max_search_radius, defaults.path_search.max_search_radius);
  EXPECT_EQ(file.path_search.node_budget, defaults.path_search.node_budget);
  EXPECT_DOUBLE_EQ(file.path_search.escape_speed, defaults.path_search.escape_speed);
  EXPECT_DOUBLE_EQ(file.corridor.drone_radius, defaults.corridor.drone_radius);
  EXPECT_DOUBLE_EQ(file.corridor.seed_clearance, defaults.corridor.seed_clearance);
  EXPECT_DOUBLE_EQ(file.corridor.min_shrink, defaults.corridor.min_shrink);
  EXPECT_EQ(file.corridor.box_margin, defaults.corridor.box_margin);
  EXPECT_EQ(file.corridor.max_faces, defaults.corridor.max_faces);
  EXPECT_EQ(file.corridor.obstacle_cells, defaults.corridor.obstacle_cells);
}

TEST(PlannerConfig, ReadsOverrides) {
  const PlannerConfig c = parse(
      "joystick: {max_yaw_rate_deg: 90, gain_levels: [1, 2, 3]}\n"
      "path_search: {connectivity: 6}\n"
      "corridor: {obstacle_cells: occupied_and_unknown, max_faces: 12, min_shrink: 0.05}\n");
  EXPECT_NEAR(c.joystick.max_yaw_rate, kPi / 2, 1e-12);
  EXPECT_EQ(c.joystick.gain_levels[2], 3.0);
  EXPECT_EQ(c.path_search.connectivity, 6);
  EXPECT_EQ(c.corridor.obstacle_cells, mapping::ObstacleCells::OccupiedAndUnknown);
  EXPECT_EQ(c.corridor.max_faces, 12);
  EXPECT_DOUBLE_EQ(c.corridor.min_shrink, 0.05);
}

TEST(PlannerConfig, RejectsValuesThatWouldBreakThePlanner) {
  expectConfigError([] { parse("joystick: {deadband: 0.5}\n"); }, {"planner.yaml", "joystick.deadband"});
  expectConfigError([] { parse("joystick: {gain_levels: [1, 2]}\n"); },
                    {"joystick.gain_levels", "3 numbers"});
  expectConfigError([] { parse("joystick: {max_yaw_rate_deg: 200}\n"); }, {"yaw_lookahead_s", "180 degrees"});
  expectConfigError([] { parse("path_search: {connectivity: 8}\n"); },
                    {"path_search.connectivity", "6 or 26"});
  expectConfigError([] { parse("path_search: {node_budget: 0}\n"); }, {"path_search.node_budget"});
  expectConfigError([] { parse("corridor: {max_faces: 5}\n"); }, {"corridor.max_faces"});
  expectConfigError([] { parse("corridor: {box_margin: [1.5, 0.3, 1.0]}\n"); },
                    {"corridor.box_margin", "seed"});
  expectConfigError([] { parse("corridor: {obstacle_cells: everything}\n"); }, {"corridor.obstacle_cells"});
  expectConfigError([] { parse("corridor: {min_shrink: 0}\n"); }, {"corridor.min_shrink"});
  expectConfigError([] { parse("corridor: {min_shrink: 0.4}\n"); }, {"corridor.min_shrink", "drone_radius"});
  expectConfigError([] { parse("corridor: {drone_size: 0.3}\n"); }, {"corridor.drone_size", "unknown key"});
}
