// Texture sampling: see texture_sample.h.
#include "texture/texture_sample.h"

#include <algorithm>
#include <cmath>

namespace sgl {

GLenum texture_env_base_format(const TextureObject& t) {
  const TextureImage& b = t.image[0][std::min(t.params.base_level, kMaxTextureLevels - 1)];
  if (b.base_format == GL_DEPTH_COMPONENT) return t.params.depth_mode;
  // RED and RG textures (R, 0, 0, 1), (R, G, 0, 1) take the RGB functions
  if (b.base_format == GL_RED || b.base_format == GL_RG) return GL_RGB;
  return b.base_format;
}

static int dims_of(int target) { return target == kTex1D ? 1 : (target == kTex3D ? 3 : 2); }

float texture_lod(const TextureObject& t, const TextureParams& sp, int target, const float deriv[6], float env_bias) {
  const TextureImage& b = t.image[0][std::min(t.params.base_level, kMaxTextureLevels - 1)];
  const int dims = dims_of(target);
  float size[3] = {float(b.width - 2 * b.border), float(b.height - 2 * b.border), float(b.depth - 2 * b.border)};
  float lx = 0.0f, ly = 0.0f;
  for (int k = 0; k < dims; ++k) {
    float ux = deriv[k] * size[k], uy = deriv[3 + k] * size[k];
    lx += ux * ux;
    ly += uy * uy;
  }
  float rho2 = std::max(lx, ly);
  float lambda = rho2 > 0.0f ? 0.5f * std::log2(rho2) : -1000.0f;
  float bias = std::clamp(sp.lod_bias + env_bias, -kMaxTextureLodBias, kMaxTextureLodBias);
  lambda += bias;
  return std::clamp(lambda, sp.min_lod, sp.max_lod);
}

Vec4 texture_border_texel(const TextureParams& sp, GLenum base) {
  const Vec4& c = sp.border_color;
  switch (base) {
    case GL_ALPHA: return vec4(0, 0, 0, c[3]);
    case GL_LUMINANCE: return vec4(c[0], c[0], c[0], 1);
    case GL_LUMINANCE_ALPHA: return vec4(c[0], c[0], c[0], c[3]);
    case GL_INTENSITY:
    case GL_DEPTH_COMPONENT: return vec4(c[0], c[0], c[0], c[0]);
    case GL_RGB: return vec4(c[0], c[1], c[2], 1);
    case GL_RED: return vec4(c[0], 0, 0, 1);
    case GL_RG: return vec4(c[0], c[1], 0, 1);
    default: return c;
  }
}

static bool depth_compare(GLenum func, float r, float d) {
  switch (func) {
    case GL_LEQUAL: return r <= d;
    case GL_GEQUAL: return r >= d;
    case GL_LESS: return r < d;
    case GL_GREATER: return r > d;
    case GL_EQUAL: return r == d;
    case GL_NOTEQUAL: return r != d;
    case GL_ALWAYS: return true;
    default: return false;
  }
}

// Texel (i, j, k) relative to the image interior (-1 / size: border).
static Vec4 fetch(const TextureParams& sp, const TextureImage& im, int i, int j, int k, int dims, bool compare,
                  float ref) {
  const int b = im.border;
  const int w = im.width - 2 * b, h = im.height - 2 * b, d = im.depth - 2 * b;
  Vec4 v;
  bool outside = i < -b || i >= w + b || (dims > 1 && (j < -b || j >= h + b)) || (dims > 2 && (k < -b || k >= d + b));
  if (outside) {
    v = texture_border_texel(sp, im.base_format);
  } else {
    im.texel_values(im.texel_index(i + b, dims > 1 ? j + b : 0, dims > 2 ? k + b : 0), v.v);
  }
  if (compare) {
    float r = depth_compare(sp.compare_func, clamp01(ref), v[0]) ? 1.0f : 0.0f;
    v = vec4(r, r, r, r);
  }
  return v;
}

// Depth textures: the value (compared or not) becomes L, I or A.
static Vec4 depth_to_env(GLenum mode, const Vec4& v) {
  switch (mode) {
    case GL_INTENSITY: return vec4(v[0], v[0], v[0], v[0]);
    case GL_ALPHA: return vec4(0, 0, 0, v[0]);
    default: return vec4(v[0], v[0], v[0], 1);
  }
}

// EXT_texture_swizzle: each component of the lookup takes the one its
// swizzle names (or 0, 1).
static Vec4 apply_swizzle(const TextureParams& p, const Vec4& v) {
  Vec4 out;
  for (int k = 0; k < 4; ++k) {
    switch (p.swizzle[k]) {
      case GL_RED: out[k] = v[0]; break;
      case GL_GREEN: out[k] = v[1]; break;
      case GL_BLUE: out[k] = v[2]; break;
      case GL_ALPHA: out[k] = v[3]; break;
      case GL_ZERO: out[k] = 0.0f; break;
      default: out[k] = 1.0f; break;
    }
  }
  return out;
}

// Integer texel coordinate i wrapped for an image of n texels (GL 3.0 table
// 3.23); linear: whether it is one of a LINEAR filter's pair (CLAMP keeps
// the border texels -1 and n there, as CLAMP_TO_BORDER always does).
static int wrap_texel(GLenum wrap, int64_t i, int n, bool linear) {
  switch (wrap) {
    case GL_REPEAT: {
      int64_t m = i % n;
      return int(m < 0 ? m + n : m);
    }
    case GL_MIRRORED_REPEAT: {
      int64_t m = i % (2 * int64_t(n));
      if (m < 0) m += 2 * int64_t(n);
      return int(m < n ? m : 2 * int64_t(n) - 1 - m);
    }
    case GL_CLAMP_TO_BORDER: return int(std::clamp<int64_t>(i, -1, n));
    case GL_CLAMP:
      if (linear) return int(std::clamp<int64_t>(i, -1, n));
      return int(std::clamp<int64_t>(i, 0, n - 1));
    default: return int(std::clamp<int64_t>(i, 0, n - 1));  // CLAMP_TO_EDGE
  }
}

// One axis of an offset lookup: u = size * s + offset (the mirror-once
// modes take |u|; GL_CLAMP then clamps u to [0, size], as it clamps s to
// [0, 1] without one), then the nearest texel or a LINEAR pair.
static void offset_axis(GLenum wrap, float s, int n, int offset, bool linear, int* i0, int* i1, float* alpha) {
  double u = double(s) * n + offset;
  float unused = 0.0f;
  const GLenum clamp_mode = mirror_once(wrap, &unused);
  if (clamp_mode != wrap) u = std::fabs(u);  // the mirror-once modes: |u|, then their clamp
  wrap = clamp_mode;
  if (wrap == GL_CLAMP) u = std::clamp(u, 0.0, double(n));  // as s in [0, 1] without an offset (Mesa)
  if (!linear) {
    *i0 = *i1 = wrap_texel(wrap, floor_i64(u), n, false);
    *alpha = 0.0f;
    return;
  }
  const double f = std::floor(u - 0.5);
  *alpha = float(u - 0.5 - f);
  const int64_t a = floor_i64(f);
  *i0 = wrap_texel(wrap, a, n, true);
  *i1 = wrap_texel(wrap, a + 1, n, true);
}

static Vec4 sample_level_offset(const TextureObject& t, const TextureParams& sp, int face, int level, GLenum filter,
                                float s, float tc, float r, int dims, bool compare, float ref, const int* offset) {
  const TextureImage& im = t.image[face][level];
  const int b = im.border;
  const int size[3] = {im.width - 2 * b, im.height - 2 * b, im.depth - 2 * b};
  const GLenum wrap[3] = {sp.wrap_s, sp.wrap_t, sp.wrap_r};
  const float coord[3] = {s, tc, r};
  const bool linear = filter == GL_LINEAR;
  int i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
  float alpha[3] = {0, 0, 0};
  for (int k = 0; k < dims; ++k) offset_axis(wrap[k], coord[k], size[k], offset[k], linear, &i0[k], &i1[k], &alpha[k]);
  if (!linear) return fetch(sp, im, i0[0], i0[1], i0[2], dims, compare, ref);
  Vec4 out = vec4(0, 0, 0, 0);
  for (int dk = 0; dk < (dims > 2 ? 2 : 1); ++dk)
    for (int dj = 0; dj < (dims > 1 ? 2 : 1); ++dj)
      for (int di = 0; di < 2; ++di) {
        float wgt = (di ? alpha[0] : 1.0f - alpha[0]) * (dims > 1 ? (dj ? alpha[1] : 1.0f - alpha[1]) : 1.0f) *
                    (dims > 2 ? (dk ? alpha[2] : 1.0f - alpha[2]) : 1.0f);
        if (wgt == 0.0f) continue;
        Vec4 v = fetch(sp, im, di ? i1[0] : i0[0], dj ? i1[1] : i0[1], dk ? i1[2] : i0[2], dims, compare, ref);
        for (int c = 0; c < 4; ++c) out[c] += wgt * v[c];
      }
  return out;
}

Vec4 sample_level(const TextureObject& t, const TextureParams& sp, int face, int level, GLenum filter, float s,
                  float tc, float r, int dims, bool compare, float ref) {
  const TextureImage& im = t.image[face][level];
  const TextureParams& p = sp;
  const int b = im.border;
  const int w = im.width - 2 * b, h = im.height - 2 * b, d = im.depth - 2 * b;
  const bool cube = t.target == GL_TEXTURE_CUBE_MAP;
  const GLenum ws = p.wrap_s, wt = p.wrap_t, wr = p.wrap_r;
  (void)cube;
  if (filter == GL_NEAREST) {
    int i = wrap_nearest(ws, s, w);
    int j = dims > 1 ? wrap_nearest(wt, tc, h) : 0;
    int k = dims > 2 ? wrap_nearest(wr, r, d) : 0;
    return fetch(sp, im, i, j, k, dims, compare, ref);
  }
  int i0, i1, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
  float a, bb = 0.0f, g = 0.0f;
  wrap_linear(ws, s, w, &i0, &i1, &a);
  if (dims > 1) wrap_linear(wt, tc, h, &j0, &j1, &bb);
  if (dims > 2) wrap_linear(wr, r, d, &k0, &k1, &g);
  Vec4 out = vec4(0, 0, 0, 0);
  if (dims == 2 && !compare && unsigned(i0) < unsigned(w) && unsigned(i1) < unsigned(w) && unsigned(j0) < unsigned(h) &&
      unsigned(j1) < unsigned(h)) {
    // 2D, four interior texels: the loop below unrolled (same products, same order of sums)
    float q[4][4];
    im.texel_values(im.texel_index(i0 + b, j0 + b, 0), q[0]);
    im.texel_values(im.texel_index(i1 + b, j0 + b, 0), q[1]);
    im.texel_values(im.texel_index(i0 + b, j1 + b, 0), q[2]);
    im.texel_values(im.texel_index(i1 + b, j1 + b, 0), q[3]);
    const float wg[4] = {(1.0f - a) * (1.0f - bb), a * (1.0f - bb), (1.0f - a) * bb, a * bb};
    for (int n = 0; n < 4; ++n) {
      if (wg[n] == 0.0f) continue;
      for (int c = 0; c < 4; ++c) out[c] += wg[n] * q[n][c];
    }
    return out;
  }
  for (int dk = 0; dk < (dims > 2 ? 2 : 1); ++dk)
    for (int dj = 0; dj < (dims > 1 ? 2 : 1); ++dj)
      for (int di = 0; di < 2; ++di) {
        float wgt =
            (di ? a : 1.0f - a) * (dims > 1 ? (dj ? bb : 1.0f - bb) : 1.0f) * (dims > 2 ? (dk ? g : 1.0f - g) : 1.0f);
        if (wgt == 0.0f) continue;
        Vec4 v = fetch(sp, im, di ? i1 : i0, dj ? j1 : j0, dk ? k1 : k0, dims, compare, ref);
        for (int c = 0; c < 4; ++c) out[c] += wgt * v[c];
      }
  return out;
}

void cube_face_coords(float rx, float ry, float rz, int* face, float* s, float* t) {
  float ax = std::fabs(rx), ay = std::fabs(ry), az = std::fabs(rz);
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    ma = ax;
    if (rx >= 0) {
      *face = 0;
      sc = -rz;
      tc = -ry;
    } else {
      *face = 1;
      sc = rz;
      tc = -ry;
    }
  } else if (ay >= az) {
    ma = ay;
    if (ry >= 0) {
      *face = 2;
      sc = rx;
      tc = rz;
    } else {
      *face = 3;
      sc = rx;
      tc = -rz;
    }
  } else {
    ma = az;
    if (rz >= 0) {
      *face = 4;
      sc = rx;
      tc = -ry;
    } else {
      *face = 5;
      sc = -rx;
      tc = -ry;
    }
  }
  if (ma == 0.0f) ma = 1.0f;
  *s = 0.5f * (sc / ma + 1.0f);
  *t = 0.5f * (tc / ma + 1.0f);
}

