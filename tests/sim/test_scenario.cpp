#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "sim_fixture.hpp"
#include "slopenav/sim/scenario.hpp"

using namespace slopenav;
using namespace slopenav::sim;

TEST(Scenario, EveryBuiltInScenarioLoadsCompletely) {
  const auto listed = listScenarios(fixture::configDir() / "scenarios");
  std::set<std::string> names;
  for (const auto& s : listed) {
    SCOPED_TRACE(s.name);
    EXPECT_EQ(s.error, "");
    const Scenario scenario = Scenario::load(s.file);  // throws on any unread key
    names.insert(scenario.name);
    EXPECT_FALSE(scenario.description.empty());
    EXPECT_EQ(scenario.description, s.description);
    EXPECT_GT(scenario.duration_s, 0.0);
    EXPECT_FALSE(scenario.pilot.waypoints.empty());
  }
  for (const char* required : {"narrow", "dynamic", "field-nd3", "field-nd6", "field-yiu-hing", "field-bnd1",
                               "field-bnd2", "field-nd11", "mavic-bench"}) {
    EXPECT_TRUE(names.contains(required)) << required;
  }
}

TEST(Scenario, AnUnknownKeyAnywhereIsAnError) {
  const std::string base = fixture::kRopeScenario;
  EXPECT_NO_THROW(fixture::scenarioFromText("sim_test_ok", base));
  for (const std::string& extra :
       {std::string("avoidance_distanse_m: 0.3\n"), std::string("pilot_mode: x\n")}) {
    try {
      fixture::scenarioFromText("sim_test_bad", base + extra);
      FAIL() << "accepted " << extra;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("sim_test_bad.yaml"), std::string::npos) << e.what();
    }
  }
  std::string typo = base;
  typo.replace(typo.find("hold_s"), 6, "hold_t");
  EXPECT_THROW(fixture::scenarioFromText("sim_test_bad", typo), ConfigError);
}

TEST(Scenario, TheUnknownInflationRadiusIsOptionalAndChecked) {
  const std::string base = fixture::kRopeScenario;
  EXPECT_FALSE(fixture::scenarioFromText("sim_test_ok", base).unknown_inflation_m.has_value());
  const Scenario given = fixture::scenarioFromText("sim_test_ok", base + "unknown_inflation_m: 0.5\n");
  ASSERT_TRUE(given.unknown_inflation_m.has_value());
  EXPECT_DOUBLE_EQ(*given.unknown_inflation_m, 0.5);
  for (const char* bad :
       {"unknown_inflation_m: -0.1\n", "unknown_inflation_m: 5.1\n", "unknown_inflation_m: wide\n"}) {
    try {
      fixture::scenarioFromText("sim_test_bad", base + bad);
      FAIL() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("unknown_inflation_m"), std::string::npos) << e.what();
    }
  }
}

TEST(Scenario, APushTowardAnActorMustNameOneOfItsActors) {
  // The rope scenario's pilot: section is last, so its segments follow it, then the actors.
  auto withPush = [](int actor, int actors) {
    std::string yaml =
        std::string(fixture::kRopeScenario) +
        fmt::format("  segments: [{{start_s: 1, duration_s: 2, push_toward_actor: {}}}]\n", actor);
    if (actors > 0) yaml += "actors:\n";
    for (int i = 0; i < actors; ++i)
      yaml += fmt::format("  - {{type: person, path: [{{p: [2, {}, 0]}}]}}\n", i);
    return yaml;
  };
  const Scenario ok = fixture::scenarioFromText("sim_test_push_ok", withPush(1, 2));
  EXPECT_EQ(ok.pilot.segments.at(0).push_toward_actor, std::optional<std::size_t>(1));
  for (const auto& [actor, actors] : {std::pair{2, 2}, std::pair{0, 0}}) {
    SCOPED_TRACE(actor);
    try {
      fixture::scenarioFromText("sim_test_push_bad", withPush(actor, actors));
      FAIL() << "accepted actor " << actor << " of " << actors;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("sim_test_push_bad.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("pilot.segments[0].push_toward_actor"), std::string::npos) << what;
      EXPECT_NE(what.find(fmt::format("no actor {}", actor)), std::string::npos) << what;
    }
  }
}

TEST(Scenario, ResolvesNamesAndPathsAndListsKnownNames) {
  EXPECT_EQ(resolveScenario("narrow", fixture::configDir()).filename(), "narrow.yaml");
  const auto file = fixture::configDir() / "scenarios" / "dynamic.yaml";
  EXPECT_EQ(resolveScenario(file.string(), fixture::configDir()), file);
  try {
    resolveScenario("narow", fixture::configDir());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("narrow"), std::string::npos) << e.what();
  }
}

