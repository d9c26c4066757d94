#pragma once
// Reference path searching: the paper's Algorithm 1, run at 10 Hz.
//
//   p_s <- p_odom; P_inf <- {}
//   if p_odom is inflated:      p_s, P_inf <- BFS(p_odom)            (leave inflation)
//   if p_g is not inflated:     p_g, P_no_inf <- FindFarestGrid(p_s, p_g)
//   else:                       p_gn <- BFS(p_g); p_g, P_no_inf <- FindFarestGrid(p_s, p_gn)
//   P <- P_inf followed by P_no_inf
//
// Additions the paper leaves implicit, each reported in the result:
// - a goal outside the map window is first pulled back along p_s -> p_g to the window's edge
//   (outside it everything is Unknown Inflation and a BFS there could only burn its budget);
// - when the BFS from an inflated goal finds nothing, the path heads for the requested goal and
//   stops at the first inflated cell (FindFarestGrid(p_s, p_g)): still safe, and the pilot's
//   intent is kept (status GoalRelocationFailed, a usable path);
// - while escaping inflation the reference speed is at least `escape_speed`, so that a released
//   stick (v_r = 0) still lets the MPC follow P_inf out.

#include <cstdint>

#include "slopenav/common/config.hpp"
#include "slopenav/common/time.hpp"
#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"
#include "slopenav/msgs/reference_path.hpp"
#include "slopenav/planning/farthest_free_cell.hpp"
#include "slopenav/planning/joystick_mapping.hpp"
#include "slopenav/planning/nearest_free_cell_search.hpp"

namespace slopenav::planning {

struct PathSearchParams {
  int connectivity = 26;           ///< BFS graph: 6 or 26 neighbours
  double max_search_radius = 2.5;  ///< beta of Algorithm 1, m
  int node_budget = 70000;         ///< BFS expansions per search (a 2.5 m ball holds ~65,400 cells)
  double escape_speed = 0.5;       ///< minimum v_r while P_inf is not empty, m/s

  /// Reads the `path_search` section of planner.yaml.
  static PathSearchParams fromYaml(const ConfigNode& node);
};

enum class PathSearchStatus : std::uint8_t {
  NotRun,
  Ok,
  GoalRelocationFailed,  ///< usable: the goal was inflated and no free cell was found near it
  InvalidInput,          ///< non-finite position, or an invalid local goal
  StartOutsideWindow,    ///< p_odom is outside the map window
  StartEscapeFailed,     ///< the BFS from p_odom found no No Inflation cell: no path
};
const char* toString(PathSearchStatus status);

struct PathSearchResult {
  PathSearchStatus status = PathSearchStatus::NotRun;
  msgs::ReferencePath path;  ///< P; empty unless usable()
  bool start_inflated = false;
  bool goal_inflated = false;
  bool goal_clipped_to_window = false;
  bool goal_truncated = false;  ///< FindFarestGrid stopped before its target
  EscapeResult start_escape;    ///< the BFS from p_odom (NotRun when p_odom is No Inflation)
  EscapeResult goal_escape;     ///< the BFS from p_g (NotRun when p_g is No Inflation)
  FarthestFreeCell farthest;    ///< the FindFarestGrid step

  bool usable() const {
    return status == PathSearchStatus::Ok || status == PathSearchStatus::GoalRelocationFailed;
  }
};

class ReferencePathSearch {
 public:
  explicit ReferencePathSearch(const PathSearchParams& params = {});

  const PathSearchParams& params() const { return params_; }

  /// One search from the vehicle's `position` towards `goal` (from JoystickMapping). `result`
  /// is overwritten; its buffers are reused across calls.
  void search(const mapping::MapQuery& map, const Vec3& position, const LocalGoal& goal, TimeNs stamp,
              PathSearchResult& result);

 private:
  /// P_inf from the BFS cells: the start point, then the cell centres where the walk turns.
  void appendEscapePath(const mapping::MapQuery& map, const Vec3& position, const EscapeResult& escape,
                        std::vector<Vec3>& points) const;

  PathSearchParams params_;
  NearestFreeCellSearch bfs_;
};

}  // namespace slopenav::planning
