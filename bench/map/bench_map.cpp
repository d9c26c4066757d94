#include "bench_map.hpp"

#include <iostream>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "map_benchmark.hpp"
#include "slopenav/common/config.hpp"
#include "synthetic_flight.hpp"

namespace slopenav::bench {

namespace {

struct BenchMapOptions {
  bool json = false;
  std::string map_config = std::string(SLOPENAV_CONFIG_DIR) + "/map.yaml";
  std::string lidar_config = std::string(SLOPENAV_CONFIG_DIR) + "/lidar.yaml";
  SyntheticFlightConfig flight;
  bool no_octomap = false;
};

void runBenchMap(const BenchMapOptions& o) {
  const ConfigNode map_node = ConfigNode::loadFile(o.map_config);
  const mapping::MapConfig config = mapping::MapConfig::fromYaml(map_node);
  map_node.finish();
  const ConfigNode lidar_node = ConfigNode::loadFile(o.lidar_config);
  msgs::Mid360PatternConfig pattern_config;
  if (auto p = lidar_node.optionalChild("pattern")) pattern_config = msgs::Mid360PatternConfig::fromYaml(*p);
  const msgs::Mid360Pattern pattern(pattern_config);

  spdlog::info("bench map: synthetic flight of {} s at {} m/s", o.flight.duration, o.flight.speed);
  const auto frames = makeSyntheticFlight(o.flight, pattern);
  MapBenchmarkOptions options;
  options.source = "synthetic";
  options.run_octomap = !o.no_octomap;
  const nlohmann::json result = runMapBenchmark(frames, config, pattern, options);
  std::cout << (o.json ? result.dump() : result.dump(2)) << std::endl;
}

}  // namespace

void addBenchMapCommand(CLI::App& bench_group) {
  auto options = std::make_shared<BenchMapOptions>();
  CLI::App* cmd = bench_group.add_subcommand(
      "map", "map update time against OctoMap on a dense-vegetation flight (JSON on stdout)");
  cmd->add_flag("--json", options->json, "one-line JSON (the default is indented JSON)");
  cmd->add_option("--map-config", options->map_config, "map configuration file")->check(CLI::ExistingFile);
  cmd->add_option("--lidar-config", options->lidar_config, "LiDAR configuration file (scan pattern)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--duration", options->flight.duration, "flight length, s")->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--speed", options->flight.speed, "flight speed, m/s")->check(CLI::Range(0.0, 20.0));
  cmd->add_option("--seed", options->flight.seed, "seed of the synthetic scene");
  cmd->add_flag("--no-octomap", options->no_octomap, "skip the OctoMap peer");
  cmd->callback([options] { runBenchMap(*options); });
}

}  // namespace slopenav::bench
