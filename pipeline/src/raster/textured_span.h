// The textured span loop shared by triangle_textured.cpp (the scalar and
// AVX2 builds of it) and triangle_textured_avx512.cpp (whose eight-lane rows
// fall back to textured_row): a unit's texture as the loops read it, a
// triangle's constants, one row, and the walk over a triangle's spans.
// Internal linkage: each of the two files compiles its own copy under its
// own instruction set attributes.
#pragma once
#include <algorithm>

#include "raster/fog.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "raster/span.h"
#include "texture/texture_env.h"
#include "texture/texture_sample.h"

namespace sgl {
namespace {

// A unit's texture as the loops read it, and its coordinates' terms: s, t,
// q (components 0, 1, 3) at A, and B - A, C - A, in double.
struct TexRead {
  int unit;
  const TextureObject* obj;
  const TextureImage* im;
  int level, w, h, b;
  GLenum wrap_s, wrap_t;
  bool linear;          // GL_LINEAR (both filters), else GL_NEAREST (no level of detail)
  bool lod;             // the level of detail decides (fs.lod_units): sample_texture does
  double nx[4], ny[4];  // interpolate_triangle_extras' Nx, Ny: the screen derivatives' terms
  GLenum base;          // texture_env_base_format
  double ta[4], tb[4], tc[4];
  // texture_lod's and sample_texture's constants (lod only)
  float size_w, size_h;  // the base level's interior width and height
  float bias;            // the object's and the environment's lod bias, clamped
  float min_lod, max_lod;
  float switch_over;  // 3.8.9's c
  GLenum min_filter, mag_filter;
  int max_level;  // q of 3.8.10
};

typedef float TexelVector __attribute__((vector_size(16)));
typedef double Doubles4 __attribute__((vector_size(32)));
typedef uint8_t Codes4 __attribute__((vector_size(4)));

// Texel n of im as a vector of its four floats. A coded texel's codes are
// converted in vectors, each code times 1 / (2^b - 1) in double, rounded to
// float: code_value's float for every code of every width
// (TexelStorage.CodeTablesAreTheStoredFloats), without a table lookup per
// component.
__attribute__((always_inline)) inline TexelVector texel_vector(const TextureImage& im, size_t n) {
  if (im.coded) {
    Codes4 c;
    __builtin_memcpy(&c, &im.texel_codes[n * 4], sizeof c);
    Doubles4 scale;
    __builtin_memcpy(&scale, im.code_scale, sizeof scale);
    return __builtin_convertvector(__builtin_convertvector(c, Doubles4) * scale, TexelVector);
  }
  TexelVector v;
  __builtin_memcpy(&v, &im.texels[n * 4], sizeof v);
  return v;
}
__attribute__((always_inline)) inline Vec4 texel_vec4(const TextureImage& im, size_t n) {
  const TexelVector v = texel_vector(im, n);
  return vec4(v[0], v[1], v[2], v[3]);
}

// sample_level(obj, 0, level, LINEAR or NEAREST, s, t, ...) for a 2D colour
// texture: the interior case inline, the rest through sample_level.
__attribute__((always_inline)) inline Vec4 sample_2d(const TexRead& r, float s, float t) {
  if (r.linear) {
    int i0, i1, j0, j1;
    float a, bb;
    wrap_linear(r.wrap_s, s, r.w, &i0, &i1, &a);
    wrap_linear(r.wrap_t, t, r.h, &j0, &j1, &bb);
    if (unsigned(i0) < unsigned(r.w) && unsigned(i1) < unsigned(r.w) && unsigned(j0) < unsigned(r.h) &&
        unsigned(j1) < unsigned(r.h)) {
      const TextureImage& im = *r.im;
      const TexelVector q[4] = {texel_vector(im, im.texel_index(i0 + r.b, j0 + r.b, 0)),
                                texel_vector(im, im.texel_index(i1 + r.b, j0 + r.b, 0)),
                                texel_vector(im, im.texel_index(i0 + r.b, j1 + r.b, 0)),
                                texel_vector(im, im.texel_index(i1 + r.b, j1 + r.b, 0))};
      const float wg[4] = {(1.0f - a) * (1.0f - bb), a * (1.0f - bb), (1.0f - a) * bb, a * bb};
      Vec4 out = vec4(0, 0, 0, 0);
      for (int n = 0; n < 4; ++n) {
        if (wg[n] == 0.0f) continue;
        for (int c = 0; c < 4; ++c) out[c] += wg[n] * q[n][c];
      }
      return out;
    }
    return sample_level(*r.obj, 0, r.level, GL_LINEAR, s, t, 0.0f, 2, false, 0.0f);
  } else {
    const int i = wrap_nearest(r.wrap_s, s, r.w), j = wrap_nearest(r.wrap_t, t, r.h);
    if (unsigned(i) < unsigned(r.w) && unsigned(j) < unsigned(r.h)) {
      return texel_vec4(*r.im, r.im->texel_index(i + r.b, j + r.b, 0));
    }
    return sample_level(*r.obj, 0, r.level, GL_NEAREST, s, t, 0.0f, 2, false, 0.0f);
  }
}

// out + w * texel n of im for the four components, or out where w is 0
// (the texel skipped: sample_level's sums), in one vector.
__attribute__((always_inline)) inline TexelVector add_weighted_texel(TexelVector out, float w, const TextureImage& im,
                                                                     size_t n) {
  const TexelVector v = texel_vector(im, n);
  const TexelVector sum = out + w * v;
  return w == 0.0f ? out : sum;
}

// sample_level(obj, 0, level, LINEAR or NEAREST, s, t, ...) for a 2D colour
// texture at any level: the interior case inline, the rest through sample_level.
__attribute__((always_inline)) inline Vec4 sample_2d_level(const TexRead& r, int level, bool linear, float s, float t) {
  const TextureImage& im = r.obj->image[0][level];
  const int b = im.border, w = im.width - 2 * b, h = im.height - 2 * b;
  if (linear) {
    int i0, i1, j0, j1;
    float a, bb;
    wrap_linear(r.wrap_s, s, w, &i0, &i1, &a);
    wrap_linear(r.wrap_t, t, h, &j0, &j1, &bb);
    if (unsigned(i0) < unsigned(w) && unsigned(i1) < unsigned(w) && unsigned(j0) < unsigned(h) &&
        unsigned(j1) < unsigned(h)) {
      const size_t row0 = im.texel_index(b, j0 + b, 0);
      const size_t row1 = im.texel_index(b, j1 + b, 0);
      TexelVector out = {0.0f, 0.0f, 0.0f, 0.0f};
      out = add_weighted_texel(out, (1.0f - a) * (1.0f - bb), im, row0 + size_t(i0));
      out = add_weighted_texel(out, a * (1.0f - bb), im, row0 + size_t(i1));
      out = add_weighted_texel(out, (1.0f - a) * bb, im, row1 + size_t(i0));
      out = add_weighted_texel(out, a * bb, im, row1 + size_t(i1));
      return vec4(out[0], out[1], out[2], out[3]);
    }
    return sample_level(*r.obj, 0, level, GL_LINEAR, s, t, 0.0f, 2, false, 0.0f);
  }
  const int i = wrap_nearest(r.wrap_s, s, w), j = wrap_nearest(r.wrap_t, t, h);
  if (unsigned(i) < unsigned(w) && unsigned(j) < unsigned(h)) {
    return texel_vec4(im, im.texel_index(i + b, j + b, 0));
  }
  return sample_level(*r.obj, 0, level, GL_NEAREST, s, t, 0.0f, 2, false, 0.0f);
}

// texture_lod(obj, kTex2D, d, env bias) with the triangle's constants.
__attribute__((always_inline)) inline float lod_2d(const TexRead& r, const float d[6]) {
  float lx = 0.0f, ly = 0.0f;
  const float ux0 = d[0] * r.size_w, uy0 = d[3] * r.size_w;
  lx += ux0 * ux0;
  ly += uy0 * uy0;
  const float ux1 = d[1] * r.size_h, uy1 = d[4] * r.size_h;
  lx += ux1 * ux1;
  ly += uy1 * uy1;
  const float rho2 = std::max(lx, ly);
  float lambda = rho2 > 0.0f ? 0.5f * std::log2(rho2) : -1000.0f;
  lambda += r.bias;
  return std::clamp(lambda, r.min_lod, r.max_lod);
}

// sample_texture(obj, kTex2D, s, t, 0, lambda) for a colour texture without
// swizzle (what textured_rows_eligible lets through).
__attribute__((always_inline)) inline Vec4 sample_2d_mipmapped(const TexRead& r, float s, float t, float lambda) {
  if (!(lambda == lambda)) lambda = 0.0f;
  const int base = r.level, q = r.max_level;
  if (lambda <= r.switch_over) return sample_2d_level(r, base, r.mag_filter == GL_LINEAR, s, t);
  switch (r.min_filter) {
    case GL_NEAREST:
    case GL_LINEAR: return sample_2d_level(r, base, r.min_filter == GL_LINEAR, s, t);
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST: {
      int lvl = lambda <= 0.5f ? base : base + int(std::ceil(lambda + 0.5f)) - 1;
      lvl = std::min(lvl, q);
      return sample_2d_level(r, lvl, r.min_filter == GL_LINEAR_MIPMAP_NEAREST, s, t);
    }
    default: {  // *_MIPMAP_LINEAR
      const bool linear = r.min_filter != GL_NEAREST_MIPMAP_LINEAR;
      if (base + lambda >= float(q)) return sample_2d_level(r, q, linear, s, t);
      const int d1 = base + int(std::floor(lambda));
      const float frac = lambda - std::floor(lambda);
      const Vec4 t1 = sample_2d_level(r, d1, linear, s, t);
      const Vec4 t2 = sample_2d_level(r, d1 + 1, linear, s, t);
      Vec4 out;
      for (int k = 0; k < 4; ++k) out[k] = (1.0f - frac) * t1[k] + frac * t2[k];
      return out;
    }
  }
}

// A triangle's constants for the span loops.
struct TexTri {
  TexRead tr[kMaxTextureUnits];
  int nunits = 0;
  double inv_area;
  float dB[4], dC[4];  // B - A, C - A of the primary colour
  double f0, fb, fc;   // the fog coordinate's terms
  bool depth_on, depth_write, stencil_on;
  bool alpha_first;  // the alpha test needs the colour before the other tests
  GLenum depth_func;
  const StencilFace* sf;
  uint8_t sref;
  uint32_t smask;
};

__attribute__((always_inline)) inline void setup_tex_tri(const GeneralTri& g, TexTri* t) {
  const TriangleSetup& s = *g.s;
  const FragmentState& fs = g.fs;
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  // interpolate_triangle_extras' screen derivatives of the perspective weights
  const double scale = double(kSubpixelOne) / double(s.area2);
  double wx[3], wy[3];
  for (int i = 0; i < 3; ++i) {
    wx[i] = double(s.a[i]) * scale * s.v[i]->q;
    wy[i] = double(s.b[i]) * scale * s.v[i]->q;
  }
  t->nunits = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!fs.tex[u]) continue;
    const TextureObject& obj = *fs.tex[u];
    TexRead& r = t->tr[t->nunits++];
    r.unit = u;
    r.obj = &obj;
    r.level = obj.params.base_level;
    r.im = &obj.image[0][r.level];
    r.b = r.im->border;
    r.w = r.im->width - 2 * r.b;
    r.h = r.im->height - 2 * r.b;
    r.wrap_s = obj.params.wrap_s;
    r.wrap_t = obj.params.wrap_t;
    r.linear = obj.params.mag_filter == GL_LINEAR;
    r.lod = fs.lod_units & (1u << u);
    r.base = texture_env_base_format(obj);
    const TextureParams& p = obj.params;
    r.size_w = float(r.w);
    r.size_h = float(r.h);
    r.bias = std::clamp(p.lod_bias + g.env[u].lod_bias, -kMaxTextureLodBias, kMaxTextureLodBias);
    r.min_lod = p.min_lod;
    r.max_lod = p.max_lod;
    r.min_filter = p.min_filter;
    r.mag_filter = p.mag_filter;
    r.switch_over = (p.mag_filter == GL_LINEAR &&
                     (p.min_filter == GL_NEAREST_MIPMAP_NEAREST || p.min_filter == GL_NEAREST_MIPMAP_LINEAR))
                        ? 0.5f
                        : 0.0f;
    r.max_level = obj.max_level_used;
    for (int k = 0; k < 4; ++k) {
      r.ta[k] = A.texcoord[u][k];
      r.tb[k] = B.texcoord[u][k] - r.ta[k];
      r.tc[k] = C.texcoord[u][k] - r.ta[k];
      r.nx[k] = r.ny[k] = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double c = s.v[i]->texcoord[u][k];
        r.nx[k] += wx[i] * c;
        r.ny[k] += wy[i] * c;
      }
    }
  }
  t->inv_area = 1.0 / double(s.area2);
  for (int k = 0; k < 4; ++k) {
    t->dB[k] = B.color[k] - A.color[k];
    t->dC[k] = C.color[k] - A.color[k];
  }
  t->f0 = A.fogcoord;
  t->fb = B.fogcoord - t->f0;
  t->fc = C.fogcoord - t->f0;
  t->depth_on = g.depth.test && g.ops.fb->has_depth();
  t->depth_func = g.depth.func;
  t->depth_write = g.depth.mask;
  t->stencil_on = g.stencil.test && g.ops.fb->has_stencil();
  t->sf = &g.stencil.face[fs.back_face ? g.stencil.back_index() : 0];
  t->sref = static_cast<uint8_t>(std::clamp(t->sf->ref, 0, 255));
  t->smask = t->sf->value_mask & 0xFF;
  t->alpha_first = g.cb.alpha_test;
}

