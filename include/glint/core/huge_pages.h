// Allocation of large per-frame arrays (images, vertex arrays, visibility buffer, setup records)
// on transparent huge pages where the kernel offers them. Does not pool or reuse memory.
//
// Why: a 1080p visibility buffer is 16 MiB of fresh memory per frame. In 4 KiB pages that is
// 4096 page faults, measured at ~5-20 µs each on the 2-core CI VM (32 MiB of std::vector cost
// 83 ms to fill, against 1.8 ms with 2 MiB pages); with 2 MiB pages it is 8 faults.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glint {

// Blocks this large or larger are aligned to, and advised as, huge pages.
inline constexpr size_t kHugePageBytes = size_t(2) << 20;

// Memory from allocate_huge() is released with std::free().
inline void* allocate_huge(size_t bytes) {
  // Also keeps the rounding below from overflowing.
  if (bytes > size_t(PTRDIFF_MAX) - kHugePageBytes) throw std::bad_alloc();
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
  // resize() default-initializes: frame arrays are written in full before they are read, so
  // zero-filling them first would only cost a pass over memory.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

// A std::vector for frame-sized arrays. resize() leaves new elements default-initialized
// (indeterminate for arithmetic types); assign() or a value argument fills them.
template <class T>
using FrameVector = std::vector<T, HugePageAllocator<T>>;

// Uninitialized storage for per-frame arrays that are written in full before they are read
// (vertex stage outputs, setup records, bins): no zero fill, huge pages. Does not construct
// elements, so T must be trivial.
template <class T>
class HugeBuffer {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  HugeBuffer() = default;
  explicit HugeBuffer(size_t n) { resize(n); }

  // Makes room for n elements, keeping the storage when it is already large enough (frame
  // after frame, the same memory is reused instead of faulting in fresh pages). The contents
  // are unspecified afterwards.
  void resize(size_t n) {
    if (n > m_capacity) {
      m_data.reset(static_cast<T*>(allocate_huge(n * sizeof(T))));
      m_capacity = n;
    }
    m_size = n;
  }

  T* data() { return m_data.get(); }
  const T* data() const { return m_data.get(); }
  size_t size() const { return m_size; }
  T& operator[](size_t i) { return m_data.get()[i]; }
  const T& operator[](size_t i) const { return m_data.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> m_data;
  size_t m_size = 0;
  size_t m_capacity = 0;
};

}  // namespace glint
