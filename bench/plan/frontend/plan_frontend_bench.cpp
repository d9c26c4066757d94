#include "plan_frontend_bench.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "slopenav/common/stats.hpp"
#include "slopenav/common/stopwatch.hpp"
#include "slopenav/planning/corridor_generator.hpp"
#include "slopenav/planning/joystick_mapping.hpp"
#include "slopenav/planning/reference_path_search.hpp"

namespace slopenav::bench {

using mapping::ObstacleCells;
using planning::CorridorResult;
using planning::PathSearchResult;

namespace {

/// The compute time of one problem: the median of its repeated calls, so that a preemption of
/// the process during one call (the machine is shared) does not count as the problem's cost.
template <typename Call>
double problemMs(int repetitions, std::vector<double>& scratch, Call&& call) {
  scratch.clear();
  for (int r = 0; r < repetitions; ++r) {
    const Stopwatch watch;
    call();
    scratch.push_back(watch.elapsedMs());
  }
  return median(scratch);
}

/// Forwards every query to a map and measures the time spent collecting obstacle cells, which
/// is the map's work, not the planner's: the benchmark reports the corridor's time with and
/// without it.
class CollectTimingMap final : public mapping::MapQuery {
 public:
  explicit CollectTimingMap(const mapping::MapQuery& map) : map_(map) {}

  double collectMs() const { return collect_ms_; }
  void resetTiming() { collect_ms_ = 0.0; }

  double resolution() const override { return map_.resolution(); }
  mapping::Box windowBounds() const override { return map_.windowBounds(); }
  bool inWindow(const Vec3i& idx) const override { return map_.inWindow(idx); }
  mapping::Occupancy occupancy(const Vec3i& idx) const override { return map_.occupancy(idx); }
  mapping::Inflation inflation(const Vec3i& idx) const override { return map_.inflation(idx); }
  bool isFrontier(const Vec3i& idx) const override { return map_.isFrontier(idx); }
  void collectObstacleCells(const mapping::Box& box, ObstacleCells which,
                            std::vector<Vec3>& out) const override {
    const Stopwatch watch;
    map_.collectObstacleCells(box, which, out);
    collect_ms_ += watch.elapsedMs();
  }
  std::optional<Vec3i> firstInflatedOnSegment(const Vec3& a, const Vec3& b) const override {
    return map_.firstInflatedOnSegment(a, b);
  }
  TimeNs lastUpdateStamp() const override { return map_.lastUpdateStamp(); }

 private:
  const mapping::MapQuery& map_;
  mutable double collect_ms_ = 0.0;
};

/// Per-problem compute times and counts of one corridor variant.
struct CorridorTimes {
  std::vector<double> ms;      ///< whole corridor generation
  std::vector<double> cut_ms;  ///< the same without the map's collection of obstacle cells
  std::vector<double> points;
  std::vector<double> faces;
  std::map<std::string, int> status;
};

void addTimes(nlohmann::json& j, const std::string& prefix, const std::string& suffix,
              const std::vector<double>& ms) {
  const Summary s = summarize(ms);
  j[prefix + "_ms_median" + suffix] = s.median;
  j[prefix + "_ms_p99" + suffix] = s.p99;
  j[prefix + "_ms_mean" + suffix] = s.mean;
}

}  // namespace

struct FrontendTimer::State {
  State(const planning::PlannerConfig& config, int reps)
      : repetitions(reps),
        joystick(config.joystick),
        path_search(config.path_search),
        corridor(config.corridor) {}

  void timeCorridor(const FrontendProblem& p, ObstacleCells which, CorridorTimes& out) {
    CollectTimingMap map(*p.map);
    std::vector<double> total, cut;
    for (int r = 0; r < repetitions; ++r) {
      map.resetTiming();
      const Stopwatch watch;
      corridor.generate(map, path.path, p.odometry.position, p.odometry.stamp, which, sfc);
      total.push_back(watch.elapsedMs());
      cut.push_back(total.back() - map.collectMs());
    }
    out.ms.push_back(median(total));
    out.cut_ms.push_back(median(cut));
    ++out.status[planning::toString(sfc.status)];
    out.points.push_back(sfc.obstacle_points);
    if (sfc.ok()) out.faces.push_back(static_cast<double>(sfc.corridor.faces.size()));
  }

  int repetitions;
  planning::JoystickMapping joystick;
  planning::ReferencePathSearch path_search;
  planning::CorridorGenerator corridor;
  PathSearchResult path;
  CorridorResult sfc;

