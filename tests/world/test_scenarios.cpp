#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "slopenav/world/scenario_world.hpp"
#include "slopenav/world/scene.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

struct Expected {
  const char* name;
  double route_length_m;  ///< the paper's figure; 0 when the paper gives none
};

// Trajectory lengths from the paper: the narrow-environment test (~99.46 m) and the Table of field
// tests. `dynamic` hovers; `mavic-bench` has no published length.
constexpr Expected kScenarios[] = {
    {"narrow", 99.46},      {"dynamic", 0.0},           {"field-nd3", 133.49},
    {"field-nd6", 79.31},   {"field-yiu-hing", 425.99}, {"field-bnd1", 274.68},
    {"field-bnd2", 154.34}, {"field-nd11", 186.18},     {"mavic-bench", 0.0},
};

constexpr double kRouteClearance = 0.4;  // m, from every static obstacle

std::filesystem::path scenarioFile(const std::string& name) {
  return std::filesystem::path(SLOPENAV_CONFIG_DIR) / "scenarios" / (name + ".yaml");
}

}  // namespace

TEST(Scenarios, EveryScenarioFileIsABuiltInScenario) {
  std::set<std::string> expected, found;
  for (const auto& s : kScenarios) expected.insert(s.name);
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(SLOPENAV_CONFIG_DIR) / "scenarios")) {
    if (entry.path().extension() == ".yaml") found.insert(entry.path().stem().string());
  }
  EXPECT_EQ(found, expected);
}

class ScenarioRoute : public ::testing::TestWithParam<Expected> {};

TEST_P(ScenarioRoute, LoadsAndItsRouteIsFlyable) {
  const Expected& expected = GetParam();
  const ConfigNode root = ConfigNode::loadFile(scenarioFile(expected.name));
  const ScenarioWorldSpec spec = readScenarioWorld(root);
  root.child("world").finish();  // the world section alone is complete
  World world = buildScenarioWorld(spec);
  EXPECT_EQ(world.actors.size(), spec.actors.size());
  world.actors.clear();  // static obstacles only: actors move into the route by design
  const Scene scene(world);
  const std::vector<Vec3>& route = spec.world.route;
  ASSERT_GE(route.size(), 2u);
  EXPECT_EQ(route.front(), spec.start_position);

  if (expected.route_length_m > 0.0) {
    EXPECT_NEAR(polylineLength(route) / expected.route_length_m, 1.0, 0.05)
        << "route length " << polylineLength(route);
  }
  const NearestObstacle at_start = scene.nearest(spec.start_position, 2.0, 0);
  EXPECT_GT(at_start.distance, kRouteClearance) << "start touches " << toString(at_start.kind);

  NearestObstacle closest;
  Vec3 where = Vec3::Zero();
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const double leg = (route[i + 1] - route[i]).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(leg / 0.1)));
    for (int k = 0; k <= samples; ++k) {
      const Vec3 p = route[i] + (route[i + 1] - route[i]) * (static_cast<double>(k) / samples);
      const NearestObstacle n = scene.nearest(p, 2.0, 0);
      if (n.distance < closest.distance) {
        closest = n;
        where = p;
      }
    }
  }
  EXPECT_GE(closest.distance, kRouteClearance)
      << expected.name << ": the route passes " << closest.distance << " m from a " << toString(closest.kind)
      << " at (" << where.transpose() << ")";
  // The inspection does come close to the structures (it is not a flight in the open).
  if (expected.route_length_m > 100.0) {
    EXPECT_LT(closest.distance, 1.0) << expected.name;
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, ScenarioRoute, ::testing::ValuesIn(kScenarios),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                           std::string name = info.param.name;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

TEST(Scenarios, UnknownKeysInTheWorldSectionAreRejected) {
  const auto file = std::filesystem::temp_directory_path() / "slopenav_bad_scenario.yaml";
  {
    std::ofstream out(file);
    out << "seed: 1\nstart: {position: [0, 0, 1]}\nworld:\n  terrain: {inclination_deg: 30}\n  tres: {}\n";
  }
  try {
    const ConfigNode root = ConfigNode::loadFile(file);
    readScenarioWorld(root);
    root.finish();
    FAIL() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("world.tres"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(readScenarioWorld(ConfigNode::loadFile(scenarioFile("no-such-scenario"))), ConfigError);
}
