#include "slopenav/eval/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "slopenav/common/rng.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/eval/flight.hpp"

namespace slopenav::eval {

std::vector<CampaignFlight> campaignFlights(const CampaignSettings& settings) {
  std::vector<CampaignFlight> all, mine;
  for (int k = 0; k < settings.seeds; ++k) {
    for (const auto& s : settings.scenarios) all.push_back({s, k});
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(settings.shard_count)) == settings.shard_index) mine.push_back(all[i]);
  }
  return mine;
}

namespace {

// The variant's randomization: a new world layout (the route stays clear by construction), a new
// flight seed (sensor noise, wind, the pilot's erratic inputs), a pilot 20 % slower or faster and
// more or less shaky.
sim::Scenario randomized(sim::Scenario scenario, int variant, std::uint64_t& flight_seed) {
  Rng rng(hashOf(scenario.world.seed, static_cast<std::uint64_t>(variant), 0xCA4Bu));
  scenario.world.seed = rng.next();
  flight_seed = rng.next();
  scenario.pilot.speed_mps *= rng.uniform(0.8, 1.2);
  scenario.pilot.noise = rng.uniform(0.0, 0.15);
  return scenario;
}

}  // namespace

nlohmann::json runCampaign(const CampaignSettings& settings) {
  const std::vector<CampaignFlight> flights = campaignFlights(settings);
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(settings.config_dir);
  const nav::NavConfig nav_config = nav::NavConfig::load(settings.config_dir);
  std::vector<nlohmann::json> rows(flights.size());
  std::atomic<std::size_t> next{0};
  std::mutex log_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < flights.size(); i = next++) {
      const CampaignFlight& f = flights[i];
      std::uint64_t flight_seed = 0;
      const sim::Scenario scenario =
          randomized(sim::Scenario::load(sim::resolveScenario(f.scenario, settings.config_dir)), f.variant, flight_seed);
      FlightOptions options;
      options.seed = flight_seed;
      options.duration = fromSeconds(settings.duration_s);
      const std::filesystem::path out =
          settings.out_dir.empty() ? std::filesystem::path() : settings.out_dir / fmt::format("{}-{}", f.scenario, f.variant);
      const FlightResult r = flyScenario(scenario, sim_config, nav_config, options, {});
      nlohmann::json row = {{"scenario", f.scenario}, {"variant", f.variant}, {"summary", r.summary}};
      if (!out.empty()) {
        std::filesystem::create_directories(out);
        std::ofstream(out / "summary.json") << r.summary.dump(2) << "\n";
      }
      const std::lock_guard lock(log_mutex);
      spdlog::info("campaign: {}/{} {} #{}: {} collisions, {:.0f} m, min clearance {}", i + 1, flights.size(), f.scenario,
                   f.variant, r.summary["collisions"]["count"].get<int>(), r.summary["trajectory_length_m"].get<double>(),
                   r.summary["min_clearance_m"].dump());
      rows[i] = std::move(row);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, settings.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  double metres = 0.0;
  int collisions = 0;
  std::vector<double> clearances;
  nlohmann::json fallbacks = nlohmann::json::object(), collision_kinds = nlohmann::json::object();
  for (const auto& row : rows) {
    const auto& s = row["summary"];
    metres += s["trajectory_length_m"].get<double>();
    collisions += s["collisions"]["count"].get<int>();
    for (const auto& e : s["collisions"]["events"]) collision_kinds[e["kind"].get<std::string>()] = collision_kinds.value(e["kind"].get<std::string>(), 0) + 1;
    if (!s["min_clearance_m"].is_null()) clearances.push_back(s["min_clearance_m"].get<double>());
    for (const auto& [cause, n] : s["fallbacks"].items()) fallbacks[cause] = fallbacks.value(cause, 0) + n.get<int>();
  }
  const double km = metres / 1000.0;
  nlohmann::json clearance = {{"flights", clearances.size()}};
  if (!clearances.empty()) {
    clearance["min"] = *std::min_element(clearances.begin(), clearances.end());
    clearance["p05"] = quantile(clearances, 0.05);
    clearance["median"] = median(clearances);
    clearance["p95"] = quantile(clearances, 0.95);
  }
  return {{"scenarios", settings.scenarios},
          {"seeds", settings.seeds},
          {"shard", fmt::format("{}/{}", settings.shard_index, settings.shard_count)},
          {"flights", rows.size()},
          {"distance_km", km},
          {"collisions", collisions},
          {"collisions_by_kind", collision_kinds},
          {"collision_rate_per_km", km > 0 ? collisions / km : 0.0},
          {"min_clearance_per_flight_m", clearance},
          {"fallbacks", fallbacks},
          {"flight_results", rows}};
}

}  // namespace slopenav::eval