// What textured_row interpolates for four consecutive pixels of a row (x
// to x + 3), in vectors of four lanes: per lane the scalar operations of
// barycentrics, the depth plane, interpolate_triangle_extras' weights and
// coordinates and the derivatives of s/q and t/q, in the same order (the
// same bits; pixels past the span's end are computed and not read).
typedef float Floats4 __attribute__((vector_size(16)));
struct PixelTerms4 {
  Doubles4 z;
  Floats4 p1, p2;                   // the primary colour's weights (smooth shading)
  Floats4 tc[kMaxTextureUnits][3];  // s, t, q of each read unit (by TexRead index)
  Floats4 d[kMaxTextureUnits][4];   // d(s/q)/dx, d(t/q)/dx, d(s/q)/dy, d(t/q)/dy (lod units)
  Floats4 fog;                      // the fog coordinate
};

__attribute__((always_inline)) inline void pixel_terms4(const GeneralTri& g, const TexTri& t, int x, int y, int64_t e0,
                                                        int64_t e1, int64_t e2, int64_t st0, int64_t st1, int64_t st2,
                                                        PixelTerms4* o) {
  const TriangleSetup& s = *g.s;
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  const Doubles4 px = Doubles4{double(x), double(x + 1), double(x + 2), double(x + 3)} + 0.5;
  Doubles4 l0, l1, l2;
  if (s.z_plane) {
    const double py = y + 0.5;
    l1 = s.l1a + s.l1x * px + s.l1y * py;
    l2 = s.l2a + s.l2x * px + s.l2y * py;
    l0 = 1.0 - l1 - l2;
    o->z = s.z0 + s.dzdx * (px - s.x0) + s.dzdy * ((y + 0.5) - s.y0) + s.z_offset;
  } else {
    l0 = Doubles4{double(e0), double(e0 + st0), double(e0 + 2 * st0), double(e0 + 3 * st0)} * t.inv_area;
    l1 = Doubles4{double(e1), double(e1 + st1), double(e1 + 2 * st1), double(e1 + 3 * st1)} * t.inv_area;
    l2 = Doubles4{double(e2), double(e2 + st2), double(e2 + 2 * st2), double(e2 + 3 * st2)} * t.inv_area;
    o->z = A.z + l1 * (B.z - A.z) + l2 * (C.z - A.z) + s.z_offset;
  }
  const Doubles4 w0 = l0 * A.q, w1 = l1 * B.q, w2 = l2 * C.q;
  if (!s.flat) {
    const Doubles4 inv = 1.0 / (w0 + w1 + w2);
    o->p1 = __builtin_convertvector(w1 * inv, Floats4);
    o->p2 = __builtin_convertvector(w2 * inv, Floats4);
  }
  Doubles4 W = Doubles4{0.0, 0.0, 0.0, 0.0};
  W += w0;
  W += w1;
  W += w2;
  const Doubles4 invW = W != 0.0 ? 1.0 / W : Doubles4{0.0, 0.0, 0.0, 0.0};
  const Doubles4 q1 = w1 * invW, q2 = w2 * invW;
  for (int n = 0; n < t.nunits; ++n) {
    const TexRead& r = t.tr[n];
    o->tc[n][0] = __builtin_convertvector(r.ta[0] + q1 * r.tb[0] + q2 * r.tc[0], Floats4);
    o->tc[n][1] = __builtin_convertvector(r.ta[1] + q1 * r.tb[1] + q2 * r.tc[1], Floats4);
    o->tc[n][2] = __builtin_convertvector(r.ta[3] + q1 * r.tb[3] + q2 * r.tc[3], Floats4);
    if (!r.lod) continue;
    Doubles4 N[4];
    for (int k : {0, 1, 3}) {
      N[k] = Doubles4{0.0, 0.0, 0.0, 0.0};
      N[k] += w0 * double(A.texcoord[r.unit][k]);
      N[k] += w1 * double(B.texcoord[r.unit][k]);
      N[k] += w2 * double(C.texcoord[r.unit][k]);
    }
    const Doubles4 nq = N[3];
    const Doubles4 inv2 = 1.0 / (nq * nq);
    const Doubles4 zero = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      o->d[n][k] = __builtin_convertvector(nq != 0.0 ? (r.nx[k] * nq - N[k] * r.nx[3]) * inv2 : zero, Floats4);
      o->d[n][2 + k] = __builtin_convertvector(nq != 0.0 ? (r.ny[k] * nq - N[k] * r.ny[3]) * inv2 : zero, Floats4);
    }
  }
  if (g.fs.fog) o->fog = __builtin_convertvector(t.f0 + q1 * t.fb + q2 * t.fc, Floats4);
}

