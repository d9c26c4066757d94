#include "bench_map.hpp"

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "machine_load.hpp"
#include "map_benchmark.hpp"
#include "simulated_flight.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/config.hpp"
#include "synthetic_flight.hpp"

namespace slopenav::bench {

namespace {

struct BenchMapOptions {
  bool json = false;
  std::string source = "simulator";
  std::string config_dir = SLOPENAV_CONFIG_DIR;
  std::string map_config = std::string(SLOPENAV_CONFIG_DIR) + "/map.yaml";
  std::string lidar_config = std::string(SLOPENAV_CONFIG_DIR) + "/lidar.yaml";
  std::string scenario = "mavic-bench";
  std::optional<double> duration;  // absent: the source's own length
  double speed = 2.0;
  std::optional<std::uint64_t> seed;  // absent: the source's own seed
  bool no_octomap = false;
  bool paced = false;
  std::optional<int> threads;  // absent: the map configuration's
  std::string frames_csv;
};

void runBenchMap(const BenchMapOptions& o) {
  const ConfigNode map_node = ConfigNode::loadFile(o.map_config);
  mapping::MapConfig config = mapping::MapConfig::fromYaml(map_node);
  map_node.finish();
  if (o.threads) {
    config.threads = *o.threads;
    if (auto v = config.check()) throw ConfigError("--threads: " + v->what);
  }

  MapBenchmarkOptions options;
  options.source = o.source;
  options.run_octomap = !o.no_octomap;
  options.paced = o.paced;
  options.frames_csv = o.frames_csv;
  nlohmann::json result;
  if (o.source == "simulator") {
    SimulatedFlightConfig flight;
    flight.scenario = o.scenario;
    flight.config_dir = o.config_dir;
    flight.speed = o.speed;
    flight.duration = o.duration.value_or(0.0);
    flight.seed = o.seed;
    const SimulatedFlight recorded = recordSimulatedFlight(flight);
    options.scenario = recorded.scenario;
    result = runMapBenchmark(recorded.frames, config, recorded.pattern, options);
    result["straight_run_m"] = recorded.run.length();
    result["contacts"] = recorded.contacts;
  } else {
    const ConfigNode lidar_node = ConfigNode::loadFile(o.lidar_config);
    msgs::Mid360PatternConfig pattern_config;
    if (auto p = lidar_node.optionalChild("pattern"))
      pattern_config = msgs::Mid360PatternConfig::fromYaml(*p);
    const msgs::Mid360Pattern pattern(pattern_config);
    SyntheticFlightConfig flight;
    flight.duration = o.duration.value_or(flight.duration);
    flight.speed = o.speed;
    flight.seed = o.seed.value_or(flight.seed);
    spdlog::info("bench map: synthetic flight of {} s at {} m/s", flight.duration, flight.speed);
    result = runMapBenchmark(makeSyntheticFlight(flight, pattern), config, pattern, options);
  }
  result["load_average_after"] = loadAverage();
  std::cout << (o.json ? result.dump() : result.dump(2)) << std::endl;
}

}  // namespace

void addBenchMapCommand(CLI::App& bench_group) {
  auto options = std::make_shared<BenchMapOptions>();
  CLI::App* cmd = bench_group.add_subcommand(
      "map", "map update time against OctoMap on a dense-vegetation flight (JSON on stdout)");
  cmd->add_flag("--json", options->json, "one-line JSON (the default is indented JSON)");
  cmd->add_option("--source", options->source,
                  "frames from a flight recorded in the simulator, or from the synthetic stand of trunks")
      ->check(CLI::IsMember({"simulator", "synthetic"}));
  cmd->add_option("--scenario", options->scenario, "simulator source: scenario name or file")
      ->capture_default_str();
  cmd->add_option("--config-dir", options->config_dir,
                  "simulator source: configuration folder (vehicle, lidar, scenarios)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--map-config", options->map_config, "map configuration file")->check(CLI::ExistingFile);
  cmd->add_option("--lidar-config", options->lidar_config,
                  "synthetic source: LiDAR configuration file (scan pattern)")
      ->check(CLI::ExistingFile);
  cli::addNumber(*cmd, "--duration", options->duration,
                 "flight length, s (default: the scenario's longest straight run at --speed; 6 s for the "
                 "synthetic source)",
                 Range{0.0, 600.0, true, false});
  cli::addNumber(*cmd, "--speed", options->speed, "flight speed, m/s", Range::closed(0.1, 20.0));
  cli::addSeed(*cmd, "--seed", options->seed,
               "seed of the flight (default: the scenario's or the synthetic scene's own)");
  cmd->add_flag("--no-octomap", options->no_octomap, "skip the OctoMap peer");
  cli::addInteger(
      *cmd, "--threads", options->threads,
      "threads of our map (1, 2, 4 or 8; default: the map configuration's); with more than one, the "
      "frames are replayed on one thread too",
      1, 8);
  cmd->add_flag(
      "--paced", options->paced,
      "hand the frames to our map at their own rate (30 Hz), as in flight, instead of back to back");
  cmd->add_option(
      "--frames-csv", options->frames_csv,
      "also write one CSV row per frame (stage times and counts of our map, OctoMap's time) to this file");
  cmd->callback([options] { runBenchMap(*options); });
}

}  // namespace slopenav::bench