// sample_texture's body; offset null: none (sample_level itself)
static Vec4 sample_filtered(const TextureObject& t, const TextureParams& sp, int target, float s, float tc, float r,
                            float lambda, const int* offset) {
  auto level_at = [offset](const TextureObject& tex, const TextureParams& par, int fc, int lv, GLenum filter, float cs,
                           float ct, float cr, int n, bool cmp, float rf) {
    return offset ? sample_level_offset(tex, par, fc, lv, filter, cs, ct, cr, n, cmp, rf, offset)
                  : sample_level(tex, par, fc, lv, filter, cs, ct, cr, n, cmp, rf);
  };
  if (!(lambda == lambda)) lambda = 0.0f;  // NaN derivatives: the base level
  const TextureParams& p = sp;
  const int dims = dims_of(target);
  const int base = t.params.base_level;
  const int q = t.max_level_used;
  int face = 0;
  float ref = r;  // depth comparison reference (R coordinate)
  if (target == kTexCube) {
    ref = 0.0f;
    cube_face_coords(s, tc, r, &face, &s, &tc);
  }
  const bool depth = t.image[0][base].base_format == GL_DEPTH_COMPONENT;
  const bool compare = depth && p.compare_mode == GL_COMPARE_R_TO_TEXTURE;
  // 3.8.9: the mag/min switch-over point c
  float c = (p.mag_filter == GL_LINEAR &&
             (p.min_filter == GL_NEAREST_MIPMAP_NEAREST || p.min_filter == GL_NEAREST_MIPMAP_LINEAR))
                ? 0.5f
                : 0.0f;
  Vec4 out;
  if (lambda <= c) {
    out = level_at(t, sp, face, base, p.mag_filter, s, tc, r, dims, compare, ref);
  } else {
    switch (p.min_filter) {
      case GL_NEAREST:
      case GL_LINEAR: out = level_at(t, sp, face, base, p.min_filter, s, tc, r, dims, compare, ref); break;
      case GL_NEAREST_MIPMAP_NEAREST:
      case GL_LINEAR_MIPMAP_NEAREST: {
        int lvl = lambda <= 0.5f ? base : base + int(std::ceil(lambda + 0.5f)) - 1;
        lvl = std::min(lvl, q);
        out = level_at(t, sp, face, lvl, p.min_filter == GL_NEAREST_MIPMAP_NEAREST ? GL_NEAREST : GL_LINEAR, s, tc, r,
                       dims, compare, ref);
        break;
      }
      default: {  // *_MIPMAP_LINEAR
        GLenum f = p.min_filter == GL_NEAREST_MIPMAP_LINEAR ? GL_NEAREST : GL_LINEAR;
        if (base + lambda >= float(q)) {
          out = level_at(t, sp, face, q, f, s, tc, r, dims, compare, ref);
        } else {
          int d1 = base + int(std::floor(lambda));
          float frac = lambda - std::floor(lambda);
          Vec4 t1 = level_at(t, sp, face, d1, f, s, tc, r, dims, compare, ref);
          Vec4 t2 = level_at(t, sp, face, d1 + 1, f, s, tc, r, dims, compare, ref);
          for (int k = 0; k < 4; ++k) out[k] = (1.0f - frac) * t1[k] + frac * t2[k];
        }
        break;
      }
    }
  }
  if (depth) out = depth_to_env(t.params.depth_mode, out);
  if (t.params.swizzled()) out = apply_swizzle(t.params, out);
  return out;
}

