#include "slopenav/planning/reference_path_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slopenav::planning {

using mapping::Inflation;

PathSearchParams PathSearchParams::fromYaml(const ConfigNode& node) {
  PathSearchParams p;
  node.read("connectivity", p.connectivity, 6, 26);
  if (p.connectivity != 6 && p.connectivity != 26) node.fail("connectivity", "expected 6 or 26");
  node.read("max_search_radius", p.max_search_radius, Range{0.0, 5.0, true, false});
  node.read("node_budget", p.node_budget, 1, 10'000'000);
  node.read("escape_speed", p.escape_speed, Range{0.0, 5.0, true, false});
  return p;
}

const char* toString(PathSearchStatus status) {
  switch (status) {
    case PathSearchStatus::NotRun:
      return "not_run";
    case PathSearchStatus::Ok:
      return "ok";
    case PathSearchStatus::GoalRelocationFailed:
      return "goal_relocation_failed";
    case PathSearchStatus::InvalidInput:
      return "invalid_input";
    case PathSearchStatus::StartOutsideWindow:
      return "start_outside_window";
    case PathSearchStatus::StartEscapeFailed:
      return "start_escape_failed";
  }
  return "unknown";
}

namespace {

/// Pulls `goal` back along start -> goal into the window, half a cell inside its faces so that
/// the clipped point's cell is surely a window cell. `start` is inside the window.
Vec3 clipToWindow(const mapping::MapQuery& map, const Vec3& start, const Vec3& goal) {
  const double half_cell = 0.5 * map.resolution();
  const Vec3 lo = map.windowBounds().min() + Vec3::Constant(half_cell);
  const Vec3 hi = map.windowBounds().max() - Vec3::Constant(half_cell);
  const Vec3 d = goal - start;
  double t = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] > 0.0 && goal[axis] > hi[axis]) t = std::min(t, (hi[axis] - start[axis]) / d[axis]);
    if (d[axis] < 0.0 && goal[axis] < lo[axis]) t = std::min(t, (lo[axis] - start[axis]) / d[axis]);
  }
  return start + d * std::max(t, 0.0);
}

}  // namespace

ReferencePathSearch::ReferencePathSearch(const PathSearchParams& params)
    : params_(params), bfs_(params.connectivity, params.max_search_radius, params.node_budget) {
  if (!(params.escape_speed > 0.0))
    throw std::invalid_argument("path search parameters: need escape_speed > 0");
}

void ReferencePathSearch::appendEscapePath(const mapping::MapQuery& map, const Vec3& position,
                                           const EscapeResult& escape, std::vector<Vec3>& points) const {
  points.push_back(position);
  const auto& cells = escape.cells;
  // Interior cells where the step direction changes; the last cell is p_s, the start of P_no_inf.
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    if (cells[i + 1] - cells[i] != cells[i] - cells[i - 1]) points.push_back(map.centerOf(cells[i]));
  }
}

void ReferencePathSearch::search(const mapping::MapQuery& map, const Vec3& position, const LocalGoal& goal,
                                 TimeNs stamp, PathSearchResult& result) {
  result.status = PathSearchStatus::NotRun;
  result.start_inflated = result.goal_inflated = false;
  result.goal_clipped_to_window = result.goal_truncated = false;
  result.start_escape.outcome = result.goal_escape.outcome = EscapeOutcome::NotRun;
  result.farthest = {};
  msgs::ReferencePath& path = result.path;
  path.stamp = stamp;
  path.points.clear();
  path.no_inflation_begin = 0;
  path.goal = position;
  path.yaw_reference = goal.yaw_reference;
  path.reference_speed = 0.0;

  if (!allFinite(position) || !goal.valid() || !allFinite(goal.goal) ||
      !std::isfinite(goal.reference_speed)) {
    result.status = PathSearchStatus::InvalidInput;
    return;
  }
  const Vec3i start_cell = map.indexOf(position);
  if (!map.inWindow(start_cell)) {
    result.status = PathSearchStatus::StartOutsideWindow;
    return;
  }

  // Lines 1-4: leave inflation.
  Vec3 p_s = position;
  result.start_inflated = map.inflation(start_cell) != Inflation::None;
  if (result.start_inflated) {
    bfs_.search(map, position, result.start_escape);
    if (!result.start_escape.found()) {
      result.status = PathSearchStatus::StartEscapeFailed;
      return;
    }
    appendEscapePath(map, position, result.start_escape, path.points);
    p_s = map.centerOf(result.start_escape.cells.back());
  }

  // Lines 5-9: the farthest visible No Inflation point towards the (relocated) goal.
  Vec3 p_g = clipToWindow(map, p_s, goal.goal);
  result.goal_clipped_to_window = p_g != goal.goal;
  if (!map.inWindow(map.indexOf(p_g))) p_g = p_s;  // a window not aligned to its cells: stay put
  Vec3 target = p_g;
  result.status = PathSearchStatus::Ok;
  result.goal_inflated = map.inflation(map.indexOf(p_g)) != Inflation::None;
  if (result.goal_inflated) {
    bfs_.search(map, p_g, result.goal_escape);
    if (result.goal_escape.found()) {
      target = map.centerOf(result.goal_escape.cells.back());
    } else {
      result.status = PathSearchStatus::GoalRelocationFailed;
    }
  }
  result.farthest = findFarthestFreeCell(map, p_s, target);
  result.goal_truncated = !result.farthest.reached_target;

  // Line 10: P = P_inf followed by P_no_inf.
  path.no_inflation_begin = path.points.size();
  path.points.push_back(p_s);
  path.points.push_back(result.farthest.end);
  path.goal = result.farthest.end;
  path.reference_speed =
      result.start_inflated ? std::max(goal.reference_speed, params_.escape_speed) : goal.reference_speed;
}

}  // namespace slopenav::planning
