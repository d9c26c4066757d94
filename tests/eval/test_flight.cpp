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
  for (const char* f :
       {"summary.json", "report.html", "trajectory.tum", "trajectory_truth.tum", "map.ply", "cloud.ply"}) {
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

TEST(Flight, TheTruthTrajectoryCoversTheWholeFlightForEveryAssistant) {
  // Ours has no estimate before the LIO is initialised, a camera-drone baseline none at all: the
  // truth is the whole flight at the IMU rate either way, the estimate only where there is one.
  const sim::Scenario scenario = sim::Scenario::load(kConfig / "scenarios" / "dynamic.yaml");
  const sim::SimulatorConfig sim_config = sim::SimulatorConfig::load(kConfig);
  eval::FlightOptions options;
  options.duration = fromSeconds(3.0);
  const std::size_t imu_samples = static_cast<std::size_t>(3.0 * sim_config.vehicle.imu.rate_hz);
  const eval::FlightResult ours =
      eval::flyScenario(scenario, sim_config, nav::NavConfig::load(kConfig), options, {});
  EXPECT_NEAR(static_cast<double>(ours.record.truth_trajectory.size()), static_cast<double>(imu_samples),
              1.0);
  EXPECT_GT(ours.record.estimated_trajectory.size(), 0u);
  EXPECT_LT(ours.record.estimated_trajectory.size(), ours.record.truth_trajectory.size());
  ASSERT_EQ(ours.record.truth_at_estimates.size(), ours.record.estimated_trajectory.size());
  for (std::size_t i = 0; i < ours.record.truth_at_estimates.size(); ++i) {
    ASSERT_EQ(ours.record.truth_at_estimates[i].stamp, ours.record.estimated_trajectory[i].stamp);
  }
  const eval::FlightResult brake = eval::flyBaseline(
      scenario, sim_config, eval::BaselineParams::forMode(eval::BaselineMode::Brake), options, {});
  EXPECT_NEAR(static_cast<double>(brake.record.truth_trajectory.size()), static_cast<double>(imu_samples),
              1.0);
  EXPECT_TRUE(brake.record.estimated_trajectory.empty());
  EXPECT_TRUE(brake.summary["ate_rmse_m"].is_null());
}
