// An allocator for large arrays read at scattered places (the occupancy map's 64 MiB window):
// it aligns them to 2 MiB and asks the kernel to back them with transparent huge pages before
// they are first touched. With 4 KiB pages a ray through such an array misses the TLB on almost
// every step across a row or a layer; with 2 MiB pages the whole window takes 32 TLB entries.
// Where the kernel does not offer huge pages (THP "never", another OS) the hint is ignored and
// the array is an ordinary aligned allocation.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace slopenav {

namespace huge_pages {
inline constexpr std::size_t kAlignment = std::size_t{2} << 20;
/// Aligned storage of at least `bytes`, advised for huge pages; throws std::bad_alloc.
void* allocate(std::size_t bytes);
void deallocate(void* p) noexcept;
}  // namespace huge_pages

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(huge_pages::allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t) noexcept { huge_pages::deallocate(p); }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace slopenav
