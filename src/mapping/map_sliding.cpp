// The window follows the sensor. Each one-slab step keeps every counter exact with "outside the
// window = Unknown": the departing cells become Unknown (their contributions are withdrawn
// from the cells that stay), and the entering cells start all-Unknown and receive the
// contributions of the known cells near the face they enter by.

#include <algorithm>
#include <cstdlib>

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
  auto forEachInSlab = [&](int coordinate, auto&& visit) {
    Vec3i idx;
    idx[axis] = coordinate;
    const Vec3i& o = window_.origin();
    const int inner_end = o[inner] + window_.size()[inner];
    const int outer_end = o[outer] + window_.size()[outer];
    for (idx[outer] = o[outer]; idx[outer] < outer_end; ++idx[outer])
      for (idx[inner] = o[inner]; idx[inner] < inner_end; ++idx[inner]) visit(idx, window_.slotOf(idx));
  };

  auto knownIn = [&](int coordinate) -> std::int32_t& {
    return known_in_layer_[axis][static_cast<std::size_t>(coordinate & (side - 1))];
  };

  // 1. While still in the window, each known departing cell withdraws its contributions from
  //    the cells beyond its slab (those in the slab are reset below).
  if (knownIn(departing) > 0) {
    forEachInSlab(departing, [&](const Vec3i& idx, std::uint32_t slot) {
      const Occupancy state = model_.classify(cells_[slot].log_odds);
      if (state == Occupancy::Unknown) return;
      inflation_.forgetDeparting(window_, idx, slot, state, axis, direction);
      if (frontiers_ && state == Occupancy::Free) updateFrontierCounts(frontier_beyond_slab_[interior_side], idx, slot, -1);
      for (const int other : {inner, outer}) --known_in_layer_[other][static_cast<std::size_t>(idx[other] & (window_.size()[other] - 1))];
    });
    knownIn(departing) = 0;
  }

  // 2. Move the window: the slab's slots now hold the entering cells, all Unknown.
  Vec3i new_origin = old_origin;
  new_origin[axis] += direction;
  window_.setOrigin(new_origin);
  forEachInSlab(entering, [&](const Vec3i&, std::uint32_t slot) {
    // Sliding runs before any update of the frame, when the settled cells are the clamped ones.
    if (cells_[slot].log_odds == model_.clampMin()) {
      const std::uint32_t brick = window_.brickOfSlot(slot);
      --saturated_cells_[brick];
      --settled_cells_[brick];
    }
    cells_[slot] = Cell{};
    inflation_.resetEntering(slot);
  });

  // 3. The known cells near the entering face add their contributions to it.
  const int reach = std::max({inflation_.occupiedOffsets().reach(),
                              inflation_.unknownInflation() ? inflation_.unknownOffsets().reach() : 0, frontiers_ ? 1 : 0});
  for (int k = 1; k <= std::min(reach, side - 1); ++k) {
    const int layer = entering - direction * k;
    if (knownIn(layer) == 0) continue;
    forEachInSlab(layer, [&](const Vec3i& idx, std::uint32_t slot) {
      const Occupancy state = model_.classify(cells_[slot].log_odds);
      if (state == Occupancy::Unknown) return;
      inflation_.addToEnteringSlab(window_, idx, state, axis, entering);
      if (frontiers_ && k == 1 && state == Occupancy::Free) {
        window_.forEachInWindow(idx, frontier_offsets_.withComponent(axis, direction), [&](std::uint32_t target) {
          cells_[target].n_f = static_cast<std::uint8_t>(cells_[target].n_f + 1);
        });
      }
    });
  }
}

}  // namespace slopenav::mapping
