#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "slopenav/vehicle/wind_model.hpp"
#include "strict_load.hpp"

namespace slopenav::vehicle {
namespace {

TEST(WindModel, MeanAndGustStatisticsOverALongRun) {
  WindParams p;
  p.mean_velocity_mps = Vec3(7.0, -2.0, 0.0);
  p.gust_std_mps = Vec3(1.5, 1.5, 0.5);
  p.gust_correlation_time_s = Vec3(2.0, 2.0, 1.0);
  WindModel wind(p, 11);
  const double duration = 4000.0, step = 0.1;
  const int n = static_cast<int>(duration / step);
  std::vector<Vec3> v(n);
  for (int k = 0; k < n; ++k) v[k] = wind.velocityAt(fromSeconds(k * step));
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : v) mean += x;
  mean /= n;
  Vec3 var = Vec3::Zero();
  for (const Vec3& x : v) var += (x - mean).cwiseAbs2();
  const Vec3 stddev = (var / (n - 1)).cwiseSqrt();
  for (int axis = 0; axis < 3; ++axis) {
    // ~duration / (2 tau) = 1000+ independent values per axis: the mean is within 0.15 sigma
    // and the std within 10 % (about 3 standard errors).
    EXPECT_NEAR(mean[axis], p.mean_velocity_mps[axis], 0.15 * p.gust_std_mps[axis]) << axis;
    EXPECT_NEAR(stddev[axis] / p.gust_std_mps[axis], 1.0, 0.10) << axis;
  }
  // Correlation at one correlation time is 1/e.
  const int lag = static_cast<int>(p.gust_correlation_time_s.x() / step);
  double c = 0.0;
  for (int k = 0; k + lag < n; ++k) c += (v[k].x() - mean.x()) * (v[k + lag].x() - mean.x());
  c /= (n - lag) * var.x() / (n - 1);
  EXPECT_NEAR(c, std::exp(-1.0), 0.08);
}

TEST(WindModel, ValueDependsOnTimeAloneNotOnTheCallPattern) {
  WindParams p;
  p.gust_std_mps = Vec3(2.0, 2.0, 1.0);
  WindModel fine(p, 5), coarse(p, 5);
  for (TimeNs t = 0; t <= fromSeconds(10.0); t += 1'000'000) {
    const Vec3 a = fine.velocityAt(t);
    if (t % 33'000'000 == 0) {
      EXPECT_EQ(a, coarse.velocityAt(t));
    }
  }
  WindModel other_seed(p, 6);
  EXPECT_NE(other_seed.velocityAt(fromSeconds(10.0)), WindModel(p, 5).velocityAt(fromSeconds(10.0)));
}

TEST(WindModel, CalmByDefaultAndConfigurableTo7mps) {
  WindModel calm(WindParams{}, 1);
  EXPECT_EQ(calm.velocityAt(fromSeconds(3.0)), Vec3::Zero());
  const ConfigNode node =
      ConfigNode::fromString("mean_velocity_mps: [7, 0, 0]\ngust_std_mps: [1, 1, 0.3]", "wind.yaml");
  const WindParams p = WindParams::fromYaml(node);
  node.finish();
  EXPECT_EQ(p.mean_velocity_mps, Vec3(7, 0, 0));
}

TEST(WindModel, TimeGoingBackIsAnError) {
  WindParams p;
  p.gust_std_mps = Vec3::Ones();
  WindModel wind(p, 1);
  wind.velocityAt(fromSeconds(1.005));
  EXPECT_NO_THROW(wind.velocityAt(fromSeconds(1.001)));  // within the current grid interval
  EXPECT_THROW(wind.velocityAt(fromSeconds(0.5)), std::invalid_argument);
  EXPECT_THROW(wind.velocityAt(-1), std::invalid_argument);
}

TEST(WindParams, ConfigErrors) {
  const auto load = [](const std::string& text) { testing::loadStrict<WindParams>(text, "wind.yaml"); };
  EXPECT_THROW(load("gust_std_mps: [-1, 0, 0]"), ConfigError);
  EXPECT_THROW(load("gust_correlation_time_s: [0, 1, 1]"), ConfigError);
  EXPECT_THROW(load("mean_velocity_mps: [40, 0, 0]"), ConfigError);
  EXPECT_THROW(load("speed: 3"), ConfigError);
}

}  // namespace
}  // namespace slopenav::vehicle
