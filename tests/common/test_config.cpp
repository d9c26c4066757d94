#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "slopenav/common/config.hpp"

using slopenav::ConfigError;
using slopenav::ConfigNode;
using slopenav::Range;

namespace {

// Expects `fn` to throw a ConfigError whose message contains every one of `parts`.
template <typename Fn>
void expectConfigError(Fn fn, std::initializer_list<std::string> parts) {
  try {
    fn();
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const auto& part : parts) EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg;
  }
}

struct Sample {
  double p_hit = 0.7;
  int steps = 3;
  bool enabled = false;
  std::string mode = "brake";
  slopenav::Vec3 offset = slopenav::Vec3::Zero();

  static Sample load(const ConfigNode& root) {
    Sample s;
    const ConfigNode prob = root.child("probability");
    prob.read("p_hit", s.p_hit, Range{0.5, 1.0, true, false});
    root.read("steps", s.steps, 1, 10);
    root.read("enabled", s.enabled);
    root.read("mode", s.mode, {"brake", "hover"});
    root.read("offset", s.offset, Range::closed(-1.0, 1.0));
    root.finish();
    return s;
  }
};

}  // namespace

TEST(Config, ReadsValuesAndKeepsDefaultsForAbsentKeys) {
  const auto root = ConfigNode::fromString(
      "probability: {p_hit: 0.9}\nmode: hover\noffset: [0.1, -0.2, 0.3]\n", "sample.yaml");
  const Sample s = Sample::load(root);
  EXPECT_DOUBLE_EQ(s.p_hit, 0.9);
  EXPECT_EQ(s.steps, 3);
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.mode, "hover");
  EXPECT_DOUBLE_EQ(s.offset.y(), -0.2);
}

TEST(Config, UnknownKeyNamesFileKeyAndAllowedKeys) {
  const auto root = ConfigNode::fromString("probability: {p_hti: 0.9}\n", "map.yaml");
  expectConfigError([&] { Sample::load(root); }, {"map.yaml", "probability.p_hti", "unknown key", "p_hit"});
}

TEST(Config, UnknownTopLevelKeyIsRejected) {
  const auto root = ConfigNode::fromString("probability: {}\nstepz: 4\n", "map.yaml");
  expectConfigError([&] { Sample::load(root); }, {"map.yaml", "'stepz'", "unknown key", "steps"});
}

TEST(Config, WrongTypeNamesExpectedType) {
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {p_hit: high}\n", "a.yaml")); },
                    {"a.yaml", "probability.p_hit", "expected a number", "'high'"});
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {}\nsteps: 2.5\n", "a.yaml")); },
                    {"a.yaml", "steps", "expected an integer"});
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {}\nenabled: 3\n", "a.yaml")); },
                    {"enabled", "expected true or false"});
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: 5\n", "a.yaml")); },
                    {"probability", "expected a mapping"});
  expectConfigError(
      [] { Sample::load(ConfigNode::fromString("probability: {}\noffset: [1, 2]\n", "a.yaml")); },
      {"offset", "expected a list of 3 numbers"});
}

TEST(Config, OutOfRangeNamesTheAllowedInterval) {
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {p_hit: 1.5}\n", "map.yaml")); },
                    {"map.yaml", "probability.p_hit", "(0.5, 1]", "1.5"});
  // The open end is really open.
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {p_hit: 0.5}\n", "map.yaml")); },
                    {"(0.5, 1]", "0.5"});
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {}\nsteps: 11\n", "map.yaml")); },
                    {"steps", "[1, 10]", "11"});
  expectConfigError([] { Sample::load(ConfigNode::fromString("probability: {}\nmode: fly\n", "map.yaml")); },
                    {"mode", "brake, hover", "'fly'"});
}

TEST(Config, NonFiniteValuesAreRejectedEvenWhereTheRangeIsUnbounded) {
  struct Limit {
    double value = 1.0;
    static Limit load(const ConfigNode& root) {
      Limit l;
      root.read("value", l.value, Range::positive());
      return l;
    }
  };
  const auto load = [](const std::string& text) {
    return Limit::load(ConfigNode::fromString("value: " + text, "limit.yaml"));
  };
  for (const char* text : {".inf", ".nan", "-.inf"})
    expectConfigError([&] { load(text); }, {"limit.yaml", "value", "(0, inf)", text});
  expectConfigError([&] { load("1e400"); }, {"limit.yaml", "value", "1e400"});  // beyond a double
  EXPECT_EQ(load("1e300").value, 1e300);
}

