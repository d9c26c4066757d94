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
