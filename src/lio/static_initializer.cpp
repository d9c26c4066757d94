#include "slopenav/lio/static_initializer.hpp"

#include <cmath>

namespace slopenav::lio {

namespace {

// Plausible norms of the mean specific force at rest, per unit (generous: a tilted, vibrating,
// miscalibrated sensor still falls inside, free fall or a spike does not).
constexpr double kMinNormInG = 0.5;
constexpr double kMaxNormInG = 2.0;
constexpr double kMinNormInMps2 = 0.5 * kGravity;
constexpr double kMaxNormInMps2 = 2.0 * kGravity;

}  // namespace

StaticInitConfig StaticInitConfig::fromYaml(const ConfigNode& node) {
  StaticInitConfig c;
  node.read("samples", c.samples, 10, 10000);
  node.read("max_accel_std_ratio", c.max_accel_std_ratio, Range::positive());
  node.read("max_gyro_std", c.max_gyro_std, Range::positive());
  node.read("max_gyro_mean", c.max_gyro_mean, Range::positive());
  node.read("max_norm_error", c.max_norm_error, Range{0.0, 0.5, true, false});
  return c;
}

StaticInitializer::StaticInitializer(const StaticInitConfig& config)
    : config_(config), window_(static_cast<std::size_t>(config.samples)) {}

std::optional<ImuInitialisation> StaticInitializer::add(const msgs::ImuSample& sample) {
  window_[next_] = sample;
  next_ = (next_ + 1) % window_.size();
  count_ = std::min(count_ + 1, window_.size());
  if (count_ < window_.size()) return std::nullopt;

  const double n = static_cast<double>(window_.size());
  Vec3 acc_mean = Vec3::Zero(), gyro_mean = Vec3::Zero();
  for (const auto& s : window_) {
    acc_mean += s.linear_acceleration;
    gyro_mean += s.angular_velocity;
  }
  acc_mean /= n;
  gyro_mean /= n;
  Vec3 acc_var = Vec3::Zero(), gyro_var = Vec3::Zero();
  for (const auto& s : window_) {
    acc_var += (s.linear_acceleration - acc_mean).cwiseAbs2();
    gyro_var += (s.angular_velocity - gyro_mean).cwiseAbs2();
  }
  acc_var /= n;
  gyro_var /= n;

  const double norm = acc_mean.norm();
  const bool in_g = norm >= kMinNormInG && norm <= kMaxNormInG;
  const bool in_mps2 = norm >= kMinNormInMps2 && norm <= kMaxNormInMps2;
  const double one_g = in_g ? 1.0 : kGravity;
  const bool is_static = (in_g || in_mps2) && std::abs(norm / one_g - 1.0) <= config_.max_norm_error &&
                         acc_var.cwiseSqrt().maxCoeff() <= config_.max_accel_std_ratio * norm &&
                         gyro_var.cwiseSqrt().maxCoeff() <= config_.max_gyro_std &&
                         gyro_mean.norm() <= config_.max_gyro_mean;
  if (!is_static) {
    ++rejected_windows_;
    return std::nullopt;
  }

  ImuInitialisation init;
  init.stamp = sample.stamp;
  init.up_in_imu = acc_mean / norm;
  init.gyro_bias = gyro_mean;
  init.accel_scale = kGravity / norm;
  init.unit = in_g ? AccelUnit::StandardGravity : AccelUnit::MetresPerSecondSquared;
  init.last_reading = {sample.stamp, sample.angular_velocity, sample.linear_acceleration * init.accel_scale};
  return init;
}

}  // namespace slopenav::lio