TEST(Config, MissingRequiredKeyAndMissingFile) {
  expectConfigError([] { Sample::load(ConfigNode::fromString("steps: 2\n", "map.yaml")); },
                    {"map.yaml", "probability", "missing"});
  expectConfigError([] { ConfigNode::loadFile("/nonexistent/slopenav/map.yaml"); },
                    {"/nonexistent/slopenav/map.yaml", "not found"});
}

TEST(Config, MalformedYamlNamesTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "slopenav_test_config";
  std::filesystem::create_directories(dir);
  const auto file = dir / "broken.yaml";
  std::ofstream(file) << "probability: {p_hit: 0.9\n";
  expectConfigError([&] { ConfigNode::loadFile(file); }, {file.string(), "not valid YAML"});
  std::ofstream(file) << "- 1\n- 2\n";
  expectConfigError([&] { ConfigNode::loadFile(file); }, {file.string(), "top level must be a mapping"});
}

TEST(Config, ChildListsReportTheirIndex) {
  const auto root =
      ConfigNode::fromString("segments:\n  - {duration: 1}\n  - {durration: 2}\n", "pilot.yaml");
  const auto items = root.childList("segments");
  ASSERT_EQ(items.size(), 2u);
  for (const auto& item : items) {
    double d = 0.0;
    item.read("duration", d, Range::positive());
  }
  expectConfigError([&] { root.finish(); }, {"pilot.yaml", "segments[1].durration", "unknown key"});
}

TEST(Config, DegreesAreStoredInRadians) {
  const auto root = ConfigNode::fromString("angle_deg: 90\n", "x.yaml");
  double a = 0.0;
  root.read("angle_deg", a, Range::any());
  double r = 0.0;
  root.readDegrees("angle_deg", r, Range::closed(-180, 180));
  EXPECT_NEAR(r, slopenav::kPi / 2, 1e-12);
}

TEST(Config, AChildReadByTwoOwnersCountsBothOwnersKeys) {
  const auto root = ConfigNode::fromString("pilot: {rate_hz: 10, waypoints: [[1, 2, 3]]}\n", "s.yaml");
  std::vector<slopenav::Vec3> route;
  root.child("pilot").read("waypoints", route, Range::any());
  double rate = 0.0;
  root.child("pilot").read("rate_hz", rate, Range::positive());
  EXPECT_NO_THROW(root.finish());
  ASSERT_EQ(route.size(), 1u);
  EXPECT_DOUBLE_EQ(route[0].z(), 3.0);
}

TEST(Config, PointListsAreCheckedPerItem) {
  const auto root = ConfigNode::fromString("targets: [[0, 0, 1], [5, 1]]\n", "s.yaml");
  std::vector<slopenav::Vec3> targets;
  expectConfigError([&] { root.read("targets", targets, Range::any()); },
                    {"s.yaml", "targets[1]", "3 numbers"});
  const auto far = ConfigNode::fromString("targets: [[0, 0, 1e9]]\n", "s.yaml");
  expectConfigError([&] { far.read("targets", targets, Range::closed(-1e4, 1e4)); },
                    {"targets[0]", "got 1e9"});
}

TEST(Config, PosesReadPositionAndRollPitchYaw) {
  const auto root =
      ConfigNode::fromString("mount: {position_m: [0, 0, 0.1], rpy_deg: [0, 0, 90]}\nbare: {}\n", "x.yaml");
  slopenav::Pose pose;
  root.child("mount").readPose(pose, Range::closed(-1, 1));
  EXPECT_TRUE(pose.apply(slopenav::Vec3::UnitX()).isApprox(slopenav::Vec3(0, 1, 0.1), 1e-12));
  slopenav::Pose kept{slopenav::Vec3(1, 2, 3), slopenav::yawRotation(0.5)};
  root.child("bare").readPose(kept, Range::any());
  EXPECT_NEAR(slopenav::yawOf(kept.orientation), 0.5, 1e-12);
  EXPECT_NO_THROW(root.finish());
  const auto bad = ConfigNode::fromString("rpy_deg: [0, 0, 270]\n", "x.yaml");
  expectConfigError([&] { bad.readPose(kept, Range::any()); }, {"rpy_deg", "[-180, 180]"});
}
