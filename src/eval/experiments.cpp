#include "slopenav/eval/experiments.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "slopenav/common/output_files.hpp"
#include "slopenav/eval/flight.hpp"

namespace slopenav::eval {

namespace {

struct Context {
  const ExperimentSettings& settings;
  sim::SimulatorConfig sim_config;
  nav::NavConfig nav_config;

  explicit Context(const ExperimentSettings& s)
      : settings(s),
        sim_config(sim::SimulatorConfig::load(s.config_dir)),
        nav_config(nav::NavConfig::load(s.config_dir)) {}

  sim::Scenario scenario(const std::string& name) const {
    return sim::Scenario::load(sim::resolveScenario(name, settings.config_dir));
  }
  FlightOptions options(const sim::Scenario& scenario) const {
    FlightOptions o;
    o.seed = scenario.world.seed;
    o.duration = fromSeconds(scenario.duration_s * settings.duration_scale);
    return o;
  }
  void log(const std::string& line) const {
    if (settings.log) settings.log(line);
  }
  FlightResult ours(const sim::Scenario& scenario, const std::string& folder, nav::NavConfig config,
                    const FlightOptions& options) const {
    log(fmt::format("flying {} ({})", scenario.name, folder));
    FlightResult r = flyScenario(scenario, sim_config, std::move(config), options, settings.out_dir / folder);
    log(fmt::format("  {} collisions, d_min {} m, {:.1f} m", r.summary["collisions"]["count"].get<int>(),
                    r.summary["d_min_m"].dump(), r.summary["trajectory_length_m"].get<double>()));
    return r;
  }
  FlightResult ours(const sim::Scenario& scenario, const std::string& folder) const {
    return ours(scenario, folder, nav_config, options(scenario));
  }
};

double number(const nlohmann::json& j, const char* key) {
  return j[key].is_null() ? std::nan("") : j[key].get<double>();
}
std::string fixed(double v, int digits = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}
std::string minSec(double seconds) {
  const int s = static_cast<int>(std::lround(seconds));
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}
int collisions(const nlohmann::json& summary) { return summary["collisions"]["count"].get<int>(); }
double fallbackSeconds(const nlohmann::json& summary) {
  double total = 0.0;
  for (const auto& [cause, seconds] : summary["fallback_time_s"].items()) total += seconds.get<double>();
  return total;
}

ExperimentResult narrow(const Context& c) {
  const sim::Scenario s = c.scenario("narrow");
  const FlightResult r = c.ours(s, "narrow");
  const auto& m = r.summary;
  ExperimentResult out{"narrow", "", m};
  out.markdown = fmt::format(
      "## Narrow environment (paper Fig. \"indoor\")\n\n"
      "A {:.0f} x {:.0f} m enclosure of fine nets with boxes and a scaffold of 3 cm rods; avoidance distance "
      "d_0 = the drone's size ({:.2f} m). Report: `narrow/report.html`.\n\n"
      "| | paper | ours |\n|---|---|---|\n"
      "| trajectory length (m) | 99.46 | {} |\n"
      "| min distance centre-obstacle d_min (m) | > drone size | {} |\n"
      "| min body clearance (m) | - | {} |\n"
      "| collisions | 0 | {} |\n"
      "| route progress | - | {:.0f} % |\n"
      "| time in fallbacks (s) | - | {} |\n\n",
      20.0, 10.0, m["drone_size_m"].get<double>(), fixed(number(m, "trajectory_length_m"), 1),
      fixed(number(m, "d_min_m")), fixed(number(m, "min_clearance_m")), collisions(m),
      100.0 * number(m, "route_progress"), fixed(fallbackSeconds(m), 1));
  return out;
}

ExperimentResult dynamic(const Context& c) {
  const sim::Scenario s = c.scenario("dynamic");
  const FlightResult r = c.ours(s, "dynamic");
  const auto& m = r.summary;
  // How far the drone retreated from where it hovered.
  double retreat = 0.0;
  const auto& series = r.record.series;
  if (!series.empty()) {
    for (const auto& sample : series)
      retreat = std::max(retreat, (sample.position - series.front().position).norm());
  }
  ExperimentResult out{"dynamic", "", m};
  out.data["retreat_m"] = retreat;
  out.markdown = fmt::format(
      "## Dynamic environment (paper Fig. \"indoor_dyn\")\n\n"
      "A person walks toward the hovering drone while the pilot pushes toward the person; d_0 = 0.9 m. "
      "Report: `dynamic/report.html`.\n\n"
      "| | paper | ours |\n|---|---|---|\n"
      "| min distance centre-obstacle d_min (m) | > drone size ({:.2f}) | {} |\n"
      "| min body clearance (m) | - | {} |\n"
      "| collisions | 0 | {} |\n"
      "| largest retreat from the hover point (m) | moves away | {} |\n\n",
      m["drone_size_m"].get<double>(), fixed(number(m, "d_min_m")), fixed(number(m, "min_clearance_m")),
      collisions(m), fixed(retreat));
  return out;
}

ExperimentResult field(const Context& c) {
  struct Row {
    const char* scenario;
    const char* test;
    const char* barrier;
    double max_speed, length, time_s;
  };
  const Row rows[] = {{"field-nd3", "1", "11SW-C/ND3", 1.33, 133.49, 7 * 60 + 30},
                      {"field-nd6", "2", "11SW-C/ND6", 1.28, 79.31, 3 * 60 + 43},
                      {"field-yiu-hing", "3", "- (Yiu Hing Road)", 2.82, 425.99, 6 * 60 + 55},
                      {"field-bnd1", "4", "11SE-B/ND1", 1.37, 274.68, 8 * 60 + 28},
                      {"field-bnd2", "5", "11SE-B/ND2", 1.29, 154.34, 5 * 60 + 24},
                      {"field-nd11", "6 (part 1)", "11SW-C/ND11", 1.91, 186.18, 8 * 60 + 25}};
  ExperimentResult out{"field", "", nlohmann::json::array()};
  std::string table =
      "| test | barrier | max speed paper / ours (m/s) | trajectory paper / ours (m) | flight time paper / "
      "ours | "
      "collisions | d_min (m) | route progress |\n|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    const sim::Scenario s = c.scenario(row.scenario);
    const FlightResult r = c.ours(s, row.scenario);
    const auto& m = r.summary;
    out.data.push_back(m);
    table += fmt::format("| {} | {} | {:.2f} / {} | {:.2f} / {} | {} / {} | {} | {} | {:.0f} % |\n", row.test,
                         row.barrier, row.max_speed, fixed(number(m, "max_speed_mps")), row.length,
                         fixed(number(m, "trajectory_length_m")), minSec(row.time_s),
                         minSec(number(m, "flight_time_s")), collisions(m), fixed(number(m, "d_min_m")),
                         100.0 * number(m, "route_progress"));
  }
  out.markdown =
      "## The six field slopes (paper Table \"flight_field\")\n\n"
      "Each slope is modelled on its row (route length, speed); the pilot flies its route and holds for "
      "photos. "
      "The paper's flight times include the pilot's inspection pauses, which our scripts only partly "
      "reproduce. "
      "Reports: `field-*/report.html`.\n\n" +
      table + "\n";
  return out;
}

ExperimentResult commercial(const Context& c) {
  struct Entry {
    std::string name;
    nlohmann::json bench, dynamic;
  };
  std::vector<Entry> entries;
  const sim::Scenario bench = c.scenario("mavic-bench");
  const sim::Scenario person = c.scenario("dynamic");
  entries.push_back({"ours (slopenav)", c.ours(bench, "commercial/ours-mavic-bench").summary,
                     c.ours(person, "commercial/ours-dynamic").summary});
  for (BaselineMode mode : {BaselineMode::Brake, BaselineMode::NormalBypass, BaselineMode::NiftyBypass}) {
    const BaselineParams params = BaselineParams::forMode(mode);
    Entry e{std::string("camera drone, ") + toString(mode), {}, {}};
    for (const auto* s : {&bench, &person}) {
      const std::string folder = fmt::format("commercial/{}-{}", toString(mode), s->name);
      c.log(fmt::format("flying {} ({})", s->name, folder));
      (s == &bench ? e.bench : e.dynamic) =
          flyBaseline(*s, c.sim_config, params, c.options(*s), c.settings.out_dir / folder).summary;
    }
    entries.push_back(std::move(e));
  }
  auto byKind = [](const nlohmann::json& summary, std::initializer_list<const char*> kinds) {
    int n = 0;
    for (const auto& event : summary["collisions"]["events"]) {
      for (const char* k : kinds) n += event["kind"] == k;
    }
    return n;
  };
  std::string table =
      "| assistant | nets | wire rope | branches, vines, foliage | person | other | hovering while the pilot "
      "pushes (s) | of which against a clear corridor (s) | route progress "
      "|\n|---|---|---|---|---|---|---|---|---|\n";
  ExperimentResult out{"commercial", "", nlohmann::json::array()};
  for (const auto& e : entries) {
    const int nets = byKind(e.bench, {"net"}) + byKind(e.dynamic, {"net"});
    const int rope = byKind(e.bench, {"wire_rope"}) + byKind(e.dynamic, {"wire_rope"});
    const int veg = byKind(e.bench, {"branch", "vine", "foliage", "trunk"}) +
                    byKind(e.dynamic, {"branch", "vine", "foliage", "trunk"});
    const int person_hits = byKind(e.dynamic, {"person"}) + byKind(e.bench, {"person"});
    const int other = collisions(e.bench) + collisions(e.dynamic) - nets - rope - veg - person_hits;
    table += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.0f} % |\n", e.name, nets, rope, veg,
                         person_hits, other, fixed(number(e.bench, "time_hovering_against_stick_s"), 1),
                         fixed(number(e.bench, "time_stuck_against_clear_corridor_s"), 1),
                         100.0 * number(e.bench, "route_progress"));
    out.data.push_back({{"assistant", e.name}, {"mavic_bench", e.bench}, {"dynamic", e.dynamic}});
  }
  out.markdown =
      "## Against a camera drone's obstacle avoidance (paper Sec. \"Benchmark with DJI Mavic 3\")\n\n"
      "The same pilot scripts in `mavic-bench` (fine nets, a wire rope, thin branches, dense canopy; the "
      "pilot pushes "
      "into a thin branch, into the net and toward the rope) and in `dynamic` (a person walks toward the "
      "drone). The camera drone is "
      "emulated: depth rays against the scene with 15 m range and 0.1 deg pixels, fine nets and structures "
      "thinner "
      "than 3 cm (or than a pixel at their distance) unseen, foliage seen as a surface, and the paper's "
      "three "
      "behaviours (Brake stops when anything seen lies in the tube around the body's path, of its size plus "
      "1 m "
      "sideways and 0.5 m up and down, sampled by depth rays 0.15 m apart; Normal Bypass steers around "
      "keeping the "
      "same clearance, Nifty Bypass 0.35 m; none retreats from an approaching obstacle). Collisions are "
      "counted "
      "over both scenes; hovering time (speed below 0.15 m/s while the stick asks for 0.3 m/s or more; "
      "against a "
      "clear corridor: where the body fits 2 m along the stick) and progress are in `mavic-bench`.\n\n" +
      table + "\n";
  return out;
}