// The pixels [xa, xb) of row y, every one inside the triangle; e0..e2 are
// the edge values at xa. srow, drow: the stencil and depth rows when tested.
// Four pixels at a time: pixel_terms4, then each pixel's tests, texturing
// and write in x order.
__attribute__((always_inline)) inline void textured_row(const GeneralTri& g, const TexTri& t, int y, int xa, int xb,
                                                        int64_t e0, int64_t e1, int64_t e2, uint8_t* srow,
                                                        uint32_t* drow, uint8_t* crow) {
  const TriangleSetup& s = *g.s;
  const FragmentState& fs = g.fs;
  const RasterVertex& A = *s.v[0];
  const ColorBufferState& cb = g.cb;
  const bool dst_alpha = fs.buffers[0]->alpha;  // blend_pixel's destination alpha
  const bool blend_over = cb.blend && blend_is_over(cb);
  const StencilFace& sf = *t.sf;
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  PixelTerms4 pt;
  for (int x4 = xa; x4 < xb; x4 += 4, e0 += 4 * st0, e1 += 4 * st1, e2 += 4 * st2) {
    pixel_terms4(g, t, x4, y, e0, e1, e2, st0, st1, st2, &pt);
    const int n4 = std::min(4, xb - x4);
    for (int i = 0; i < n4; ++i) {
      const int x = x4 + i;
      const double z = pt.z[i];
      // the fragment's colour as process_fragment_ops has it before its tests
      auto shade = [&]() __attribute__((always_inline)) {
        Vec4 primary;
        if (!s.flat) {
          const float p1 = pt.p1[i], p2 = pt.p2[i];
          for (int k = 0; k < 4; ++k) primary[k] = A.color[k] + p1 * t.dB[k] + p2 * t.dC[k];
        } else {
          primary = s.flat_color;
        }
        // apply_texturing: every unit samples, then the environments in unit order
        Vec4 unit_tex[kMaxTextureUnits];
        bool ok[kMaxTextureUnits] = {};
        for (int n = 0; n < t.nunits; ++n) {
          const TexRead& r = t.tr[n];
          const float tc0 = pt.tc[n][0][i], tc1 = pt.tc[n][1][i], tc3 = pt.tc[n][2][i];
          const float q = tc3 != 0.0f ? tc3 : 1.0f;
          ok[r.unit] = true;
          if (!r.lod) {
            unit_tex[r.unit] = sample_2d(r, tc0 / q, tc1 / q);
            continue;
          }
          // the derivatives of s/q and t/q (what a 2D texture's lambda reads)
          const float d[6] = {pt.d[n][0][i], pt.d[n][1][i], 0.0f, pt.d[n][2][i], pt.d[n][3][i], 0.0f};
          unit_tex[r.unit] = sample_2d_mipmapped(r, tc0 / q, tc1 / q, lod_2d(r, d));
        }
        Vec4 c = primary;
        for (int n = 0; n < t.nunits; ++n) {
          const int u = t.tr[n].unit;
          const TexEnvState& env = g.env[u];
          if (env.mode == GL_COMBINE) c = texture_combine(env, unit_tex[u], c, primary, unit_tex, ok);
          else c = texture_function(env.mode, t.tr[n].base, c, unit_tex[u], env.color);
        }
        if (fs.fog) c = apply_fog(g.fog, pt.fog[i], c);
        for (int k = 0; k < 4; ++k) c[k] = clamp01(c[k]);  // (coverage is 1: no antialiasing)
        return c;
      };
      Vec4 c;
      if (t.alpha_first) {
        c = shade();
        if (!alpha_test_passes(cb, c[3])) continue;
      }
      uint8_t* sp = t.stencil_on ? srow + x : nullptr;
      if (t.stencil_on && !compare_func(sf.func, t.sref & t.smask, *sp & t.smask)) {
        stencil_write(sp, sf.fail, t.sref, sf.write_mask);
        continue;
      }
      if (t.depth_on) {
        const uint32_t zi = depth_to_u24(z);
        if (!compare_func(t.depth_func, zi, drow[x])) {
          if (t.stencil_on) stencil_write(sp, sf.zfail, t.sref, sf.write_mask);
          continue;
        }
        if (t.depth_write) drow[x] = zi;
      }
      if (t.stencil_on) stencil_write(sp, sf.zpass, t.sref, sf.write_mask);
      if (!t.alpha_first) c = shade();
      uint8_t* px = crow + 4 * size_t(x);
      if (blend_over) {
        blend_pixel_over(c.v, px, dst_alpha);
      } else if (cb.blend) {
        blend_pixel(cb, c.v, px, px, dst_alpha);
      } else {
        for (int k = 0; k < 4; ++k) px[k] = float_to_u8(c[k]);
      }
    }
  }
}

