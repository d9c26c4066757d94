#include "slopenav/planning/nearest_free_cell_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slopenav::planning {

using mapping::Inflation;
using mapping::Occupancy;

const char* toString(EscapeOutcome outcome) {
  switch (outcome) {
    case EscapeOutcome::NotRun:
      return "not_run";
    case EscapeOutcome::Found:
      return "found";
    case EscapeOutcome::BudgetExhausted:
      return "budget_exhausted";
    case EscapeOutcome::RadiusExhausted:
      return "radius_exhausted";
    case EscapeOutcome::StartOutsideWindow:
      return "start_outside_window";
  }
  return "unknown";
}

NearestFreeCellSearch::NearestFreeCellSearch(int connectivity, double max_radius, int node_budget)
    : node_budget_(node_budget), max_radius_(max_radius) {
  if (connectivity != 6 && connectivity != 26)
    throw std::invalid_argument("BFS connectivity must be 6 or 26");
  if (!(max_radius > 0.0) || !std::isfinite(max_radius))
    throw std::invalid_argument("BFS radius must be > 0");
  if (node_budget <= 0) throw std::invalid_argument("BFS node budget must be > 0");
  // Faces first, then edges, then corners: a fixed order makes every tie-break deterministic,
  // and a cell's face neighbours are reached through it before its diagonal ones.
  for (int norm1 = 1; norm1 <= 3; ++norm1) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (std::abs(dx) + std::abs(dy) + std::abs(dz) != norm1) continue;
          if (connectivity == 6 && norm1 > 1) continue;
          neighbour_offsets_.emplace_back(dx, dy, dz);
        }
  }
}

void NearestFreeCellSearch::prepareWorkspace(double resolution) {
  if (resolution == workspace_resolution_) return;
  workspace_resolution_ = resolution;
  // A cell belongs to the search ball when its centre is within max_radius of the start cell's.
  radius_cells_ = static_cast<int>(std::floor(max_radius_ / resolution + 1e-9));
  radius_cells_sq_ =
      static_cast<int>(std::floor((max_radius_ / resolution) * (max_radius_ / resolution) + 1e-9));
  side_ = 2 * radius_cells_ + 1;
  const std::size_t cells = static_cast<std::size_t>(side_) * side_ * side_;
  visited_generation_.assign(cells, 0);
  parent_step_.assign(cells, 0);
  queue_.assign(cells, 0);
  generation_ = 0;
}

int NearestFreeCellSearch::localIndex(const Vec3i& offset) const {
  return ((offset.z() + radius_cells_) * side_ + (offset.y() + radius_cells_)) * side_ +
         (offset.x() + radius_cells_);
}

void NearestFreeCellSearch::search(const mapping::MapQuery& map, const Vec3& from, EscapeResult& result) {
  result.outcome = EscapeOutcome::NotRun;
  result.depth = 0;
  result.nodes_expanded = 0;
  result.cells.clear();
  const double res = map.resolution();
  const Vec3i start = map.indexOf(from);
  if (!map.inWindow(start)) {
    result.outcome = EscapeOutcome::StartOutsideWindow;
    return;
  }
  prepareWorkspace(res);
  if (++generation_ == 0) {  // wrapped after 2^32 searches: forget every stamp once
    std::fill(visited_generation_.begin(), visited_generation_.end(), 0u);
    generation_ = 1;
  }

  const auto offsetOf = [this](int local) {
    const int x = local % side_, y = (local / side_) % side_, z = local / (side_ * side_);
    return Vec3i(x - radius_cells_, y - radius_cells_, z - radius_cells_);
  };

  int head = 0, tail = 0;
  const int start_local = localIndex(Vec3i::Zero());
  visited_generation_[start_local] = generation_;
  queue_[tail++] = start_local;
  int level_end = tail;  // queue index one past the current BFS level
  int depth = 0;
  int best_local = -1;
  double best_distance_sq = std::numeric_limits<double>::infinity();
  bool budget_exhausted = false;

  while (head < tail) {
    if (head == level_end) {
      if (best_local >= 0) break;  // the nearest level with a free cell is complete
      ++depth;
      level_end = tail;
    }
    if (result.nodes_expanded == node_budget_) {
      budget_exhausted = true;
      break;
    }
    const int local = queue_[head++];
    ++result.nodes_expanded;
    const Vec3i offset = offsetOf(local);
    const Vec3i cell = start + offset;
    if (map.inflation(cell) == Inflation::None) {
      const double d2 = (map.centerOf(cell) - from).squaredNorm();
      if (d2 < best_distance_sq) {
        best_distance_sq = d2;
        best_local = local;
      }
      continue;  // a free cell ends its branch
    }
    if (best_local >= 0) continue;  // the next level is not needed any more
    for (std::size_t k = 0; k < neighbour_offsets_.size(); ++k) {
      const Vec3i next_offset = offset + neighbour_offsets_[k];
      if (next_offset.squaredNorm() > radius_cells_sq_) continue;
      const int next_local = localIndex(next_offset);
      if (visited_generation_[next_local] == generation_) continue;
      const Vec3i next = start + next_offset;
      if (!map.inWindow(next) || map.occupancy(next) == Occupancy::Occupied) continue;
      visited_generation_[next_local] = generation_;
      parent_step_[next_local] = static_cast<std::uint8_t>(k);
      queue_[tail++] = next_local;
    }
  }

  if (best_local < 0) {
    result.outcome = budget_exhausted ? EscapeOutcome::BudgetExhausted : EscapeOutcome::RadiusExhausted;
    return;
  }
  result.outcome = EscapeOutcome::Found;
  result.depth = depth;
  result.cells.resize(static_cast<std::size_t>(depth) + 1);
  Vec3i offset = offsetOf(best_local);
  for (int i = depth; i >= 0; --i) {
    result.cells[static_cast<std::size_t>(i)] = start + offset;
    if (i > 0) offset -= neighbour_offsets_[parent_step_[localIndex(offset)]];
  }
}

}  // namespace slopenav::planning
