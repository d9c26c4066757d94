// The configuration, the log-odds model and its one threshold convention, the window geometry
// and the offset sets.

#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "map_test_support.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

TEST(MapConfig, DefaultsAreTheFieldConfiguration) {
  const MapConfig c;
  EXPECT_DOUBLE_EQ(c.resolution, 0.1);
  EXPECT_DOUBLE_EQ(c.probability.p_hit, 0.9);
  EXPECT_DOUBLE_EQ(c.probability.p_miss, 0.4);
  EXPECT_DOUBLE_EQ(c.probability.p_free, 0.4);
  EXPECT_DOUBLE_EQ(c.probability.p_occ, 0.6);
  EXPECT_DOUBLE_EQ(c.probability.p_min, 0.12);
  EXPECT_DOUBLE_EQ(c.probability.p_max, 0.95);
  EXPECT_DOUBLE_EQ(c.rays.range_min, 0.2);
  EXPECT_DOUBLE_EQ(c.rays.range_max, 10.0);
  EXPECT_DOUBLE_EQ(c.infinite_points.blind_check_range, 1.0);
  EXPECT_FALSE(c.check());
}

TEST(MapConfig, ShippedFileLoadsAndEqualsTheDefaults) {
  const ConfigNode node = ConfigNode::loadFile(std::string(SLOPENAV_CONFIG_DIR) + "/map.yaml");
  const MapConfig c = MapConfig::fromYaml(node);
  EXPECT_NO_THROW(node.finish());
  const MapConfig d;
  EXPECT_EQ(c.window.size_cells, d.window.size_cells);
  EXPECT_DOUBLE_EQ(c.window.slide_threshold, d.window.slide_threshold);
  EXPECT_DOUBLE_EQ(c.inflation.r_occ, d.inflation.r_occ);
  EXPECT_DOUBLE_EQ(c.inflation.r_unk, d.inflation.r_unk);
  EXPECT_DOUBLE_EQ(c.infinite_points.ray_length, d.infinite_points.ray_length);
  EXPECT_DOUBLE_EQ(c.rays.sanity_distance, d.rays.sanity_distance);
  EXPECT_EQ(c.frontiers.enabled, d.frontiers.enabled);
}

TEST(MapConfig, RejectsBadValuesNamingTheKey) {
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      const ConfigNode node = ConfigNode::fromString(yaml, "map.yaml");
      MapConfig::fromYaml(node);
      node.finish();
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorOf("probability: {p_hit: 1.5}").find("probability.p_hit"), std::string::npos);
  EXPECT_NE(errorOf("probability: {p_free: 0.45, p_min: 0.46}").find("probability.p_min"), std::string::npos);
  EXPECT_NE(errorOf("probability: {p_occ: 0.97}").find("probability.p_max"), std::string::npos);
  EXPECT_NE(errorOf("window: {size_cells: [256, 200, 128]}").find("window.size_cells"), std::string::npos);
  EXPECT_NE(errorOf("window: {size_cells: [256, 256]}").find("window.size_cells"), std::string::npos);
  EXPECT_NE(errorOf("window: {slide_threshold: 5.0}").find("window.slide_threshold"), std::string::npos);
  EXPECT_NE(errorOf("inflation: {r_unk: 3.0}").find("inflation.r_unk"), std::string::npos);
  EXPECT_NE(errorOf("rays: {range_min: 12.0}").find("rays.range_min"), std::string::npos);
  EXPECT_NE(errorOf("infinite_points: {enabled: maybe}").find("infinite_points.enabled"), std::string::npos);
  EXPECT_NE(errorOf("inflation: {r_ocupied: 0.3}").find("r_ocupied"), std::string::npos);
  EXPECT_EQ(errorOf("inflation: {r_occ: 0.9, r_unk: 0.9}\nfrontiers: {enabled: false}"), "");
  // A programmatic configuration is checked too.
  MapConfig bad;
  bad.probability.p_free = 0.55;
  EXPECT_THROW(OccupancyMap{bad}, std::invalid_argument);
}

