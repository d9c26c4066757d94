#include <gtest/gtest.h>

#include <cmath>

#include "slopenav/world/actors.hpp"

using namespace slopenav;
using namespace slopenav::world;

namespace {

double topOf(const ActorShape& s) {
  double top = -1e9;
  for (int i = 0; i < s.capsule_count; ++i) {
    const Capsule& c = s.capsules[static_cast<std::size_t>(i)];
    top = std::max(top, std::max(c.a.z(), c.b.z()) + c.radius);
  }
  return top;
}

double bottomOf(const ActorShape& s) {
  double bottom = 1e9;
  for (int i = 0; i < s.capsule_count; ++i) {
    const Capsule& c = s.capsules[static_cast<std::size_t>(i)];
    bottom = std::min(bottom, std::min(c.a.z(), c.b.z()) - c.radius);
  }
  return bottom;
}

bool insideBound(const ActorShape& s) {
  for (int i = 0; i < s.capsule_count; ++i) {
    const Capsule& c = s.capsules[static_cast<std::size_t>(i)];
    for (const Vec3& p : {c.a, c.b}) {
      if ((p - s.bound_center).norm() + c.radius > s.bound_radius + 1e-9) return false;
    }
  }
  return true;
}

}  // namespace

TEST(WalkingPerson, WalksThePathAtItsSpeedAfterTheDelayThenStops) {
  WalkingPersonSpec spec;
  spec.path = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 3, 0)};
  spec.speed_mps = 1.0;
  spec.start_delay_s = 2.0;
  const WalkingPerson person(spec);
  EXPECT_NEAR((person.feetAt(0) - Vec3(0, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((person.feetAt(fromSeconds(2.0)) - Vec3(0, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((person.feetAt(fromSeconds(4.5)) - Vec3(2.5, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((person.feetAt(fromSeconds(7.0)) - Vec3(4, 1, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((person.feetAt(fromSeconds(100.0)) - Vec3(4, 3, 0)).norm(), 0.0, 1e-12);
}

TEST(WalkingPerson, IsAboutOnePointSevenFiveMetresTallAndStandsOnItsFeet) {
  WalkingPersonSpec spec;
  spec.path = {Vec3(1, 2, 3), Vec3(9, 2, 3)};
  const WalkingPerson person(spec);
  for (const double t : {0.0, 1.3, 2.7, 20.0}) {
    const ActorShape s = person.shapeAt(fromSeconds(t));
    const Vec3 feet = person.feetAt(fromSeconds(t));
    EXPECT_EQ(s.kind, ObjectKind::Person);
    EXPECT_NEAR(topOf(s) - feet.z(), 1.75, 1e-9);
    EXPECT_NEAR(bottomOf(s), feet.z(), 0.1) << "t = " << t;  // swinging legs lift a little
    EXPECT_TRUE(insideBound(s));
  }
  // Legs swing while walking and are still once the person stops.
  const auto legTip = [&](double t) { return person.shapeAt(fromSeconds(t)).capsules[0].b; };
  EXPECT_GT(std::fabs((legTip(0.5) - person.feetAt(fromSeconds(0.5))).x()), 0.05);
  EXPECT_NEAR((legTip(30.0) - legTip(31.0)).norm(), 0.0, 1e-12);
}

TEST(SwayingBranch, RotatesAboutItsBaseWithTheConfiguredAmplitude) {
  SwayingBranchSpec spec;
  spec.base = Vec3(0, 0, 3);
  spec.tip = Vec3(2, 0, 3);
  spec.amplitude = degToRad(10.0);
  spec.period_s = 2.0;
  const SwayingBranch branch(spec);
  const ActorShape rest = branch.shapeAt(0);
  const ActorShape peak = branch.shapeAt(fromSeconds(0.5));
  const Vec3 tip_rest = rest.capsules[static_cast<std::size_t>(rest.capsule_count - 1)].b;
  const Vec3 tip_peak = peak.capsules[static_cast<std::size_t>(peak.capsule_count - 1)].b;
  EXPECT_NEAR((rest.capsules[0].a - spec.base).norm(), 0.0, 1e-12);
  EXPECT_NEAR((peak.capsules[0].a - spec.base).norm(), 0.0, 1e-12);
  EXPECT_NEAR((tip_rest - spec.tip).norm(), 0.0, 1e-12);
  const double angle =
      std::acos((tip_rest - spec.base).normalized().dot((tip_peak - spec.base).normalized()));
  EXPECT_NEAR(radToDeg(angle), 10.0, 1e-6);
  EXPECT_NEAR((tip_peak - spec.base).norm(), 2.0, 1e-12);
  EXPECT_TRUE(insideBound(peak));
}

TEST(Actors, LoadFromYaml) {
  const ConfigNode root = ConfigNode::fromString(R"(
actors:
  - type: person
    path: [{p: [0, 0, 0]}, {p: [5, 0, 0]}]
    speed_mps: 1.2
    start_delay_s: 3
  - type: branch
    base: [0, 0, 2]
    tip: [1.5, 0, 2.2]
    amplitude_deg: 12
    period_s: 3
)",
                                                 "scenario.yaml");
  const auto items = root.childList("actors");
  const auto actors = actorsFromYaml(items);
  root.finish();
  ASSERT_EQ(actors.size(), 2u);
  const auto& person = std::get<WalkingPerson>(actors[0]);
  EXPECT_DOUBLE_EQ(person.spec().speed_mps, 1.2);
  EXPECT_EQ(person.spec().path.size(), 2u);
  EXPECT_NEAR(radToDeg(std::get<SwayingBranch>(actors[1]).spec().amplitude), 12.0, 1e-12);
}

TEST(Actors, YamlErrorsNameTheKey) {
  auto load = [](const std::string& text) {
    const ConfigNode root = ConfigNode::fromString(text, "scenario.yaml");
    const auto items = root.childList("actors");
    actorsFromYaml(items);
    root.finish();
  };
  EXPECT_THROW(load("actors:\n  - type: dragon\n"), ConfigError);
  EXPECT_THROW(load("actors:\n  - type: person\n"), ConfigError);  // no path
  EXPECT_THROW(load("actors:\n  - type: person\n    path: [{p: [0, 0, 0]}]\n    speed_mps: 9\n"),
               ConfigError);
  EXPECT_THROW(load("actors:\n  - type: person\n    path: [{p: [0, 0, 0]}]\n    sped_mps: 1\n"), ConfigError);
  try {
    load("actors:\n  - type: person\n    path: [{p: [0, 0, 0]}]\n    height_m: 3.5\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("actors[0].height_m"), std::string::npos) << e.what();
  }
}
