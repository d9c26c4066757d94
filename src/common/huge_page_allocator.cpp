#include "slopenav/common/huge_page_allocator.hpp"

#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace slopenav::huge_pages {

void* allocate(std::size_t bytes) {
  // Small arrays gain nothing from a huge page and would waste most of one.
  const std::size_t alignment = bytes >= kAlignment ? kAlignment : alignof(std::max_align_t);
  if (bytes > static_cast<std::size_t>(-1) - alignment) throw std::bad_alloc();  // rounding up would wrap
  const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;
  void* p = std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded);
  if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // A hint only: failure (no THP support) leaves ordinary pages, which is still correct.
  if (alignment == kAlignment) static_cast<void>(madvise(p, rounded, MADV_HUGEPAGE));
#endif
  return p;
}

void deallocate(void* p) noexcept { std::free(p); }

}  // namespace slopenav::huge_pages
