// Unpacking, packing and pixel transfer (GL 1.5 sections 3.6.4, 3.6.5, 4.3.2)
// and the glPixelTransfer/glPixelMap/glPixelZoom state.
#include "pixel/pixel_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "main/display_list.h"

namespace sgl {

namespace {

struct PackedLayout {
  int n;        // components
  int bits[4];  // widths in component order
  bool rev;     // first component in the least significant bits
  int bytes;
};

bool packed_layout(GLenum type, PackedLayout* l) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: *l = {3, {3, 3, 2, 0}, false, 1}; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: *l = {3, {3, 3, 2, 0}, true, 1}; return true;
    case GL_UNSIGNED_SHORT_5_6_5: *l = {3, {5, 6, 5, 0}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: *l = {3, {5, 6, 5, 0}, true, 2}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: *l = {4, {4, 4, 4, 4}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: *l = {4, {4, 4, 4, 4}, true, 2}; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: *l = {4, {5, 5, 5, 1}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: *l = {4, {5, 5, 5, 1}, true, 2}; return true;
    case GL_UNSIGNED_INT_8_8_8_8: *l = {4, {8, 8, 8, 8}, false, 4}; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: *l = {4, {8, 8, 8, 8}, true, 4}; return true;
    case GL_UNSIGNED_INT_10_10_10_2: *l = {4, {10, 10, 10, 2}, false, 4}; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: *l = {4, {10, 10, 10, 2}, true, 4}; return true;
    default: return false;
  }
}

int packed_shift(const PackedLayout& l, int i) {
  int total = l.bytes * 8, below = 0;
  for (int k = 0; k < i; ++k) below += l.bits[k];
  return l.rev ? below : total - below - l.bits[i];
}

int element_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: {
      PackedLayout l;
      return packed_layout(type, &l) ? l.bytes : 0;
    }
  }
}

// RGBA slot of each component of format; -1: luminance (R = G = B).
int format_slots(GLenum format, int* slots) {
  switch (format) {
    case GL_RED: slots[0] = 0; return 1;
    case GL_GREEN: slots[0] = 1; return 1;
    case GL_BLUE: slots[0] = 2; return 1;
    case GL_ALPHA: slots[0] = 3; return 1;
    case GL_LUMINANCE: slots[0] = -1; return 1;
    case GL_LUMINANCE_ALPHA: slots[0] = -1; slots[1] = 3; return 2;
    case GL_RGB: slots[0] = 0; slots[1] = 1; slots[2] = 2; return 3;
    case GL_BGR: slots[0] = 2; slots[1] = 1; slots[2] = 0; return 3;
    case GL_RGBA: slots[0] = 0; slots[1] = 1; slots[2] = 2; slots[3] = 3; return 4;
    case GL_BGRA: slots[0] = 2; slots[1] = 1; slots[2] = 0; slots[3] = 3; return 4;
    default: slots[0] = 0; return 1;  // index, stencil, depth
  }
}

double read_element(const uint8_t* p, GLenum type, bool swap, bool normalized) {
  uint8_t b[4];
  int n = element_bytes(type);
  std::memcpy(b, p, n);
  if (swap && n > 1) std::reverse(b, b + n);
  switch (type) {
    case GL_UNSIGNED_BYTE: return normalized ? b[0] / 255.0 : b[0];
    case GL_BYTE: { int8_t v; std::memcpy(&v, b, 1); return normalized ? (2.0 * v + 1.0) / 255.0 : v; }
    case GL_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, b, 2); return normalized ? v / 65535.0 : v; }
    case GL_SHORT: { int16_t v; std::memcpy(&v, b, 2); return normalized ? (2.0 * v + 1.0) / 65535.0 : v; }
    case GL_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, b, 4); return normalized ? v / 4294967295.0 : v; }
    case GL_INT: { int32_t v; std::memcpy(&v, b, 4); return normalized ? (2.0 * v + 1.0) / 4294967295.0 : v; }
    default: { float v; std::memcpy(&v, b, 4); return v; }
  }
}

