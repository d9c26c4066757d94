#include "bench_plan.hpp"

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "machine_load.hpp"
#include "plan_frontend_bench.hpp"
#include "qp_bench.hpp"
#include "slopenav/cli/options.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/eval/assistant.hpp"
#include "slopenav/eval/closed_loop.hpp"
#include "slopenav/sim/scenario.hpp"

namespace slopenav::bench {

namespace {

// The targets of the planning-and-control issue on this machine.
constexpr double kQpMedianTargetMs = 0.3;
constexpr double kSfcMedianTargetMs = 0.2;
constexpr double kTickP99TargetMs = 2.0;

struct BenchPlanOptions {
  bool json = false;
  std::string source = "simulator";
  std::string scenario = "field-nd3";
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  int repetitions = 5;    ///< timed calls per frontend problem
  int replays = 3;        ///< replays of every recorded QP
  int oracle_every = 10;  ///< Ipopt on every this many QPs
};

/// Our stack in the closed loop, with the planning problems of the flight measured as they
/// arise: every 10 Hz frontend problem is solved again on the live map (path search, the
/// corridor from frontiers, the corridor from all Unknown cells), every QP the MPC solves is
/// recorded for the replays, and every 100 Hz tick of the stack is timed whole.
class PlanProbe final : public eval::Assistant {
 public:
  PlanProbe(const nav::NavConfig& config, std::shared_ptr<const msgs::BeamPattern> pattern,
            FrontendTimer& frontend, QpRecording& qps)
      : nav_(config, std::move(pattern)),
        frontend_(frontend),
        qps_(qps),
        frontend_period_(periodOf(config.settings.path_rate_hz)) {}

  std::string name() const override { return nav_.name(); }
  void onOutputs(const sim::SensorOutputs& outputs, const sim::Simulator& sim) override {
    if (outputs.joystick) joystick_ = *outputs.joystick;
    nav_.onOutputs(outputs, sim);
  }
  std::optional<nav::NavCommand> tick(TimeNs now) override {
    const nav::NavigationStack& stack = nav_.stack();
    const Stopwatch watch;
    std::optional<nav::NavCommand> command = nav_.tick(now);
    const double tick_ms = watch.elapsedMs();
    if (!command) return command;
    tick_ms_.push_back(tick_ms);
    const control::Command& solved = *stack.lastCommand();
    if (solved.qp_solves > 0) {
      qps_.add(stack.controller(), solved, stack.timings().mpc.last(),
               stack.lastPlan().corridor.corridor.faces.size());
    }
    if (now >= next_frontend_ && stack.odometry() && joystick_) {
      msgs::Odometry at_now = *stack.odometry();
      at_now.stamp = now;
      frontend_.add({&stack.map(), at_now, *joystick_});
      next_frontend_ = now + frontend_period_;
    }
    return command;
  }
  std::optional<msgs::Odometry> odometry() const override { return nav_.odometry(); }
  const std::vector<double>& tickMs() const { return tick_ms_; }

