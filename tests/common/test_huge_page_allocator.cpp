#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "slopenav/common/huge_page_allocator.hpp"

namespace slopenav {
namespace {

std::uintptr_t addressOf(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

TEST(HugePageAllocator, LargeArraysStartOnAHugePageBoundaryAndHoldTheirValues) {
  // The size of the occupancy map's cell array (64 MiB), which must start on a 2 MiB boundary for
  // the kernel to back it with huge pages.
  const std::size_t n = (std::size_t{64} << 20) / sizeof(std::uint32_t);
  HugePageVector<std::uint32_t> cells(n);
  EXPECT_EQ(addressOf(cells.data()) % huge_pages::kAlignment, 0u);
  std::iota(cells.begin(), cells.end(), 0u);
  EXPECT_EQ(cells.front(), 0u);
  EXPECT_EQ(cells[n / 2], n / 2);
  EXPECT_EQ(cells.back(), n - 1);

  // A copy is an independent array with the same values, also aligned.
  const HugePageVector<std::uint32_t> copy = cells;
  EXPECT_EQ(addressOf(copy.data()) % huge_pages::kAlignment, 0u);
  EXPECT_NE(copy.data(), cells.data());
  EXPECT_TRUE(copy == cells);
}

TEST(HugePageAllocator, SmallArraysAreOrdinaryAlignedAllocations) {
  HugePageVector<double> small(3, 1.5);
  EXPECT_EQ(addressOf(small.data()) % alignof(std::max_align_t), 0u);
  small.push_back(2.5);
  EXPECT_EQ(small.size(), 4u);
  EXPECT_DOUBLE_EQ(small[0] + small[3], 4.0);
  HugePageVector<double> empty;
  empty.shrink_to_fit();
  EXPECT_TRUE(empty.empty());
}

TEST(HugePageAllocator, AnImpossibleSizeThrowsInsteadOfWrapping) {
  HugePageAllocator<std::uint64_t> allocator;
  EXPECT_THROW(static_cast<void>(allocator.allocate(static_cast<std::size_t>(-1) / 4)),
               std::bad_array_new_length);
  EXPECT_THROW(static_cast<void>(allocator.allocate(static_cast<std::size_t>(1) << 60)), std::bad_alloc);
  // A byte count just below the largest size_t, which rounding up to 2 MiB would wrap to a tiny one.
  EXPECT_THROW(static_cast<void>(huge_pages::allocate(static_cast<std::size_t>(-1) - 16)), std::bad_alloc);
}

}  // namespace
}  // namespace slopenav
