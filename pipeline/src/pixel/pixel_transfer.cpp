// Pixel transfer (GL 1.5 section 3.6.5), the pixel path's images unpacked and
// packed through pixel_pack.cpp, and the glPixelTransfer/glPixelMap/glPixelZoom state.
#include "pixel/pixel_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "main/display_list.h"

namespace sgl {

namespace {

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
    case GL_DEPTH_STENCIL: return PixelKind::DepthStencil;
    default: return PixelKind::Color;
  }
}

// The pixel path's images are two-dimensional: SKIP_IMAGES does not apply (4.3.2).
static ClientImage pixel_path_image(const PixelStore& ps, int w, int h, GLenum format, GLenum type) {
  ClientImage im{ps, w, h, 1, format, type};
  im.store.skip_images = 0;
  return im;
}

void unpack_image(const PixelStore& ps, int w, int h, GLenum format, GLenum type, const void* data, PixelImage* out) {
  out->w = w;
  out->h = h;
  out->kind = pixel_kind(format);
  out->v.assign(size_t(w) * h * out->stride(), 0.0f);
  unpack_pixels(pixel_path_image(ps, w, h, format, type), data, out->stride(), out->v.data());
}

void pack_image(const PixelStore& ps, const PixelImage& img, GLenum format, GLenum type, void* data) {
  pack_pixels(pixel_path_image(ps, img.w, img.h, format, type), img.v.data(), img.stride(), LuminanceFrom::kRgbSum,
              data);
}

void unpack_index_as_rgba(const Context* ctx, const ClientImage& im, const void* data, float* rgba, size_t n) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  std::vector<float> idx(n);
  unpack_pixels(im, data, 1, idx.data());
  for (size_t i = 0; i < n; ++i) {
    const float v = shift_offset(t, idx[i]);
    for (int k = 0; k < 4; ++k) rgba[i * 4 + k] = lookup_map(t.maps[GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I + k], v);
  }
}

void apply_pixel_transfer(const Context* ctx, PixelImage* img, bool clamp_color) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  const size_t n = size_t(img->w) * img->h;
  switch (img->kind) {
    case PixelKind::Index: {
      std::vector<float> rgba(n * 4);
      for (size_t i = 0; i < n; ++i) {
        float idx = shift_offset(t, img->v[i]);
        for (int k = 0; k < 4; ++k)
          rgba[i * 4 + k] = lookup_map(t.maps[GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I + k], idx);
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
          for (int k = 0; k < 4; ++k)
            c[k] = lookup_color_map(t.maps[GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I + k], c[k]);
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
    case PixelKind::DepthStencil:
      for (size_t i = 0; i < n; ++i) {
        float* g = &img->v[i * 2];
        g[0] = clamp01(g[0] * t.depth_scale + t.depth_bias);
        g[1] = shift_offset(t, g[1]);
        if (t.map_stencil) g[1] = lookup_map(t.maps[GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I], g[1]);
      }
      return;
  }
  if (clamp_color)
    for (float& c : img->v) c = clamp01(c);
}

bool color_transfer_is_identity(const Context* ctx) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  for (int k = 0; k < 4; ++k)
    if (t.scale[k] != 1.0f || t.bias[k] != 0.0f) return false;
  return !t.map_color;
}

void apply_color_transfer(const Context* ctx, float* rgba, size_t n) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  for (size_t i = 0; i < n; ++i) {
    float* c = &rgba[i * 4];
    for (int k = 0; k < 4; ++k) c[k] = c[k] * t.scale[k] + t.bias[k];
    if (t.map_color)
      for (int k = 0; k < 4; ++k) c[k] = lookup_color_map(t.maps[GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I + k], c[k]);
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

bool map_is_index_valued(GLenum map) { return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S; }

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
  SGL_GET_CTX();
  // compiled as the glPixelMapfv it becomes (its glBegin check at execution)
  if (ctx->in_begin && !dlist_active(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (n < 0 || n > kMaxPixelMapTable) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<float> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    f[i] = map_is_index_valued(map) ? float(values[i]) : float(double(values[i]) / 4294967295.0);
  glPixelMapfv(map, n, f.data());
}
void glPixelMapusv(GLenum map, GLsizei n, const GLushort* values) {
  SGL_GET_CTX();
  // compiled as the glPixelMapfv it becomes (its glBegin check at execution)
  if (ctx->in_begin && !dlist_active(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (n < 0 || n > kMaxPixelMapTable) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<float> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) f[i] = map_is_index_valued(map) ? float(values[i]) : float(values[i]) / 65535.0f;
  glPixelMapfv(map, n, f.data());
}

void glGetPixelMapfv(GLenum map, GLfloat* v) { get_pixel_map(map, v); }
void glGetPixelMapuiv(GLenum map, GLuint* v) { get_pixel_map(map, v); }
void glGetPixelMapusv(GLenum map, GLushort* v) { get_pixel_map(map, v); }

}  // extern "C"
