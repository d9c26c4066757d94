// Long random flights (frames, slides of every direction, resets) against brute-force
// references, after every frame:
//  - every log-odds value of the window equals a plain reference fusion: a dictionary, every
//    ray walked cell by cell with the exact traversal, sets of hits and misses, blind points
//    found along the beam, infinite rays after the valid ones. The map's shortcuts (frame
//    stamps instead of sets, bricks at the free clamp passed over, the map's team of threads,
//    clipping to the window) must not change a single value;
//  - every counter (N_occ, N_unk, N_f) equals its recomputation from the probability map, with
//    outside the window Unknown.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "map_test_support.hpp"
#include "slopenav/common/voxel_traversal.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

class ReferenceMap {
 public:
  explicit ReferenceMap(const MapConfig& config) : config_(config), model_(config.probability) {}

  /// Fuses a frame into the reference; `window` is the window the map used for it.
  void insert(const msgs::RegisteredFrame& f, const msgs::Mid360Pattern& pattern, const RingWindow& window) {
    for (auto it = log_odds_.begin(); it != log_odds_.end();) {
      const auto& [x, y, z] = it->first;
      it = window.contains(Vec3i(x, y, z)) ? std::next(it) : log_odds_.erase(it);
    }
    const double res = config_.resolution;
    std::set<Key> hits, misses;
    std::vector<std::pair<Vec3, Vec3>> rays;
    for (const auto& p : f.points) {
      const Vec3 end = p.position.cast<double>();
      if (!end.allFinite()) continue;
      const Vec3 origin = f.sensorPoseAt(f.timebase_ns + p.offset_time_ns).position;
      const double dist = (end - origin).norm();
      if (dist > config_.rays.sanity_distance || dist < config_.rays.range_min) continue;
      if (dist > config_.rays.range_max) {
        rays.emplace_back(origin, origin + (end - origin) * (config_.rays.range_max / dist));
      } else {
        rays.emplace_back(origin, end);
        if (window.contains(cellIndexOf(end, res))) hits.insert(keyOf(cellIndexOf(end, res)));
      }
    }
    for (const auto& [a, b] : rays) {
      traverseSegment(a, b, res, [&](const Vec3i& c) {
        if (window.contains(c) && !hits.contains(keyOf(c))) misses.insert(keyOf(c));
        return true;
      });
    }
    for (const Key& k : hits) at(k) = model_.afterHit(at(k));
    for (const Key& k : misses) at(k) = model_.afterMiss(at(k));
    if (!config_.infinite_points.enabled) return;
    std::set<Key> infinite;
    for (const auto& r : f.invalid) {
      const TimeNs t = f.timebase_ns + r.offset_time_ns;
      const Pose pose = f.sensorPoseAt(t);
      const Vec3 d = (pose.orientation * pattern.direction(t, r.line)).normalized();
      bool blind = false;
      traverseSegment(pose.position, pose.position + d * config_.infinite_points.blind_check_range, res,
                      [&](const Vec3i& c) {
                        blind = blind ||
                                (window.contains(c) && model_.classify(at(keyOf(c))) == Occupancy::Occupied);
                        return true;
                      });
      if (blind) continue;
      traverseSegment(pose.position, pose.position + d * config_.infinite_points.ray_length, res,
                      [&](const Vec3i& c) {
                        const Key k = keyOf(c);
                        if (window.contains(c) && !hits.contains(k) && !misses.contains(k))
                          infinite.insert(k);
                        return true;
                      });
    }
    for (const Key& k : infinite) at(k) = model_.afterMiss(at(k));
  }

  /// A reset of the map (the sensor left its window): every cell Unknown again.
  void clear() { log_odds_.clear(); }

  LogOdds valueOf(const Vec3i& c) const {
    const auto it = log_odds_.find(keyOf(c));
    return it == log_odds_.end() ? LogOdds{0} : it->second;
  }

 private:
  LogOdds& at(const Key& k) { return log_odds_[k]; }
  MapConfig config_;
  LogOddsModel model_;
  std::map<Key, LogOdds> log_odds_;
};

// `settles_bricks`: whether the flight must pass over settled bricks (a window too small to
// settle a brick between resets cannot).
void runRandomFlight(const MapConfig& config, std::uint64_t seed, int frames, bool settles_bricks = true) {
  const msgs::Mid360Pattern pattern;
  OccupancyMap map(config);
  ReferenceMap reference(config);
  RandomFlight flight(seed);
  int slides = 0, resets = 0;
  std::size_t changes = 0, passed_over = 0, saturated = 0, blind = 0;
  for (int k = 0; k < frames; ++k) {
    const auto frame = flight.next(pattern);
    const FrameStats s = map.insertFrame(frame, pattern);
    slides += s.slabs_slid;
    resets += s.map_reset ? 1 : 0;
    changes += s.state_changes;
    passed_over += s.bricks_passed_over;
    blind += s.blind_points;
    // A reset clears the map before the frame is fused, even where the new window overlaps the
    // old one (small windows, where the sensor steps out of the window without a jump).
    if (s.map_reset) reference.clear();
    reference.insert(frame, pattern, map.window());
    const RingWindow& w = map.window();
    int mismatches = 0;
    std::vector<int> occupied_in_brick(w.brickCount(), 0);
    for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
      const Vec3i idx = w.indexOfSlot(slot);
      if (map.occupancy(idx) == Occupancy::Occupied) ++occupied_in_brick[w.brickOfSlot(slot)];
      if (map.logOdds(idx) != reference.valueOf(idx) && ++mismatches <= 3) {
        ADD_FAILURE() << "frame " << k << ", cell " << idx.transpose() << ": " << map.logOdds(idx) << " vs "
                      << reference.valueOf(idx);
      }
      saturated += map.logOdds(idx) == map.model().clampMin() ? 1 : 0;
    }
    ASSERT_EQ(mismatches, 0) << "log-odds after frame " << k;
    for (std::uint32_t brick = 0; brick < w.brickCount(); ++brick) {
      ASSERT_EQ(map.occupiedCellsOfBrick(brick), occupied_in_brick[brick])
          << "brick " << brick << " after frame " << k;
    }
    ASSERT_EQ(countCounterMismatches(map), 0) << "counters after frame " << k;
  }
  // The sequence must really exercise what it claims to.
  EXPECT_GT(slides, 50);
  EXPECT_GE(resets, 2);
  EXPECT_GT(changes, 5000u);
  EXPECT_GT(saturated, 0u);
  // Blind checks that found an Occupied cell (the walk passes over bricks without one).
  if (config.infinite_points.enabled) {
    EXPECT_GT(blind, 0u);
  }
  if (settles_bricks) {
    EXPECT_GT(passed_over, 0u);
  }
}

}  // namespace

