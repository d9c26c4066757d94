// slopenav: the command-line program. `slopenav --help` lists the subcommands.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#if SLOPENAV_WITH_BENCH
#include "bench_lio.hpp"
#include "bench_map.hpp"
#include "bench_plan.hpp"
#include "bench_sim.hpp"
#endif

#include "commands.hpp"
#include "slopenav/common/config.hpp"

int main(int argc, char** argv) {
  // Logs go to stderr so that stdout carries only a command's requested output (e.g. JSON).
  spdlog::set_default_logger(spdlog::stderr_color_st("slopenav"));
  spdlog::set_pattern("[%l] %v");

  slopenav::app::GlobalOptions options;
  options.config_dir = SLOPENAV_CONFIG_DIR;

  CLI::App app{"slopenav: LiDAR quadrotor navigation for slope inspection in dense vegetation"};
  app.require_subcommand(1);
  app.add_option("--config", options.config_dir, "folder of the YAML configuration")
      ->check(CLI::ExistingDirectory);

  slopenav::app::addScenariosCommand(app, options);
  slopenav::app::addSimCommand(app, options);
  slopenav::app::addFlyCommand(app, options);
  slopenav::app::addExperimentsCommand(app, options);
  slopenav::app::addCampaignCommand(app, options);

#if SLOPENAV_WITH_ROS
  slopenav::app::addReplayCommand(app, options);
#endif
#if SLOPENAV_WITH_BENCH
  CLI::App* bench = app.add_subcommand("bench", "benchmarks of the hot paths, JSON on stdout");
  bench->require_subcommand(1);
  // Each subcommand registers itself here (one line per command, defined in its own file).
  slopenav::bench::addBenchMapCommand(*bench);
  slopenav::bench::addBenchPlanCommand(*bench, options.config_dir);
  slopenav::bench::addBenchSimCommand(*bench);
  slopenav::bench::addBenchLioCommand(*bench, options.config_dir);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const slopenav::ConfigError& e) {
    std::fprintf(stderr, "slopenav: configuration error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slopenav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
