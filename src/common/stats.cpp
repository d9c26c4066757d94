#include "slopenav/common/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace slopenav {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  return values[lo] + frac * (values[hi] - values[lo]);
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double rms(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  s.mean = mean(values);
  s.median = quantile(values, 0.5);
  s.p99 = quantile(values, 0.99);
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

namespace {

// The logarithm of StreamingSummary's bucket ratio r = (1 + e)^2.
const double kLogRatio = 2.0 * std::log1p(StreamingSummary::kRelativeError);

}  // namespace

std::size_t StreamingSummary::bucketOf(double value) {
  if (!(value > kSmallest)) return 0;
  const double i = std::floor(std::log(value / kSmallest) / kLogRatio);
  return std::min(static_cast<std::size_t>(i), kBuckets - 1);
}

double StreamingSummary::centreOf(std::size_t bucket) {
  return kSmallest * std::exp((static_cast<double>(bucket) + 0.5) * kLogRatio);
}

void StreamingSummary::add(double value) {
  if (!std::isfinite(value) || value < 0.0) {
    ++rejected_;
    return;
  }
  ++buckets_[bucketOf(value)];
  min_ = count_ == 0 ? value : std::min(min_, value);
  max_ = std::max(max_, value);
  ++count_;
  sum_ += value;
  last_ = value;
}

double StreamingSummary::quantile(double q) const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // The order statistic of rank floor(q (n - 1)), as quantile() takes for its lower neighbour.
  const auto rank =
      static_cast<std::size_t>(std::floor(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1)));
  if (rank == 0) return min_;  // the extremes are kept exactly
  if (rank + 1 == count_) return max_;
  std::size_t seen = 0;
  for (std::size_t i = 0; i < kBuckets; ++i) {
    seen += buckets_[i];
    if (seen > rank) return std::clamp(centreOf(i), min_, max_);
  }
  return max_;
}

Summary StreamingSummary::summary() const {
  Summary s;
  s.count = count_;
  if (count_ == 0) return s;
  s.mean = sum_ / static_cast<double>(count_);
  s.median = quantile(0.5);
  s.p99 = quantile(0.99);
  s.max = max_;
  return s;
}

}  // namespace slopenav
