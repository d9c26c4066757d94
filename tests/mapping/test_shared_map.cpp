// The read pattern of a real-time process: one writer at the map's rate, several readers at
// the planner's rate, each reader seeing one consistent map. Run it under ThreadSanitizer
// (SLOPENAV_SANITIZE_THREAD) to check that it is race-free.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "map_test_support.hpp"
#include "slopenav/mapping/shared_map.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

constexpr int kFrames = 49;

// Frame k hits one cell of its own on a grid 1.25 m in front of the sensor; no ray of another
// frame crosses it.
Vec3 targetOf(long k) {
  return {1.25, -0.55 + 0.2 * static_cast<double>(k % 7), -0.55 + 0.2 * static_cast<double>(k / 7)};
}

// Frame k, its sensor at rest, with its one point on its target.
msgs::RegisteredFrame frameOf(long k) {
  msgs::RegisteredFrame f = restingFrame(poseAt(Vec3(0.05, 0.05, 0.05)), k * kFramePeriod);
  addPoint(f, targetOf(k));
  return f;
}

}  // namespace

TEST(SharedMap, ReadersSeeConsistentMapsWhileTheWriterUpdates) {
  const msgs::Mid360Pattern pattern;
  MapConfig config = smallMapConfig();
  config.window.slide_threshold = 0.0;
  SharedMap shared(config);
  std::atomic<bool> done{false};
  std::atomic<int> inconsistent{0};
  std::atomic<long> reads{0};

  // One reader waits for its views, the other takes them only when the map is free.
  auto reader = [&](bool waits) {
    TimeNs last_seen = 0;
    std::vector<Vec3> cells;
    while (!done.load()) {
      const auto view = waits ? std::optional(shared.read()) : shared.tryRead();
      if (!view) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const MapQuery& q = view->query();
      const TimeNs stamp = q.lastUpdateStamp();
      if (stamp < last_seen) ++inconsistent;
      last_seen = stamp;
      if (stamp > 0) {
        // The map holds exactly the frames up to the one that stamped it.
        const long k = stamp / kFramePeriod - 1;
        if (q.occupancy(q.indexOf(targetOf(k))) != Occupancy::Occupied) ++inconsistent;
        if (q.inflation(q.indexOf(targetOf(k))) != Inflation::Occupied) ++inconsistent;
        if (k + 1 < kFrames && q.occupancy(q.indexOf(targetOf(k + 1))) == Occupancy::Occupied) ++inconsistent;
        cells.clear();
        q.collectObstacleCells(Box(Vec3(-0.5, -0.7, -0.6), Vec3(1.5, 0.7, 0.7)),
                               ObstacleCells::OccupiedAndFrontier, cells);
      }
      ++reads;
      // A planner ten times faster than the real one's 100 Hz.
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  };
  std::thread r1(reader, true), r2(reader, false);
  for (int k = 0; k < kFrames; ++k) {
    shared.insertFrame(frameOf(k), pattern);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  while (reads.load() < 100) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  done = true;
  r1.join();
  r2.join();
  EXPECT_EQ(inconsistent.load(), 0);
  const auto view = shared.read();
  EXPECT_EQ(view.map().lastUpdateStamp(), kFrames * kFramePeriod);
  for (long k = 0; k < kFrames; ++k)
    EXPECT_EQ(view.map().occupancy(view.map().indexOf(targetOf(k))), Occupancy::Occupied) << k;
  EXPECT_EQ(countCounterMismatches(view.map()), 0);
}

TEST(SharedMap, TryReadGivesNoViewWhileTheWriterWaitsInsteadOfWaiting) {
  const msgs::Mid360Pattern pattern;
  SharedMap shared(smallMapConfig());
  shared.insertFrame(frameOf(0), pattern);
  std::thread writer;
  {
    const auto held = shared.read();
    // Readers share the map.
    ASSERT_TRUE(shared.tryRead().has_value());
    writer = std::thread([&] { shared.insertFrame(frameOf(1), pattern); });
    // Once the writer waits for the view held here, tryRead must refuse rather than queue behind
    // it: a read() would now wait for ever. Until then it may still give views, all of the first frame.
    bool refused = false;
    for (int i = 0; i < 10'000 && !refused; ++i) {
      if (const auto view = shared.tryRead()) {
        EXPECT_EQ(view->map().lastUpdateStamp(), kFramePeriod);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      } else {
        refused = true;
      }
    }
    EXPECT_TRUE(refused);
    EXPECT_EQ(held.map().lastUpdateStamp(), kFramePeriod);
  }
  writer.join();
  const auto view = shared.tryRead();
  ASSERT_TRUE(view.has_value());
  EXPECT_EQ(view->map().lastUpdateStamp(), 2 * kFramePeriod);
  EXPECT_EQ(view->map().occupancy(view->map().indexOf(targetOf(1))), Occupancy::Occupied);
}