void write_element(uint8_t* p, GLenum type, bool swap, bool normalized, double c) {
  uint8_t b[4];
  int n = element_bytes(type);
  auto unorm = [&](double max) { return std::llround(std::clamp(c, 0.0, 1.0) * max); };
  auto snorm = [&](double max) { return std::llround((std::clamp(c, -1.0, 1.0) * max - 1.0) / 2.0); };
  auto idx = [&]() { return static_cast<long long>(std::floor(c)); };
  switch (type) {
    case GL_UNSIGNED_BYTE: b[0] = uint8_t(normalized ? unorm(255.0) : idx()); break;
    case GL_BYTE: { int8_t v = int8_t(normalized ? snorm(255.0) : idx()); std::memcpy(b, &v, 1); break; }
    case GL_UNSIGNED_SHORT: { uint16_t v = uint16_t(normalized ? unorm(65535.0) : idx()); std::memcpy(b, &v, 2); break; }
    case GL_SHORT: { int16_t v = int16_t(normalized ? snorm(65535.0) : idx()); std::memcpy(b, &v, 2); break; }
    case GL_UNSIGNED_INT: { uint32_t v = uint32_t(normalized ? unorm(4294967295.0) : idx()); std::memcpy(b, &v, 4); break; }
    case GL_INT: { int32_t v = int32_t(normalized ? snorm(4294967295.0) : idx()); std::memcpy(b, &v, 4); break; }
    default: { float v = float(c); std::memcpy(b, &v, 4); break; }
  }
  if (swap && n > 1) std::reverse(b, b + n);
  std::memcpy(p, b, n);
}

float lookup_map(const std::vector<float>& m, float index) {
  // integer index masked to the (power of two) table size
  long i = static_cast<long>(std::floor(index));
  size_t n = m.size();
  return m[static_cast<size_t>(i) & (n - 1)];
}

float lookup_color_map(const std::vector<float>& m, float c) {
  c = clamp01(c);
  size_t i = static_cast<size_t>(std::lround(c * float(m.size() - 1)));
  return m[std::min(i, m.size() - 1)];
}

float shift_offset(const PixelTransferState& t, float index) {
  float v = t.index_shift >= 0 ? index * float(1u << std::min(t.index_shift, 31))
                               : index / float(1u << std::min(-t.index_shift, 31));
  return v + float(t.index_offset);
}

}  // namespace

PixelKind pixel_kind(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX: return PixelKind::Index;
    case GL_STENCIL_INDEX: return PixelKind::Stencil;
    case GL_DEPTH_COMPONENT: return PixelKind::Depth;
    default: return PixelKind::Color;
  }
}

