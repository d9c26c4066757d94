#include "slopenav/eval/campaign.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <iterator>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "slopenav/common/output_files.hpp"
#include "slopenav/common/parse_number.hpp"
#include "slopenav/common/rng.hpp"
#include "slopenav/common/stats.hpp"
#include "slopenav/eval/flight.hpp"
#include "slopenav/sim/scenario_geometry.hpp"

namespace slopenav::eval {

std::vector<CampaignFlight> campaignFlights(const CampaignSettings& settings) {
  std::vector<CampaignFlight> all, mine;
  for (int k = 0; k < settings.seeds; ++k) {
    for (const auto& s : settings.scenarios) all.push_back({s, k});
  }
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(settings.shard_count)) == settings.shard_index)
      mine.push_back(all[i]);
  }
  return mine;
}

std::optional<std::pair<int, int>> parseShard(const std::string& label) {
  const std::size_t slash = label.find('/');
  if (slash == std::string::npos) return std::nullopt;
  try {
    const auto n = static_cast<int>(parseInteger(std::string_view(label).substr(slash + 1), 1, kMaxShards));
    const auto i = static_cast<int>(parseInteger(std::string_view(label).substr(0, slash), 0, n - 1));
    return std::pair(i, n);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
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
  // Everything a flight reads, before the first one flies: a bad name stops the campaign here,
  // not in a worker thread hours in.
  std::map<std::string, sim::Scenario> scenarios;
  for (const auto& name : settings.scenarios) {
    if (scenarios.contains(name)) continue;
    const sim::Scenario& scenario =
        scenarios.emplace(name, sim::Scenario::load(sim::resolveScenario(name, settings.config_dir)))
            .first->second;
    // In its own world (each variant's is checked again when it flies: its seed moves the bumps).
    sim::checkScenarioGeometry(scenario, sim_config.vehicle.vehicle.quadrotor.size());
  }
  if (!settings.out_dir.empty()) prepareOutputFolder(settings.out_dir, "campaign output folder");

  std::vector<nlohmann::json> rows(flights.size());
  std::vector<nlohmann::json> failures(flights.size());
  std::atomic<std::size_t> next{0};
  std::mutex log_mutex;
  auto fly = [&](std::size_t i) {
    const CampaignFlight& f = flights[i];
    std::uint64_t flight_seed = 0;
    const sim::Scenario scenario = randomized(scenarios.at(f.scenario), f.variant, flight_seed);
    try {
      FlightOptions options;
      options.seed = flight_seed;
      options.duration = fromSeconds(settings.duration_s);
      const FlightResult r = flyScenario(scenario, sim_config, nav_config, options, {});
      if (!settings.out_dir.empty()) {
        const std::filesystem::path out = settings.out_dir / fmt::format("{}-{}", f.scenario, f.variant);
        std::filesystem::create_directories(out);
        writeTextFile(out / "summary.json", r.summary.dump(2) + "\n");
      }
      const std::lock_guard lock(log_mutex);
      spdlog::info("campaign: {}/{} {} #{}: {} collisions, {:.0f} m, min clearance {}", i + 1, flights.size(),
                   f.scenario, f.variant, r.summary["collisions"]["count"].get<int>(),
                   r.summary["trajectory_length_m"].get<double>(), r.summary["min_clearance_m"].dump());
      rows[i] = {{"scenario", f.scenario}, {"variant", f.variant}, {"summary", r.summary}};
    } catch (const std::exception& e) {
      // One flight's failure must not take the others' results with it (nor abort the process
      // from this thread): it is reported with what reproduces it.
      const std::lock_guard lock(log_mutex);
      spdlog::error("campaign: {}/{} {} #{} (flight seed {}) failed: {}", i + 1, flights.size(), f.scenario,
                    f.variant, flight_seed, e.what());
      failures[i] = {{"scenario", f.scenario},
                     {"variant", f.variant},
                     {"flight_seed", flight_seed},
                     {"error", e.what()}};
    }
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < flights.size(); i = next++) fly(i);
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, settings.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();

  const auto flown = [](const std::vector<nlohmann::json>& all) {
    std::vector<nlohmann::json> kept;
    std::copy_if(all.begin(), all.end(), std::back_inserter(kept),
                 [](const auto& j) { return !j.is_null(); });
    return kept;
  };
  return summarizeCampaign(campaignHeader(settings), flown(rows), flown(failures));
}

nlohmann::json campaignHeader(const CampaignSettings& settings) {
  return {{"scenarios", settings.scenarios},
          {"seeds", settings.seeds},
          {"duration_s", settings.duration_s},
          {"shard", fmt::format("{}/{}", settings.shard_index, settings.shard_count)}};
}

nlohmann::json summarizeCampaign(nlohmann::json header, const std::vector<nlohmann::json>& rows,
                                 const nlohmann::json& failed_flights) {
  double metres = 0.0;
  int collisions = 0;
  std::vector<double> clearances;
  nlohmann::json fallbacks = nlohmann::json::object(), collision_kinds = nlohmann::json::object();
  for (const auto& row : rows) {
    const auto& s = row.at("summary");
    metres += s.at("trajectory_length_m").get<double>();
    collisions += s.at("collisions").at("count").get<int>();
    for (const auto& e : s.at("collisions").at("events")) {
      const std::string kind = e.at("kind").get<std::string>();
      collision_kinds[kind] = collision_kinds.value(kind, 0) + 1;
    }
    if (!s.at("min_clearance_m").is_null()) clearances.push_back(s.at("min_clearance_m").get<double>());
    for (const auto& [cause, n] : s.at("fallbacks").items())
      fallbacks[cause] = fallbacks.value(cause, 0) + n.get<int>();
  }
  const double km = metres / 1000.0;
  nlohmann::json clearance = {{"flights", clearances.size()}};
  if (!clearances.empty()) {
    clearance["min"] = *std::min_element(clearances.begin(), clearances.end());
    clearance["p05"] = quantile(clearances, 0.05);
    clearance["median"] = median(clearances);
    clearance["p95"] = quantile(clearances, 0.95);
  }
  header["flights"] = rows.size();
  header["distance_km"] = km;
  header["collisions"] = collisions;
  header["collisions_by_kind"] = collision_kinds;
  header["collision_rate_per_km"] = km > 0 ? collisions / km : 0.0;
  header["min_clearance_per_flight_m"] = clearance;
  header["fallbacks"] = fallbacks;
  header["flight_results"] = rows;
  header["failed_flights"] = failed_flights;
  return header;
}

nlohmann::json mergeCampaignShards(const std::vector<nlohmann::json>& shards) {
  if (shards.empty()) throw std::invalid_argument("campaign merge: no shard results given");
  // The fields that make shards parts of one campaign.
  constexpr std::array<const char*, 3> kIdentity{"scenarios", "seeds", "duration_s"};
  auto identity = [&](const nlohmann::json& shard) {
    nlohmann::json id;
    for (const char* key : kIdentity) id[key] = shard.at(key);
    return id;
  };
  auto isShard = [&](const nlohmann::json& shard) {
    if (!shard.is_object() || !shard.contains("shard") || !shard["shard"].is_string() ||
        !shard.contains("flight_results")) {
      return false;
    }
    return std::all_of(kIdentity.begin(), kIdentity.end(),
                       [&](const char* key) { return shard.contains(key); });
  };
  if (!isShard(shards.front()))
    throw std::invalid_argument("campaign merge: result 1 is not the JSON of a campaign shard");
  const nlohmann::json id = identity(shards.front());
  int count = 0;
  std::vector<int> seen;
  std::vector<nlohmann::json> rows;
  nlohmann::json failed_flights = nlohmann::json::array();
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const nlohmann::json& shard = shards[k];
    if (!isShard(shard)) {
      throw std::invalid_argument(
          fmt::format("campaign merge: result {} is not the JSON of a campaign shard", k + 1));
    }
    if (identity(shard) != id) {
      throw std::invalid_argument(fmt::format("campaign merge: result {} is from another campaign ({} vs {})",
                                              k + 1, identity(shard).dump(), id.dump()));
    }
    const std::string label = shard["shard"].get<std::string>();
    const auto parsed = parseShard(label);
    if (!parsed || (count != 0 && parsed->second != count)) {
      throw std::invalid_argument(fmt::format(
          "campaign merge: result {} has shard '{}', not one of the others' i/{}", k + 1, label, count));
    }
    const auto [i, n] = *parsed;
    count = n;
    if (seen.empty()) seen.assign(static_cast<std::size_t>(n), 0);
    if (seen[static_cast<std::size_t>(i)]++)
      throw std::invalid_argument(fmt::format("campaign merge: shard {} given twice", label));
    for (const auto& row : shard["flight_results"]) rows.push_back(row);
    for (const auto& failed : shard.value("failed_flights", nlohmann::json::array()))
      failed_flights.push_back(failed);
  }
  std::string missing;
  for (int i = 0; i < count; ++i) {
    if (!seen[static_cast<std::size_t>(i)])
      missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", i, count);
  }
  if (!missing.empty()) throw std::invalid_argument("campaign merge: missing shards " + missing);
  // In the order of the unsharded campaign: variant by variant, scenarios in their given order.
  const auto& scenarios = id["scenarios"];
  auto order = [&](const nlohmann::json& row) {
    const auto it = std::find(scenarios.begin(), scenarios.end(), row.at("scenario"));
    return std::pair(row.at("variant").get<int>(), std::distance(scenarios.begin(), it));
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const auto& a, const auto& b) { return order(a) < order(b); });
  nlohmann::json header = id;
  header["shard"] = "0/1";
  header["merged_shards"] = count;
  return summarizeCampaign(std::move(header), rows, failed_flights);
}

}  // namespace slopenav::eval
