#pragma once
// One assisted flight of a scenario with our navigation stack, end to end: build the simulator
// and the stack, fly in closed loop, compute the summary and (optionally) write every output.
//
// Outputs written to the folder:
//   summary.json          metrics (see docs/experiments.md for each field)
//   report.html           the flight report, self-contained, opens offline
//   trajectory.tum        the odometry the stack flew with (LIO), TUM format
//   trajectory_truth.tum  the simulator's truth at the same stamps
//   map.ply               Occupied cells of the final occupancy map (its window around the drone)
//   cloud.ply             the registered point cloud of the whole flight (0.1 m voxels)

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "slopenav/eval/baseline_assistant.hpp"
#include "slopenav/eval/closed_loop.hpp"

namespace slopenav::eval {

struct FlightOptions {
  std::uint64_t seed = 1;
  TimeNs duration = 0;  ///< 0: the scenario's
  bool ground_truth_odometry = false;
  bool inject_latency = false;
  /// Overrides the scenario's avoidance distance d_0.
  std::optional<double> avoidance_distance;
};

struct FlightResult {
  FlightRecord record;
  nlohmann::json summary;
};

/// Flies with our stack configured by `nav_config` (the options' switches and avoidance
/// distance applied on top). `out` may be empty (no files written).
FlightResult flyScenario(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                         nav::NavConfig nav_config, const FlightOptions& options,
                         const std::filesystem::path& out, const ProgressCallback& progress = {});

/// Flies the same scenario with a baseline assistant (summary.json, report.html and the truth
/// trajectory are written; it builds no map).
FlightResult flyBaseline(const sim::Scenario& scenario, const sim::SimulatorConfig& sim_config,
                         const BaselineParams& baseline, const FlightOptions& options,
                         const std::filesystem::path& out, const ProgressCallback& progress = {});

}  // namespace slopenav::eval
