#include "slopenav/mapping/inflation_counters.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>

#include "prefetch.hpp"

namespace slopenav::mapping {

InflationCounters::InflationCounters(const MapConfig& config, const RingWindow& window)
    : unknown_inflation_(config.inflation.unknown_inflation),
      occupied_offsets_(CellOffsets::ball(config.inflation.r_occ / config.resolution, window)),
      unknown_offsets_(CellOffsets::ball(config.inflation.r_unk / config.resolution, window)),
      n_occ_(window.cellCount() + 2 * kPadding, 0) {
  if (unknown_inflation_) n_unk_.assign(window.cellCount() + 2 * kPadding, 0);
  resetAll();
}

void InflationCounters::resetAll() {
  std::fill(n_occ_.begin(), n_occ_.end(), 0);
  std::fill(n_unk_.begin(), n_unk_.end(), static_cast<std::uint16_t>(unknown_offsets_.size()));
}

void InflationCounters::scatter(const RingWindow& window, HugePageVector<std::uint16_t>& counters,
                                const CellOffsets& offsets, const Vec3i& idx, std::uint32_t slot, int delta,
                                const SlotOwner& owner) {
  if (window.size()[RingWindow::kRowAxis] % 8 == 0 &&
      window.holdsNeighbourhood(idx, offsets.lower(), offsets.upper())) {
    // Fast path (most cells): the whole neighbourhood is in the window and does not wrap, so
    // each row of it is one or two aligned blocks of eight counters, one vector add each.
    // (Copies in and out of locals let the compiler use one SIMD add: the counters and the
    // masks have the same type and might otherwise alias.)
    // In a parallel stage, only the owner's rows (most neighbourhoods lie in one stripe).
    const std::uint32_t centre_layer = owner.layerOf(slot);
    const SlotOwner::Share share =
        owner.shareOfLayers(centre_layer, offsets.lower().y(), offsets.upper().y());
    if (share == SlotOwner::Share::None) return;
    const std::uint32_t phase = slot & 7;
    std::uint16_t* base = counters.data() + kPadding + slot - phase;
    for (const CellOffsets::RowChunk& chunk : offsets.chunks(phase)) {
      if (share == SlotOwner::Share::Some &&
          !owner.ownsLayer(centre_layer + static_cast<std::uint32_t>(chunk.y)))
        continue;
      std::uint16_t* p = base + chunk.linear;
      std::array<std::uint16_t, 8> row, mask;
      std::memcpy(row.data(), p, sizeof(row));
      std::memcpy(mask.data(), chunk.mask.data(), sizeof(mask));
      if (delta > 0) {
        for (std::size_t i = 0; i < 8; ++i) row[i] = static_cast<std::uint16_t>(row[i] + mask[i]);
      } else {
        for (std::size_t i = 0; i < 8; ++i) row[i] = static_cast<std::uint16_t>(row[i] - mask[i]);
      }
      std::memcpy(p, row.data(), sizeof(row));
    }
    return;
  }
  addInWindow(window, counters, offsets.offsets(), idx, delta, owner);
}

void InflationCounters::addInWindow(const RingWindow& window, HugePageVector<std::uint16_t>& counters,
                                    std::span<const Vec3i> offsets, const Vec3i& idx, int delta,
                                    const SlotOwner& owner) {
  window.forEachInWindow(idx, offsets, [&](std::uint32_t target) {
    if (!owner.owns(target)) return;
    std::uint16_t& c = counters[kPadding + target];
    c = static_cast<std::uint16_t>(c + delta);
  });
}

void InflationCounters::prefetch(std::uint32_t slot, Occupancy from, Occupancy to,
                                 const SlotOwner& owner) const {
  // Only the rows this member writes: a hint for another member's row would pull its cache line
  // away from the core that writes it.
  const std::uint32_t layer = owner.layerOf(slot);
  auto hint = [&](const HugePageVector<std::uint16_t>& counters, const CellOffsets& offsets) {
    const SlotOwner::Share share = owner.shareOfLayers(layer, offsets.lower().y(), offsets.upper().y());
    if (share == SlotOwner::Share::None) return;
    for (const CellOffsets::RowStart& start : offsets.rowStarts()) {
      if (share == SlotOwner::Share::All || owner.ownsLayer(layer + static_cast<std::uint32_t>(start.y))) {
        prefetchForWrite(counters.data() + kPadding + slot + start.linear);
      }
    }
  };
  if (from == Occupancy::Occupied || to == Occupancy::Occupied) hint(n_occ_, occupied_offsets_);
  if (unknown_inflation_ && (from == Occupancy::Unknown || to == Occupancy::Unknown))
    hint(n_unk_, unknown_offsets_);
}

void InflationCounters::apply(const RingWindow& window, const Vec3i& idx, std::uint32_t slot, Occupancy from,
                              Occupancy to, const SlotOwner& owner) {
  if (from == Occupancy::Occupied) scatter(window, n_occ_, occupied_offsets_, idx, slot, -1, owner);
  if (to == Occupancy::Occupied) scatter(window, n_occ_, occupied_offsets_, idx, slot, +1, owner);
  if (!unknown_inflation_) return;
  if (from == Occupancy::Unknown) scatter(window, n_unk_, unknown_offsets_, idx, slot, -1, owner);
  if (to == Occupancy::Unknown) scatter(window, n_unk_, unknown_offsets_, idx, slot, +1, owner);
}

void InflationCounters::resetEntering(std::uint32_t slot) {
  n_occ_[kPadding + slot] = 0;
  if (unknown_inflation_) n_unk_[kPadding + slot] = static_cast<std::uint16_t>(unknown_offsets_.size());
}

void InflationCounters::addToEnteringSlab(const RingWindow& window, const Vec3i& idx, Occupancy state,
                                          int axis, int slab_coordinate, const SlotOwner& owner) {
  if (state == Occupancy::Unknown) return;
  const int component = slab_coordinate - idx[axis];
  auto addOver = [&](HugePageVector<std::uint16_t>& counters, const CellOffsets& offsets, int delta) {
    if (std::abs(component) <= offsets.reach()) {
      addInWindow(window, counters, offsets.withComponent(axis, component), idx, delta, owner);
    }
  };
  if (state == Occupancy::Occupied) addOver(n_occ_, occupied_offsets_, +1);
  if (unknown_inflation_) addOver(n_unk_, unknown_offsets_, -1);
}

}  // namespace slopenav::mapping
