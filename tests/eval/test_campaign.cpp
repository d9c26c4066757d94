#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "slopenav/common/config.hpp"
#include "slopenav/eval/campaign.hpp"

using namespace slopenav;

TEST(Campaign, ShardsPartitionTheFlights) {
  eval::CampaignSettings s;
  s.scenarios = {"narrow", "dynamic", "field-nd3"};
  s.seeds = 7;
  std::set<std::pair<std::string, int>> seen;
  std::size_t total = 0;
  s.shard_count = 4;
  for (int i = 0; i < 4; ++i) {
    s.shard_index = i;
    for (const auto& f : eval::campaignFlights(s)) {
      EXPECT_TRUE(seen.insert({f.scenario, f.variant}).second) << "a flight is in two shards";
      ++total;
    }
  }
  EXPECT_EQ(total, 21u);
}

namespace {

// A campaign of the built-in scenarios, on two threads.
eval::CampaignSettings campaignOf(std::vector<std::string> scenarios, int seeds, double duration_s) {
  eval::CampaignSettings s;
  s.config_dir = SLOPENAV_CONFIG_DIR;
  s.scenarios = std::move(scenarios);
  s.seeds = seeds;
  s.duration_s = duration_s;
  s.jobs = 2;
  return s;
}

}  // namespace

TEST(Campaign, AShortCampaignHasNoCollision) {
  const eval::CampaignSettings s = campaignOf({"narrow", "dynamic"}, 1, 15.0);
  const nlohmann::json r = eval::runCampaign(s);
  EXPECT_EQ(r["flights"].get<int>(), 2);
  EXPECT_GT(r["distance_km"].get<double>(), 0.0);
  EXPECT_EQ(r["collisions"].get<int>(), 0) << r.dump(2);
  EXPECT_EQ(r["collision_rate_per_km"].get<double>(), 0.0);
  EXPECT_GT(r["min_clearance_per_flight_m"]["min"].get<double>(), 0.0);
}

TEST(Campaign, AFailingFlightIsReportedWithItsSeedAndTheOthersAreKept) {
  eval::CampaignSettings s = campaignOf({"narrow"}, 2, 1.0);
  s.out_dir = std::filesystem::temp_directory_path() / "slopenav_campaign_failure";
  std::filesystem::remove_all(s.out_dir);
  std::filesystem::create_directories(s.out_dir);
  std::ofstream(s.out_dir / "narrow-0") << "a file where flight 0 writes its folder\n";
  const nlohmann::json r = eval::runCampaign(s);
  EXPECT_EQ(r["flights"].get<int>(), 1);
  ASSERT_EQ(r["failed_flights"].size(), 1u) << r.dump(2);
  const nlohmann::json& failed = r["failed_flights"][0];
  EXPECT_EQ(failed["scenario"], "narrow");
  EXPECT_EQ(failed["variant"], 0);
  EXPECT_TRUE(failed["flight_seed"].is_number_unsigned());
  EXPECT_NE(failed["error"].get<std::string>().find("narrow-0"), std::string::npos) << failed.dump();
  EXPECT_EQ(r["flight_results"][0]["variant"], 1);
  EXPECT_TRUE(std::filesystem::exists(s.out_dir / "narrow-1" / "summary.json"));
}

