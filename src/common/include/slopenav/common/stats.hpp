#pragma once
// Order statistics for timings and metrics.

#include <vector>

namespace slopenav {

/// The q-quantile (q in [0, 1]) by linear interpolation between order statistics; NaN when empty.
double quantile(std::vector<double> values, double q);
inline double median(std::vector<double> values) { return quantile(std::move(values), 0.5); }
double mean(const std::vector<double>& values);
double rms(const std::vector<double>& values);

/// Summary of a set of samples (e.g. per-call compute times in milliseconds).
struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};
Summary summarize(const std::vector<double>& values);

}  // namespace slopenav
