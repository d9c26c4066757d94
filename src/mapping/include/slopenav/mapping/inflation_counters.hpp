#pragma once
// The inflated map: two counters per cell, kept exact while the probability map changes and
// while the window slides.
//
// Definitions, with every cell outside the window Unknown:
//   N_occ(c) = number of Occupied cells u with u - c in I_occ
//   N_unk(c) = number of Unknown cells u with u - c in I_unk
// Both start from the all-Unknown map (N_occ = 0, N_unk = |I_unk|) and move by +-1 over an
// offset set on each change of a cell's state. The offset sets are symmetric, so scattering
// from the changed cell reaches exactly the cells whose count it belongs to.

#include <cstdint>
#include <vector>

#include "slopenav/common/huge_page_allocator.hpp"
#include "slopenav/mapping/cell_offsets.hpp"
#include "slopenav/mapping/map_config.hpp"
#include "slopenav/mapping/map_query.hpp"
#include "slopenav/mapping/ring_window.hpp"
#include "slopenav/mapping/slot_owner.hpp"

namespace slopenav::mapping {

class InflationCounters {
 public:
  /// Counters for every cell of `window` (its geometry, not its position, is used); every update
  /// takes the window in its current position.
  InflationCounters(const MapConfig& config, const RingWindow& window);

  bool unknownInflation() const { return unknown_inflation_; }
  const CellOffsets& occupiedOffsets() const { return occupied_offsets_; }
  const CellOffsets& unknownOffsets() const { return unknown_offsets_; }
  std::size_t bytesPerCell() const { return sizeof(std::uint16_t) * (unknown_inflation_ ? 2 : 1); }

  /// Every cell Unknown.
  void resetAll();

  /// Hints that `owner`'s counters around `slot` will soon be updated (no effect on results).
  void prefetch(std::uint32_t slot, Occupancy from, Occupancy to, const SlotOwner& owner) const;
  /// A cell in the window changed state: updates the counters around it that `owner` writes
  /// (in a parallel stage every member applies every change).
  void apply(const RingWindow& window, const Vec3i& idx, std::uint32_t slot, Occupancy from, Occupancy to,
             const SlotOwner& owner);

  // Sliding by one slab. The departing cells become "outside", i.e. Unknown; the entering cells
  // start all-Unknown and receive what the known cells near them contribute.
  /// N_occ += occupied and N_unk += unknown (when kept) at one slot: what a departing slab
  /// withdraws from a cell beyond it, summed over the slab.
  void add(std::uint32_t slot, int occupied, int unknown) {
    n_occ_[kPadding + slot] = static_cast<std::uint16_t>(n_occ_[kPadding + slot] + occupied);
    if (unknown_inflation_)
      n_unk_[kPadding + slot] = static_cast<std::uint16_t>(n_unk_[kPadding + slot] + unknown);
  }
  /// The counters of a cell entering the window (Unknown), before its known neighbours are added.
  void resetEntering(std::uint32_t slot);
  /// Adds what the known cell `idx` (state `state`) contributes to the cells of the entering
  /// slab at world coordinate `slab_coordinate` along `axis`; only the owner's cells change.
  void addToEnteringSlab(const RingWindow& window, const Vec3i& idx, Occupancy state, int axis,
                         int slab_coordinate, const SlotOwner& owner);

  std::uint16_t occupiedCount(std::uint32_t slot) const { return n_occ_[kPadding + slot]; }
  std::uint16_t unknownCount(std::uint32_t slot) const {
    return unknown_inflation_ ? n_unk_[kPadding + slot] : 0;
  }
  Inflation inflationAt(std::uint32_t slot) const {
    if (n_occ_[kPadding + slot] > 0) return Inflation::Occupied;
    if (unknown_inflation_ && n_unk_[kPadding + slot] > 0) return Inflation::Unknown;
    return Inflation::None;
  }

 private:
  // The 8-wide row chunks of the fast path may read and write (adding 0) up to a chunk beyond
  // the first and last cell.
  static constexpr std::size_t kPadding = 64;

  static void scatter(const RingWindow& window, HugePageVector<std::uint16_t>& counters,
                      const CellOffsets& offsets, const Vec3i& idx, std::uint32_t slot, int delta,
                      const SlotOwner& owner);
  static void addInWindow(const RingWindow& window, HugePageVector<std::uint16_t>& counters,
                          std::span<const Vec3i> offsets, const Vec3i& idx, int delta,
                          const SlotOwner& owner);

  bool unknown_inflation_;
  CellOffsets occupied_offsets_;
  CellOffsets unknown_offsets_;
  HugePageVector<std::uint16_t> n_occ_;  // kPadding + cells + kPadding
  HugePageVector<std::uint16_t> n_unk_;  // empty when unknown inflation is off
};

}  // namespace slopenav::mapping
