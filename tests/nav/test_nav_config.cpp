#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim_fixture.hpp"
#include "slopenav/nav/fallback_cause.hpp"
#include "slopenav/nav/nav_config.hpp"

using namespace slopenav;

TEST(NavConfig, InflationRadiiFollowTheAvoidanceDistanceUnlessTheUnknownRadiusIsGiven) {
  nav::NavConfig config = nav::NavConfig::load(sim::fixture::configDir());
  config.map.inflation.r_unk = 0.5;  // what map.yaml might say: a flight sets both radii

  config.setInflationRadii(0.9);
  EXPECT_DOUBLE_EQ(config.map.inflation.r_occ, 0.9);
  EXPECT_DOUBLE_EQ(config.map.inflation.r_unk, 0.9);

  config.setInflationRadii(0.9, 0.4);
  EXPECT_DOUBLE_EQ(config.map.inflation.r_occ, 0.9);
  EXPECT_DOUBLE_EQ(config.map.inflation.r_unk, 0.4);
}

TEST(NavConfig, InflationRadiiTheMapRejectsAreNamedAndLeaveTheConfigUnchanged) {
  nav::NavConfig config = nav::NavConfig::load(sim::fixture::configDir());
  const nav::NavConfig before = config;
  // 24 cells of 0.1 m is the largest radius the map accepts.
  for (const auto& [d0, r_unk, key] :
       {std::tuple{3.0, 0.3, "inflation.r_occ"}, std::tuple{0.3, 3.0, "inflation.r_unk"}}) {
    try {
      config.setInflationRadii(d0, r_unk);
      FAIL() << "accepted r_occ " << d0 << ", r_unk " << r_unk;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    EXPECT_DOUBLE_EQ(config.map.inflation.r_occ, before.map.inflation.r_occ);
    EXPECT_DOUBLE_EQ(config.map.inflation.r_unk, before.map.inflation.r_unk);
  }
}

TEST(NavConfig, FallbackCauseNamesAreDistinct) {
  std::set<std::string> names;
  for (std::size_t c = 0; c < nav::kFallbackCauseCount; ++c) {
    names.insert(nav::toString(static_cast<nav::FallbackCause>(c)));
  }
  EXPECT_EQ(names.size(), nav::kFallbackCauseCount);
  EXPECT_EQ(names.count("unknown"), 0u);
}

TEST(NavConfig, LocalizationIsLioOrExternal) {
  const auto settings = [](const std::string& value) {
    return nav::NavSettings::fromYaml(ConfigNode::fromString("localization: " + value + "\n", "nav.yaml"));
  };
  EXPECT_EQ(settings("lio").localization, nav::Localization::Lio);
  EXPECT_EQ(settings("external").localization, nav::Localization::External);
  EXPECT_THROW(settings("truth"), ConfigError);
}
