#pragma once
// Precomputed neighbourhoods of a cell: the paper's offset sets I_occ and I_unk (a ball) and
// the 3 x 3 x 3 block of the frontier counters.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/ring_window.hpp"

namespace slopenav::mapping {

class CellOffsets {
 public:
  /// Eight consecutive cells of a row (RingWindow::kRowAxis), starting at a linear offset;
  /// mask[i] is 1 where the i-th of them belongs to the set. The set is the union of its chunks,
  /// which lets a scatter add a row with one SIMD add per aligned block of eight it touches (one or
  /// two) instead of cell by cell.
  struct RowChunk {
    std::int32_t linear;
    std::int32_t y;  ///< the row's offset along y, the slow axis (which member writes it: SlotOwner)
    std::array<std::uint16_t, 8> mask;
  };
  /// The first cell of one row of the set.
  struct RowStart {
    std::int32_t linear;
    std::int32_t y;
  };

  /// The cell itself and every cell whose centre is closer than `radius_cells` (in cells) to
  /// its centre: |d| < r, strictly, as in the paper's Fig. of Unknown Grid Cells Inflation
  /// (r = 2 cells gives 9 cells in a plane). A No-Inflation cell is therefore at least r from
  /// the centre of every cell it is inflated by.
  static CellOffsets ball(double radius_cells, const RingWindow& window);
  /// The cell and its 26 neighbours.
  static CellOffsets block27(const RingWindow& window);

  std::size_t size() const { return offsets_.size(); }
  /// Largest |component| of any offset.
  int reach() const { return reach_; }
  /// Smallest and largest component of the offsets, per axis.
  const Vec3i& lower() const { return lower_; }
  const Vec3i& upper() const { return upper_; }
  std::span<const Vec3i> offsets() const { return offsets_; }
  /// The same offsets as linear slot differences, valid where
  /// RingWindow::holdsNeighbourhood(idx, lower(), upper()).
  std::span<const std::int32_t> linear() const { return linear_; }
  /// The chunks covering the set around a cell whose slot has row phase `phase` (= slot % 8),
  /// relative to slot - phase: every chunk starts on a multiple of 8 cells, so the scatters of
  /// neighbouring cells update identical 8-cell blocks (a partly overlapping unaligned update
  /// would stall on store forwarding). Valid where holdsNeighbourhood as for linear(), with
  /// rows of a multiple of 8 cells; a chunk may extend up to 7 cells beyond the set's
  /// extent along the row (mask 0 there).
  std::span<const RowChunk> chunks(std::uint32_t phase) const { return chunks_[phase]; }
  /// The first cell of each row (RingWindow::kRowAxis) of the set (for prefetching a neighbourhood, and for
  /// row-wise updates).
  std::span<const RowStart> rowStarts() const { return row_starts_; }
  /// The offsets whose component along `axis` equals `value` (|value| <= reach()).
  std::span<const Vec3i> withComponent(int axis, int value) const {
    return by_component_[static_cast<std::size_t>(axis * (2 * reach_ + 1) + value + reach_)];
  }

 private:
  CellOffsets(std::vector<Vec3i> offsets, const RingWindow& window);

  std::vector<Vec3i> offsets_;
  std::vector<std::int32_t> linear_;
  std::array<std::vector<RowChunk>, 8> chunks_;
  std::vector<RowStart> row_starts_;
  std::vector<std::vector<Vec3i>> by_component_;
  int reach_ = 0;
  Vec3i lower_ = Vec3i::Zero();
  Vec3i upper_ = Vec3i::Zero();
};

}  // namespace slopenav::mapping
