#include <gtest/gtest.h>

#include <set>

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

TEST(Campaign, AShortCampaignHasNoCollision) {
  eval::CampaignSettings s;
  s.config_dir = SLOPENAV_CONFIG_DIR;
  s.scenarios = {"narrow", "dynamic"};
  s.seeds = 1;
  s.duration_s = 15.0;
  s.jobs = 2;
  const nlohmann::json r = eval::runCampaign(s);
  EXPECT_EQ(r["flights"].get<int>(), 2);
  EXPECT_GT(r["distance_km"].get<double>(), 0.0);
  EXPECT_EQ(r["collisions"].get<int>(), 0) << r.dump(2);
  EXPECT_EQ(r["collision_rate_per_km"].get<double>(), 0.0);
  EXPECT_GT(r["min_clearance_per_flight_m"]["min"].get<double>(), 0.0);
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
  for (const char* bad : {"8/8", "-1/4", "1/0", "1", "a/b", "1/4x", ""})
    EXPECT_FALSE(eval::parseShard(bad)) << bad;
}
