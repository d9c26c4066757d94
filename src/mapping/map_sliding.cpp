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

namespace {

// Index of a slide (axis, direction) in the per-slide tables.
std::size_t slideIndex(int axis, int direction) {
  return static_cast<std::size_t>(2 * axis + (direction > 0 ? 1 : 0));
}

}  // namespace

std::pair<int, int> OccupancyMap::slabAxes(int axis) const {
  const int first = axis == 0 ? 1 : 0;
  const int second = 3 - axis - first;
  const auto axes =
      window_.stride(first) < window_.stride(second) ? std::pair{first, second} : std::pair{second, first};
  // y has the largest stride, so it is never the inner axis: a row of a slab lies in one y
  // layer, hence in one member's stripe (the parallel stages of a slide rely on it).
  static_assert(RingWindow::kSlowAxis == 1);
  return axes;
}

int OccupancyMap::slideReach() const {
  return std::max({inflation_.occupiedOffsets().reach(),
                   inflation_.unknownInflation() ? inflation_.unknownOffsets().reach() : 0,
                   frontiers_ ? 1 : 0});
}

void OccupancyMap::prepareSliding() {
  slide_sections_.assign(6, {});
  for (int axis = 0; axis < 3; ++axis) {
    const auto [inner, outer] = slabAxes(axis);
    const int reach = slideReach();
    // The row sums' room for the largest slab, so that no slide allocates.
    slab_sums_.resize(window_.size()[outer], window_.size()[inner], reach);
    const int beyond = std::min(reach, window_.size()[axis] - 1);
    for (const int direction : {-1, 1}) {
      auto& sections = slide_sections_[slideIndex(axis, direction)];
      sections.resize(static_cast<std::size_t>(beyond) + 1);
      for (int a = 1; a <= beyond; ++a) {
        auto add = [&](SlabSums::Kind kind, const CellOffsets& set) {
          if (a > set.reach()) return;
          sections[static_cast<std::size_t>(a)].push_back(
              {kind, sectionRuns(set.withComponent(axis, direction * a), inner, outer)});
        };
        add(SlabSums::kOccupied, inflation_.occupiedOffsets());
        if (inflation_.unknownInflation()) add(SlabSums::kKnown, inflation_.unknownOffsets());
        if (frontiers_) add(SlabSums::kFree, frontier_offsets_);
      }
    }
  }
}