Vec4 sample_texture(const TextureObject& t, const TextureParams& sp, int target, float s, float tc, float r,
                    float lambda) {
  return sample_filtered(t, sp, target, s, tc, r, lambda, nullptr);
}

Vec4 sample_texture_offset(const TextureObject& t, const TextureParams& sp, int target, float s, float tc, float r,
                           float lambda, const int offset[3]) {
  return sample_filtered(t, sp, target, s, tc, r, lambda, offset);
}

void texture_level_size(const TextureObject& t, int lod, int size[3]) {
  size[0] = size[1] = size[2] = 0;
  if (lod < 0 || lod >= kMaxTextureLevels) return;
  const int64_t level = int64_t(t.params.base_level) + lod;
  if (level >= kMaxTextureLevels) return;
  const TextureImage& im = t.image[0][level];
  if (im.width == 0) return;
  size[0] = im.width - 2 * im.border;
  size[1] = im.height - 2 * im.border;
  size[2] = im.depth - 2 * im.border;
}

Vec4 fetch_texel(const TextureObject& t, int target, int lod, int i, int j, int k) {
  const int dims = dims_of(target);
  if (lod < 0 || lod >= kMaxTextureLevels) return vec4(0, 0, 0, 0);
  const int64_t level = int64_t(t.params.base_level) + lod;
  if (level > t.max_level_used || level >= kMaxTextureLevels) return vec4(0, 0, 0, 0);
  const TextureImage& im = t.image[0][level];
  const int b = im.border;
  const int w = im.width - 2 * b, h = im.height - 2 * b, d = im.depth - 2 * b;
  if (i < 0 || i >= w || (dims > 1 && (j < 0 || j >= h)) || (dims > 2 && (k < 0 || k >= d))) return vec4(0, 0, 0, 0);
  Vec4 out = fetch(t.params, im, i, j, k, dims, false, 0.0f);
  if (im.base_format == GL_DEPTH_COMPONENT) out = depth_to_env(t.params.depth_mode, out);
  if (t.params.swizzled()) out = apply_swizzle(t.params, out);
  return out;
}

