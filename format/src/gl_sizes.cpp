// Size rules of format/gen/param_sizes.txt, computed from the GL 1.5
// specification's tables (pixel storage: section 3.6.4 and 4.3.2; state
// tables: chapter 6; evaluators: 5.1) and the state tables of the model's
// extensions (format/gen/glapi.py: every pname they add has one value but
// GL_TEXTURE_SWIZZLE_RGBA_EXT's four; GL 2.0's glGetShaderiv/glGetProgramiv
// pnames have one, glGetVertexAttrib*'s GL_CURRENT_VERTEX_ATTRIB four).
// Shared by the capture (how many bytes to record) and the replay (whether
// the recorded bytes cover the call).
#include "gltape/gl_sizes.h"

#include <GL/gl.h>
#include <GL/glext.h>

namespace gltape::glsizes {

size_t pname_count(uint32_t pname) {
  switch (pname) {
    case GL_MODELVIEW_MATRIX:
    case GL_PROJECTION_MATRIX:
    case GL_TEXTURE_MATRIX:
    case GL_COLOR_MATRIX:
    case GL_TRANSPOSE_MODELVIEW_MATRIX:
    case GL_TRANSPOSE_PROJECTION_MATRIX:
    case GL_TRANSPOSE_TEXTURE_MATRIX:
    case GL_TRANSPOSE_COLOR_MATRIX: return 16;
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_FOG_COLOR:
    case GL_LIGHT_MODEL_AMBIENT:
    case GL_TEXTURE_ENV_COLOR:
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE:
    case GL_TEXTURE_BORDER_COLOR:
    case GL_VIEWPORT:
    case GL_SCISSOR_BOX:
    case GL_COLOR_CLEAR_VALUE:
    case GL_COLOR_WRITEMASK:
    case GL_CURRENT_COLOR:
    case GL_CURRENT_TEXTURE_COORDS:
    case GL_CURRENT_RASTER_COLOR:
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
    case GL_CURRENT_RASTER_POSITION:
    case GL_ACCUM_CLEAR_VALUE:
    case GL_BLEND_COLOR:
    case GL_MAP2_GRID_DOMAIN:
    case GL_CURRENT_SECONDARY_COLOR:
    case GL_TEXTURE_SWIZZLE_RGBA_EXT:
    case GL_CURRENT_VERTEX_ATTRIB: return 4;
    case GL_SPOT_DIRECTION:
    case GL_COLOR_INDEXES:
    case GL_CURRENT_NORMAL:
    case GL_POINT_DISTANCE_ATTENUATION: return 3;
    case GL_DEPTH_RANGE:
    case GL_LINE_WIDTH_RANGE:
    case GL_POINT_SIZE_RANGE:
    case GL_MAX_VIEWPORT_DIMS:
    case GL_POLYGON_MODE:
    case GL_MAP1_GRID_DOMAIN:
    case GL_MAP2_GRID_SEGMENTS:
    case GL_ALIASED_POINT_SIZE_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE:
    case GL_SAMPLE_POSITION: return 2;
    case GL_COMPRESSED_TEXTURE_FORMATS: return 0;  // GL_NUM_COMPRESSED_TEXTURE_FORMATS values: the caller asks GL
    default: return 1;
  }
}

size_t type_size(uint32_t type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_HALF_FLOAT:
    case GL_2_BYTES: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
    case GL_4_BYTES: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

namespace {

size_t format_components(uint32_t format) {
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_DEPTH_STENCIL:
    case GL_RED_INTEGER: return 1;
    case GL_LUMINANCE_ALPHA:
    case GL_RG: return 2;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_RGBA:
    case GL_BGRA:
    case GL_ABGR_EXT: return 4;
    default: return 0;
  }
}

// Bytes of one pixel of a packed type (0: not packed).
size_t packed_size(uint32_t type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2:
    case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_24_8:
    case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_5_9_9_9_REV: return 4;
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV:  // a float depth, then a 32-bit word holding the stencil
      return 8;
    default: return 0;
  }
}

size_t align_up(size_t v, size_t a) { return a > 1 ? (v + a - 1) / a * a : v; }

}  // namespace

size_t bitmap_bytes(const PixelStore& ps, int64_t width, int64_t height) {
  if (width <= 0 || height <= 0) return 0;
  size_t l = ps.row_length > 0 ? static_cast<size_t>(ps.row_length) : static_cast<size_t>(width);
  size_t a = ps.alignment > 0 ? static_cast<size_t>(ps.alignment) : 1;
  size_t row = align_up((l + 7) / 8, a);
  size_t skip_rows = ps.skip_rows > 0 ? static_cast<size_t>(ps.skip_rows) : 0;
  size_t skip_pixels = ps.skip_pixels > 0 ? static_cast<size_t>(ps.skip_pixels) : 0;
  return (skip_rows + static_cast<size_t>(height) - 1) * row + (skip_pixels + static_cast<size_t>(width) + 7) / 8;
}

