// Uninitialized storage for setup's per-frame arrays (vertices, triangle records, bins), on
// huge pages (glint/raster/huge_pages.h explains why). Does not construct elements.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <type_traits>

#include "glint/raster/huge_pages.h"

namespace glint::raster {

template <class T>
class HugeBuffer {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  HugeBuffer() = default;
  explicit HugeBuffer(size_t n) : m_size(n) {
    if (n > 0) m_data.reset(static_cast<T*>(allocate_huge(n * sizeof(T))));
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
};

}  // namespace glint::raster
