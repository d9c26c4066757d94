#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <vector>

#include "slopenav/msgs/mid360_pattern.hpp"

using namespace slopenav;
using slopenav::msgs::Mid360Pattern;

namespace {

// Share of 0.5 x 0.5 degree bins of the field of view hit by at least one beam in [0, duration).
double coverage(const Mid360Pattern& pattern, double duration_s) {
  const double bin = degToRad(0.5);
  const auto& c = pattern.config();
  const int az_bins = static_cast<int>(std::round(2 * kPi / bin));
  const int el_bins = static_cast<int>(std::ceil((c.elevation_max - c.elevation_min) / bin));
  std::vector<char> hit(static_cast<std::size_t>(az_bins * el_bins), 0);
  const std::uint64_t n = pattern.firstFiringAtOrAfter(fromSeconds(duration_s));
  for (std::uint64_t k = 0; k < n; ++k) {
    const TimeNs t = pattern.firingTime(k);
    const int line = pattern.firingLine(k);
    const int a = std::min(az_bins - 1, static_cast<int>(pattern.azimuth(t) / bin));
    const int e =
        std::clamp(static_cast<int>((pattern.elevation(t, line) - c.elevation_min) / bin), 0, el_bins - 1);
    hit[static_cast<std::size_t>(a * el_bins + e)] = 1;
  }
  double count = 0;
  for (char h : hit) count += h;
  return count / static_cast<double>(hit.size());
}

}  // namespace

TEST(Mid360Pattern, FieldOfViewRateAndLines) {
  const Mid360Pattern pattern;
  // 200,000 points per second over 4 interleaved lines.
  EXPECT_EQ(pattern.firstFiringAtOrAfter(kNsPerSecond), 200'000u);
  std::set<int> lines;
  double el_min = 1e9, el_max = -1e9, az_min = 1e9, az_max = -1e9;
  for (std::uint64_t k = 0; k < 200'000; ++k) {
    const TimeNs t = pattern.firingTime(k);
    const int line = pattern.firingLine(k);
    lines.insert(line);
    el_min = std::min(el_min, pattern.elevation(t, line));
    el_max = std::max(el_max, pattern.elevation(t, line));
    az_min = std::min(az_min, pattern.azimuth(t));
    az_max = std::max(az_max, pattern.azimuth(t));
    ASSERT_NEAR(pattern.direction(t, line).norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(lines.size(), 4u);
  EXPECT_NEAR(radToDeg(el_min), -7.0, 0.05);
  EXPECT_NEAR(radToDeg(el_max), 52.0, 0.05);
  EXPECT_LT(radToDeg(az_min), 0.5);
  EXPECT_GT(radToDeg(az_max), 359.5);
}

TEST(Mid360Pattern, CoverageFillsInOverAboutASecond) {
  const Mid360Pattern pattern;
  const double c01 = coverage(pattern, 0.1), c05 = coverage(pattern, 0.5), c1 = coverage(pattern, 1.0);
  // 20,000 beams in 0.1 s over 84,960 bins can cover at most 24 %; a non-repetitive pattern
  // keeps adding new bins, approaching the 1 - exp(-2.35) = 90 % of uniform random sampling.
  EXPECT_GT(c01, 0.18);
  EXPECT_LT(c01, 0.24);
  EXPECT_GT(c05, 0.60);
  EXPECT_GT(c1, 0.85);
  EXPECT_GT(c1, c05 + 0.1);
}

TEST(Mid360Pattern, IsNotPeriodicOverASecond) {
  const Mid360Pattern pattern;
  // The same firing slot one spin period later points elsewhere in elevation.
  const TimeNs spin = fromSeconds(1.0 / pattern.config().spin_rate_hz);
  int repeats = 0;
  for (int i = 1; i <= 170; ++i) {
    const TimeNs t = i * spin;
    if (std::fabs(pattern.elevation(t, 0) - pattern.elevation(0, 0)) < degToRad(0.25)) ++repeats;
  }
  EXPECT_LT(repeats, 10);
}

TEST(Mid360Pattern, DirectionIsAPureFunctionOfTimeAndLine) {
  const Mid360Pattern a, b;
  const TimeNs t = fromSeconds(3601.123456);
  EXPECT_EQ(a.direction(t, 2), b.direction(t, 2));
  EXPECT_NE(a.direction(t, 2), a.direction(t, 1));
}

TEST(Mid360Pattern, ConfigRejectsABandNarrowerThanTheFan) {
  const auto node = ConfigNode::fromString(
      "elevation_min_deg: 0\nelevation_max_deg: 5\nline_spacing_deg: 2\n", "lidar.yaml");
  EXPECT_THROW(msgs::Mid360PatternConfig::fromYaml(node), ConfigError);
}

TEST(Mid360Pattern, TheCodeDefaultsAreThoseOfLidarYaml) {
  // The simulator and the navigation stack read lidar.yaml; tests and synthetic benchmarks use
  // the defaults. Two patterns differing in the nod rate by 2.2e-4 Hz already disagree by a degree
  // of elevation after 45 s, so the two must be the same numbers.
  const auto file = msgs::Mid360PatternConfig::fromYaml(
      ConfigNode::loadFile(std::filesystem::path(SLOPENAV_CONFIG_DIR) / "lidar.yaml").child("pattern"));
  const msgs::Mid360PatternConfig defaults;
  EXPECT_EQ(file.lines, defaults.lines);
  EXPECT_EQ(file.points_per_second, defaults.points_per_second);
  EXPECT_EQ(file.spin_rate_hz, defaults.spin_rate_hz);
  EXPECT_EQ(file.nod_rate_hz, defaults.nod_rate_hz);
  EXPECT_EQ(file.elevation_min, defaults.elevation_min);
  EXPECT_EQ(file.elevation_max, defaults.elevation_max);
  EXPECT_EQ(file.line_spacing, defaults.line_spacing);
}
