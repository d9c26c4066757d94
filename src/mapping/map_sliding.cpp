// The window follows the sensor. Each one-slab step keeps every counter exact with "outside the
// window = Unknown": the departing cells become Unknown (their contributions are withdrawn
// from the cells that stay), and the entering cells start all-Unknown and receive the
// contributions of the known cells near the face they enter by.

#include <algorithm>
#include <cstdlib>

#include "prefetch.hpp"
#include "slopenav/mapping/occupancy_map.hpp"

namespace slopenav::mapping {

void OccupancyMap::followSensor(const Vec3& sensor_position, FrameStats& stats) {
  const Vec3i cell = cellIndexOf(sensor_position, config_.resolution);
  if (!window_.contains(cell)) {
    reset(sensor_position);
    stats.map_reset = true;
    return;
  }
  const Vec3i offset = cell - window_.center();
  for (int axis = 0; axis < 3; ++axis) {
    // Follow by the excess over the threshold only: one slab at a time in steady flight.
    const int excess = offset[axis] > slide_threshold_cells_    ? offset[axis] - slide_threshold_cells_
                       : offset[axis] < -slide_threshold_cells_ ? offset[axis] + slide_threshold_cells_
                                                                : 0;
    for (int k = 0; k < std::abs(excess); ++k) slideOneSlab(axis, excess > 0 ? 1 : -1);
    stats.slabs_slid += std::abs(excess);
  }
}

void OccupancyMap::slideOneSlab(int axis, int direction) {
  const Vec3i old_origin = window_.origin();
  const int side = window_.size()[axis];
  const int departing = direction > 0 ? old_origin[axis] : old_origin[axis] + side - 1;
  const int entering = direction > 0 ? old_origin[axis] + side : old_origin[axis] - 1;
  const std::size_t interior_side = static_cast<std::size_t>(2 * axis + (direction > 0 ? 1 : 0));

  // The other two axes, the one with the smaller stride innermost.
  const int inner = axis == 0 ? 1 : 0;
  const int outer = 3 - axis - inner;
  // Memory hints: `ahead(slot)` is called for the cell kAhead steps further along the slab's
  // rows and, when lead_rows > 0, for the one lead_rows rows further too. A slab across x-rows
  // (the common slide) touches one cache line per cell and array, which the hardware does not
  // fetch ahead by itself; that line also holds the cell's neighbours beyond the slab, and what
  // a departing cell scatters reaches the rows up to the counters' reach ahead of it. Measured:
  // the slide of a slab takes ~40 % less time (docs/mapping.md, round 5).
  constexpr int kAhead = 16;
  auto forEachInSlab = [&](int coordinate, int lead_rows, auto&& visit, auto&& ahead) {
    Vec3i idx;
    idx[axis] = coordinate;
    const Vec3i& o = window_.origin();
    const int inner_end = o[inner] + window_.size()[inner];
    const int outer_end = o[outer] + window_.size()[outer];
    for (idx[outer] = o[outer]; idx[outer] < outer_end; ++idx[outer]) {
      for (idx[inner] = o[inner]; idx[inner] < inner_end; ++idx[inner]) {
        // Near a row's end `next` wraps onto a slot of the slab already visited: a wasted
        // hint, never a wrong one.
        Vec3i next = idx;
        next[inner] += kAhead;
        ahead(window_.slotOf(next));
        if (lead_rows > 0) {
          next[outer] += lead_rows;
          ahead(window_.slotOf(next));
        }
        visit(idx, window_.slotOf(idx));
      }
    }
  };

  auto knownIn = [&](int coordinate) -> std::int32_t& {
    return known_in_layer_[axis][static_cast<std::size_t>(coordinate & (side - 1))];
  };

  // 1. One pass over the departing slab, while it is still in the window: each known cell
  //    withdraws its contributions from the cells beyond the slab (none lies in the slab), then
  //    the slot is reset for the entering cell, all Unknown. Sliding runs before any update of
  //    the frame, when the settled cells are the clamped ones.
  const bool any_known = knownIn(departing) > 0;
  const int reach = std::max({inflation_.occupiedOffsets().reach(),
                              inflation_.unknownInflation() ? inflation_.unknownOffsets().reach() : 0, frontiers_ ? 1 : 0});
  forEachInSlab(
      departing, any_known ? reach : 0,
      [&](const Vec3i& idx, std::uint32_t slot) {
        Cell& cell = cells_[slot];
        if (any_known) {
          if (const Occupancy state = model_.classify(cell.log_odds); state != Occupancy::Unknown) {
            inflation_.forgetDeparting(window_, idx, slot, state, axis, direction);
            if (frontiers_ && state == Occupancy::Free) updateFrontierCounts(frontier_beyond_slab_[interior_side], idx, slot, -1);
            for (const int other : {inner, outer}) --known_in_layer_[other][static_cast<std::size_t>(idx[other] & (window_.size()[other] - 1))];
          }
        }
        if (cell.log_odds == model_.clampMin()) {
          const std::uint32_t brick = window_.brickOfSlot(slot);
          --saturated_cells_[brick];
          --settled_cells_[brick];
        }
        cell = Cell{};
        inflation_.resetEntering(slot);
      },
      [&](std::uint32_t slot) {
        prefetchForWrite(&cells_[slot]);
        inflation_.prefetchEntering(slot);
      });
  knownIn(departing) = 0;

  // 2. Move the window: the slab's slots now hold the entering cells.
  Vec3i new_origin = old_origin;
  new_origin[axis] += direction;
  window_.setOrigin(new_origin);

  // 3. The known cells near the entering face add their contributions to it.
  for (int k = 1; k <= std::min(reach, side - 1); ++k) {
    const int layer = entering - direction * k;
    if (knownIn(layer) == 0) continue;
    forEachInSlab(
        layer, 0,
        [&](const Vec3i& idx, std::uint32_t slot) {
          const Occupancy state = model_.classify(cells_[slot].log_odds);
          if (state == Occupancy::Unknown) return;
          inflation_.addToEnteringSlab(window_, idx, state, axis, entering);
          if (frontiers_ && k == 1 && state == Occupancy::Free) {
            window_.forEachInWindow(idx, frontier_offsets_.withComponent(axis, direction), [&](std::uint32_t target) {
              cells_[target].n_f = static_cast<std::uint8_t>(cells_[target].n_f + 1);
            });
          }
        },
        [&](std::uint32_t slot) { prefetchForWrite(&cells_[slot]); });
  }
}

}  // namespace slopenav::mapping