int format_components(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

GLenum validate_pixel_format_type(GLenum format, GLenum type) {
  int n = format_components(format);
  if (n == 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP)
    return (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) ? GL_NO_ERROR : GL_INVALID_ENUM;
  if (element_bytes(type) == 0) return GL_INVALID_ENUM;
  PackedLayout l;
  if (packed_layout(type, &l)) {
    if (l.n == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
    if (l.n == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

size_t pixel_row_bytes(const PixelStore& ps, int w, GLenum format, GLenum type) {
  const size_t l = size_t(ps.row_length > 0 ? ps.row_length : w);
  const size_t a = size_t(std::max(1, ps.alignment));
  if (type == GL_BITMAP) return (l + 8 * a - 1) / (8 * a) * a;
  PackedLayout pl;
  const size_t s = size_t(element_bytes(type));
  const size_t n = packed_layout(type, &pl) ? 1 : size_t(format_components(format));
  if (s >= a) return n * l * s;
  return (s * n * l + a - 1) / a * a;
}

void unpack_image(const PixelStore& ps, int w, int h, GLenum format, GLenum type, const void* data,
                  PixelImage* out) {
  out->w = w;
  out->h = h;
  out->kind = pixel_kind(format);
  const int st = out->stride();
  out->v.assign(size_t(w) * h * st, 0.0f);
  if (out->kind == PixelKind::Color)
    for (size_t i = 0; i < size_t(w) * h; ++i) out->v[i * 4 + 3] = 1.0f;
  if (type == GL_BITMAP) {
    std::vector<uint8_t> bits = unpack_bitmap(ps, w, h, data);
    for (size_t i = 0; i < bits.size(); ++i) out->v[i] = bits[i];
    return;
  }
  const bool normalized = out->kind == PixelKind::Color || out->kind == PixelKind::Depth;
  const size_t row = pixel_row_bytes(ps, w, format, type);
  PackedLayout pl;
  const bool packed = packed_layout(type, &pl);
  const int n = format_components(format);
  const size_t group = packed ? size_t(pl.bytes) : size_t(n) * element_bytes(type);
  int slots[4];
  format_slots(format, slots);
  const uint8_t* base = static_cast<const uint8_t*>(data) + size_t(ps.skip_rows) * row + size_t(ps.skip_pixels) * group;
  for (int j = 0; j < h; ++j) {
    const uint8_t* p = base + size_t(j) * row;
    for (int i = 0; i < w; ++i, p += group) {
      float* o = &out->v[(size_t(j) * w + i) * st];
      double comp[4];
      if (packed) {
        uint32_t word = uint32_t(read_element(p, pl.bytes == 1 ? GL_UNSIGNED_BYTE : pl.bytes == 2 ? GL_UNSIGNED_SHORT
                                                                                            : GL_UNSIGNED_INT,
                                              ps.swap_bytes, false));
        for (int k = 0; k < pl.n; ++k) {
          uint32_t mask = (1u << pl.bits[k]) - 1u;
          comp[k] = double((word >> packed_shift(pl, k)) & mask) / double(mask);
        }
      } else {
        for (int k = 0; k < n; ++k) comp[k] = read_element(p + k * element_bytes(type), type, ps.swap_bytes, normalized);
      }
      if (out->kind != PixelKind::Color) {
        o[0] = float(comp[0]);
        continue;
      }
      for (int k = 0; k < n; ++k) {
        if (slots[k] < 0)
          o[0] = o[1] = o[2] = float(comp[k]);
        else
          o[slots[k]] = float(comp[k]);
      }
    }
  }
}

void pack_image(const PixelStore& ps, const PixelImage& img, GLenum format, GLenum type, void* data) {
  const int w = img.w, h = img.h, st = img.stride();
  const size_t row = pixel_row_bytes(ps, w, format, type);
  uint8_t* base = static_cast<uint8_t*>(data);
  if (type == GL_BITMAP) {
    base += size_t(ps.skip_rows) * row;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        int bit = ps.skip_pixels + i;
        uint8_t* byte = base + size_t(j) * row + bit / 8;
        uint8_t m = ps.lsb_first ? uint8_t(1u << (bit % 8)) : uint8_t(0x80u >> (bit % 8));
        if (long(std::floor(img.v[size_t(j) * w + i])) & 1)
          *byte |= m;
        else
          *byte &= uint8_t(~m);
      }
    return;
  }
  PackedLayout pl;
  const bool packed = packed_layout(type, &pl);
  const int n = format_components(format);
  const size_t group = packed ? size_t(pl.bytes) : size_t(n) * element_bytes(type);
  const bool normalized = img.kind == PixelKind::Color || img.kind == PixelKind::Depth;
  int slots[4];
  format_slots(format, slots);
  base += size_t(ps.skip_rows) * row + size_t(ps.skip_pixels) * group;
  for (int j = 0; j < h; ++j) {
    uint8_t* p = base + size_t(j) * row;
    for (int i = 0; i < w; ++i, p += group) {
      const float* c = &img.v[(size_t(j) * w + i) * st];
      double comp[4];
      for (int k = 0; k < n; ++k) {
        if (img.kind != PixelKind::Color)
          comp[k] = c[0];
        else if (slots[k] < 0)
          comp[k] = std::min(1.0, double(clamp01(c[0])) + clamp01(c[1]) + clamp01(c[2]));
        else
          comp[k] = clamp01(c[slots[k]]);
      }
      if (packed) {
        uint32_t word = 0;
        for (int k = 0; k < pl.n; ++k) {
          uint32_t mask = (1u << pl.bits[k]) - 1u;
          word |= (uint32_t(std::lround(comp[k] * mask)) & mask) << packed_shift(pl, k);
        }
        write_element(p, pl.bytes == 1 ? GL_UNSIGNED_BYTE : pl.bytes == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                      ps.swap_bytes, false, double(word));
      } else {
        for (int k = 0; k < n; ++k) write_element(p + k * element_bytes(type), type, ps.swap_bytes, normalized, comp[k]);
      }
    }
  }
}

std::vector<uint8_t> unpack_bitmap(const PixelStore& ps, int w, int h, const void* data) {
  std::vector<uint8_t> out(size_t(w) * h, 0);
  if (!data) return out;
  const size_t row = pixel_row_bytes(ps, w, GL_COLOR_INDEX, GL_BITMAP);
  const uint8_t* base = static_cast<const uint8_t*>(data) + size_t(ps.skip_rows) * row;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int bit = ps.skip_pixels + i;
      uint8_t byte = base[size_t(j) * row + bit / 8];
      uint8_t m = ps.lsb_first ? uint8_t(1u << (bit % 8)) : uint8_t(0x80u >> (bit % 8));
      out[size_t(j) * w + i] = (byte & m) ? 1 : 0;
    }
  return out;
}

void apply_pixel_transfer(const Context* ctx, PixelImage* img, bool clamp_color) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  const size_t n = size_t(img->w) * img->h;
  switch (img->kind) {
    case PixelKind::Index: {
      std::vector<float> rgba(n * 4);
      for (size_t i = 0; i < n; ++i) {
        float idx = shift_offset(t, img->v[i]);
        for (int k = 0; k < 4; ++k) rgba[i * 4 + k] = lookup_map(t.maps[GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I + k], idx);
      }
      img->v.swap(rgba);
      img->kind = PixelKind::Color;
      break;
    }
    case PixelKind::Color:
      for (size_t i = 0; i < n; ++i) {
        float* c = &img->v[i * 4];
        for (int k = 0; k < 4; ++k) c[k] = c[k] * t.scale[k] + t.bias[k];
        if (t.map_color)
          for (int k = 0; k < 4; ++k) c[k] = lookup_color_map(t.maps[GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I + k], c[k]);
      }
      break;
    case PixelKind::Stencil:
      for (size_t i = 0; i < n; ++i) {
        float s = shift_offset(t, img->v[i]);
        if (t.map_stencil) s = lookup_map(t.maps[GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I], s);
        img->v[i] = s;
      }
      return;
    case PixelKind::Depth:
      for (size_t i = 0; i < n; ++i) img->v[i] = clamp01(img->v[i] * t.depth_scale + t.depth_bias);
      return;
  }
  if (clamp_color)
    for (float& c : img->v) c = clamp01(c);
}

void apply_color_transfer(const Context* ctx, float* rgba, size_t n) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  for (size_t i = 0; i < n; ++i) {
    float* c = &rgba[i * 4];
    for (int k = 0; k < 4; ++k) c[k] = c[k] * t.scale[k] + t.bias[k];
    if (t.map_color)
      for (int k = 0; k < 4; ++k) c[k] = lookup_color_map(t.maps[GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I + k], c[k]);
    for (int k = 0; k < 4; ++k) c[k] = clamp01(c[k]);
  }
}

}  // namespace sgl

