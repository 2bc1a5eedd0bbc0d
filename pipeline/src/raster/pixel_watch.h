// Pixel history (softgl_watch_pixel, softgl/softgl.h): the fragments one
// watched window pixel receives, recorded as the per-fragment operations
// treat them. Off (a null Context::pixel_watch) unless asked for: the
// rasterizers test that pointer once per primitive, and the fragment-at-a-time
// paths once per fragment, so nothing else pays for the feature.
#pragma once
#include <softgl/softgl.h>

#include <cstddef>
#include <cstdint>
#include <deque>

namespace sgl {

struct PixelWatch {
  static constexpr size_t kMaxRecords = 65536;  // kept between two takes (the newest)
  int x = 0, y = 0;                             // the watched pixel, window coordinates
  unsigned primitive = 0;                       // primitives begun since the last take
  GLenum kind = 0;                              // SOFTGL_FRAGMENT_* of the primitive being drawn
  std::deque<softgl_fragment> records;
  uint64_t dropped = 0;  // records forgotten for the limit since the last take
  void add(const softgl_fragment& rec);
};

}  // namespace sgl
