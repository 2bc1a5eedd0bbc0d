// Pixel memory: see pixel_alloc.h.
#include "framebuffer/pixel_alloc.h"

#include <atomic>
#include <cstdint>
#include <cstdlib>

#include <sys/mman.h>

namespace sgl {

namespace {
constexpr size_t kHuge = size_t(2) << 20;
constexpr size_t kMmapFrom = size_t(1) << 20;
// Each block starts at its own offset into its first huge page: buffers all
// aligned to 2 MiB would put pixel (x, y) of the colour and depth buffers at
// the same address modulo 4 KiB, and the CPU then takes a depth load after a
// colour store as dependent on it (4K aliasing: ~5% of a 1024x768 replay).
constexpr size_t kOffsetStep = 320, kOffsets = 13;
std::atomic<unsigned> g_next_offset{0};
#ifdef MADV_POPULATE_WRITE
constexpr int kMadvPopulateWrite = MADV_POPULATE_WRITE;
#else
constexpr int kMadvPopulateWrite = 23;  // the Linux value (older headers lack the name)
#endif
size_t rounded(size_t bytes) { return (bytes + kOffsetStep * kOffsets + kHuge - 1) & ~(kHuge - 1); }
}  // namespace

void* alloc_pixels(size_t bytes) {
  if (bytes < kMmapFrom) {
    if (void* p = std::malloc(bytes ? bytes : 1)) return p;
    throw std::bad_alloc();
  }
  if (bytes > size_t(-1) / 2) throw std::bad_alloc();
  const size_t size = rounded(bytes);
  // map one huge page more than needed and trim to a 2 MiB boundary
  void* m = ::mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) throw std::bad_alloc();
  const uintptr_t start = reinterpret_cast<uintptr_t>(m);
  const uintptr_t aligned = (start + kHuge - 1) & ~uintptr_t(kHuge - 1);
  if (aligned > start) ::munmap(m, aligned - start);
  const uintptr_t end = start + size + kHuge;
  if (end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - (aligned + size));
  void* p = reinterpret_cast<void*>(aligned);
#ifdef MADV_HUGEPAGE
  ::madvise(p, size, MADV_HUGEPAGE);  // advice only: without huge pages it is ordinary memory
#endif
  // Fault the block in now, in one system call (MADV_POPULATE_WRITE, Linux
  // 5.14; older kernels refuse it and the pages fault at first touch): a
  // buffer is cleared before it is drawn into anyway, and on the CI VM one
  // fault per 4 KiB page costs 3-14 us where the bulk call costs under 1 us
  // a page.
  ::madvise(p, size, kMadvPopulateWrite);
  const size_t offset = kOffsetStep * (g_next_offset.fetch_add(1, std::memory_order_relaxed) % kOffsets);
  return static_cast<uint8_t*>(p) + offset;
}

void free_pixels(void* p, size_t bytes) {
  if (!p) return;
  if (bytes < kMmapFrom) {
    std::free(p);
    return;
  }
  // the block's start is its huge page's (the offset is below 2 MiB)
  ::munmap(reinterpret_cast<void*>(reinterpret_cast<uintptr_t>(p) & ~uintptr_t(kHuge - 1)), rounded(bytes));
}

}  // namespace sgl