// The rows of g's triangle inside [x0, x1) x [y0, y1): the first pixel of
// each covered span and its edge values, handed to row(y, xa, xb, e0, e1,
// e2, srow, drow, crow).
template <typename Row>
__attribute__((always_inline)) inline void for_each_span(const GeneralTri& g, const TexTri& t, int x0, int y0, int x1,
                                                         int y1, Row&& row) {
  const TriangleSetup& s = *g.s;
  Framebuffer& fbuf = *g.ops.fb;
  ColorBuffer& out = *g.fs.buffers[0];
  x0 = std::max(x0, s.minx);
  y0 = std::max(y0, s.miny);
  x1 = std::min(x1, s.maxx);
  y1 = std::min(y1, s.maxy);
  if (x0 >= x1 || y0 >= y1) return;
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  for (int y = y0; y < y1; ++y) {
    const int64_t py = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
    int64_t e[3];
    for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * py + s.c[i];
    int xa, xb;
    row_span(s, e, x0, x1, &xa, &xb);
    if (xa >= xb) continue;
    const int64_t e0 = e[0] + st0 * int64_t(xa - x0), e1 = e[1] + st1 * int64_t(xa - x0),
                  e2 = e[2] + st2 * int64_t(xa - x0);
    uint8_t* srow = t.stencil_on ? fbuf.stencil_at(0, y) : nullptr;
    uint32_t* drow = t.depth_on ? fbuf.depth_at(0, y) : nullptr;
    row(y, xa, xb, e0, e1, e2, srow, drow, out.pixel(0, y));
  }
}

__attribute__((always_inline)) inline void textured_rows_body(const GeneralTri& g, int x0, int y0, int x1, int y1) {
  TexTri t;
  setup_tex_tri(g, &t);
  for_each_span(
      g, t, x0, y0, x1, y1,
      [&](int y, int xa, int xb, int64_t e0, int64_t e1, int64_t e2, uint8_t* srow, uint32_t* drow, uint8_t* crow)
          __attribute__((always_inline)) { textured_row(g, t, y, xa, xb, e0, e1, e2, srow, drow, crow); });
}

}  // namespace

#if defined(__x86_64__)
// The rows eight pixels at a time (triangle_textured_avx512.cpp).
void textured_rows_avx512(const GeneralTri& g, int x0, int y0, int x1, int y1);
#endif

}  // namespace sgl
