// The map's team of threads: the members write disjoint cells, so the map after every frame, and
// every count of the frame's statistics, must be those of the single-threaded update, bit for
// bit. (The RandomFlights tests check the default team of two against brute-force references.)

#include <gtest/gtest.h>

#include "map_test_support.hpp"
#include "slopenav/common/config.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

// The counts of a frame (not its times), as one comparable tuple.
auto countsOf(const FrameStats& s) {
  return std::make_tuple(s.points_used, s.points_beyond_range, s.points_outside_window, s.skipped_non_finite,
                         s.skipped_absurd, s.skipped_too_close, s.infinite_points, s.blind_points,
                         s.invalid_bad_line, s.cells_traversed, s.bricks_passed_over, s.cells_updated,
                         s.cells_hit, s.state_changes, s.slabs_slid, s.map_reset);
}

// Flies the same random frames into a map of one thread and into one of `threads`, and counts
// the cells whose log-odds, counters or frontier flag differ after any frame.
void expectSameMapAsOneThread(MapConfig config, int threads, std::uint64_t seed, int frames) {
  const msgs::Mid360Pattern pattern;
  config.threads = 1;
  OccupancyMap single(config);
  config.threads = threads;
  OccupancyMap team(config);
  RandomFlight flight(seed);
  std::size_t changes = 0;
  for (int k = 0; k < frames; ++k) {
    const auto frame = flight.next(pattern);
    const FrameStats a = single.insertFrame(frame, pattern);
    const FrameStats b = team.insertFrame(frame, pattern);
    ASSERT_EQ(countsOf(a), countsOf(b)) << "frame statistics of frame " << k;
    changes += a.state_changes;
    ASSERT_EQ(single.window().origin(), team.window().origin());
    int mismatches = 0;
    const RingWindow& w = single.window();
    for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
      const Vec3i idx = w.indexOfSlot(slot);
      const bool same = single.logOdds(idx) == team.logOdds(idx) &&
                        single.countersOf(idx) == team.countersOf(idx) &&
                        single.isFrontier(idx) == team.isFrontier(idx);
      if (!same && ++mismatches <= 3) ADD_FAILURE() << "frame " << k << ", cell " << idx.transpose();
    }
    ASSERT_EQ(mismatches, 0) << "after frame " << k << " with " << threads << " threads";
  }
  EXPECT_GT(changes, 5000u);  // the flight really changes the map
}

}  // namespace

TEST(MapThreads, TwoFourAndEightThreadsLeaveTheMapOfOneThread) {
  for (const int threads : {2, 4, 8}) expectSameMapAsOneThread(smallMapConfig(), threads, 21, 120);
}

TEST(MapThreads, ANeighbourhoodWiderThanAStripeIsSharedExactly) {
  // r_unk = 0.45 m reaches 5 rows: with four members the stripes are 4 rows thick, so a ball
  // spans up to three stripes.
  MapConfig c = smallMapConfig();
  c.inflation.r_unk = 0.45;
  c.window.slide_threshold = 0.0;
  expectSameMapAsOneThread(c, 4, 22, 80);
}

TEST(MapThreads, TheCountIsCheckedAgainstTheWindow) {
  MapConfig c = smallMapConfig();  // 32 cells along y
  for (const int bad : {0, 3, 6, 16}) {
    c.threads = bad;
    ASSERT_TRUE(c.check()) << bad;
    EXPECT_EQ(c.check()->key, "threads");
  }
  c.threads = 8;
  EXPECT_FALSE(c.check());  // eight stripes of four rows
  c.window.size_cells.y() = 16;
  ASSERT_TRUE(c.check());
  EXPECT_EQ(c.check()->key, "threads");
  EXPECT_THROW(OccupancyMap{c}, std::invalid_argument);
}

TEST(MapThreads, TheYamlKeyIsReadAndChecked) {
  EXPECT_EQ(MapConfig::fromYaml(ConfigNode::fromString("threads: 4\n", "map")).threads, 4);
  EXPECT_EQ(MapConfig{}.threads, 2);
  EXPECT_THROW(MapConfig::fromYaml(ConfigNode::fromString("threads: 3\n", "map")), ConfigError);
  EXPECT_THROW(MapConfig::fromYaml(ConfigNode::fromString("threads: 0\n", "map")), ConfigError);
  EXPECT_THROW(MapConfig::fromYaml(ConfigNode::fromString("threads: 1.5\n", "map")), ConfigError);
}