TEST(Scenario, FaultsAreReadWithTheKeysOfTheirTypeOnly) {
  const std::string base = fixture::kRopeScenario;
  const Scenario s = fixture::scenarioFromText("sim_test_faults", base + R"(faults:
  - {type: lidar_frame_drop, start_s: 1, duration_s: 2, probability: 0.25}
  - {type: timestamp_jump, sensor: imu, start_s: 3, duration_s: 0.1, jump_s: -0.5}
  - {type: corrupt_points, start_s: 2, duration_s: 1, kind: origin}
)");
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].type, FaultType::LidarFrameDrop);
  EXPECT_DOUBLE_EQ(s.faults[0].probability, 0.25);
  EXPECT_EQ(s.faults[1].sensor, FaultSensor::Imu);
  EXPECT_DOUBLE_EQ(s.faults[1].jump_s, -0.5);
  EXPECT_EQ(s.faults[2].corruption, PointCorruption::Origin);
  EXPECT_DOUBLE_EQ(s.faults[2].fraction, 1.0);
  EXPECT_TRUE(s.faults[0].activeAt(fromSeconds(1.0)));
  EXPECT_FALSE(s.faults[0].activeAt(fromSeconds(3.0)));
  for (const std::string& bad :
       {std::string(
            "faults: [{type: imu_gap, start_s: 1, duration_s: 1, probability: 0.5}]\n"),  // not its key
        std::string(
            "faults: [{type: lidar_frame_drop, start_s: 1, duration_s: 1}]\n"),  // probability missing
        std::string("faults: [{type: imu_spike, start_s: 1, duration_s: 1, probability: 0.1}]\n"),  // no size
        std::string("faults: [{type: timestamp_jump, sensor: gps, start_s: 1, duration_s: 1, jump_s: 1}]\n"),
        std::string("faults: [{type: imu_gap, start_s: 1, duration_s: 0}]\n"),
        std::string("faults: [{type: lightning, start_s: 1, duration_s: 1}]\n")}) {
    EXPECT_THROW(fixture::scenarioFromText("sim_test_bad_fault", base + bad), ConfigError) << bad;
  }
}