// One convention (Occupied iff L >= l_occ, Free iff L <= l_free) for the queries and the
// counters: a cell exactly at a threshold is classified the same by both.
TEST(LogOddsModel, ThresholdsAreInclusiveAndSharedByQueriesAndCounters) {
  const LogOddsModel m(ProbabilityConfig{});
  EXPECT_EQ(m.classify(m.occupiedThreshold()), Occupancy::Occupied);
  EXPECT_EQ(m.classify(static_cast<LogOdds>(m.occupiedThreshold() - 1)), Occupancy::Unknown);
  EXPECT_EQ(m.classify(m.freeThreshold()), Occupancy::Free);
  EXPECT_EQ(m.classify(static_cast<LogOdds>(m.freeThreshold() + 1)), Occupancy::Unknown);
  EXPECT_EQ(m.classify(0), Occupancy::Unknown);
  // p_miss = p_free: one miss from the prior lands exactly on the threshold, and is Free.
  EXPECT_EQ(m.afterMiss(0), m.freeThreshold());
  EXPECT_EQ(m.classify(m.afterMiss(0)), Occupancy::Free);
  EXPECT_EQ(m.classify(m.afterHit(0)), Occupancy::Occupied);
  EXPECT_EQ(m.afterHit(m.afterHit(m.afterHit(0))), m.clampMax());
  EXPECT_NEAR(LogOddsModel::probabilityOf(m.clampMax()), 0.95, 1e-3);
  EXPECT_NEAR(LogOddsModel::probabilityOf(m.hitIncrement()), 0.9, 1e-3);

  // In a map: a cell driven exactly onto l_occ is Occupied for the query and counted in N_occ
  // by its neighbours. With p_hit such that hit + miss = l_occ after quantisation.
  ProbabilityConfig p;
  p.p_miss = 0.4;
  p.p_occ = LogOddsModel::probabilityOf(
      static_cast<LogOdds>(LogOddsModel::quantise(0.7) + LogOddsModel::quantise(0.4)));
  p.p_hit = 0.7;
  p.p_max = 0.95;
  const LogOddsModel edge(p);
  ASSERT_EQ(edge.afterMiss(edge.afterHit(0)), edge.occupiedThreshold());
  MapConfig config = smallMapConfig();
  config.probability = p;
  const msgs::Mid360Pattern pattern;
  OccupancyMap map(config);
  const Vec3 target(0.85, 0.05, 0.05);
  msgs::RegisteredFrame hit = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), 0);
  addPoint(hit, target);
  map.insertFrame(hit, pattern);
  msgs::RegisteredFrame miss = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), kFramePeriod);
  addPoint(miss, Vec3(1.25, 0.05, 0.05));
  map.insertFrame(miss, pattern);
  const Vec3i cell = cellIndexOf(target, 0.1);
  ASSERT_EQ(map.logOdds(cell), edge.occupiedThreshold());
  EXPECT_EQ(map.occupancy(cell), Occupancy::Occupied);
  EXPECT_EQ(map.inflation(cell), Inflation::Occupied);
  EXPECT_GE(map.countersOf(cell)->n_occ, 1);
  EXPECT_EQ(countCounterMismatches(map), 0);
}

TEST(RingWindow, SlotsAreABijectionOverTheWindow) {
  RingWindow w(Vec3i(8, 4, 16));
  w.setOrigin(Vec3i(-13, 6, -2));
  std::set<std::uint32_t> slots;
  for (int z = -2; z < 14; ++z)
    for (int y = 6; y < 10; ++y)
      for (int x = -13; x < -5; ++x) {
        const Vec3i idx(x, y, z);
        ASSERT_TRUE(w.contains(idx));
        const std::uint32_t s = w.slotOf(idx);
        ASSERT_LT(s, w.cellCount());
        ASSERT_EQ(w.indexOfSlot(s), idx);
        slots.insert(s);
      }
  EXPECT_EQ(slots.size(), w.cellCount());
  EXPECT_FALSE(w.contains(Vec3i(-5, 6, -2)));
  EXPECT_FALSE(w.contains(Vec3i(-14, 6, -2)));
  EXPECT_THROW(RingWindow(Vec3i(8, 6, 8)), std::invalid_argument);
}

TEST(CellOffsets, BallIsStrictlyInsideTheRadiusAsInThePaperFigure) {
  const RingWindow w(Vec3i(64, 64, 64));
  // The paper's 2-D example: r = 0.2 m at 0.1 m gives 9 cells.
  const CellOffsets b = CellOffsets::ball(0.2 / 0.1, w);
  int in_plane = 0;
  for (const Vec3i& d : b.offsets()) in_plane += d.z() == 0 ? 1 : 0;
  EXPECT_EQ(in_plane, 9);
  for (const double r : {0.0, 0.1, 0.25, 0.3, 0.9}) {
    const CellOffsets ball = CellOffsets::ball(r / 0.1, w);
    const auto expected = ballByDefinition(r, 0.1);
    std::set<std::tuple<int, int, int>> a, e;
    for (const Vec3i& d : ball.offsets()) a.emplace(d.x(), d.y(), d.z());
    for (const Vec3i& d : expected) e.emplace(d.x(), d.y(), d.z());
    EXPECT_EQ(a, e) << r;
    for (std::size_t i = 0; i < ball.size(); ++i) {
      const Vec3i& d = ball.offsets()[i];
      EXPECT_EQ(ball.linear()[i], d.z() + 64 * d.x() + 64 * 64 * d.y());
    }
  }
  EXPECT_EQ(CellOffsets::block27(w).size(), 27u);
}
