// Byte counts of pointer parameters, one function per size rule of
// format/gen/param_sizes.txt. They read the GL state the shim tracks (pixel
// store, buffer bindings); none of them calls GL except pixel_map_count.
#pragma once

#include <cstddef>
#include <cstdint>

#include "shim.h"

namespace gltape::capture {

template <class T>
inline size_t count_bytes(T n, size_t elem_bytes) {
  return n > 0 ? static_cast<size_t>(n) * elem_bytes : 0;
}

// Values of a pname in the GL state tables (glLightfv, glGetFloatv, ...); 1 if unlisted.
size_t pname_count(uint32_t pname);
// Bytes of the type of one index / list name / array component; 0 if unknown.
size_t type_size(uint32_t type);
// Pixel rectangle as read (unpack) or written (pack) under `ps`.
size_t image_bytes(const PixelStore& ps, uint32_t format, uint32_t type, int64_t width, int64_t height,
                   int64_t depth, bool three_d = false);
size_t bitmap_bytes(const PixelStore& ps, int64_t width, int64_t height);
size_t call_lists_bytes(int64_t n, uint32_t type);
size_t map1_count(uint32_t target, int64_t stride, int64_t order);
size_t map2_count(uint32_t target, int64_t ustride, int64_t uorder, int64_t vstride, int64_t vorder);
size_t pixel_map_count(uint32_t map);
size_t attribs_glx_bytes(const int* list, bool choose_visual);
size_t attribs_egl_bytes(const int32_t* list);
size_t attribs_egl_bytes(const intptr_t* list);
// Bytes of one vertex of a glInterleavedArrays format; 0 if unknown.
size_t interleaved_bytes(uint32_t format);

// Element indices of a draw: data, or the offset when an element buffer is bound.
void put_indices(trace::TraceWriter& w, int64_t count, uint32_t type, const void* indices);
// glMultiDrawElements: the index arrays of every draw, concatenated (offsets
// as 64-bit values when an element buffer is bound).
void put_multi_indices(trace::TraceWriter& w, const int32_t* count, uint32_t type, const void* const* indices,
                       int64_t drawcount);

}  // namespace gltape::capture
