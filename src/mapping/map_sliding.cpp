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
  const int first = axis == 0 ? 1 : 0;
  const int second = 3 - axis - first;
  const int inner = window_.stride(first) < window_.stride(second) ? first : second;
  const int outer = 3 - axis - inner;
  // Visits the owner's cells of a slab. Memory hints: a slab across z-rows (a vertical slide)
  // touches one cache line per cell and array, which the hardware does not fetch ahead by itself,
  // so there `ahead(slot)` is called for the cell kAhead steps further along the slab's rows
  // (measured: the slide of such a slab took ~40 % less time with the hints, docs/mapping.md,
  // round 5). A slab of whole z-rows is read in order and needs none.
  constexpr int kAhead = 16;
  const bool hints = window_.stride(inner) > 1;
  auto forEachInSlab = [&](int coordinate, const SlotOwner& owner, auto&& visit, auto&& ahead) {
    Vec3i idx;
    idx[axis] = coordinate;
    const Vec3i& o = window_.origin();
    const int inner_end = o[inner] + window_.size()[inner];
    const int outer_end = o[outer] + window_.size()[outer];
    for (idx[outer] = o[outer]; idx[outer] < outer_end; ++idx[outer]) {
      for (idx[inner] = o[inner]; idx[inner] < inner_end; ++idx[inner]) {
        const std::uint32_t slot = window_.slotOf(idx);
        if (!owner.owns(slot)) continue;
        // Near a row's end `next` wraps onto a slot of the slab already visited: a wasted
        // hint, never a wrong one.
        if (hints) {
          Vec3i next = idx;
          next[inner] += kAhead;
          if (const std::uint32_t next_slot = window_.slotOf(next); owner.owns(next_slot)) ahead(next_slot);
        }
        visit(idx, slot);
      }
    }
  };
  auto knownIn = [&](int coordinate) -> std::int32_t& {
    return known_in_layer_[axis][static_cast<std::size_t>(coordinate & (side - 1))];
  };
  auto forEachNoted = [&](auto&& visit) {
    for (const Lane& lane : lanes_)
      for (const KnownCell& c : lane.known) visit(c);
  };
  const int reach = std::max({inflation_.occupiedOffsets().reach(),
                              inflation_.unknownInflation() ? inflation_.unknownOffsets().reach() : 0, frontiers_ ? 1 : 0});

  // Each stage runs on the team, each member on the cells of its stripes: the map after the
  // slide does not depend on the number of members.
  // 1. The departing slab, while it is still in the window: each member notes its known cells
  //    and resets its slots for the entering cells, all Unknown. Sliding runs before any update
  //    of the frame, when the settled cells are the clamped ones.
  const bool any_known = knownIn(departing) > 0;
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    lane.known.clear();
    forEachInSlab(
        departing, lane.owner,
        [&](const Vec3i& idx, std::uint32_t slot) {
          Cell& cell = cells_[slot];
          if (any_known) {
            const Occupancy state = model_.classify(cell.log_odds);
            if (state != Occupancy::Unknown) lane.known.push_back({idx, slot, state});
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
  });
  // 2. Each member withdraws the noted cells' contributions from its cells beyond the slab
  //    (none lies in the slab).
  if (any_known) {
    team_->run([&](int k) {
      const SlotOwner& owner = lanes_[static_cast<std::size_t>(k)].owner;
      forEachNoted([&](const KnownCell& c) {
        inflation_.forgetDeparting(window_, c.idx, c.slot, c.state, axis, direction, owner);
        if (frontiers_ && c.state == Occupancy::Free) {
          updateFrontierCounts(frontier_beyond_slab_[interior_side], c.idx, c.slot, -1, owner);
        }
      });
    });
    forEachNoted([&](const KnownCell& c) {
      for (const int other : {inner, outer}) --known_in_layer_[other][static_cast<std::size_t>(c.idx[other] & (window_.size()[other] - 1))];
    });
  }
  knownIn(departing) = 0;

  // 3. Move the window: the slab's slots now hold the entering cells.
  Vec3i new_origin = old_origin;
  new_origin[axis] += direction;
  window_.setOrigin(new_origin);

  // 4. The known cells near the entering face add their contributions to it: each member notes
  //    those of its stripes, then adds what all of them contribute to its cells of the entering
  //    slab.
  const int layers = std::min(reach, side - 1);
  bool any_near = false;
  for (int k = 1; k <= layers; ++k) any_near = any_near || knownIn(entering - direction * k) > 0;
  if (!any_near) return;
  team_->run([&](int k) {
    Lane& lane = lanes_[static_cast<std::size_t>(k)];
    lane.known.clear();
    for (int layer = 1; layer <= layers; ++layer) {
      const int coordinate = entering - direction * layer;
      if (knownIn(coordinate) == 0) continue;
      forEachInSlab(
          coordinate, lane.owner,
          [&](const Vec3i& idx, std::uint32_t slot) {
            const Occupancy state = model_.classify(cells_[slot].log_odds);
            if (state != Occupancy::Unknown) lane.known.push_back({idx, slot, state});
          },
          [&](std::uint32_t slot) { prefetchForWrite(&cells_[slot]); });
    }
  });
  team_->run([&](int k) {
    const SlotOwner& owner = lanes_[static_cast<std::size_t>(k)].owner;
    const std::span<const Vec3i> beside = frontier_offsets_.withComponent(axis, direction);
    forEachNoted([&](const KnownCell& c) {
      inflation_.addToEnteringSlab(window_, c.idx, c.state, axis, entering, owner);
      if (frontiers_ && c.idx[axis] == entering - direction && c.state == Occupancy::Free) {
        window_.forEachInWindow(c.idx, beside, [&](std::uint32_t target) {
          if (owner.owns(target)) cells_[target].n_f = static_cast<std::uint8_t>(cells_[target].n_f + 1);
        });
      }
    });
  });
}

}  // namespace slopenav::mapping
