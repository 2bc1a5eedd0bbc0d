// Byte counts of GL pointer parameters by their size rule
// (format/gen/param_sizes.txt), as pure functions of the call's arguments
// and the pixel store state: the capture records that many bytes, the replay
// checks that the recorded bytes cover them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gltape::glsizes {

// Unpack (or pack) pixel storage state, GL 1.5 section 3.6.4 / 4.3.2.
struct PixelStore {
  int alignment = 4, row_length = 0, skip_pixels = 0, skip_rows = 0, image_height = 0, skip_images = 0;
};

// Values of a pname in the GL state tables (glLightfv, glGetFloatv,
// glGetFramebufferAttachmentParameteriv, ...); 1 if unlisted (as is every
// pname the model's extensions add, but GL_TEXTURE_SWIZZLE_RGBA_EXT; GL 2.0's
// GL_CURRENT_VERTEX_ATTRIB has 4), 0 for GL_COMPRESSED_TEXTURE_FORMATS (its
// count is GL state).
size_t pname_count(uint32_t pname);
// Bytes of the type of one index / list name / array component; 0 if unknown.
size_t type_size(uint32_t type);
// Pixel rectangle as read (unpack) or written (pack) under `ps`.
size_t image_bytes(const PixelStore& ps, uint32_t format, uint32_t type, int64_t width, int64_t height, int64_t depth,
                   bool three_d = false);
size_t bitmap_bytes(const PixelStore& ps, int64_t width, int64_t height);
size_t call_lists_bytes(int64_t n, uint32_t type);
// n values of elem bytes, `stride` bytes from one to the next (0: all the
// first); 0 for a negative stride.
size_t strided_bytes(int64_t n, int64_t stride, size_t elem);
// Values of a glMap1/glMap2 control point array.
size_t map1_count(uint32_t target, int64_t stride, int64_t order);
size_t map2_count(uint32_t target, int64_t ustride, int64_t uorder, int64_t vstride, int64_t vorder);
// Bytes of one vertex of a glInterleavedArrays format; 0 if unknown.
size_t interleaved_bytes(uint32_t format);

}  // namespace gltape::glsizes
