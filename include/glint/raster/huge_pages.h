// Allocation of large per-frame arrays (visibility buffer, setup's triangle records and bins)
// on transparent huge pages where the kernel offers them. Does not pool or reuse memory.
//
// Why: a 1080p visibility buffer is 16 MiB of fresh memory per frame. In 4 KiB pages that is
// 4096 page faults, measured at ~5-20 µs each on the 2-core CI VM (32 MiB of std::vector cost
// 83 ms to fill, against 1.8 ms with 2 MiB pages); with 2 MiB pages it is 8 faults.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glint::raster {

// Blocks this large or larger are aligned to, and advised as, huge pages.
inline constexpr size_t kHugePageBytes = size_t(2) << 20;

// Memory from allocate_huge() is released with std::free().
inline void* allocate_huge(size_t bytes) {
  const size_t align = bytes >= kHugePageBytes ? kHugePageBytes : alignof(std::max_align_t);
  const size_t rounded = (bytes + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded == 0 ? align : rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (align == kHugePageBytes) madvise(p, rounded, MADV_HUGEPAGE);  // a hint: failure is harmless
#endif
  return p;
}

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}
  T* allocate(size_t n) { return static_cast<T*>(allocate_huge(n * sizeof(T))); }
  void deallocate(T* p, size_t) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

// A std::vector for frame-sized arrays.
template <class T>
using FrameVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace glint::raster
