#pragma once
// Timing of the planner's frontend for `slopenav bench plan`: the reference path search
// (Algorithm 1) and the safe flight corridor, the latter built twice from the same paths, from
// Occupied + Frontier cells (the paper's choice) and from Occupied + every Unknown cell.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "slopenav/mapping/map_query.hpp"
#include "slopenav/msgs/joystick.hpp"
#include "slopenav/msgs/odometry.hpp"
#include "slopenav/planning/planner_config.hpp"

namespace slopenav::bench {

/// One frontend tick to replay: the map as it was, the odometry and the pilot's sticks.
struct FrontendProblem {
  const mapping::MapQuery* map = nullptr;
  msgs::Odometry odometry;
  msgs::JoystickCommand joystick;
};

/// Times frontend problems one at a time, as they come (from a live flight, or a list): each is
/// solved `repetitions` times (a problem's time is the median of its repetitions, the
/// statistics are over problems). report(): path_ms_median / p99, sfc_ms_median / p99,
/// sfc_ms_median_all_unknown / p99, their ratio, point and face counts, and status counts.
class FrontendTimer {
 public:
  FrontendTimer(const planning::PlannerConfig& config, int repetitions);
  ~FrontendTimer();
  FrontendTimer(const FrontendTimer&) = delete;
  FrontendTimer& operator=(const FrontendTimer&) = delete;

  void add(const FrontendProblem& problem);
  nlohmann::json report() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// A FrontendTimer over a list of problems.
nlohmann::json benchFrontend(const std::vector<FrontendProblem>& problems,
                             const planning::PlannerConfig& config, int repetitions);

/// A synthetic dense-vegetation flight: a sloped forest floor with trunks, branches and shrubs,
/// mapped by ray casting the Mid-360 scan pattern from viewpoints along a trail, with one map
/// snapshot per stage of the flight and frontend problems near the latest viewpoint of each.
struct SyntheticFlightOptions {
  std::uint64_t seed = 1;
  int stages = 4;
  int problems_per_stage = 25;
  double r_occ = 0.9;  ///< inflation radii of the field configuration, m
  double r_unk = 0.9;
};

class SyntheticFlight {
 public:
  explicit SyntheticFlight(const SyntheticFlightOptions& options);
  ~SyntheticFlight();
  SyntheticFlight(const SyntheticFlight&) = delete;
  SyntheticFlight& operator=(const SyntheticFlight&) = delete;

  const std::vector<FrontendProblem>& problems() const { return problems_; }
  /// Window, resolution and cell counts of the maps, for the report.
  nlohmann::json describe() const;

 private:
  struct Maps;
  std::unique_ptr<Maps> maps_;
  std::vector<FrontendProblem> problems_;
};

/// benchFrontend on a SyntheticFlight, with the flight described in the output.
nlohmann::json benchFrontendSynthetic(const planning::PlannerConfig& config,
                                      const SyntheticFlightOptions& options, int repetitions);

}  // namespace slopenav::bench