using namespace sgl;

namespace {

void pixel_transfer(Context* ctx, GLenum pname, float v) {
  PixelTransferState& t = ctx->pixel_mode.transfer;
  switch (pname) {
    case GL_MAP_COLOR: t.map_color = v != 0.0f; break;
    case GL_MAP_STENCIL: t.map_stencil = v != 0.0f; break;
    case GL_INDEX_SHIFT: t.index_shift = int(std::lround(v)); break;
    case GL_INDEX_OFFSET: t.index_offset = int(std::lround(v)); break;
    case GL_RED_SCALE: t.scale[0] = v; break;
    case GL_GREEN_SCALE: t.scale[1] = v; break;
    case GL_BLUE_SCALE: t.scale[2] = v; break;
    case GL_ALPHA_SCALE: t.scale[3] = v; break;
    case GL_RED_BIAS: t.bias[0] = v; break;
    case GL_GREEN_BIAS: t.bias[1] = v; break;
    case GL_BLUE_BIAS: t.bias[2] = v; break;
    case GL_ALPHA_BIAS: t.bias[3] = v; break;
    case GL_DEPTH_SCALE: t.depth_scale = v; break;
    case GL_DEPTH_BIAS: t.depth_bias = v; break;
    default: set_error(ctx, GL_INVALID_ENUM); break;
  }
}

bool map_is_index_valued(GLenum map) {
  return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
}

void pixel_map(Context* ctx, GLenum map, GLsizei n, const float* values) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) SGL_ERROR(GL_INVALID_ENUM, );
  if (n < 1 || n > kMaxPixelMapTable) SGL_ERROR(GL_INVALID_VALUE, );
  const bool from_index = map <= GL_PIXEL_MAP_I_TO_A;  // I_TO_x and S_TO_S take indices
  if (from_index && (n & (n - 1)) != 0) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<float>& m = ctx->pixel_mode.transfer.maps[map - GL_PIXEL_MAP_I_TO_I];
  m.assign(values, values + n);
  if (!map_is_index_valued(map))
    for (float& v : m) v = clamp01(v);
}

