// What the paper's enhancements change for a user: thin obstacles appear at once and are
// inflated, the sky becomes Known Free only through infinite points, and the blind points in
// front of a close net do not erase it.

#include <gtest/gtest.h>

#include "map_test_support.hpp"

using namespace slopenav;
using namespace slopenav::mapping;
using namespace slopenav::mapping::test;

namespace {

// Distance along a beam to a vertical cylinder (axis through `center`, z in [z0, z1]).
std::optional<double> cylinderRange(const Vec3& o, const Vec3& d, const Vec2& center, double radius,
                                    double z0, double z1) {
  const Vec2 m = o.head<2>() - center;
  const Vec2 dh = d.head<2>();
  const double a = dh.squaredNorm(), b = m.dot(dh), c = m.squaredNorm() - radius * radius;
  const double disc = b * b - a * c;
  if (a < 1e-12 || disc < 0.0) return std::nullopt;
  const double s = (-b - std::sqrt(disc)) / a;
  const double z = o.z() + s * d.z();
  if (s <= 0.0 || z < z0 || z > z1) return std::nullopt;
  return s;
}

// The Mid-360's near-range loss (the paper's figure): 80 % of the returns at 0.1 m, 10 % at
// 1 m, none beyond; decided per firing by a hash, so it is deterministic.
bool lostToBlindEffect(double range, std::uint64_t firing) {
  const double loss = range >= 1.0 ? 0.0 : 0.8 - 0.7 * std::max(range - 0.1, 0.0) / 0.9;
  return unitFromHash(hashOf(firing, 77)) < loss;
}

int countCells(const OccupancyMap& map, const Vec3i& lo, const Vec3i& hi, Occupancy state) {
  int n = 0;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) n += map.occupancy(Vec3i(x, y, z)) == state ? 1 : 0;
  return n;
}

}  // namespace

TEST(Enhancements, ThinWireFiveMetresAwayIsOccupiedAfterOneFrameAndInflated) {
  const msgs::Mid360Pattern pattern;
  const MapConfig config;  // the field defaults: 0.1 m cells, r_occ = 0.3 m
  OccupancyMap map(config);
  const Vec2 wire(5.0, 0.03);
  const double radius = 0.01;  // a 2 cm wire
  const Pose pose = poseAt(Vec3(0.0, 0.0, 1.0));
  const auto frame = scanFrame(pattern, pose, 0, [&](const Vec3& o, const Vec3& d) {
    return cylinderRange(o, d, wire, radius, -1.0, 4.0);
  });
  ASSERT_GT(frame.points.size(), 0u);
  map.insertFrame(frame, pattern);
  std::vector<Vec3> occupied;
  map.collectOccupiedCells(map.windowBounds(), occupied);
  ASSERT_GE(occupied.size(), 1u) << "the wire is not in the map after one frame";
  const auto ball = ballByDefinition(config.inflation.r_occ, config.resolution);
  for (const Vec3& c : occupied) {
    // Only the wire's cells.
    EXPECT_LT((c.head<2>() - wire).norm(), 0.1);
    // Its Occupied Inflation around it, out to r_occ.
    for (const Vec3i& d : ball) EXPECT_EQ(map.inflation(map.indexOf(c) + d), Inflation::Occupied);
  }
  // No Occupied Inflation beyond r_occ of the wire's cells: the planner sees a free gap.
  const Vec3i beside = map.indexOf(Vec3(wire.x(), wire.y() + 0.6, 1.0));
  EXPECT_NE(map.inflation(beside), Inflation::Occupied);
}