size_t image_bytes(const PixelStore& ps, uint32_t format, uint32_t type, int64_t width, int64_t height, int64_t depth,
                   bool three_d) {
  if (width <= 0 || height <= 0 || depth <= 0) return 0;
  if (type == GL_BITMAP) return bitmap_bytes(ps, width, height);
  size_t n = format_components(format);
  size_t s = packed_size(type);
  size_t group;
  if (s) {
    group = s;
    n = 1;
  } else {
    s = type_size(type);
    if (type == GL_2_BYTES || type == GL_3_BYTES || type == GL_4_BYTES) s = 0;
    group = n * s;
  }
  if (group == 0) return 0;
  size_t l = ps.row_length > 0 ? static_cast<size_t>(ps.row_length) : static_cast<size_t>(width);
  size_t a = ps.alignment > 0 ? static_cast<size_t>(ps.alignment) : 1;
  size_t row = s >= a ? l * group : align_up(l * group, a);
  size_t h = static_cast<size_t>(height);
  size_t skip_rows = ps.skip_rows > 0 ? static_cast<size_t>(ps.skip_rows) : 0;
  size_t skip_pixels = ps.skip_pixels > 0 ? static_cast<size_t>(ps.skip_pixels) : 0;
  size_t bytes = (skip_rows + h - 1) * row + (skip_pixels + static_cast<size_t>(width)) * group;
  if (three_d) {
    size_t image_h = ps.image_height > 0 ? static_cast<size_t>(ps.image_height) : h;
    size_t skip_images = ps.skip_images > 0 ? static_cast<size_t>(ps.skip_images) : 0;
    bytes += (skip_images + static_cast<size_t>(depth) - 1) * image_h * row;
  }
  return bytes;
}

size_t call_lists_bytes(int64_t n, uint32_t type) { return n > 0 ? static_cast<size_t>(n) * type_size(type) : 0; }
size_t strided_bytes(int64_t n, int64_t stride, size_t elem) {
  if (n <= 0 || stride < 0 || n > (int64_t(1) << 30) || stride > (int64_t(1) << 20)) return 0;
  return static_cast<size_t>(n - 1) * static_cast<size_t>(stride) + elem;
}

namespace {
size_t map_values(uint32_t target) {
  switch (target) {
    case GL_MAP1_INDEX:
    case GL_MAP2_INDEX:
    case GL_MAP1_TEXTURE_COORD_1:
    case GL_MAP2_TEXTURE_COORD_1: return 1;
    case GL_MAP1_TEXTURE_COORD_2:
    case GL_MAP2_TEXTURE_COORD_2: return 2;
    case GL_MAP1_VERTEX_3:
    case GL_MAP2_VERTEX_3:
    case GL_MAP1_NORMAL:
    case GL_MAP2_NORMAL:
    case GL_MAP1_TEXTURE_COORD_3:
    case GL_MAP2_TEXTURE_COORD_3: return 3;
    case GL_MAP1_VERTEX_4:
    case GL_MAP2_VERTEX_4:
    case GL_MAP1_COLOR_4:
    case GL_MAP2_COLOR_4:
    case GL_MAP1_TEXTURE_COORD_4:
    case GL_MAP2_TEXTURE_COORD_4: return 4;
    default: return 0;
  }
}
}  // namespace

size_t map1_count(uint32_t target, int64_t stride, int64_t order) {
  size_t k = map_values(target);
  if (!k || order <= 0 || stride < static_cast<int64_t>(k)) return 0;
  return static_cast<size_t>(order - 1) * static_cast<size_t>(stride) + k;
}

size_t map2_count(uint32_t target, int64_t ustride, int64_t uorder, int64_t vstride, int64_t vorder) {
  size_t k = map_values(target);
  if (!k || uorder <= 0 || vorder <= 0 || ustride < static_cast<int64_t>(k) || vstride < static_cast<int64_t>(k))
    return 0;
  return static_cast<size_t>(uorder - 1) * static_cast<size_t>(ustride) +
         static_cast<size_t>(vorder - 1) * static_cast<size_t>(vstride) + k;
}

size_t interleaved_bytes(uint32_t format) {
  static const uint8_t kBytes[] = {8, 12, 12, 16, 24, 24, 40, 20, 32, 24, 32, 32, 48, 60};
  if (format < GL_V2F || format > GL_T4F_C4F_N3F_V4F) return 0;
  return kBytes[format - GL_V2F];
}

}  // namespace gltape::glsizes
