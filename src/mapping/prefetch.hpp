#pragma once
// A hint that memory will soon be written; no effect on results.

namespace slopenav::mapping {

template <typename T>
inline void prefetchForWrite(const T* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p, 1);
#else
  (void)p;
#endif
}

}  // namespace slopenav::mapping
