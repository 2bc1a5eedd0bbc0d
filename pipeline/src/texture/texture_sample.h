// Texture sampling (GL 1.5 3.8.7-3.8.9, 3.8.14): wrap modes, NEAREST and
// LINEAR filtering, the level of detail and the four mipmap filters, cube
// map face selection, depth comparison. Also the rasterizer-side helpers
// that interpolate texture and fog coordinates per fragment and their
// screen-space derivatives.
//
// Level of detail is computed per pixel (GL 1.5 eq. 3.18 with the exact
// derivatives of the perspective-correct s/q, t/q, r/q at the pixel centre:
// rho = max(|d(u,v,w)/dx|, |d(u,v,w)/dy|)). Lines use the derivative along
// the line; points have rho = 0 (magnification).
//
//   float lambda = texture_lod(*obj, target, frag.tex_deriv[u], bias);
//   Vec4 c = sample_texture(*obj, target, s, t, r, lambda);
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "main/context.h"
#include "raster/raster.h"

namespace sgl {

// Base format the environment sees: the image's, or for depth textures
// GL_DEPTH_TEXTURE_MODE (LUMINANCE, INTENSITY or ALPHA).
GLenum texture_env_base_format(const TextureObject& t);

// The sampling state `sp` is the texture's own params, or a bound sampler
// object's (ARB_sampler_objects): filters, wraps, border colour, LOD range
// and bias, compare mode and function come from sp; base/max level,
// depth texture mode and swizzle always from t.params. The overloads
// without sp read t.params.

// lambda of 3.8.8, bias = env bias (texture bias added inside), clamped
// to [MIN_LOD, MAX_LOD]. deriv = d(s,t,r)/dx then d(s,t,r)/dy.
float texture_lod(const TextureObject& t, const TextureParams& sp, int target, const float deriv[6], float env_bias);
inline float texture_lod(const TextureObject& t, int target, const float deriv[6], float env_bias) {
  return texture_lod(t, t.params, target, deriv, env_bias);
}

// RGBA of the texture at (s, t, r) (already divided by q) for lambda.
// Components the base format lacks follow table 3.15 (L -> (L, L, L, 1) ...),
// then the texture's swizzle (EXT_texture_swizzle) applies.
Vec4 sample_texture(const TextureObject& t, const TextureParams& sp, int target, float s, float tc, float r,
                    float lambda);
inline Vec4 sample_texture(const TextureObject& t, int target, float s, float tc, float r, float lambda) {
  return sample_texture(t, t.params, target, s, tc, r, lambda);
}

// The same with texel offsets (GLSL 1.30 textureOffset, GL 3.0 3.8.8):
// offset[k] is added to u, v, w after the scaling by each level's size,
// before the wrap mode applies to the integer texel coordinates (table
// 3.23). Cube maps take no offsets (the GLSL front end refuses them).
Vec4 sample_texture_offset(const TextureObject& t, const TextureParams& sp, int target, float s, float tc, float r,
                           float lambda, const int offset[3]);

// texelFetch (GL 3.0 3.8.8, "Texel fetches"): texel (i, j, k) of level
// base + lod, no filter or wrap; (0, 0, 0, 0) outside the level or past the
// levels. The base format's expansion, depth mode and swizzle apply.
Vec4 fetch_texel(const TextureObject& t, int target, int lod, int i, int j, int k);
// textureSize: the size of level base + lod without borders, zeros past the levels.
void texture_level_size(const TextureObject& t, int lod, int size[3]);

// Filters at one level (exposed for tests). filter = GL_NEAREST or GL_LINEAR.
Vec4 sample_level(const TextureObject& t, const TextureParams& sp, int face, int level, GLenum filter, float s,
                  float tc, float r, int dims, bool compare, float ref);
inline Vec4 sample_level(const TextureObject& t, int face, int level, GLenum filter, float s, float tc, float r,
                         int dims, bool compare, float ref) {
  return sample_level(t, t.params, face, level, filter, s, tc, r, dims, compare, ref);
}

// The texel a fetch outside an image of base format base reads: the border
// colour, expanded as the format's texels are (table 3.15).
Vec4 texture_border_texel(const TextureParams& sp, GLenum base);
inline Vec4 texture_border_texel(const TextureObject& t, GLenum base) { return texture_border_texel(t.params, base); }

// Cube map: face (0..5 = +X..-Z) and 2D coordinates in [0, 1] (table 3.19).
void cube_face_coords(float rx, float ry, float rz, int* face, float* s, float* t);

// Wraps a texel index for one axis (NEAREST case of table 3.19 / 3.8.7;
// also the mirror-once modes of EXT_texture_mirror_clamp):
// wrap_nearest returns an index in [-1, size] (-1 and size: the border);
// wrap_linear (LINEAR case) gives i0, i1 and the weight of i1. Inline: the
// textured span loops (raster/textured_span.h) inline them.
// floor(v) as an integer; NaN gives 0 and huge values are clamped to
// +-2^62 (the conversion of an out-of-range double is undefined behaviour).
__attribute__((always_inline)) inline int64_t floor_i64(double v) {
  if (!(v == v)) return 0;
  v = std::floor(v);
  constexpr double kMax = 4611686018427387904.0;  // 2^62
  if (v > kMax) return int64_t(1) << 62;
  if (v < -kMax) return -(int64_t(1) << 62);
  return int64_t(v);
}

__attribute__((always_inline)) inline float mirror(float s) {
  float f = std::floor(s);
  float frac = s - f;
  return (floor_i64(f) & 1) ? 1.0f - frac : frac;
}

// The mirror-once modes (EXT_texture_mirror_clamp, ATI_texture_mirror_once):
// |s| under the clamp mode they name.
__attribute__((always_inline)) inline GLenum mirror_once(GLenum wrap, float* s) {
  switch (wrap) {
    case GL_MIRROR_CLAMP_EXT: *s = std::fabs(*s); return GL_CLAMP;
    case GL_MIRROR_CLAMP_TO_EDGE_EXT: *s = std::fabs(*s); return GL_CLAMP_TO_EDGE;
    case GL_MIRROR_CLAMP_TO_BORDER_EXT: *s = std::fabs(*s); return GL_CLAMP_TO_BORDER;
    default: return wrap;
  }
}

__attribute__((always_inline)) inline int wrap_nearest(GLenum wrap, float s, int n) {
  wrap = mirror_once(wrap, &s);
  switch (wrap) {
    case GL_REPEAT: {
      int64_t i = floor_i64(double(s) * n);
      if ((n & (n - 1)) == 0) return int(i & (n - 1));  // a power of two: the modulo below
      int64_t m = i % n;
      return int(m < 0 ? m + n : m);
    }
    case GL_CLAMP_TO_BORDER: {
      float lo = -0.5f / float(n), hi = 1.0f + 0.5f / float(n);
      int64_t i = floor_i64(std::clamp(s, lo, hi) * float(n));
      return int(std::clamp<int64_t>(i, -1, n));
    }
    case GL_MIRRORED_REPEAT: s = mirror(s); [[fallthrough]];
    default: {  // CLAMP, CLAMP_TO_EDGE
      int64_t i = floor_i64(std::clamp(s, 0.0f, 1.0f) * float(n));
      return int(std::clamp<int64_t>(i, 0, n - 1));
    }
  }
}

__attribute__((always_inline)) inline void wrap_linear(GLenum wrap, float s, int n, int* i0, int* i1, float* alpha) {
  wrap = mirror_once(wrap, &s);
  double u;
  switch (wrap) {
    case GL_REPEAT: u = double(s) * n; break;
    case GL_CLAMP: u = std::clamp(double(s), 0.0, 1.0) * n; break;
    case GL_CLAMP_TO_BORDER: u = std::clamp(double(s), -0.5 / n, 1.0 + 0.5 / n) * n; break;
    case GL_MIRRORED_REPEAT: u = std::clamp(double(mirror(s)), 0.5 / n, 1.0 - 0.5 / n) * n; break;
    default: u = std::clamp(double(s), 0.5 / n, 1.0 - 0.5 / n) * n; break;  // CLAMP_TO_EDGE
  }
  double f = std::floor(u - 0.5);
  *alpha = float(u - 0.5 - f);
  int64_t a = floor_i64(f), b = a + 1;
  if (wrap == GL_REPEAT && (n & (n - 1)) == 0) {  // a power of two: the same as the modulo below
    a &= n - 1;
    b &= n - 1;
  } else if (wrap == GL_REPEAT) {
    a %= n;
    if (a < 0) a += n;
    b %= n;
    if (b < 0) b += n;
  } else if (wrap == GL_CLAMP_TO_EDGE || wrap == GL_MIRRORED_REPEAT) {
    a = std::clamp<int64_t>(a, 0, n - 1);
    b = std::clamp<int64_t>(b, 0, n - 1);
  } else {  // CLAMP, CLAMP_TO_BORDER: -1 and n are border texels
    a = std::clamp<int64_t>(a, -1, n);
    b = std::clamp<int64_t>(b, -1, n);
  }
  *i0 = int(a);
  *i1 = int(b);
}

// Rasterizer hooks: fill f->texcoord, f->tex_deriv and f->fogcoord.
// Texture coordinates (with their screen derivatives) of the units in
// unit_mask (bit u: unit u samples a texture), derivatives only for the
// units in lod_mask, and the fog coordinate.
void interpolate_triangle_extras(const TriangleSetup& s, double l0, double l1, double l2, unsigned unit_mask,
                                 unsigned lod_mask, Fragment* f);
// Whether sampling depends on the level of detail: false when the minifying
// filter is GL_NEAREST or GL_LINEAR and equals the magnifying filter.
bool texture_needs_lod(const TextureParams& sp);
inline bool texture_needs_lod(const TextureObject& t) { return texture_needs_lod(t.params); }
// Lines: the coordinates and derivatives along the line of the units in
// unit_mask, and the fog coordinate.
void interpolate_line_extras(const RasterVertex& a, const RasterVertex& b, double t, double dt, bool xmajor,
                             unsigned unit_mask, Fragment* f);

}  // namespace sgl