  std::size_t problems = 0;
  std::vector<double> path_ms, path_nodes, scratch;
  std::map<std::string, int> path_status;
  int start_escapes = 0, goal_relocations = 0, goal_truncations = 0;
  CorridorTimes frontier, unknown;
  std::vector<double> rotated, tightened, min_applied_shrink;
  int reduced_corridors = 0;
};

FrontendTimer::FrontendTimer(const planning::PlannerConfig& config, int repetitions)
    : state_(std::make_unique<State>(config, repetitions)) {}

FrontendTimer::~FrontendTimer() = default;

void FrontendTimer::add(const FrontendProblem& p) {
  State& s = *state_;
  ++s.problems;
  const planning::LocalGoal goal =
      s.joystick.map(p.joystick, p.odometry.position, yawOf(p.odometry.orientation));
  s.path_ms.push_back(problemMs(s.repetitions, s.scratch, [&] {
    s.path_search.search(*p.map, p.odometry.position, goal, p.odometry.stamp, s.path);
  }));
  s.path_nodes.push_back(s.path.start_escape.nodes_expanded + s.path.goal_escape.nodes_expanded);
  ++s.path_status[planning::toString(s.path.status)];
  s.start_escapes += s.path.start_inflated && s.path.start_escape.found();
  s.goal_relocations += s.path.goal_escape.found();
  s.goal_truncations += s.path.usable() && s.path.goal_truncated;
  if (!s.path.usable()) return;
  s.timeCorridor(p, ObstacleCells::OccupiedAndUnknown, s.unknown);
  s.timeCorridor(p, ObstacleCells::OccupiedAndFrontier, s.frontier);  // last: `sfc` keeps this one
  s.rotated.push_back(s.sfc.rotated_planes);
  s.tightened.push_back(s.sfc.box_tightenings);
  if (s.sfc.ok()) {
    s.min_applied_shrink.push_back(s.sfc.min_applied_shrink);
    s.reduced_corridors += s.sfc.reduced_faces > 0;
  }
}

nlohmann::json FrontendTimer::report() const {
  const State& s = *state_;
  const CorridorTimes& frontier = s.frontier;
  const CorridorTimes& unknown = s.unknown;
  nlohmann::json j;
  j["problems"] = s.problems;
  j["repetitions"] = s.repetitions;
  if (s.path_ms.empty()) return j;
  addTimes(j, "path", "", s.path_ms);
  j["path_bfs_nodes_p99"] = quantile(s.path_nodes, 0.99);
  j["path_bfs_nodes_max"] = summarize(s.path_nodes).max;
  j["path_status"] = s.path_status;
  j["path_start_escapes"] = s.start_escapes;
  j["path_goal_relocations"] = s.goal_relocations;
  j["path_goal_truncations"] = s.goal_truncations;
  if (frontier.ms.empty()) return j;
  addTimes(j, "sfc", "", frontier.ms);
  addTimes(j, "sfc", "_all_unknown", unknown.ms);
  addTimes(j, "sfc_cut", "", frontier.cut_ms);
  addTimes(j, "sfc_cut", "_all_unknown", unknown.cut_ms);
  j["sfc_all_unknown_over_frontier_median"] = median(unknown.ms) / median(frontier.ms);
  j["sfc_cut_all_unknown_over_frontier_median"] = median(unknown.cut_ms) / median(frontier.cut_ms);
  j["sfc_points_median"] = median(frontier.points);
  j["sfc_points_max"] = summarize(frontier.points).max;
  j["sfc_points_median_all_unknown"] = median(unknown.points);
  j["sfc_faces_median"] = median(frontier.faces);
  j["sfc_rotated_planes_mean"] = mean(s.rotated);
  j["sfc_box_tightenings_mean"] = mean(s.tightened);
  // How close the corridors let the drone come to an obstacle cube (the drone's radius unless a
  // face had to be reduced because the seed was closer than that).
  j["sfc_reduced_corridors"] = s.reduced_corridors;
  if (!s.min_applied_shrink.empty()) {
    j["sfc_min_applied_shrink_median"] = median(s.min_applied_shrink);
    j["sfc_min_applied_shrink_min"] =
        *std::min_element(s.min_applied_shrink.begin(), s.min_applied_shrink.end());
  }
  j["sfc_status"] = frontier.status;
  j["sfc_status_all_unknown"] = unknown.status;
  return j;
}

nlohmann::json benchFrontend(const std::vector<FrontendProblem>& problems,
                             const planning::PlannerConfig& config, int repetitions) {
  FrontendTimer timer(config, repetitions);
  for (const FrontendProblem& p : problems) timer.add(p);
  return timer.report();
}

nlohmann::json benchFrontendSynthetic(const planning::PlannerConfig& config,
                                      const SyntheticFlightOptions& options, int repetitions) {
  const SyntheticFlight flight(options);
  nlohmann::json j = benchFrontend(flight.problems(), config, repetitions);
  j["flight"] = flight.describe();
  j["flight"]["seed"] = options.seed;
  j["flight"]["r_occ_m"] = options.r_occ;
  j["flight"]["r_unk_m"] = options.r_unk;
  return j;
}

}  // namespace slopenav::bench
