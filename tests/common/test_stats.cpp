#include <gtest/gtest.h>

#include <cmath>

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
