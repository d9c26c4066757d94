#include "bench_lio.hpp"

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench_lio_estimator.hpp"
#include "kdtree_bench.hpp"
#include "machine_load.hpp"
#include "slopenav/cli/options.hpp"

namespace slopenav::bench {

namespace {

// The targets of issue 5 on this machine.
constexpr double kAteTargetM = 0.05;
constexpr double kScanMedianTargetMs = 5.0;
constexpr double kOdometryRateTargetHz = 200.0;
constexpr double kKdTreeSpeedupTarget = 2.0;

struct BenchLioOptions {
  bool json = false;
  LioEstimatorBenchOptions estimator;
  KdTreeBenchOptions kdtree;
  bool skip_static = false;
  bool skip_flights = false;
  bool skip_kdtree = false;
  std::optional<double> max_flight_s;  // absent: whole flights
};

void runBenchLio(BenchLioOptions o, const std::filesystem::path& config_dir) {
  o.estimator.config_dir = config_dir;
  o.estimator.max_flight_s = o.max_flight_s.value_or(0.0);
  o.kdtree.run_static_rebuild = !o.skip_static;
  nlohmann::json result;
  result["load_average_before"] = loadAverage();
  nlohmann::json targets = {{"ate_rmse_m", kAteTargetM},
                            {"scan_ms_median", kScanMedianTargetMs},
                            {"odom_rate_hz", kOdometryRateTargetHz},
                            {"kdtree_speedup_vs_nanoflann", kKdTreeSpeedupTarget}};
  nlohmann::json met;
  if (!o.skip_flights) {
    const nlohmann::json e = benchLioEstimator(o.estimator);
    result.update(e);
    met["ate_rmse_m"] = e["ate_rmse_m"].is_number() && e["ate_rmse_m"].get<double>() < kAteTargetM;
    met["scan_ms_median"] =
        e["scan_ms_median"].is_number() && e["scan_ms_median"].get<double>() < kScanMedianTargetMs;
    met["odom_rate_hz"] = e["odom_rate_hz"].get<double>() >= kOdometryRateTargetHz;
  }
  if (!o.skip_kdtree) {
    spdlog::info("bench lio: kd-tree against nanoflann{}",
                 o.skip_static ? " (without the static rebuild)" : "");
    const nlohmann::json k = benchKdTree(o.kdtree);
    for (const char* key : {"kdtree_total_ms", "nanoflann_dynamic_total_ms", "nanoflann_static_total_ms",
                            "kdtree_speedup_vs_nanoflann", "knn_mismatches_vs_bruteforce"}) {
      result[key] = k.at(key);
    }
    result["kdtree"] = k;
    met["kdtree_speedup_vs_nanoflann"] =
        k.at("kdtree_speedup_vs_nanoflann").get<double>() >= kKdTreeSpeedupTarget &&
        k.at("knn_mismatches_vs_bruteforce") == 0;
  }
  result["targets"] = targets;
  result["targets_met"] = met;
  result["load_average_after"] = loadAverage();
  std::cout << (o.json ? result.dump() : result.dump(2)) << std::endl;
}

}  // namespace

void addBenchLioCommand(CLI::App& bench_group, const std::filesystem::path& config_dir) {
  auto options = std::make_shared<BenchLioOptions>();
  CLI::App* cmd = bench_group.add_subcommand(
      "lio", "the LIO on simulated flights and the kd-tree against nanoflann (JSON on stdout)");
  cmd->add_flag("--json", options->json, "one-line JSON (the default is indented JSON)");
  cli::addSeed(*cmd, "--seed", options->estimator.seed, "seed of the simulator's noise, wind and pilot");
  cli::addNumber(*cmd, "--max-flight-s", options->max_flight_s, "cut every flight to this many seconds",
                 Range::closed(2.0, 1000.0));
  cmd->add_option("--tum-dir", options->estimator.tum_dir,
                  "write the estimated and true trajectories here (TUM)");
  cmd->add_flag("--skip-static", options->skip_static, "skip the kd-tree's static nanoflann peer (~30 s)");
  cmd->add_flag("--skip-flights", options->skip_flights, "only the kd-tree part");
  cmd->add_flag("--skip-kdtree", options->skip_kdtree, "only the flights");
  cli::addInteger(*cmd, "--kdtree-rounds", options->kdtree.rounds, "rounds of the kd-tree workload", 1,
                  100'000);
  cli::addInteger(*cmd, "--kdtree-repetitions", options->kdtree.repetitions,
                  "runs of our tree and of nanoflann's dynamic index; the fastest of each counts", 1, 100);
  cmd->callback([options, &config_dir] { runBenchLio(*options, config_dir); });
}

}  // namespace slopenav::bench
