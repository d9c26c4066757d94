#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "slopenav/eval/flight.hpp"

using namespace slopenav;

namespace {
const std::filesystem::path kConfig = SLOPENAV_CONFIG_DIR;
}

TEST(Flight, ShortNarrowFlightWritesEveryOutputAndASummaryThatAddsUp) {
  const sim::Scenario scenario = sim::Scenario::load(kConfig / "scenarios" / "narrow.yaml");
  eval::FlightOptions options;
  options.seed = 4;
  options.duration = fromSeconds(10.0);
  const auto out = std::filesystem::temp_directory_path() / "slopenav_test_flight";
  std::filesystem::remove_all(out);
  const eval::FlightResult r = eval::flyScenario(scenario, sim::SimulatorConfig::load(kConfig),
                                                 nav::NavConfig::load(kConfig), options, out);
  for (const char* f : {"summary.json", "report.html", "trajectory.tum", "trajectory_truth.tum", "map.ply", "cloud.ply"}) {
    EXPECT_GT(std::filesystem::file_size(out / f), 0u) << f;
  }
  const auto& s = r.summary;
  EXPECT_EQ(s["scenario"], "narrow");
  EXPECT_EQ(s["odometry_source"], "lio");
  EXPECT_NEAR(s["flight_time_s"].get<double>(), 10.0, 0.01);
  EXPECT_EQ(s["collisions"]["count"].get<std::size_t>(), r.record.contacts.size());
  EXPECT_GE(s["d_min_m"].get<double>(), s["min_clearance_m"].get<double>());  // the centre is inside the body
  EXPECT_LT(s["ate_rmse_m"].get<double>(), 0.1);
  for (const char* module : {"lio_imu", "lio_scan", "map", "frontend", "mpc"}) {
    EXPECT_GT(s["compute_ms"][module]["count"].get<int>(), 0) << module;
  }
  // 30 Hz frames mapped for most of the flight, the MPC at 100 Hz.
  EXPECT_GT(s["compute_ms"]["map"]["count"].get<int>(), 250);
  EXPECT_NEAR(s["compute_ms"]["mpc"]["count"].get<int>(), 1000, 2);
  // The page embeds the data and nothing that could end its script early.
  std::ifstream page(out / "report.html");
  std::stringstream html;
  html << page.rdbuf();
  EXPECT_EQ(html.str().find("/*SLOPENAV_DATA*/"), std::string::npos);
  EXPECT_NE(html.str().find("\"scenario\":\"narrow\""), std::string::npos);
}
