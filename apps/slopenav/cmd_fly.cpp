// `slopenav fly`: the main job — an assisted inspection flight of a scenario with the whole
// navigation stack in the loop, and its report.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <map>
#include <optional>

#include "commands.hpp"
#include "progress.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/output_files.hpp"
#include "slopenav/eval/flight.hpp"

namespace slopenav::app {

namespace {

struct FlyOptions {
  std::string scenario = "narrow";
  std::filesystem::path out = "out/fly";
  std::optional<std::uint64_t> seed;           // absent: the scenario's
  std::optional<double> duration_s;            // absent: the scenario's
  std::optional<double> avoidance_distance_m;  // absent: the scenario's
  bool ground_truth_odometry = false;
  bool inject_latency = false;
  std::string assistant = "slopenav";
};

// The assistants a flight can be flown with: ours, or an emulated camera drone's mode.
std::map<std::string, std::optional<eval::BaselineMode>> assistants() {
  return {{"slopenav", std::nullopt},
          {"brake", eval::BaselineMode::Brake},
          {"normal_bypass", eval::BaselineMode::NormalBypass},
          {"nifty_bypass", eval::BaselineMode::NiftyBypass}};
}

void runFly(const FlyOptions& o, const GlobalOptions& g) {
  const sim::Scenario scenario = sim::Scenario::load(sim::resolveScenario(o.scenario, g.config_dir));
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(g.config_dir);
  const nav::NavConfig nav_config = nav::NavConfig::load(g.config_dir);
  prepareOutputFolder(o.out, "--out");  // before the flight, not after it
  eval::FlightOptions options;
  options.seed = o.seed.value_or(scenario.world.seed);
  const double total_s = o.duration_s.value_or(scenario.duration_s);
  options.duration = fromSeconds(total_s);
  options.ground_truth_odometry = o.ground_truth_odometry;
  options.inject_latency = o.inject_latency;
  options.avoidance_distance = o.avoidance_distance_m;

  const std::optional<eval::BaselineMode> baseline = assistants().at(o.assistant);
  spdlog::info("flying '{}' with {} (seed {}, {} s{}) -> {}", scenario.name, o.assistant, options.seed,
               total_s, options.ground_truth_odometry && !baseline ? ", GROUND-TRUTH ODOMETRY" : "",
               o.out.string());
  Progress progress(total_s);
  const auto on_progress = [&](const sim::Simulator& sim) {
    progress.update(toSeconds(sim.now()),
                    fmt::format("{} collisions, battery {:.0f} %", sim.contacts().size(),
                                100.0 * sim.battery().stateOfCharge()));
  };
  const eval::FlightResult result =
      baseline ? eval::flyBaseline(scenario, sim_config, eval::BaselineParams::forMode(*baseline), options,
                                   o.out, on_progress)
               : eval::flyScenario(scenario, sim_config, nav_config, options, o.out, on_progress);
  progress.finish();
  const auto& s = result.summary;
  spdlog::info("{} collisions, d_min {:.2f} m, {:.1f} m flown in {:.0f} s, LIO ATE {} m; report: {}",
               s["collisions"]["count"].get<int>(), s["d_min_m"].is_null() ? 0.0 : s["d_min_m"].get<double>(),
               s["trajectory_length_m"].get<double>(), s["flight_time_s"].get<double>(),
               s["ate_rmse_m"].dump(), (o.out / "report.html").string());
}

}  // namespace

void addFlyCommand(CLI::App& app, const GlobalOptions& options) {
  auto o = std::make_shared<FlyOptions>();
  auto* cmd = app.add_subcommand(
      "fly", "an assisted inspection flight of a scenario with the whole stack, and its report");
  cmd->add_option("--scenario", o->scenario,
                  "built-in scenario name, or the path of a scenario .yaml or .yml file")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output folder")->capture_default_str();
  cli::addSeed(*cmd, "--seed", o->seed, "seed of the flight's random processes (default: the scenario's)");
  cli::addDuration(*cmd, "--duration", o->duration_s, "simulated seconds (default: the scenario's)");
  cli::addNumber(*cmd, "--avoidance-distance", o->avoidance_distance_m,
                 "obstacle avoidance distance d_0 in m (default: the scenario's)",
                 sim::kAvoidanceDistanceRange);
  cmd->add_flag("--ground-truth-odometry", o->ground_truth_odometry,
                "fly with the simulator's true odometry instead of the LIO (fault isolation)");
  cmd->add_flag(
      "--inject-latency", o->inject_latency,
      "make the stack's measured compute time part of the flight (LiDAR frames and commands delayed by it)");
  std::vector<std::string> names;
  for (const auto& [name, mode] : assistants()) names.push_back(name);
  cmd->add_option("--assistant", o->assistant,
                  "who keeps the drone safe: slopenav (the whole stack), or an emulated camera drone's mode")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  cmd->callback([o, &options] { runFly(*o, options); });
}

}  // namespace slopenav::app
