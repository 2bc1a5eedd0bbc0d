// The colour buffer a backend hands to OSMesaMakeCurrent: zero-filled memory
// straight from mmap, advised to huge pages, so that a fresh 512x512 buffer
// costs a page fault or two instead of 256 (and no second zeroing pass): they
// were a few milliseconds of every short replay, on either backend.
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>

namespace gltape::replay {

class PixelBuffer {
 public:
  PixelBuffer() = default;
  explicit PixelBuffer(size_t bytes) : size_(bytes) {
    if (!bytes) return;
    constexpr size_t kHuge = size_t(2) << 20;
    mapped_ = (bytes + kHuge - 1) & ~(kHuge - 1);
    void* m = ::mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
    ::madvise(m, mapped_, MADV_HUGEPAGE);  // advice only
#endif
    data_ = static_cast<uint8_t*>(m);
  }
  PixelBuffer(PixelBuffer&& o) noexcept { swap(o); }
  PixelBuffer& operator=(PixelBuffer&& o) noexcept {
    PixelBuffer(std::move(o)).swap(*this);
    return *this;
  }
  PixelBuffer(const PixelBuffer&) = delete;
  PixelBuffer& operator=(const PixelBuffer&) = delete;
  ~PixelBuffer() {
    if (data_) ::munmap(data_, mapped_);
  }
  void swap(PixelBuffer& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(size_, o.size_);
    std::swap(mapped_, o.mapped_);
  }
  uint8_t* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const uint8_t* begin() const { return data_; }
  const uint8_t* end() const { return data_ + size_; }

 private:
  uint8_t* data_ = nullptr;
  size_t size_ = 0, mapped_ = 0;
};

}  // namespace gltape::replay
