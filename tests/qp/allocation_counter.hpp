#pragma once
// Counts heap allocations of the test program, to check that hot paths allocate nothing.
//
// The program's malloc family is replaced by thin wrappers around glibc's own implementation
// (__libc_*), which glibc supports; Eigen's dynamic matrices and operator new both end up here.
// Include this header in exactly one source file of a test executable.

#include <cerrno>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);
}

namespace slopenav::testing {
// The one piece of global state of the test program: the number of allocations so far.
inline long& allocationCount() {
  static long count = 0;
  return count;
}
}  // namespace slopenav::testing

extern "C" {
void* malloc(std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  return __libc_realloc(ptr, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  ++slopenav::testing::allocationCount();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : ENOMEM;
}
void free(void* ptr) noexcept { __libc_free(ptr); }
}