ExperimentResult ablations(const Context& c) {
  struct Variant {
    const char* name;
    std::function<void(nav::NavConfig&)> change;
  };
  const std::vector<Variant> variants = {
      {"all enhancements (the paper's map)", [](nav::NavConfig&) {}},
      {"no unknown-cell inflation", [](nav::NavConfig& n) { n.map.inflation.unknown_inflation = false; }},
      {"no infinite-point ray casting", [](nav::NavConfig& n) { n.map.infinite_points.enabled = false; }},
      {"no incremental frontiers (corridor from all Unknown cells)",
       [](nav::NavConfig& n) {
         n.map.frontiers.enabled = false;
         n.planner.corridor.obstacle_cells = mapping::ObstacleCells::OccupiedAndUnknown;
       }},
  };
  std::string table =
      "| map | scenario | collisions | min body clearance (m) | route progress | time in fallbacks (s) | "
      "corridor "
      "ms (median) | frontend ms (p99) |\n|---|---|---|---|---|---|---|---|\n";
  ExperimentResult out{"ablations", "", nlohmann::json::array()};
  for (const char* scenario_name : {"field-nd3", "mavic-bench"}) {
    const sim::Scenario s = c.scenario(scenario_name);
    FlightOptions options = c.options(s);
    options.duration = std::min(options.duration, fromSeconds(90.0 * c.settings.duration_scale));
    for (std::size_t v = 0; v < variants.size(); ++v) {
      nav::NavConfig config = c.nav_config;
      variants[v].change(config);
      const FlightResult r = c.ours(s, fmt::format("ablations/{}-{}", scenario_name, v), config, options);
      const auto& m = r.summary;
      out.data.push_back({{"variant", variants[v].name}, {"scenario", scenario_name}, {"summary", m}});
      table += fmt::format("| {} | {} | {} | {} | {:.0f} % | {} | {} | {} |\n", variants[v].name,
                           scenario_name, collisions(m), fixed(number(m, "min_clearance_m")),
                           100.0 * number(m, "route_progress"), fixed(fallbackSeconds(m), 1),
                           fixed(m["compute_ms"]["frontend"]["median"].get<double>(), 3),
                           fixed(m["compute_ms"]["frontend"]["p99"].get<double>(), 3));
    }
  }
  out.markdown =
      "## Ablations of the three mapping enhancements\n\n"
      "Each enhancement switched off in turn, same scenes, seeds and pilots (the first 90 s of each "
      "flight).\n\n" +
      table + "\n";
  return out;
}

}  // namespace

