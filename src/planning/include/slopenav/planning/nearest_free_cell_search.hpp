#pragma once
// Breadth-first search from a cell to the nearest No Inflation cell: the BreadthFirstSearch of
// the paper's Algorithm 1, used both to leave inflation (from p_odom) and to move an inflated
// local goal to a nearby reachable one (from p_g).
//
// The search walks the cell graph (6- or 26-connected) through cells that are inside the map
// window, inside the maximum search radius (the paper's beta, a ball around the start cell) and
// not Occupied in the probability map (the start cell excepted: the drone may be in one after a
// disturbance). It stops at the first BFS level that holds a No Inflation cell, and among that
// level's No Inflation cells returns the one whose centre is nearest (Euclidean) to the query
// point; ties go to the first found, so the result is deterministic. Its cost is bounded by a
// budget on expanded nodes, never by wall time.
//
// The workspace (a cube of side 2 * radius + 1 cells with generation stamps) is allocated once
// per map resolution, so a search allocates nothing.

#include <cstdint>
#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::planning {

enum class EscapeOutcome : std::uint8_t {
  NotRun,
  Found,               ///< a No Inflation cell was reached
  BudgetExhausted,     ///< the node budget ran out first
  RadiusExhausted,     ///< every reachable cell within the radius was expanded, none is No Inflation
  StartOutsideWindow,  ///< the start cell is not in the map window
};
const char* toString(EscapeOutcome outcome);

struct EscapeResult {
  EscapeOutcome outcome = EscapeOutcome::NotRun;
  int depth = 0;           ///< BFS steps from the start cell to the found cell
  int nodes_expanded = 0;  ///< cells taken off the queue
  /// Start cell, ..., found cell (inclusive); consecutive cells are graph neighbours. Empty
  /// unless Found.
  std::vector<Vec3i> cells;

  bool found() const { return outcome == EscapeOutcome::Found; }
};

class NearestFreeCellSearch {
 public:
  /// `connectivity` is 6 (faces) or 26 (faces, edges, corners); `max_radius` in metres;
  /// `node_budget` > 0 cells.
  NearestFreeCellSearch(int connectivity, double max_radius, int node_budget);

  /// Searches from the cell containing `from` (finite, world frame).
  void search(const mapping::MapQuery& map, const Vec3& from, EscapeResult& result);

 private:
  void prepareWorkspace(double resolution);
  int localIndex(const Vec3i& offset) const;

  int node_budget_;
  double max_radius_;
  std::vector<Vec3i> neighbour_offsets_;
  // Workspace, sized for the current resolution.
  double workspace_resolution_ = 0.0;
  int radius_cells_ = 0;
  int radius_cells_sq_ = 0;
  int side_ = 0;
  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> visited_generation_;
  std::vector<std::uint8_t> parent_step_;  ///< index in neighbour_offsets_ of the step into the cell
  std::vector<int> queue_;                 ///< local indices
};

}  // namespace slopenav::planning
