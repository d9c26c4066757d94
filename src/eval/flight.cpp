#include "slopenav/eval/flight.hpp"

#include <fstream>

#include "slopenav/common/point_cloud_ply.hpp"
#include "slopenav/common/tum.hpp"
#include "slopenav/eval/metrics.hpp"
#include "slopenav/eval/report.hpp"

namespace slopenav::eval {

namespace {

// Flies `assistant` through the scenario and writes what every flight writes.
FlightResult fly(sim::Simulator& sim, Assistant& assistant, const FlightOptions& options,
                 SummaryContext context, const planning::JoystickMappingParams& stick_mapping,
                 const std::filesystem::path& out, const ProgressCallback& progress) {
  RunSettings run;
  run.duration = options.duration;
  run.stick_mapping = stick_mapping;
  FlightResult result;
  result.record = flyClosedLoop(sim, assistant, run, progress);
  context.scenario = sim.scenario().name;
  context.seed = options.seed;
  context.drone_size_m = sim.config().vehicle.vehicle.quadrotor.size();
  context.series_period_s = 1.0 / run.series_rate_hz;
  result.summary = summaryOf(result.record, context);
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    std::ofstream(out / "summary.json") << result.summary.dump(2) << "\n";
    writeTum(out / "trajectory_truth.tum", result.record.truth_trajectory);
    writeReport(out / "report.html", {result.record, result.summary, sim.world(), assistant.mappedPoints()});
  }
  return result;
}

}  // namespace

FlightResult flyScenario(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                         nav::NavConfig nav_config, const FlightOptions& options,
                         const std::filesystem::path& out, const ProgressCallback& progress) {
  const double d0 = options.avoidance_distance.value_or(scenario.avoidance_distance_m);
  nav_config.setInflationRadii(d0, scenario.unknown_inflation_m);

  sim::Simulator sim(scenario, sim_config, options.seed);
  NavAssistantOptions switches;
  switches.ground_truth_odometry = options.ground_truth_odometry;
  switches.inject_latency = options.inject_latency;
  NavAssistant ours(nav_config, std::make_shared<msgs::Mid360Pattern>(sim_config.lidar.pattern), switches);
  SummaryContext context;
  context.odometry_source = options.ground_truth_odometry ? "ground_truth" : "lio";
  context.avoidance_distance_m = d0;
  context.unknown_inflation_m = nav_config.map.inflation.r_unk;
  context.stack = &ours.stack();
  FlightResult result = fly(sim, ours, options, context, nav_config.planner.joystick, out, progress);
  if (!out.empty()) {
    writeTum(out / "trajectory.tum", result.record.estimated_trajectory);
    std::vector<Vec3> occupied;
    ours.stack().map().collectOccupiedCells(ours.stack().map().windowBounds(), occupied);
    std::vector<Vec3f> occupied_f;
    occupied_f.reserve(occupied.size());
    for (const Vec3& p : occupied) occupied_f.push_back(p.cast<float>());
    writePointCloudPly(out / "map.ply", occupied_f);
    writePointCloudPly(out / "cloud.ply", ours.registeredCloud().points());
  }
  return result;
}

FlightResult flyBaseline(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                         const BaselineParams& baseline, const FlightOptions& options,
                         const std::filesystem::path& out, const ProgressCallback& progress) {
  sim::Simulator sim(scenario, sim_config, options.seed);
  BaselineAssistant assistant(baseline, sim_config.vehicle.vehicle.manual_flight);
  SummaryContext context;
  context.odometry_source = "ground_truth";  // a camera drone's own VIO, emulated by the truth
  context.avoidance_distance_m = baseline.clearance_m;
  // The stick-following metric reads the sticks as the baseline's own manual mode does.
  planning::JoystickMappingParams sticks;
  const auto& flight = sim_config.vehicle.vehicle.manual_flight;
  sticks.full_stick_speed =
      Vec3(flight.full_stick_speed_mps, flight.full_stick_speed_mps, flight.full_stick_climb_mps);
  sticks.deadband = flight.deadband;
  return fly(sim, assistant, options, context, sticks, out, progress);
}

}  // namespace slopenav::eval