std::vector<std::string> experimentNames() {
  return {"narrow", "dynamic", "field", "commercial", "ablations"};
}

ExperimentResult runExperiment(const std::string& name, const ExperimentSettings& settings) {
  const Context context(settings);
  if (name == "narrow") return narrow(context);
  if (name == "dynamic") return dynamic(context);
  if (name == "field") return field(context);
  if (name == "commercial") return commercial(context);
  if (name == "ablations") return ablations(context);
  throw std::invalid_argument(fmt::format("no experiment '{}'", name));
}

std::vector<ExperimentResult> runExperiments(const std::vector<std::string>& names,
                                             const ExperimentSettings& settings,
                                             const std::filesystem::path& markdown_file) {
  std::vector<ExperimentResult> results;
  for (const auto& name : names.empty() ? experimentNames() : names)
    results.push_back(runExperiment(name, settings));
  std::filesystem::create_directories(settings.out_dir);
  nlohmann::json all = nlohmann::json::object();
  for (const auto& r : results) all[r.name] = r.data;
  writeTextFile(settings.out_dir / "experiments.json", all.dump(2) + "\n");
  if (!markdown_file.empty()) {
    if (markdown_file.has_parent_path()) std::filesystem::create_directories(markdown_file.parent_path());
    std::string md =
        "# The paper's experiments, reproduced\n\n"
        "Generated by `slopenav experiments` (simulated flights of the built-in scenarios, our whole stack "
        "in the loop: LIO, mapping, planning, control). Every flight's `summary.json` and `report.html` "
        "are in the output folder.\n\n";
    for (const auto& r : results) md += r.markdown;
    writeTextFile(markdown_file, md);
  }
  return results;
}

}  // namespace slopenav::eval
