#pragma once
// A campaign: many assisted flights over randomized worlds and pilot scripts, the statistics a
// safety case needs (collisions per kilometre, the clearance distribution, fallbacks), and a
// deterministic split of the flights into shards so any batch scheduler can spread it out.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace slopenav::eval {

struct CampaignSettings {
  std::filesystem::path config_dir;
  std::vector<std::string> scenarios;
  int seeds = 10;       ///< randomized variants per scenario
  int shard_index = 0;  ///< this shard runs flights i with i % shard_count == shard_index
  int shard_count = 1;
  double duration_s = 0.0;        ///< per flight; 0: the scenario's
  int jobs = 1;                   ///< flights run in parallel threads
  std::filesystem::path out_dir;  ///< per-flight summaries when not empty
};

/// One randomized flight: scenario, variant k: world seed, flight seed, pilot speed and noise.
struct CampaignFlight {
  std::string scenario;
  int variant = 0;
};

std::vector<CampaignFlight> campaignFlights(const CampaignSettings& settings);

/// The most shards a campaign is split into (a shard label's n; bounds what a merge allocates).
inline constexpr int kMaxShards = 10000;

/// A shard label "i/n" as (i, n) with 0 <= i < n <= kMaxShards; nullopt when it is not one.
std::optional<std::pair<int, int>> parseShard(const std::string& label);

/// Flies the settings' shard of the campaign; the JSON of summarizeCampaign. Before the first
/// flight every scenario is resolved and loaded (a ConfigError names a bad one) and the output
/// folder, when given, is prepared. A flight that fails (throws) is caught: it is listed under
/// `failed_flights` with its scenario, variant, flight seed and error, and the others fly on.
nlohmann::json runCampaign(const CampaignSettings& settings);

/// What identifies a campaign (scenarios, seeds, duration) and the shard.
nlohmann::json campaignHeader(const CampaignSettings& settings);

/// The header plus the statistics of the flights' rows ({scenario, variant, summary}): flights,
/// distance, collisions (total, by kind, per km), the per-flight minimum clearance distribution,
/// the fallbacks by cause, the rows themselves, and the flights that failed ({scenario, variant,
/// flight_seed, error}; they count nowhere else).
nlohmann::json summarizeCampaign(nlohmann::json header, const std::vector<nlohmann::json>& rows,
                                 const nlohmann::json& failed_flights = nlohmann::json::array());

/// One campaign from the results of all its shards (each the JSON runCampaign printed), in the
/// order of the unsharded campaign. Throws std::invalid_argument, naming the result, when one is
/// not a shard's JSON, is from another campaign (scenarios, seeds, duration), repeats a shard, or
/// when a shard is missing.
nlohmann::json mergeCampaignShards(const std::vector<nlohmann::json>& shards);

}  // namespace slopenav::eval
