#include "slopenav/eval/flight.hpp"

#include <fstream>

#include "slopenav/common/point_cloud_ply.hpp"
#include "slopenav/common/tum.hpp"
#include "slopenav/eval/metrics.hpp"
#include "slopenav/eval/report.hpp"

namespace slopenav::eval {

FlightResult flyScenario(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config, nav::NavConfig nav_config,
                         const FlightOptions& options, const std::filesystem::path& out,
                         const ProgressCallback& progress) {
  const double d0 = options.avoidance_distance.value_or(scenario.avoidance_distance_m);
  nav_config.setAvoidanceDistance(d0);
  nav_config.settings.ground_truth_odometry = options.ground_truth_odometry;
  nav_config.settings.inject_latency = options.inject_latency;

  sim::Simulator sim(scenario, sim_config, options.seed);
  NavAssistant ours(nav_config);
  RunSettings run;
  run.duration = options.duration;
  run.stick_mapping = nav_config.planner.joystick;
  FlightResult result;
  result.record = flyClosedLoop(sim, ours, run, progress);

  SummaryContext context;
  context.scenario = scenario.name;
  context.seed = options.seed;
  context.odometry_source = options.ground_truth_odometry ? "ground_truth" : "lio";
  context.avoidance_distance_m = d0;
  context.drone_size_m = sim_config.vehicle.vehicle.quadrotor.size();
  context.series_period_s = 1.0 / run.series_rate_hz;
  context.stack = &ours.stack();
  result.summary = summaryOf(result.record, context);

  if (!out.empty()) {
    std::filesystem::create_directories(out);
    std::ofstream(out / "summary.json") << result.summary.dump(2) << "\n";
    writeTum(out / "trajectory.tum", result.record.estimated_trajectory);
    writeTum(out / "trajectory_truth.tum", result.record.truth_trajectory);
    std::vector<Vec3> occupied;
    ours.stack().map().collectOccupiedCells(ours.stack().map().windowBounds(), occupied);
    std::vector<Vec3f> occupied_f;
    occupied_f.reserve(occupied.size());
    for (const Vec3& p : occupied) occupied_f.push_back(p.cast<float>());
    writePointCloudPly(out / "map.ply", occupied_f);
    writePointCloudPly(out / "cloud.ply", ours.registeredCloud().points());
    writeReport(out / "report.html", {result.record, result.summary, sim.world(), ours.registeredCloud().points()});
  }
  return result;
}

}  // namespace slopenav::eval