TEST(Enhancements, SkyBecomesFreeOnlyThroughInfinitePoints) {
  const msgs::Mid360Pattern pattern;
  MapConfig with;
  MapConfig without;
  without.infinite_points.enabled = false;
  OccupancyMap map_with(with), map_without(without);
  // Low over flat ground, which the Mid-360 (-7 degrees at the lowest) sees from 4 m on.
  const Pose pose = poseAt(Vec3(0.05, 0.05, 0.55));
  for (int k = 0; k < 10; ++k) {
    const auto frame = scanFrame(pattern, pose, k * kFramePeriod,
                                 [](const Vec3& o, const Vec3& d) { return groundRange(o, d, 0.05); });
    const FrameStats sw = map_with.insertFrame(frame, pattern);
    const FrameStats so = map_without.insertFrame(frame, pattern);
    EXPECT_GT(sw.infinite_points, frame.invalid.size() * 9 / 10);  // nothing near: all infinite
    EXPECT_EQ(sw.blind_points, 0u);
    EXPECT_EQ(so.invalid_ignored, frame.invalid.size());
  }
  // Sky cells: 2-4 m from the sensor, 15-45 degrees above its horizon, inside the window.
  int sky = 0, free_with = 0, unknown_without = 0;
  const RingWindow& w = map_with.window();
  for (std::uint32_t slot = 0; slot < w.cellCount(); ++slot) {
    const Vec3i idx = w.indexOfSlot(slot);
    const Vec3 v = map_with.centerOf(idx) - pose.position;
    const double elevation = std::atan2(v.z(), v.head<2>().norm());
    if (v.norm() < 2.0 || v.norm() > 4.0 || elevation < degToRad(15.0) || elevation > degToRad(45.0))
      continue;
    ++sky;
    free_with += map_with.occupancy(idx) == Occupancy::Free ? 1 : 0;
    unknown_without += map_without.occupancy(idx) == Occupancy::Unknown ? 1 : 0;
  }
  ASSERT_GT(sky, 1000);
  EXPECT_GT(free_with, sky * 9 / 10) << free_with << " of " << sky;
  EXPECT_EQ(unknown_without, sky);
  // The ground is mapped either way.
  const Vec3i lo = map_with.indexOf(Vec3(-10.0, -10.0, 0.05)), hi = map_with.indexOf(Vec3(10.0, 10.0, 0.05));
  const int ground = countCells(map_with, lo, hi, Occupancy::Occupied);
  EXPECT_GT(ground, 1000);
  EXPECT_EQ(countCells(map_without, lo, hi, Occupancy::Occupied), ground);
}

// A net (or cloth) 0.65 m in front of the hovering drone, first seen from 2 m. From 0.65 m the
// Mid-360 loses 41 % of its returns (the paper's figure), and in the worst case all of them.
// Cast as infinite points, those invalid returns would erase the net and claim free space
// behind it; recognised as blind points, they leave both as they were.
TEST(Enhancements, NetSeenFromCloseIsNotErasedByBlindPoints) {
  const msgs::Mid360Pattern pattern;
  const double net_x = 0.65;
  auto netRange = [&](const Vec3& o, const Vec3& d) -> std::optional<double> {
    if (d.x() <= 1e-9) return std::nullopt;
    const double s = (net_x - o.x()) / d.x();
    const Vec3 p = o + s * d;
    if (std::fabs(p.y()) > 1.5 || std::fabs(p.z()) > 1.5) return std::nullopt;
    return s;
  };
  auto lostAll = [](double range, std::uint64_t) { return range < 1.0; };
  MapConfig without_check_config;
  without_check_config.infinite_points.blind_check_range = 0.0;
  OccupancyMap checked{MapConfig{}}, unchecked(without_check_config);
  const Pose far = poseAt(Vec3(-1.35, 0.0, 0.0)), close = poseAt(Vec3(0.0, 0.0, 0.0));
  // The net's cells (x = 0.65 m, |y| <= 0.3 m, z in [0, 0.3] m) and the space behind it.
  const Vec3i lo = checked.indexOf(Vec3(net_x, -0.3, 0.0)), hi = checked.indexOf(Vec3(net_x, 0.3, 0.3));
  const Vec3i behind_lo = checked.indexOf(Vec3(net_x + 0.2, -0.3, 0.0)),
              behind_hi = checked.indexOf(Vec3(2.0, 0.3, 0.3));
  const int cells = (hi - lo + Vec3i::Ones()).prod();
  int k = 0;
  for (; k < 10; ++k) {
    const auto frame = scanFrame(pattern, far, k * kFramePeriod, netRange, lostToBlindEffect);
    checked.insertFrame(frame, pattern);
    unchecked.insertFrame(frame, pattern);
  }
  ASSERT_EQ(countCells(checked, lo, hi, Occupancy::Occupied), cells);
  ASSERT_EQ(countCells(checked, behind_lo, behind_hi, Occupancy::Free), 0);

  std::size_t blind = 0;
  for (; k < 40; ++k) {  // 1 s at 0.65 m with the paper's loss
    const auto frame = scanFrame(pattern, close, k * kFramePeriod, netRange, lostToBlindEffect);
    blind += checked.insertFrame(frame, pattern).blind_points;
    unchecked.insertFrame(frame, pattern);
  }
  EXPECT_GT(blind, 1000u);
  EXPECT_EQ(countCells(checked, lo, hi, Occupancy::Occupied), cells);
  for (; k < 60; ++k) {  // the worst case: every return of the net lost
    const auto frame = scanFrame(pattern, close, k * kFramePeriod, netRange, lostAll);
    checked.insertFrame(frame, pattern);
    unchecked.insertFrame(frame, pattern);
  }
  EXPECT_EQ(countCells(checked, lo, hi, Occupancy::Occupied), cells);
  EXPECT_EQ(countCells(checked, behind_lo, behind_hi, Occupancy::Free), 0);
  // Without the blind check the same frames erase the net and clear the space behind it.
  EXPECT_LT(countCells(unchecked, lo, hi, Occupancy::Occupied), cells / 10);
  EXPECT_GT(countCells(unchecked, behind_lo, behind_hi, Occupancy::Free),
            (behind_hi - behind_lo + Vec3i::Ones()).prod() / 2);
}

