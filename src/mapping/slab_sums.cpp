#include "slopenav/mapping/slab_sums.hpp"

#include <algorithm>
#include <map>

namespace slopenav::mapping {

std::vector<SectionRun> sectionRuns(std::span<const Vec3i> offsets, int inner, int outer) {
  std::map<int, std::vector<int>> by_outer;
  for (const Vec3i& d : offsets) by_outer[d[outer]].push_back(d[inner]);
  std::vector<SectionRun> runs;
  for (auto& [outer_offset, inner_offsets] : by_outer) {
    std::sort(inner_offsets.begin(), inner_offsets.end());
    for (std::size_t i = 0; i < inner_offsets.size();) {
      std::size_t j = i;
      while (j + 1 < inner_offsets.size() && inner_offsets[j + 1] == inner_offsets[j] + 1) ++j;
      runs.push_back({outer_offset, inner_offsets[i], inner_offsets[j]});
      i = j + 1;
    }
  }
  return runs;
}

void SlabSums::resize(int rows, int length, int reach) {
  if (rows == rows_ && length == length_ && reach == reach_) return;
  rows_ = rows;
  length_ = length;
  reach_ = reach;
  stride_ = static_cast<std::size_t>(length + 2 * reach + 1);
  const std::size_t needed = 3 * static_cast<std::size_t>(rows) * stride_;
  if (values_.size() < needed) values_.resize(needed);
  // fillRow writes each row from its first cell on; the padding before it must read 0.
  for (const Kind kind : {kKnown, kOccupied, kFree}) {
    for (int row = 0; row < rows; ++row) std::fill_n(sums(kind, row), reach + 1, 0);
  }
}

void SlabSums::addRunCounts(Kind kind, int row, const SectionRun& run, std::span<std::int32_t> out) const {
  // Cells i - hi .. i - lo: sums[reach + i - lo + 1] - sums[reach + i - hi]; |lo|, |hi| <= reach
  // keeps both inside the padded row.
  const std::int32_t* s = sums(kind, row);
  const std::int32_t* upper = s + (reach_ - run.lo + 1);
  const std::int32_t* lower = s + (reach_ - run.hi);
  for (int i = 0; i < length_; ++i) out[static_cast<std::size_t>(i)] += upper[i] - lower[i];
}

}  // namespace slopenav::mapping
