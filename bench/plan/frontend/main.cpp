// Prints the frontend timings on the synthetic dense-vegetation flight as one JSON object; a
// stand-alone runner until the `slopenav bench plan` command takes these functions over.

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "plan_frontend_bench.hpp"

int main(int argc, char** argv) {
  CLI::App app{"frontend timings (path search, safe flight corridor), JSON on stdout"};
  slopenav::bench::SyntheticFlightOptions options;
  int repetitions = 20;
  std::string config_file = std::string(SLOPENAV_CONFIG_DIR) + "/planner.yaml";
  app.add_option("--seed", options.seed, "seed of the synthetic forest and pilot");
  app.add_option("--stages", options.stages, "map snapshots along the flight")->check(CLI::Range(1, 100));
  app.add_option("--problems-per-stage", options.problems_per_stage)->check(CLI::Range(1, 10000));
  app.add_option("--repetitions", repetitions, "timed calls per problem")->check(CLI::Range(1, 10000));
  app.add_option("--planner-config", config_file, "planner.yaml")->check(CLI::ExistingFile);
  app.add_option("--r-occ", options.r_occ, "inflation radius of Occupied cells, m (the field's 0.9)")
      ->check(CLI::Range(0.0, 3.0));
  app.add_option("--r-unk", options.r_unk, "inflation radius of Unknown cells, m (the field's 0.9)")
      ->check(CLI::Range(0.0, 3.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const auto config = slopenav::planning::PlannerConfig::load(config_file);
    std::printf("%s\n", slopenav::bench::benchFrontendSynthetic(config, options, repetitions).dump(2).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_plan_frontend: %s\n", e.what());
    return 1;
  }
  return 0;
}