// ---- rasterizer hooks ---------------------------------------------------------

bool texture_needs_lod(const TextureParams& sp) {
  const GLenum mn = sp.min_filter;
  return !((mn == GL_NEAREST || mn == GL_LINEAR) && mn == sp.mag_filter);
}

void interpolate_triangle_extras(const TriangleSetup& s, double l0, double l1, double l2, unsigned unit_mask,
                                 unsigned lod_mask, Fragment* f) {
  const RasterVertex* v[3] = {s.v[0], s.v[1], s.v[2]};
  const double l[3] = {l0, l1, l2};
  const double scale = double(kSubpixelOne) / double(s.area2);
  double w[3], wx[3], wy[3];  // perspective weights and their screen derivatives
  double W = 0.0;
  for (int i = 0; i < 3; ++i) {
    w[i] = l[i] * v[i]->q;
    wx[i] = double(s.a[i]) * scale * v[i]->q;
    wy[i] = double(s.b[i]) * scale * v[i]->q;
    W += w[i];
  }
  const double invW = W != 0.0 ? 1.0 / W : 0.0;
  const double p1 = w[1] * invW, p2 = w[2] * invW;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(unit_mask & (1u << u))) continue;  // no texture: its coordinates are never read
    for (int k = 0; k < 4; ++k) {
      // a_A + p1 (a_B - a_A) + p2 (a_C - a_A): constant coordinates stay exact
      const double a0 = v[0]->texcoord[u][k];
      f->texcoord[u][k] = float(a0 + p1 * (v[1]->texcoord[u][k] - a0) + p2 * (v[2]->texcoord[u][k] - a0));
    }
    if (!(lod_mask & (1u << u))) continue;  // the level of detail is not needed
    double N[4], Nx[4], Ny[4];
    for (int k = 0; k < 4; ++k) {
      N[k] = Nx[k] = Ny[k] = 0.0;
      for (int i = 0; i < 3; ++i) {
        double c = v[i]->texcoord[u][k];
        N[k] += w[i] * c;
        Nx[k] += wx[i] * c;
        Ny[k] += wy[i] * c;
      }
    }
    // d(c/q) = (dNc * Nq - Nc * dNq) / Nq^2 (the common 1/W cancels)
    const double nq = N[3];
    float* d = f->tex_deriv[u];
    if (nq != 0.0) {
      double inv2 = 1.0 / (nq * nq);
      for (int k = 0; k < 3; ++k) {
        d[k] = float((Nx[k] * nq - N[k] * Nx[3]) * inv2);
        d[3 + k] = float((Ny[k] * nq - N[k] * Ny[3]) * inv2);
      }
    } else {
      for (int k = 0; k < 6; ++k) d[k] = 0.0f;
    }
  }
  const double f0 = v[0]->fogcoord;
  f->fogcoord = float(f0 + p1 * (v[1]->fogcoord - f0) + p2 * (v[2]->fogcoord - f0));
}