TEST(Campaign, BadScenariosAndOutputFoldersStopItBeforeAnyFlight) {
  eval::CampaignSettings s = campaignOf({"narrow", "no-such-scenario"}, 1, 1.0);
  s.out_dir = std::filesystem::temp_directory_path() / "slopenav_campaign_bad_input";
  std::filesystem::remove_all(s.out_dir);
  EXPECT_THROW(eval::runCampaign(s), ConfigError);
  EXPECT_FALSE(std::filesystem::exists(s.out_dir));  // stopped before anything was written
  // A scenario that loads, with a waypoint inside a box.
  const auto boxed = std::filesystem::temp_directory_path() / "slopenav_campaign_boxed.yaml";
  std::ofstream(boxed)
      << "description: boxed\nstart: {position: [0, 0, 1.5]}\nworld:\n  terrain: {inclination_deg: 0}\n"
         "  boxes: [{position: [3, 0], size_m: [1, 1, 2]}]\npilot:\n  waypoints: [{p: [3, 0, 1]}]\n";
  s.scenarios = {"narrow", boxed.string()};
  try {
    eval::runCampaign(s);
    ADD_FAILURE() << "a waypoint inside a box was flown";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pilot.waypoints[0].p"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(s.out_dir));
  s.scenarios = {"narrow"};
  std::ofstream(s.out_dir) << "a file, not a folder\n";
  EXPECT_THROW(eval::runCampaign(s), std::runtime_error);
  std::filesystem::remove(s.out_dir);
}

TEST(Campaign, MergeKeepsTheShardsFailedFlights) {
  eval::CampaignSettings s;
  s.scenarios = {"narrow"};
  s.seeds = 2;
  s.shard_count = 2;
  std::vector<nlohmann::json> shards;
  for (int i = 0; i < 2; ++i) {
    s.shard_index = i;
    const nlohmann::json failed = {
        {{"scenario", "narrow"}, {"variant", i}, {"flight_seed", 7}, {"error", "x"}}};
    shards.push_back(eval::summarizeCampaign(eval::campaignHeader(s), {}, failed));
  }
  const nlohmann::json merged = eval::mergeCampaignShards(shards);
  ASSERT_EQ(merged["failed_flights"].size(), 2u);
  EXPECT_EQ(merged["flights"].get<int>(), 0);
}

namespace {

// A shard's JSON as runCampaign prints it, with made-up flights: the merge reads only the rows.
nlohmann::json fakeShard(int index, int count, const std::vector<eval::CampaignFlight>& flights) {
  eval::CampaignSettings s;
  s.scenarios = {"narrow", "dynamic"};
  s.seeds = 3;
  s.duration_s = 30.0;
  s.shard_index = index;
  s.shard_count = count;
  std::vector<nlohmann::json> rows;
  for (const auto& f : flights) {
    const double metres = 10.0 * (f.variant + 1) + (f.scenario == "narrow" ? 1.0 : 2.0);
    nlohmann::json events = nlohmann::json::array();
    if (f.scenario == "dynamic" && f.variant == 2) events.push_back({{"time_s", 3.0}, {"kind", "person"}});
    rows.push_back({{"scenario", f.scenario},
                    {"variant", f.variant},
                    {"summary",
                     {{"trajectory_length_m", metres},
                      {"collisions", {{"count", events.size()}, {"events", events}}},
                      {"min_clearance_m", 0.1 * (f.variant + 1)},
                      {"fallbacks", {{"corridor_failure", f.variant}}}}}});
  }
  return eval::summarizeCampaign(eval::campaignHeader(s), rows);
}

std::vector<nlohmann::json> fakeShards(int count) {
  eval::CampaignSettings s;
  s.scenarios = {"narrow", "dynamic"};
  s.seeds = 3;
  s.shard_count = count;
  std::vector<nlohmann::json> shards;
  for (int i = 0; i < count; ++i) {
    s.shard_index = i;
    shards.push_back(fakeShard(i, count, eval::campaignFlights(s)));
  }
  return shards;
}

}  // namespace

TEST(Campaign, MergedShardsEqualTheUnshardedCampaign) {
  const nlohmann::json whole = fakeShards(1).front();
  std::vector<nlohmann::json> shards = fakeShards(4);
  std::swap(shards[0], shards[3]);  // the order of the files does not matter
  nlohmann::json merged = eval::mergeCampaignShards(shards);
  EXPECT_EQ(merged["merged_shards"].get<int>(), 4);
  merged.erase("merged_shards");
  EXPECT_EQ(merged, whole);
  EXPECT_EQ(whole["flights"].get<int>(), 6);
  EXPECT_EQ(whole["collisions"].get<int>(), 1);
  EXPECT_EQ(whole["collisions_by_kind"]["person"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(whole["distance_km"].get<double>(), (11 + 12 + 21 + 22 + 31 + 32) / 1000.0);
  EXPECT_EQ(whole["fallbacks"]["corridor_failure"].get<int>(), 0 + 0 + 1 + 1 + 2 + 2);
  EXPECT_DOUBLE_EQ(whole["min_clearance_per_flight_m"]["min"].get<double>(), 0.1);
}

TEST(Campaign, MergeRefusesIncompleteOrMixedShards) {
  auto refuses = [](const std::vector<nlohmann::json>& shards, const std::string& why) {
    try {
      eval::mergeCampaignShards(shards);
      ADD_FAILURE() << "merged although " << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  std::vector<nlohmann::json> shards = fakeShards(3);
  refuses({shards[0], shards[2]}, "missing shards 1/3");
  refuses({shards[0], shards[1], shards[1], shards[2]}, "given twice");
  refuses({shards[0], fakeShards(2)[1], shards[2]}, "not one of the others'");
  shards[1]["seeds"] = 4;
  refuses(shards, "from another campaign");
  refuses({nlohmann::json::array()}, "not the JSON of a campaign shard");
  refuses({}, "no shard results");
}

TEST(Campaign, ShardLabelsParseOnlyWhenWellFormed) {
  EXPECT_EQ(eval::parseShard("0/1"), std::optional(std::pair(0, 1)));
  EXPECT_EQ(eval::parseShard("7/8"), std::optional(std::pair(7, 8)));
  EXPECT_EQ(eval::parseShard("9999/10000"), std::optional(std::pair(9999, eval::kMaxShards)));
  // Counts that overflow an int, or exceed the bound, must not wrap into a small count.
  for (const char* bad : {"8/8", "-1/4", "1/0", "1", "a/b", "1/4x", "", "0/99999999999999", "0/10001",
                          "0/4294967297", "1/2/3", " 0/1", "0/+1"})
    EXPECT_FALSE(eval::parseShard(bad)) << bad;
}