template <typename T>
void get_pixel_map(GLenum map, T* out) {
  SGL_OUTSIDE_BEGIN();
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) SGL_ERROR(GL_INVALID_ENUM, );
  const std::vector<float>& m = ctx->pixel_mode.transfer.maps[map - GL_PIXEL_MAP_I_TO_I];
  for (size_t i = 0; i < m.size(); ++i) {
    if constexpr (std::is_same_v<T, GLfloat>) {
      out[i] = m[i];
    } else {
      double max = std::is_same_v<T, GLuint> ? 4294967295.0 : 65535.0;
      out[i] = map_is_index_valued(map) ? T(m[i]) : T(std::llround(double(m[i]) * max));
    }
  }
}

}  // namespace

extern "C" {

void glPixelTransferf(GLenum pname, GLfloat v) {
  SGL_DLIST(glPixelTransferf(pname, v));
  SGL_OUTSIDE_BEGIN();
  pixel_transfer(ctx, pname, v);
}
void glPixelTransferi(GLenum pname, GLint v) { glPixelTransferf(pname, GLfloat(v)); }

void glPixelZoom(GLfloat x, GLfloat y) {
  SGL_DLIST(glPixelZoom(x, y));
  SGL_OUTSIDE_BEGIN();
  ctx->pixel_mode.transfer.zoom_x = x;
  ctx->pixel_mode.transfer.zoom_y = y;
}

void glPixelMapfv(GLenum map, GLsizei n, const GLfloat* values) {
  SGL_DLIST_COPY(GLfloat, values, n > 0 ? n : 0, glPixelMapfv(map, n, dl_data_));
  SGL_OUTSIDE_BEGIN();
  pixel_map(ctx, map, n, values);
}
void glPixelMapuiv(GLenum map, GLsizei n, const GLuint* values) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0 || n > kMaxPixelMapTable) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<float> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f[i] = map_is_index_valued(map) ? float(values[i]) : float(double(values[i]) / 4294967295.0);
  glPixelMapfv(map, n, f.data());
}
void glPixelMapusv(GLenum map, GLsizei n, const GLushort* values) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0 || n > kMaxPixelMapTable) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<float> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f[i] = map_is_index_valued(map) ? float(values[i]) : float(values[i]) / 65535.0f;
  glPixelMapfv(map, n, f.data());
}

void glGetPixelMapfv(GLenum map, GLfloat* v) { get_pixel_map(map, v); }
void glGetPixelMapuiv(GLenum map, GLuint* v) { get_pixel_map(map, v); }
void glGetPixelMapusv(GLenum map, GLushort* v) { get_pixel_map(map, v); }

}  // extern "C"