 private:
  eval::NavAssistant nav_;
  FrontendTimer& frontend_;
  QpRecording& qps_;
  TimeNs frontend_period_;
  TimeNs next_frontend_ = 0;
  std::optional<msgs::JoystickCommand> joystick_;
  std::vector<double> tick_ms_;
};

nlohmann::json benchOnSimulator(const BenchPlanOptions& o, const std::filesystem::path& config_dir) {
  const sim::Scenario scenario = sim::Scenario::load(sim::resolveScenario(o.scenario, config_dir));
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(config_dir);
  nav::NavConfig nav_config = nav::NavConfig::load(config_dir);
  nav_config.setInflationRadii(scenario.avoidance_distance_m, scenario.unknown_inflation_m);
  FrontendTimer frontend(nav_config.planner, o.repetitions);
  QpRecording qps;
  PlanProbe probe(nav_config, std::make_shared<msgs::Mid360Pattern>(sim_config.lidar.pattern), frontend, qps);
  sim::Simulator sim(scenario, sim_config, o.seed);
  eval::RunSettings settings;
  settings.duration = fromSeconds(o.duration_s);
  spdlog::info("bench plan: flying {} for {:.0f} s with the stack, timing its planning problems",
               scenario.name, o.duration_s);
  const eval::FlightRecord record = eval::flyClosedLoop(sim, probe, settings);
  spdlog::info("bench plan: replaying {} QPs ({} times each, Ipopt on every {}th)", qps.size(), o.replays,
               o.oracle_every);
  nlohmann::json result = frontend.report();
  result.update(qps.replay(nav_config.controller, o.replays, o.oracle_every));
  const Summary tick = summarize(probe.tickMs());
  result["tick_ms_median"] = tick.median;
  result["tick_ms_p99"] = tick.p99;
  result["tick_ms_max"] = tick.max;
  result["flight"] = {{"scenario", scenario.name},
                      {"seed", o.seed},
                      {"duration_s", o.duration_s},
                      {"avoidance_distance_m", scenario.avoidance_distance_m},
                      {"collisions", record.contacts.size()}};
  return result;
}

nlohmann::json benchSynthetic(const BenchPlanOptions& o, const std::filesystem::path& config_dir) {
  const nav::NavConfig nav_config = nav::NavConfig::load(config_dir);
  SyntheticFlightOptions flight;
  flight.seed = o.seed;
  nlohmann::json result = benchFrontendSynthetic(nav_config.planner, flight, o.repetitions);
  QpBenchOptions qp;
  qp.seed = o.seed;
  qp.replays = o.replays;
  qp.oracle_every = o.oracle_every;
  result.update(benchQp(nav_config.controller, qp));
  result["tick_ms_p99"] = nullptr;  // no stack runs on the synthetic problems
  return result;
}

void runBenchPlan(const BenchPlanOptions& o, const std::filesystem::path& config_dir) {
  const nlohmann::json load_before = loadAverage();
  nlohmann::json result =
      o.source == "simulator" ? benchOnSimulator(o, config_dir) : benchSynthetic(o, config_dir);
  result["source"] = o.source;
  result["load_average_before"] = load_before;
  result["load_average_after"] = loadAverage();
  const auto below = [&](const char* key, double target) {
    return result.contains(key) && result[key].is_number() && result[key].get<double>() <= target;
  };
  result["targets"] = {{"qp_ms_median", kQpMedianTargetMs},
                       {"sfc_ms_median", kSfcMedianTargetMs},
                       {"tick_ms_p99", kTickP99TargetMs}};
  result["targets_met"] = {{"qp_ms_median", below("qp_ms_median", kQpMedianTargetMs)},
                           {"sfc_ms_median", below("sfc_ms_median", kSfcMedianTargetMs)},
                           {"tick_ms_p99", below("tick_ms_p99", kTickP99TargetMs)}};
  std::cout << (o.json ? result.dump() : result.dump(2)) << std::endl;
}

}  // namespace

void addBenchPlanCommand(CLI::App& bench_group, const std::filesystem::path& config_dir) {
  auto options = std::make_shared<BenchPlanOptions>();
  CLI::App* cmd = bench_group.add_subcommand("plan",
                                             "path search, corridor, QP and whole-tick times on a flight's "
                                             "problems, QP against Ipopt (JSON on stdout)");
  cmd->add_flag("--json", options->json, "one-line JSON (the default is indented JSON)");
  cmd->add_option(
         "--source", options->source,
         "problems of a closed-loop flight in the simulator, or of the synthetic forest and approach")
      ->check(CLI::IsMember({"simulator", "synthetic"}))
      ->capture_default_str();
  cmd->add_option("--scenario", options->scenario, "simulator source: scenario name or file")
      ->capture_default_str();
  cli::addNumber(*cmd, "--duration", options->duration_s, "simulator source: seconds of flight",
                 Range::closed(1.0, kMaxFlightSeconds));
  cli::addSeed(*cmd, "--seed", options->seed, "seed of the flight");
  cli::addInteger(*cmd, "--repetitions", options->repetitions,
                  "timed calls per frontend problem (the median counts)", 1, 1000);
  cli::addInteger(*cmd, "--replays", options->replays,
                  "replays of every recorded QP (each tick's median counts)", 1, 100);
  cli::addInteger(*cmd, "--oracle-every", options->oracle_every, "Ipopt solves every this many QPs", 1,
                  100000);
  cmd->callback([options, &config_dir] { runBenchPlan(*options, config_dir); });
}

}  // namespace slopenav::bench