TEST(Scenario, TheFaultInjectorDoesWhatEachFaultSays) {
  std::vector<Fault> faults(4);
  faults[0].type = FaultType::ImuSaturation;
  faults[0].accel_mps2 = 12.0;
  faults[0].gyro_rad_s = std::numeric_limits<double>::infinity();
  faults[1].type = FaultType::CorruptPoints;
  faults[1].corruption = PointCorruption::NotANumber;
  faults[2].type = FaultType::StuckSticks;
  faults[3].type = FaultType::TimestampJump;
  faults[3].sensor = FaultSensor::Joystick;
  faults[3].jump_s = -1.0;
  for (Fault& f : faults) f.duration_s = 1.0;
  FaultInjector injector(faults, 3);
  msgs::ImuSample imu;
  imu.stamp = fromSeconds(0.5);
  imu.linear_acceleration = Vec3(20.0, -5.0, 9.8);
  imu.angular_velocity = Vec3(3.0, 0.0, 0.0);
  ASSERT_TRUE(injector.applyToImu(imu, imu.stamp));
  EXPECT_EQ(imu.linear_acceleration, Vec3(12.0, -5.0, 9.8));
  EXPECT_EQ(imu.angular_velocity, Vec3(3.0, 0.0, 0.0));
  msgs::LidarFrame frame;
  frame.points.resize(5, msgs::LidarPoint{1.0f, 2.0f, 3.0f});
  ASSERT_TRUE(injector.applyToLidar(frame, fromSeconds(0.5)));
  for (const auto& p : frame.points) EXPECT_TRUE(std::isnan(p.x));
  msgs::JoystickCommand first;
  first.stamp = fromSeconds(0.2);
  first.forward = 0.7;
  ASSERT_TRUE(injector.applyToJoystick(first, first.stamp));
  msgs::JoystickCommand later;
  later.stamp = fromSeconds(0.3);
  later.forward = -0.4;
  ASSERT_TRUE(injector.applyToJoystick(later, later.stamp));
  EXPECT_DOUBLE_EQ(later.forward, 0.7);                         // frozen at the first value
  EXPECT_EQ(later.stamp, fromSeconds(0.3) - fromSeconds(1.0));  // and jumped back by 1 s
  for (std::uint64_t hits : injector.hits()) EXPECT_GT(hits, 0u);
  // Past the faults' window nothing changes.
  msgs::ImuSample after = imu;
  after.linear_acceleration = Vec3(20.0, 0.0, 0.0);
  ASSERT_TRUE(injector.applyToImu(after, fromSeconds(1.5)));
  EXPECT_EQ(after.linear_acceleration, Vec3(20.0, 0.0, 0.0));
}

namespace {

// A fresh folder under the system's temporary folder.
std::filesystem::path freshFolder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace

TEST(Scenario, AYmlFileAFolderNamedYamlAndAMissingFileAreToldApart) {
  const auto folder = freshFolder("slopenav_scenario_paths");
  std::ofstream(folder / "rope.yml") << fixture::kRopeScenario;
  const auto yml = resolveScenario((folder / "rope.yml").string(), fixture::configDir());
  EXPECT_EQ(Scenario::load(yml).name, "rope");
  std::filesystem::create_directories(folder / "x.yaml");
  try {
    Scenario::load(resolveScenario((folder / "x.yaml").string(), fixture::configDir()));
    FAIL() << "a folder loaded as a scenario";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              (folder / "x.yaml").string() + ": not a configuration file (it is a folder)");
  }
  try {
    resolveScenario((folder / "missing.yaml").string(), fixture::configDir());
    FAIL() << "a missing file resolved";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (folder / "missing.yaml").string() + ": scenario file not found");
  }
}

TEST(Scenario, ListingReportsEachBrokenFileAndStillListsTheGoodOnes) {
  const auto folder = freshFolder("slopenav_scenario_listing");
  std::ofstream(folder / "good.yaml") << fixture::kRopeScenario;
  std::ofstream(folder / "garbage.yaml") << "{{{ not: yaml [\n";
  std::ofstream(folder / "typo.yaml") << std::string(fixture::kRopeScenario) + "duraton_s: 3\n";
  std::filesystem::create_directories(folder / "folder.yaml");
  std::ofstream(folder / "notes.txt") << "not a scenario\n";
  const auto listed = listScenarios(folder);
  ASSERT_EQ(listed.size(), 4u);  // sorted by name, notes.txt is no scenario file
  EXPECT_EQ(listed[0].name, "folder");
  EXPECT_NE(listed[0].error.find("it is a folder"), std::string::npos) << listed[0].error;
  EXPECT_EQ(listed[1].name, "garbage");
  EXPECT_NE(listed[1].error.find("garbage.yaml: not valid YAML"), std::string::npos) << listed[1].error;
  EXPECT_EQ(listed[2].name, "good");
  EXPECT_EQ(listed[2].error, "");
  EXPECT_EQ(listed[2].description, "test: a rope ahead");
  EXPECT_EQ(listed[3].name, "typo");
  EXPECT_NE(listed[3].error.find("'duraton_s': unknown key"), std::string::npos) << listed[3].error;
  // An empty folder, or none at all, lists nothing (the command says so).
  EXPECT_TRUE(listScenarios(freshFolder("slopenav_scenario_none")).empty());
  EXPECT_TRUE(listScenarios(folder / "no-such-folder").empty());
}
