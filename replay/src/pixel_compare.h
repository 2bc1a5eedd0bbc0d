// Comparing recorded readbacks with the backend's, within tolerances:
// colour per channel within color_tolerance/255, depth within
// depth_tolerance of window z (never finer than one step of the stored
// type), stencil and colour indices exact.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gltape/replayer.h"

namespace gltape::replay {

struct PixelTolerance {
  double color = 2.0;            // in 1/255
  double depth = 1.0 / 65536.0;  // window z
};

// Where the pixels of a glReadPixels destination lie under the pack state.
struct PackLayout {
  size_t total_bytes = 0;  // bytes the call writes up to its last pixel
  size_t first = 0;        // offset of the first pixel (skip rows/pixels)
  size_t row_bytes = 0;    // distance between rows
  size_t pixel_bytes = 0;  // bytes per pixel
  size_t width = 0, height = 0;
  int components = 0;  // values per pixel (0: packed type, compared bytewise)
  int elem_bytes = 0;
  // DepthStencil: GL_DEPTH_STENCIL, depth within the depth tolerance, stencil exact
  enum Kind { Color, Depth, Stencil, Index, DepthStencil } kind = Color;
};

// False when format/type is not one --verify understands.
bool pack_layout(uint32_t format, uint32_t type, int width, int height, int alignment, int row_length, int skip_rows,
                 int skip_pixels, PackLayout* out);

// Fills pixels, differing and max_difference of *r.
void compare_packed(const PackLayout& l, const uint8_t* recorded, size_t recorded_size, const uint8_t* ours,
                    size_t ours_size, uint32_t format, uint32_t type, const PixelTolerance& tol, ReadbackResult* r);
void compare_rgba8(const uint8_t* recorded, const uint8_t* ours, size_t pixels, const PixelTolerance& tol,
                   ReadbackResult* r);
void compare_depth(const float* recorded, const float* ours, size_t pixels, const PixelTolerance& tol,
                   ReadbackResult* r);
void compare_stencil(const uint8_t* recorded, const uint8_t* ours, size_t pixels, ReadbackResult* r);

}  // namespace gltape::replay