void OccupancyMap::slideOneSlab(int axis, int direction) {
  const Vec3i old_origin = window_.origin();
  const int side = window_.size()[axis];
  const int departing = direction > 0 ? old_origin[axis] : old_origin[axis] + side - 1;
  const int entering = direction > 0 ? old_origin[axis] + side : old_origin[axis] - 1;

  const auto [inner, outer] = slabAxes(axis);
  auto knownIn = [&](int coordinate) -> std::int32_t& {
    return known_in_layer_[axis][static_cast<std::size_t>(coordinate & (side - 1))];
  };
  auto forEachNoted = [&](auto&& visit) {
    for (const Lane& lane : lanes_)
      for (const KnownCell& c : lane.known) visit(c);
  };
  const int reach = slideReach();

  // Each stage runs on the team, each member on the cells of its stripes: the map after the
  // slide does not depend on the number of members. (The inner axis is never y, so a row of a
  // slab lies in one stripe. A slab across y is one y layer: one member slides it alone.)
  // 1. The departing slab, while it is still in the window: each member takes the row sums of
  //    its rows and resets their slots for the entering cells, all Unknown. Sliding runs before
  //    any update of the frame, when the settled cells are the clamped ones.
  const int length = window_.size()[inner];
  const int rows = window_.size()[outer];
  // Calls visit(row, first) for each row of the slab at `coordinate` that the owner writes,
  // `first` being the row's first cell (a row lies in one stripe). Only the slide's axis of the
  // origin moves, so this holds before and after the window moves.
  auto forEachOwnedRow = [&](int coordinate, const SlotOwner& owner, auto&& visit) {
    for (int row = 0; row < rows; ++row) {
      Vec3i first;
      first[axis] = coordinate;
      first[outer] = old_origin[outer] + row;
      first[inner] = old_origin[inner];
      if (owner.owns(window_.slotOf(first))) visit(row, first);
    }
  };
  slab_sums_.resize(rows, length, reach);
  team_->run([&](int k) {
    forEachOwnedRow(departing, lanes_[static_cast<std::size_t>(k)].owner, [&](int row, Vec3i idx) {
      slab_sums_.fillRow(row, [&](int i) {
        idx[inner] = old_origin[inner] + i;
        const std::uint32_t slot = window_.slotOf(idx);
        Cell& cell = cells_[slot];
        const Occupancy state = model_.classify(cell.log_odds);
        if (cell.log_odds == model_.clampMin()) {
          const std::uint32_t brick = window_.brickOfSlot(slot);
          --saturated_cells_[brick];
          --settled_cells_[brick];
        }
        if (state == Occupancy::Occupied) --occupied_cells_[window_.brickOfSlot(slot)];
        cell = Cell{};
        inflation_.resetEntering(slot);
        return state;
      });
    });
  });
  // 2. The cells beyond the slab (distance a along the axis, towards the interior) lose what its
  //    known cells contributed: per counter, a sum of row segments of the slab (SlabSums). Each
  //    member computes and applies them for its own rows.
  if (knownIn(departing) > 0) {
    const auto& sections = slide_sections_[slideIndex(axis, direction)];
    const int beyond = static_cast<int>(sections.size()) - 1;
    team_->run([&](int k) {
      Lane& lane = lanes_[static_cast<std::size_t>(k)];
      lane.withdrawn.assign(3 * static_cast<std::size_t>(length), 0);
      // What a row of cells loses, per kind of SlabSums.
      auto withdrawn = [&](SlabSums::Kind kind) {
        return std::span<std::int32_t>(lane.withdrawn)
            .subspan(static_cast<std::size_t>(kind) * static_cast<std::size_t>(length),
                     static_cast<std::size_t>(length));
      };
      const std::span<std::int32_t> occupied = withdrawn(SlabSums::kOccupied);
      const std::span<std::int32_t> known = withdrawn(SlabSums::kKnown);
      const std::span<std::int32_t> free = withdrawn(SlabSums::kFree);
      for (int a = 1; a <= beyond; ++a) {
        forEachOwnedRow(departing + direction * a, lane.owner, [&](int row, const Vec3i& first) {
          bool any = false;
          for (const SlabSection& section : sections[static_cast<std::size_t>(a)]) {
            for (const SectionRun& run : section.runs) {
              const int from = row - run.outer_offset;
              if (from < 0 || from >= rows || slab_sums_.total(section.kind, from) == 0) continue;
              slab_sums_.addRunCounts(section.kind, from, run, withdrawn(section.kind));
              any = true;
            }
          }
          if (!any) return;
          // The row's slots: its first cell's slot with the inner coordinate's part replaced
          // (masked: it wraps). Cheaper than a slotOf per cell, which cost ~10 % of a slide.
          auto innerPart = [&](int coordinate) {
            return static_cast<std::uint32_t>((coordinate & (length - 1)) * window_.stride(inner));
          };
          const std::uint32_t base = window_.slotOf(first) - innerPart(old_origin[inner]);
          for (std::size_t i = 0; i < occupied.size(); ++i) {
            if ((occupied[i] | known[i] | free[i]) == 0) continue;
            const std::uint32_t slot = base + innerPart(old_origin[inner] + static_cast<int>(i));
            inflation_.add(slot, -occupied[i], known[i]);
            cells_[slot].n_f = static_cast<std::uint8_t>(cells_[slot].n_f - free[i]);
          }
          std::fill(lane.withdrawn.begin(), lane.withdrawn.end(), 0);
        });
      }
    });
    // The known cells of the slab leave the layer counts of the other two axes.
    for (int row = 0; row < rows; ++row) {
      const int known = slab_sums_.total(SlabSums::kKnown, row);
      if (known == 0) continue;
      known_in_layer_[outer][static_cast<std::size_t>((old_origin[outer] + row) & (rows - 1))] -= known;
      for (int i = 0; i < length; ++i) {
        if (slab_sums_.holds(SlabSums::kKnown, row, i))
          --known_in_layer_[inner][static_cast<std::size_t>((old_origin[inner] + i) & (length - 1))];
      }
    }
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
      forEachOwnedRow(coordinate, lane.owner, [&](int, Vec3i idx) {
        for (int i = 0; i < length; ++i) {
          idx[inner] = old_origin[inner] + i;
          const Occupancy state = model_.classify(cells_[window_.slotOf(idx)].log_odds);
          if (state != Occupancy::Unknown) lane.known.push_back({idx, state});
        }
      });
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
