#include "bench_lio_estimator.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lio_bench_flights.hpp"
#include "lio_sim_flight.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/common/tum.hpp"

namespace slopenav::bench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json summaryJson(const std::vector<double>& samples) {
  const Summary s = summarize(samples);
  return {{"median", s.median}, {"p99", s.p99}, {"max", s.max}, {"count", s.count}};
}

// JSON has no NaN: a figure that could not be computed is null.
nlohmann::json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double ratio(std::size_t numerator, std::size_t denominator) {
  return denominator > 0 ? static_cast<double>(numerator) / static_cast<double>(denominator) : 0.0;
}

nlohmann::json flightJson(const LioBenchFlight& f, const LioSimFlight& r, std::uint64_t seed) {
  const lio::LioStats& s = r.stats;
  return {
      {"name", f.name},
      {"description", f.description},
      {"scenario", f.scenario.name},
      {"seed", seed},
      {"flight_s", r.flight_s},
      {"length_m", r.length_m},
      {"max_speed_mps", r.max_speed_mps},
      {"max_yaw_rate_deg_s", radToDeg(r.max_yaw_rate)},
      {"max_body_rate_deg_s", radToDeg(r.max_body_rate)},
      {"contacts", r.contacts},
      {"ate_rmse_m", finiteOrNull(r.error.ate_rmse_m)},
      {"drift_percent", finiteOrNull(r.error.drift_percent)},
      {"trajectory_poses", r.error.pairs},
      {"odometry_position_error_m",
       {{"median", finiteOrNull(median(r.odometry_errors_m))},
        {"p95", finiteOrNull(quantile(r.odometry_errors_m, 0.95))},
        {"max", finiteOrNull(r.odometry_errors_m.empty() ? kNaN
                                                         : *std::max_element(r.odometry_errors_m.begin(),
                                                                             r.odometry_errors_m.end()))}}},
      {"scan_ms", summaryJson(s.scan_ms)},
      {"registration_ms_median", finiteOrNull(median(s.registration_ms))},
      {"map_ms_median", finiteOrNull(median(s.map_ms))},
      {"odom_rate_hz", r.odometryRateHz()},
      {"odometry_latency_ms", summaryJson(s.odometry_latency_ms)},
      {"frames",
       {{"received", s.frames_received},
        {"processed", s.frames_processed},
        {"dropped", s.framesDropped()},
        {"invalid_returns_per_frame", ratio(s.invalid_returns, s.frames_processed)},
        {"registered_points_per_frame", ratio(s.registered_points_total, s.frames_processed)}}},
      {"updates",
       {{"applied", s.updates},
        {"skipped", s.updates_skipped},
        {"not_converged", s.updates_not_converged},
        {"degenerate", s.degenerate_updates},
        {"iterations_per_update", ratio(s.iterations, s.updates)},
        {"searches_per_update", ratio(s.searches, s.updates)}}},
      {"map_points", s.map_points},
      {"wall_s", r.wall_s},
      {"realtime_factor", r.wall_s > 0.0 ? r.flight_s / r.wall_s : 0.0},
  };
}

}  // namespace

nlohmann::json benchLioEstimator(const LioEstimatorBenchOptions& options) {
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(options.config_dir);
  const lio::LioConfig lio_config = loadConfigFile<lio::LioConfig>(options.config_dir / "lio.yaml");
  if (!options.tum_dir.empty()) std::filesystem::create_directories(options.tum_dir);

  nlohmann::json flights = nlohmann::json::array();
  std::vector<double> scan_ms, latency_ms;
  double worst_ate = 0.0, worst_drift = 0.0, lowest_rate = std::numeric_limits<double>::infinity();
  for (const LioBenchFlight& f : lioBenchFlights(options.config_dir, options.max_flight_s)) {
    spdlog::info("bench lio: {} flight ({}), {:.0f} s", f.name, f.scenario.name, toSeconds(f.duration));
    const LioSimFlight r = flyLioOnSimulator(f.scenario, sim_config, lio_config, options.seed, f.duration);
    flights.push_back(flightJson(f, r, options.seed));
    spdlog::info("bench lio: {}: {:.1f} m, ATE {:.4f} m, drift {:.3f} %, scan median {:.2f} ms", f.name,
                 r.length_m, r.error.ate_rmse_m, r.error.drift_percent, median(r.stats.scan_ms));
    if (!options.tum_dir.empty()) {
      writeTum(options.tum_dir / (f.name + "_estimate.tum"), r.estimate);
      writeTum(options.tum_dir / (f.name + "_truth.tum"), r.truth);
    }
    // A flight without a figure makes the whole figure unknown (NaN propagates through max).
    worst_ate = std::isnan(r.error.ate_rmse_m) ? kNaN : std::max(worst_ate, r.error.ate_rmse_m);
    worst_drift = std::isnan(r.error.drift_percent) ? kNaN : std::max(worst_drift, r.error.drift_percent);
    lowest_rate = std::min(lowest_rate, r.odometryRateHz());
    scan_ms.insert(scan_ms.end(), r.stats.scan_ms.begin(), r.stats.scan_ms.end());
    latency_ms.insert(latency_ms.end(), r.stats.odometry_latency_ms.begin(),
                      r.stats.odometry_latency_ms.end());
  }
  const Summary latency = summarize(latency_ms);
  return {
      {"ate_rmse_m", finiteOrNull(worst_ate)},
      {"drift_percent", finiteOrNull(worst_drift)},
      {"scan_ms_median", finiteOrNull(median(scan_ms))},
      {"scan_ms_p99", finiteOrNull(quantile(scan_ms, 0.99))},
      {"odom_rate_hz", std::isfinite(lowest_rate) ? lowest_rate : 0.0},
      {"odometry_latency_ms", {{"median", latency.median}, {"p99", latency.p99}, {"max", latency.max}}},
      {"flights", flights},
  };
}

}  // namespace slopenav::bench
