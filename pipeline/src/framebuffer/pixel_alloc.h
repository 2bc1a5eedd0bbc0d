// Allocation of pixel-sized memory (framebuffers, the raster job ring):
// blocks of 1 MiB and more come from mmap, 2 MiB aligned, with
// MADV_HUGEPAGE, and are faulted in at once (MADV_POPULATE_WRITE), so that
// a fresh 512x512 framebuffer costs a few page faults instead of hundreds
// (they were 10-25% of a short replay's time). Smaller blocks come from
// malloc.
//
//   PixelVector<uint32_t> depth(n, 0);
#pragma once
#include <cstddef>
#include <new>
#include <vector>

namespace sgl {

void* alloc_pixels(size_t bytes);  // throws std::bad_alloc
void free_pixels(void* p, size_t bytes);

template <typename T>
struct PixelAllocator {
  using value_type = T;
  PixelAllocator() = default;
  template <typename U>
  PixelAllocator(const PixelAllocator<U>&) {}
  T* allocate(size_t n) {
    if (n > size_t(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(alloc_pixels(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) { free_pixels(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const PixelAllocator<U>&) const {
    return true;
  }
};

template <typename T>
using PixelVector = std::vector<T, PixelAllocator<T>>;

}  // namespace sgl
