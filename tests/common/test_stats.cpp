#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/stats.hpp"

TEST(Stats, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{5, 1, 4, 2, 3};
  EXPECT_DOUBLE_EQ(slopenav::median(v), 3.0);
  EXPECT_DOUBLE_EQ(slopenav::quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(slopenav::quantile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(slopenav::quantile(v, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(slopenav::quantile({1.0, 2.0}, 0.5), 1.5);
  EXPECT_TRUE(std::isnan(slopenav::median({})));
}

TEST(Stats, SummaryAndRms) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const auto s = slopenav::summarize(v);
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.median, 50.5);
  EXPECT_NEAR(s.p99, 99.01, 1e-9);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(slopenav::rms({3.0, -3.0}), 3.0);
}

TEST(Stats, TheStreamingSummaryAgreesWithTheExactOneWithinItsRelativeError) {
  // Log-normal compute times over several decades, against the exact order statistics.
  slopenav::Rng rng(7);
  std::vector<double> samples;
  slopenav::StreamingSummary streaming;
  for (int i = 0; i < 20000; ++i) {
    const double v = std::exp(rng.normal(0.0, 2.0));  // ~0.002 ms ... ~3000 ms
    samples.push_back(v);
    streaming.add(v);
  }
  const double e = slopenav::StreamingSummary::kRelativeError;
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());
  for (double q : {0.0, 0.1, 0.5, 0.9, 0.99, 1.0}) {
    // The streaming quantile is the order statistic of rank floor(q (n - 1)), within e.
    const double exact = sorted[static_cast<std::size_t>(std::floor(q * (sorted.size() - 1)))];
    EXPECT_NEAR(streaming.quantile(q), exact, e * exact) << q;
  }
  const slopenav::Summary exact = slopenav::summarize(samples);
  const slopenav::Summary s = streaming.summary();
  EXPECT_EQ(s.count, exact.count);
  EXPECT_NEAR(s.mean, exact.mean, 1e-9 * exact.mean);
  EXPECT_DOUBLE_EQ(s.max, exact.max);
  EXPECT_DOUBLE_EQ(streaming.last(), samples.back());
}

TEST(Stats, TheStreamingSummaryRejectsWhatIsNotATimeAndClampsTheExtremes) {
  slopenav::StreamingSummary s;
  EXPECT_TRUE(std::isnan(s.quantile(0.5)));
  s.add(std::nan(""));
  s.add(-1.0);
  s.add(std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.count(), 0u);
  EXPECT_EQ(s.rejected(), 3u);
  s.add(0.0);  // below the smallest bucket: counted there, and reported as the sample itself
  s.add(1e9);  // above the largest
  EXPECT_EQ(s.count(), 2u);
  EXPECT_DOUBLE_EQ(s.quantile(0.0), 0.0);
  EXPECT_DOUBLE_EQ(s.quantile(1.0), 1e9);
}
