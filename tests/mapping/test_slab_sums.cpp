// The row sums behind a slide's withdrawals, against direct counting.

#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "slopenav/common/rng.hpp"
#include "slopenav/mapping/cell_offsets.hpp"
#include "slopenav/mapping/slab_sums.hpp"

using namespace slopenav;
using namespace slopenav::mapping;

TEST(SlabSums, RunCountsEqualDirectCountsOnRandomRows) {
  Rng rng(5);
  constexpr int kRows = 6, kLength = 32, kReach = 5;
  SlabSums sums;
  sums.resize(kRows, kLength, kReach);
  std::vector<std::vector<Occupancy>> states(kRows, std::vector<Occupancy>(kLength));
  for (int row = 0; row < kRows; ++row) {
    for (Occupancy& s : states[static_cast<std::size_t>(row)])
      s = static_cast<Occupancy>(rng.uniformIndex(3));
    sums.fillRow(row,
                 [&](int i) { return states[static_cast<std::size_t>(row)][static_cast<std::size_t>(i)]; });
  }
  auto is = [](SlabSums::Kind kind, Occupancy s) {
    return kind == SlabSums::kKnown
               ? s != Occupancy::Unknown
               : s == (kind == SlabSums::kOccupied ? Occupancy::Occupied : Occupancy::Free);
  };
  for (const SlabSums::Kind kind : {SlabSums::kKnown, SlabSums::kOccupied, SlabSums::kFree}) {
    for (int row = 0; row < kRows; ++row) {
      const auto& r = states[static_cast<std::size_t>(row)];
      int total = 0;
      for (int i = 0; i < kLength; ++i) {
        EXPECT_EQ(sums.holds(kind, row, i), is(kind, r[static_cast<std::size_t>(i)]));
        total += is(kind, r[static_cast<std::size_t>(i)]) ? 1 : 0;
      }
      EXPECT_EQ(sums.total(kind, row), total);
      for (int trial = 0; trial < 20; ++trial) {
        const int lo = static_cast<int>(rng.uniformIndex(2 * kReach + 1)) - kReach;
        const SectionRun run{
            0, lo, lo + static_cast<int>(rng.uniformIndex(static_cast<std::uint64_t>(kReach - lo + 1)))};
        std::vector<std::int32_t> out(kLength, 7);  // counts are added to what is there
        sums.addRunCounts(kind, row, run, out);
        for (int i = 0; i < kLength; ++i) {
          int expected = 7;
          for (int j = i - run.hi; j <= i - run.lo; ++j) {
            if (j >= 0 && j < kLength && is(kind, r[static_cast<std::size_t>(j)])) ++expected;
          }
          ASSERT_EQ(out[static_cast<std::size_t>(i)], expected) << "row " << row << " cell " << i;
        }
      }
    }
  }
}

TEST(SlabSums, SectionRunsCoverEachSectionOfABallExactlyOnce) {
  const RingWindow w(Vec3i(64, 64, 64));
  for (const double r : {0.0, 1.0, 2.5, 3.0, 4.5}) {
    const CellOffsets ball = CellOffsets::ball(r, w);
    for (int axis = 0; axis < 3; ++axis) {
      const int inner = axis == 2 ? 0 : 2, outer = 3 - axis - inner;
      for (int value = -ball.reach(); value <= ball.reach(); ++value) {
        std::multiset<std::tuple<int, int>> expected, covered;
        for (const Vec3i& d : ball.withComponent(axis, value)) expected.emplace(d[outer], d[inner]);
        for (const SectionRun& run : sectionRuns(ball.withComponent(axis, value), inner, outer)) {
          ASSERT_LE(run.lo, run.hi);
          for (int u = run.lo; u <= run.hi; ++u) covered.emplace(run.outer_offset, u);
        }
        EXPECT_EQ(covered, expected) << "r " << r << " axis " << axis << " value " << value;
      }
    }
  }
  // A set with a hole in a row gives two runs for it.
  const std::vector<Vec3i> holed{{0, 0, -2}, {0, 0, -1}, {0, 0, 1}};
  const auto runs = sectionRuns(holed, 2, 1);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(std::make_tuple(runs[0].lo, runs[0].hi, runs[1].lo, runs[1].hi), std::make_tuple(-2, -1, 1, 1));
}
