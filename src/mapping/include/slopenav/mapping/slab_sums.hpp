#pragma once
// Row sums over the departing slab of a slide: what the cells beyond it lose, as sums of row
// segments of the slab, at a cost that does not depend on how many of the slab's cells are known.
//
// A counter of a cell t beyond the slab counts the slab's cells u with t - u in an offset set I,
// as the scatters add it (the sets are symmetric: the same as u - t in I). Those offsets have one value along
// the slide's axis (the distance of t from the slab); grouped by their component along the slab's outer axis,
// their components along its inner axis form runs, so the count is, per run, the difference of two running
// sums of one row of the slab.

#include <cstdint>
#include <span>
#include <vector>

#include "slopenav/common/types.hpp"
#include "slopenav/mapping/map_query.hpp"

namespace slopenav::mapping {

/// The offsets d of a set with d[outer] == outer_offset and lo <= d[inner] <= hi.
struct SectionRun {
  int outer_offset;
  int lo;
  int hi;
};

/// The runs covering `offsets` (one section of a set: a single value along the slide's axis).
std::vector<SectionRun> sectionRuns(std::span<const Vec3i> offsets, int inner, int outer);

/// Running sums of the Known, Occupied and Free cells along each row of a slab.
class SlabSums {
 public:
  enum Kind { kKnown = 0, kOccupied = 1, kFree = 2 };

  /// Room for `rows` rows of `length` cells, read with offsets up to `reach` beyond the row ends.
  /// Every row must be filled again before it is read; memory is allocated only when the shape
  /// needs more than any shape before it.
  void resize(int rows, int length, int reach);

  /// Fills row `row` from the states of its cells: state(i) for i = 0 .. length - 1 is the
  /// Occupancy of the i-th cell. Rows are independent: different threads may fill different rows.
  template <typename StateOf>
  void fillRow(int row, StateOf&& state);

  /// How many cells of `kind` row `row` holds.
  int total(Kind kind, int row) const { return sums(kind, row)[reach_ + length_]; }
  /// Whether cell `i` of row `row` is of `kind`.
  bool holds(Kind kind, int row, int i) const {
    const std::int32_t* s = sums(kind, row);
    return s[reach_ + i + 1] != s[reach_ + i];
  }
  /// For i = 0 .. length - 1: out[i] += the number of cells of `kind` in row `row` at positions
  /// i - run.hi .. i - run.lo (positions outside the row hold none).
  void addRunCounts(Kind kind, int row, const SectionRun& run, std::span<std::int32_t> out) const;

 private:
  // Row r of kind k: stride_ values, value reach_ + i + 1 = cells of the kind among 0 .. i
  // (0 before the row, its total after it).
  const std::int32_t* sums(Kind kind, int row) const { return values_.data() + offsetOf(kind, row); }
  std::int32_t* sums(Kind kind, int row) { return values_.data() + offsetOf(kind, row); }
  std::size_t offsetOf(Kind kind, int row) const {
    return (static_cast<std::size_t>(kind) * static_cast<std::size_t>(rows_) +
            static_cast<std::size_t>(row)) *
           stride_;
  }

  int rows_ = 0;
  int length_ = 0;
  int reach_ = 0;
  std::size_t stride_ = 0;
  std::vector<std::int32_t> values_;
};

/// The runs of one section of an offset set, and the kind of cells its counter counts.
struct SlabSection {
  SlabSums::Kind kind;
  std::vector<SectionRun> runs;
};

template <typename StateOf>
void SlabSums::fillRow(int row, StateOf&& state) {
  std::int32_t* known = sums(kKnown, row);
  std::int32_t* occupied = sums(kOccupied, row);
  std::int32_t* free = sums(kFree, row);
  std::int32_t k = 0, o = 0, f = 0;
  for (int i = 0; i < length_; ++i) {
    const Occupancy s = state(i);
    k += s != Occupancy::Unknown ? 1 : 0;
    o += s == Occupancy::Occupied ? 1 : 0;
    f += s == Occupancy::Free ? 1 : 0;
    const std::size_t at = static_cast<std::size_t>(reach_ + i + 1);
    known[at] = k;
    occupied[at] = o;
    free[at] = f;
  }
  for (std::size_t at = static_cast<std::size_t>(reach_ + length_ + 1); at < stride_; ++at) {
    known[at] = k;
    occupied[at] = o;
    free[at] = f;
  }
}

}  // namespace slopenav::mapping