static void line_attribs(const RasterVertex& a, const RasterVertex& b, double t, unsigned unit_mask,
                         float tex[kMaxTextureUnits][4], float* fog) {
  double wa = (1.0 - t) * a.q, wb = t * b.q;
  double sum = wa + wb;
  double p = sum != 0.0 ? wb / sum : 0.0;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(unit_mask & (1u << u))) continue;
    for (int k = 0; k < 4; ++k) tex[u][k] = float(a.texcoord[u][k] + p * (b.texcoord[u][k] - a.texcoord[u][k]));
  }
  *fog = float(a.fogcoord + p * (b.fogcoord - a.fogcoord));
}

void interpolate_line_extras(const RasterVertex& a, const RasterVertex& b, double t, double dt, bool xmajor,
                             unsigned unit_mask, Fragment* f) {
  float t0[kMaxTextureUnits][4], t1[kMaxTextureUnits][4], fog, fog1;
  line_attribs(a, b, t, unit_mask, t0, &fog);
  line_attribs(a, b, t + dt, unit_mask, t1, &fog1);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!(unit_mask & (1u << u))) continue;  // no texture: its coordinates are never read
    for (int k = 0; k < 4; ++k) f->texcoord[u][k] = t0[u][k];
    float* d = f->tex_deriv[u];
    for (int k = 0; k < 6; ++k) d[k] = 0.0f;
    if (t0[u][3] != 0.0f && t1[u][3] != 0.0f)
      for (int k = 0; k < 3; ++k) d[(xmajor ? 0 : 3) + k] = t1[u][k] / t1[u][3] - t0[u][k] / t0[u][3];
  }
  f->fogcoord = fog;
}

}  // namespace sgl