// A sensor of another make: two lines, one straight up, one horizontal and turning once a
// second. The map recovers the beams of its invalid returns through the pattern it is given,
// not through the Mid-360 model.
class UpAndAroundPattern final : public msgs::BeamPattern {
 public:
  int lines() const override { return 2; }
  Vec3 direction(TimeNs t, int line) const override {
    if (line == 0) return Vec3::UnitZ();
    const double a = 2.0 * kPi * toSeconds(t);
    return {std::cos(a), std::sin(a), 0.0};
  }
};

TEST(Enhancements, InvalidReturnsAreRecoveredThroughAnyBeamPattern) {
  const UpAndAroundPattern pattern;
  OccupancyMap map(MapConfig{});
  const Vec3 sensor(0.05, 0.05, 0.05);
  // A frame of a quarter of a second: at its end line 1 looks along +y. A return on a line the
  // pattern does not have is counted, not used.
  constexpr TimeNs kQuarter = 250'000'000;
  msgs::RegisteredFrame frame;
  frame.stamp = kQuarter;
  frame.sensor_trajectory = {{0, poseAt(sensor)}, {kQuarter, poseAt(sensor)}};
  frame.invalid = {{0, 0}, {kQuarter, 1}, {0, 2}};
  const FrameStats stats = map.insertFrame(frame, pattern);
  EXPECT_EQ(stats.infinite_points, 2u);
  EXPECT_EQ(stats.invalid_bad_line, 1u);
  // Free along both beams up to the ray length (or the window's top), Unknown beside them.
  for (double s = 0.5; s < 5.5; s += 0.5) {
    EXPECT_EQ(map.occupancy(map.indexOf(sensor + s * Vec3::UnitZ())), Occupancy::Free) << "up " << s;
    EXPECT_EQ(map.occupancy(map.indexOf(sensor + s * Vec3::UnitY())), Occupancy::Free) << "along +y " << s;
    EXPECT_EQ(map.occupancy(map.indexOf(sensor + s * Vec3::UnitX())), Occupancy::Unknown) << "along +x " << s;
  }
  EXPECT_EQ(map.occupancy(map.indexOf(sensor + 9.5 * Vec3::UnitY())), Occupancy::Free);
}
