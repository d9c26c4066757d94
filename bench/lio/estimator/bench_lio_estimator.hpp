#pragma once
// The estimator part of `slopenav bench lio`: the LIO of config/lio.yaml on the simulated
// flights of lio_bench_flights.hpp, with the figures of issue 5 per flight and over all flights.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace slopenav::bench {

struct LioEstimatorBenchOptions {
  std::filesystem::path config_dir;  ///< lio.yaml, the simulator's files and the scenarios
  std::uint64_t seed = 1;            ///< of the simulator's noise, wind and pilot
  double max_flight_s = 0.0;         ///< cut every flight to this long (<= 0: whole flights)
  std::filesystem::path tum_dir;     ///< when set, <flight>_estimate.tum and <flight>_truth.tum go here
};

/// Fields: flights (per flight: length, speeds, ATE, drift, odometry error, scan time, rate,
/// latency, the odometry's counters), and over all flights ate_rmse_m and drift_percent (the
/// worst flight), scan_ms_median and scan_ms_p99 (all frames), odom_rate_hz (the lowest flight),
/// odometry_latency_ms {median, p99, max} (all outputs).
nlohmann::json benchLioEstimator(const LioEstimatorBenchOptions& options);

}  // namespace slopenav::bench