// 300 frames: the 8-bit frame stamps wrap around too.
TEST(RandomFlights, ExactWithTheDefaultsOfASmallWindow) { runRandomFlight(smallMapConfig(), 1, 300); }

TEST(RandomFlights, ExactWithLargerUnknownRadiusAndNoSlideThreshold) {
  MapConfig c = smallMapConfig();
  c.inflation.r_occ = 0.1;
  c.inflation.r_unk = 0.45;
  c.window.slide_threshold = 0.0;
  runRandomFlight(c, 2, 81);
}

TEST(RandomFlights, ExactWithEnhancementsSwitchedOff) {
  MapConfig c = smallMapConfig();
  c.inflation.unknown_inflation = false;
  c.frontiers.enabled = false;
  c.infinite_points.enabled = false;
  runRandomFlight(c, 3, 80);
}

TEST(RandomFlights, ExactWithUnknownInflationOrFrontiersOffAlone) {
  MapConfig c = smallMapConfig();
  c.inflation.unknown_inflation = false;
  runRandomFlight(c, 32, 80);
  c = smallMapConfig();
  c.frontiers.enabled = false;
  runRandomFlight(c, 33, 80);
}

TEST(RandomFlights, ExactInAWindowThinnerThanTheCountersReach) {
  // 4 cells along z against an unknown radius of 5 cells: a slide's withdrawals and the
  // entering face are clipped to the window, and a ball is longer than a row of the slab.
  MapConfig c = smallMapConfig();
  c.window.size_cells = Vec3i(8, 8, 4);
  c.window.slide_threshold = 0.1;
  c.inflation.r_unk = 0.5;
  c.threads = 2;
  runRandomFlight(c, 31, 300, false);
}

TEST(RandomFlights, ExactWithInfiniteRaysToTheWindowBorder) {
  MapConfig c = smallMapConfig();
  c.infinite_points.ray_length = 40.0;
  c.infinite_points.blind_check_range = 0.5;
  runRandomFlight(c, 12, 120);
}

// A fresh map has nothing to clear when its first frame lands outside the window; the map it
// builds must be the one a map that had to clear builds from the same frame.
TEST(RandomFlights, AFreshMapFarFromItsWindowBuildsWhatAClearedMapBuilds) {
  const MapConfig config = smallMapConfig();
  const msgs::Mid360Pattern pattern;
  RandomFlight flight(21);
  OccupancyMap used(config);
  for (int k = 0; k < 10; ++k) used.insertFrame(flight.next(pattern), pattern);
  msgs::RegisteredFrame far = flight.next(pattern);
  const Vec3 shift(50.0, -30.0, 2.0);
  for (msgs::RegisteredPoint& p : far.points) p.position += shift.cast<float>();
  for (StampedPose& s : far.sensor_trajectory) s.pose.position += shift;
  OccupancyMap fresh(config);
  ASSERT_TRUE(used.insertFrame(far, pattern).map_reset);
  ASSERT_TRUE(fresh.insertFrame(far, pattern).map_reset);
  const RingWindow& w = fresh.window();
  ASSERT_EQ(w.origin(), used.window().origin());
  int mismatches = 0, known = 0;
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    known += fresh.occupancy(idx) != Occupancy::Unknown ? 1 : 0;
    if (fresh.logOdds(idx) != used.logOdds(idx) || !(*fresh.countersOf(idx) == *used.countersOf(idx)))
      ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(known, 100);  // the frame really built a map
  for (std::uint32_t brick = 0; brick < w.brickCount(); ++brick) {
    EXPECT_EQ(fresh.occupiedCellsOfBrick(brick), used.occupiedCellsOfBrick(brick)) << "brick " << brick;
  }
}

TEST(RandomFlights, FreshMapIsAllUnknownIncludingTheBorder) {
  const OccupancyMap map(smallMapConfig());
  const auto unknown_ball = ballByDefinition(0.3, 0.1).size();
  EXPECT_EQ(map.inflationCounters().unknownOffsets().size(), unknown_ball);
  for (const Vec3i& idx : {map.window().origin(), map.window().center(),
                           Vec3i(map.window().origin() + map.window().size() - Vec3i::Ones())}) {
    const auto c = map.countersOf(idx);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->n_occ, 0);
    EXPECT_EQ(c->n_unk, unknown_ball);
    EXPECT_EQ(c->n_f, 0);
    EXPECT_EQ(map.inflation(idx), Inflation::Unknown);
  }
}
