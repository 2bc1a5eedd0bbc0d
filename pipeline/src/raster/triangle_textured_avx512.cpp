// Textured triangles' rows eight pixels at a time (AVX-512): see below and
// triangle_textured.cpp.
#include "raster/textured_span.h"

#if defined(__x86_64__)
#include "raster/simd512.h"
#include "raster/texture_wrap8.h"

namespace sgl {
namespace {

// Every triangle textured_rows_eligible takes (2D textures on any units, the
// environment modes and GL_COMBINE, fog, the alpha, stencil and depth tests,
// blending): textured_row's operations lane by
// lane, in the same order and precision (doubles stay doubles, the wrap
// modes' floor and clamps included), with gathers for the texels and mask
// registers for the span's end and the tests. A texture with a level of
// detail samples lane by lane through texture_lod and sample_texture.
// Rows whose edge values could stop being exact in double take textured_row.
// (GCC 12 warns about its own _mm512_undefined_* inside the conversion
// intrinsics: a known false positive.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

struct C8 {
  __m256 v[4];
};

bool wrap8_supported(GLenum wrap, int n) {
  return (wrap == GL_REPEAT && n > 0 && (n & (n - 1)) == 0) || wrap == GL_CLAMP || wrap == GL_CLAMP_TO_EDGE;
}

// One level of a texture as the eight-lane loops read it.
struct Img8 {
  const float* texels;         // float storage
  const uint8_t* texel_codes;  // the codes (coded)
  bool coded;
  bool codes8;  // coded, every component an 8-bit code
  uint8_t code_bits[4];
  const float* code_value[4];
  int width;    // with the border
  int w, h, b;  // the interior's size, the border
  Vec4 border;  // the texel outside it
  bool gather;  // the wrap modes and sizes textured_span8 samples itself, 32-bit texel offsets
};

Img8 img8(const TexRead& r, int level) {
  const TextureImage& im = r.obj->image[0][level];
  Img8 v;
  v.texels = im.texels.data();
  v.texel_codes = im.texel_codes.data();
  v.coded = im.coded;
  v.codes8 = im.coded;
  for (int c = 0; c < 4; ++c) {
    v.code_bits[c] = im.code_bits[c];
    v.code_value[c] = im.code_value[c];
    v.codes8 = v.codes8 && im.code_bits[c] == 8;
  }
  v.width = im.width;
  v.b = im.border;
  v.w = im.width - 2 * v.b;
  v.h = im.height - 2 * v.b;
  v.border = texture_border_texel(*r.obj, im.base_format);
  v.gather = size_t(im.width) * size_t(im.height) * 4 < (size_t(1) << 31) && wrap8_supported(r.wrap_s, v.w) &&
             wrap8_supported(r.wrap_t, v.h);
  return v;
}

// What textured_span8 samples with: the levels it reads (the base level
// without a level of detail, base..q with one) and whether it samples them
// itself (else lane by lane through sample_level or sample_texture).
struct Tex8 {
  Img8 lv[kMaxTextureLevels];
  bool vector;  // every level's gather
  float bias;   // texture_lod's clamped bias
};

void setup_tex8(const GeneralTri& g, const TexRead& r, Tex8* x) {
  const TextureParams& p = r.obj->params;
  // the levels sample_mip8 reads: base..q with a mipmap filter, else the base
  // level alone (levels above it need not exist then)
  const bool mipmap = p.min_filter != GL_NEAREST && p.min_filter != GL_LINEAR;
  const int top = r.lod && mipmap ? std::min(r.obj->max_level_used, kMaxTextureLevels - 1) : r.level;
  x->vector = true;
  for (int l = r.level; l <= top; ++l) {
    x->lv[l] = img8(r, l);
    x->vector = x->vector && x->lv[l].gather;
  }
  // lambda and the levels as integers (a lambda far beyond the levels is
  // lane by lane)
  if (r.lod && !(std::fabs(p.min_lod) <= 1e6f && std::fabs(p.max_lod) <= 1e6f)) x->vector = false;
  x->bias = std::clamp(p.lod_bias + g.env[r.unit].lod_bias, -kMaxTextureLodBias, kMaxTextureLodBias);
}

// clamp01 (NaN kept)
SGL_AVX512 __attribute__((always_inline)) inline __m256 clamp01x8(__m256 v) {
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  v = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, one, _CMP_GT_OQ), one);
  return _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, zero, _CMP_LT_OQ), zero);
}

// kUnorm8ToFloat of the codes x (0..255, as floats): x / 255.0f, correctly
// rounded, from the product with 1 / 255.0f and one Newton step of fused
// multiply-adds (the same float as the division for each of the 256 codes:
// tests/pipeline TexelStorage.CodeTablesAreTheStoredFloats).
SGL_AVX512 __attribute__((always_inline)) inline __m256 unorm8_to_float8(__m256 x) {
  const __m256 r = _mm256_set1_ps(1.0f / 255.0f);
  const __m256 q0 = _mm256_mul_ps(x, r);
  const __m256 e = _mm256_mask_fnmadd_ps(q0, 0xFF, _mm256_set1_ps(255.0f), x);  // x - q0 * 255
  return _mm256_mask_fmadd_ps(e, 0xFF, r, q0);                                  // q0 + e * r
}

// code_value of the codes (0 .. 2^bits - 1) of eight lanes: the 8-bit
// ones converted, the narrower ones looked up in their 64-entry table
// (permutes of its four 16-float quarters).
SGL_AVX512 __attribute__((always_inline)) inline __m256 code_floats8(__m256i code, int bits, const float* table) {
  if (bits == 8) return unorm8_to_float8(_mm256_cvtepi32_ps(code));
  const __m512i idx = _mm512_castsi256_si512(code);  // the upper lanes' results are not read
  __m512 v = _mm512_permutex2var_ps(_mm512_loadu_ps(table), idx, _mm512_loadu_ps(table + 16));
  if (bits > 5) {  // codes 32..63
    const __m512 hi = _mm512_permutex2var_ps(_mm512_loadu_ps(table + 32), idx, _mm512_loadu_ps(table + 48));
    v = _mm512_mask_mov_ps(v, _mm512_test_epi32_mask(idx, _mm512_set1_epi32(32)), hi);
  }
  return _mm512_castps512_ps256(v);
}

// The lanes' texels at (i, j) of the image (relative to the interior), the
// border texel where they lie outside it; only the lanes of m are read, and
// without check (every lane inside) the other lanes' values are unspecified.
SGL_AVX512 __attribute__((always_inline)) inline void gather8(const Img8& im, __mmask8 m, __m256i i, __m256i j,
                                                              bool check, __m256 out[4]) {
  const __m256i bv = _mm256_set1_epi32(im.b);
  if (check) {  // fetch(): outside [-b, size + b) reads the border texel
    const __m256i lo = _mm256_set1_epi32(-im.b);
    m &= _mm256_cmpge_epi32_mask(i, lo) & _mm256_cmplt_epi32_mask(i, _mm256_set1_epi32(im.w + im.b)) &
         _mm256_cmpge_epi32_mask(j, lo) & _mm256_cmplt_epi32_mask(j, _mm256_set1_epi32(im.h + im.b));
  }
  const __m256i n = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_add_epi32(j, bv), _mm256_set1_epi32(im.width)),
                                     _mm256_add_epi32(i, bv));
  if (im.coded) {  // one gather of the four codes, each then its float
    const __m256i codes = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), m, n, im.texel_codes, 4);
    if (im.codes8) {  // the common case in straight-line code
#pragma GCC unroll 4
      for (int c = 0; c < 4; ++c) {
        const __m256i code = _mm256_and_si256(_mm256_srli_epi32(codes, 8 * c), _mm256_set1_epi32(0xFF));
        out[c] = unorm8_to_float8(_mm256_cvtepi32_ps(code));
      }
    } else {
#pragma GCC unroll 4
      for (int c = 0; c < 4; ++c) {
        const __m256i code = _mm256_and_si256(_mm256_srli_epi32(codes, 8 * c), _mm256_set1_epi32(0xFF));
        out[c] = code_floats8(code, im.code_bits[c], im.code_value[c]);
      }
    }
    if (check)
#pragma GCC unroll 4
      for (int c = 0; c < 4; ++c) out[c] = _mm256_mask_mov_ps(_mm256_set1_ps(im.border.v[c]), m, out[c]);
    return;
  }
  const __m256i idx = _mm256_slli_epi32(n, 2);
  for (int c = 0; c < 4; ++c)
    out[c] = _mm256_mmask_i32gather_ps(_mm256_set1_ps(im.border.v[c]), m, idx, im.texels + c, 4);
}

// sample_level(obj, 0, level, linear ? GL_LINEAR : GL_NEAREST, s, t, ...) of
// a 2D colour texture on eight lanes (the lanes of m; the others are 0)
SGL_AVX512 __attribute__((always_inline)) inline void sample_level8(const TexRead& r, const Img8& im, bool linear,
                                                                    __mmask8 m, __m256 s, __m256 t, C8* out) {
  if (!linear) {
    gather8(im, m, wrap_nearest8(r.wrap_s, s, im.w), wrap_nearest8(r.wrap_t, t, im.h), false, out->v);
    for (int c = 0; c < 4; ++c) out->v[c] = _mm256_maskz_mov_ps(m, out->v[c]);
    return;
  }
  __m256i i0, i1, j0, j1;
  __m256 a, bb;
  wrap_linear8(r.wrap_s, s, im.w, &i0, &i1, &a);
  wrap_linear8(r.wrap_t, t, im.h, &j0, &j1, &bb);
  const bool check = r.wrap_s == GL_CLAMP || r.wrap_t == GL_CLAMP;
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 na = _mm256_sub_ps(one, a), nb = _mm256_sub_ps(one, bb);
  const __m256 wg[4] = {_mm256_mul_ps(na, nb), _mm256_mul_ps(a, nb), _mm256_mul_ps(na, bb), _mm256_mul_ps(a, bb)};
  const __m256i ii[4] = {i0, i1, i0, i1}, jj[4] = {j0, j0, j1, j1};
  for (int c = 0; c < 4; ++c) out->v[c] = _mm256_setzero_ps();
  for (int n = 0; n < 4; ++n) {
    // a zero weight adds nothing (sample_level skips it)
    const __mmask8 mn = m & _mm256_cmp_ps_mask(wg[n], _mm256_setzero_ps(), _CMP_NEQ_UQ);
    if (!mn) continue;
    __m256 q[4];
    gather8(im, mn, ii[n], jj[n], check, q);
    for (int c = 0; c < 4; ++c) out->v[c] = _mm256_mask_add_ps(out->v[c], mn, out->v[c], _mm256_mul_ps(wg[n], q[c]));
  }
}

// Lanes of m, grouped by the level each reads (lv, one per lane): f(L, mask)
// once per level.
template <typename F>
SGL_AVX512 __attribute__((always_inline)) inline void per_level(__mmask8 m, __m256i lv, F&& f) {
  alignas(32) int32_t l[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(l), lv);
  while (m) {
    const int L = l[__builtin_ctz(m)];
    const __mmask8 same = m & _mm256_cmpeq_epi32_mask(lv, _mm256_set1_epi32(L));
    f(L, same);
    m &= __mmask8(~same);
  }
}

// out = out where m is clear, v where it is set
SGL_AVX512 __attribute__((always_inline)) inline void merge8(C8* out, __mmask8 m, const C8& v) {
  for (int c = 0; c < 4; ++c) out->v[c] = _mm256_mask_mov_ps(out->v[c], m, v.v[c]);
}

// texture_lod and sample_texture of a 2D colour texture on eight lanes (the
// lanes of m): d[0], d[1], d[3], d[4] are the derivatives of s and t
SGL_AVX512 __attribute__((always_inline)) inline void sample_mip8(const TexRead& r, const Tex8& x, __mmask8 m, __m256 s,
                                                                  __m256 t, const __m256 d[6], C8* out) {
  const TextureParams& p = r.obj->params;
  const int base = r.level, q = r.obj->max_level_used;
  const Img8& b0 = x.lv[base];
  // texture_lod
  const __m256 sx = _mm256_set1_ps(float(b0.w)), sy = _mm256_set1_ps(float(b0.h)), zf = _mm256_setzero_ps();
  const __m256 ux0 = _mm256_mul_ps(d[0], sx), ux1 = _mm256_mul_ps(d[1], sy);
  const __m256 uy0 = _mm256_mul_ps(d[3], sx), uy1 = _mm256_mul_ps(d[4], sy);
  const __m256 lx = _mm256_add_ps(_mm256_add_ps(zf, _mm256_mul_ps(ux0, ux0)), _mm256_mul_ps(ux1, ux1));
  const __m256 ly = _mm256_add_ps(_mm256_add_ps(zf, _mm256_mul_ps(uy0, uy0)), _mm256_mul_ps(uy1, uy1));
  const __m256 rho2 = _mm256_mask_mov_ps(lx, _mm256_cmp_ps_mask(lx, ly, _CMP_LT_OQ), ly);  // std::max
  // 3.8.9: the mag/min switch-over point c
  const float c = (p.mag_filter == GL_LINEAR &&
                   (p.min_filter == GL_NEAREST_MIPMAP_NEAREST || p.min_filter == GL_NEAREST_MIPMAP_LINEAR))
                      ? 0.5f
                      : 0.0f;
  // 0.5 log2(rho2) + bias, clamped; with rho2 <= 1 it is at most the
  // clamped bias, and where that is <= c only "lambda <= c" is read: no log2
  const bool mag_below_1 = std::clamp(x.bias, p.min_lod, p.max_lod) <= c;
  __mmask8 need_log = m & _mm256_cmp_ps_mask(rho2, zf, _CMP_GT_OQ);
  if (mag_below_1) need_log &= _mm256_cmp_ps_mask(rho2, _mm256_set1_ps(1.0f), _CMP_NLE_UQ);
  alignas(32) float rl[8], lg[8];
  _mm256_store_ps(rl, rho2);
  _mm256_store_ps(lg, zf);
  for (__mmask8 n = need_log; n; n &= __mmask8(n - 1)) {
    const int l = __builtin_ctz(n);
    lg[l] = std::log2(rl[l]);
  }
  __m256 lambda =
      _mm256_mask_mov_ps(_mm256_set1_ps(-1000.0f), need_log, _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_load_ps(lg)));
  lambda = clamp_ps8(_mm256_add_ps(lambda, _mm256_set1_ps(x.bias)), p.min_lod, p.max_lod);
  // lanes that skipped log2 get -1000 + bias, clamped: at most the clamped
  // bias, <= c as their lambda is
  // sample_texture
  lambda = _mm256_mask_mov_ps(lambda, _mm256_cmp_ps_mask(lambda, lambda, _CMP_UNORD_Q), zf);  // NaN: base level
  const __mmask8 mag = m & _mm256_cmp_ps_mask(lambda, _mm256_set1_ps(c), _CMP_LE_OQ);
  const __mmask8 mn = m & __mmask8(~mag);
  for (int k = 0; k < 4; ++k) out->v[k] = zf;
  if (mag) {
    C8 v;
    sample_level8(r, b0, p.mag_filter == GL_LINEAR, mag, s, t, &v);
    merge8(out, mag, v);
  }
  if (!mn) return;
  switch (p.min_filter) {
    case GL_NEAREST:
    case GL_LINEAR: {
      C8 v;
      sample_level8(r, b0, p.min_filter == GL_LINEAR, mn, s, t, &v);
      merge8(out, mn, v);
      break;
    }
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST: {
      // lambda <= 0.5 ? base : base + ceil(lambda + 0.5) - 1, at most q
      const __m256i up = _mm256_cvttps_epi32(
          _mm256_roundscale_ps(_mm256_add_ps(lambda, _mm256_set1_ps(0.5f)), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
      __m256i lvl = _mm256_add_epi32(_mm256_set1_epi32(base - 1), up);
      lvl = _mm256_mask_mov_epi32(lvl, _mm256_cmp_ps_mask(lambda, _mm256_set1_ps(0.5f), _CMP_LE_OQ),
                                  _mm256_set1_epi32(base));
      lvl = _mm256_min_epi32(lvl, _mm256_set1_epi32(q));
      const bool lin = p.min_filter == GL_LINEAR_MIPMAP_NEAREST;
      per_level(mn, lvl, [&](int L, __mmask8 lm) SGL_AVX512 {
        C8 v;
        sample_level8(r, x.lv[L], lin, lm, s, t, &v);
        merge8(out, lm, v);
      });
      break;
    }
    default: {  // *_MIPMAP_LINEAR
      const bool lin = p.min_filter == GL_LINEAR_MIPMAP_LINEAR;
      const __mmask8 top = mn & _mm256_cmp_ps_mask(_mm256_add_ps(_mm256_set1_ps(float(base)), lambda),
                                                   _mm256_set1_ps(float(q)), _CMP_GE_OQ);
      if (top) {
        C8 v;
        sample_level8(r, x.lv[q], lin, top, s, t, &v);
        merge8(out, top, v);
      }
      const __mmask8 two = mn & __mmask8(~top);
      if (!two) break;
      const __m256 fl = _mm256_roundscale_ps(lambda, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
      const __m256 frac = _mm256_sub_ps(lambda, fl), nfrac = _mm256_sub_ps(_mm256_set1_ps(1.0f), frac);
      const __m256i d1 = _mm256_add_epi32(_mm256_set1_epi32(base), _mm256_cvttps_epi32(fl));
      per_level(two, d1, [&](int L, __mmask8 lm) SGL_AVX512 {
        C8 t1, t2, v;
        sample_level8(r, x.lv[L], lin, lm, s, t, &t1);
        sample_level8(r, x.lv[L + 1], lin, lm, s, t, &t2);
        for (int k = 0; k < 4; ++k) v.v[k] = _mm256_add_ps(_mm256_mul_ps(nfrac, t1.v[k]), _mm256_mul_ps(frac, t2.v[k]));
        merge8(out, lm, v);
      });
      break;
    }
  }
}

// texture_function on eight lanes
SGL_AVX512 __attribute__((always_inline)) inline C8 texture_function8(GLenum mode, GLenum base, const C8& cf,
                                                                      const C8& ct, const Vec4& cc) {
  C8 r = cf;
  const bool has_rgb = base != GL_ALPHA;
  const bool has_alpha = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY || base == GL_RGBA;
  const __m256 one = _mm256_set1_ps(1.0f);
  switch (mode) {
    case GL_REPLACE:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r.v[k] = ct.v[k];
      if (has_alpha) r.v[3] = ct.v[3];
      break;
    case GL_MODULATE:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r.v[k] = _mm256_mul_ps(cf.v[k], ct.v[k]);
      if (has_alpha) r.v[3] = _mm256_mul_ps(cf.v[3], ct.v[3]);
      break;
    case GL_DECAL:
      if (base == GL_RGB) {
        for (int k = 0; k < 3; ++k) r.v[k] = ct.v[k];
      } else if (base == GL_RGBA) {
        const __m256 na = _mm256_sub_ps(one, ct.v[3]);
        for (int k = 0; k < 3; ++k) r.v[k] = _mm256_add_ps(_mm256_mul_ps(cf.v[k], na), _mm256_mul_ps(ct.v[k], ct.v[3]));
      }
      break;
    case GL_BLEND:
      if (has_rgb)
        for (int k = 0; k < 3; ++k)
          r.v[k] = _mm256_add_ps(_mm256_mul_ps(cf.v[k], _mm256_sub_ps(one, ct.v[k])),
                                 _mm256_mul_ps(_mm256_set1_ps(cc.v[k]), ct.v[k]));
      if (base == GL_INTENSITY)
        r.v[3] = _mm256_add_ps(_mm256_mul_ps(cf.v[3], _mm256_sub_ps(one, ct.v[3])),
                               _mm256_mul_ps(_mm256_set1_ps(cc.v[3]), ct.v[3]));
      else if (has_alpha) r.v[3] = _mm256_mul_ps(cf.v[3], ct.v[3]);
      break;
    case GL_ADD:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r.v[k] = _mm256_add_ps(cf.v[k], ct.v[k]);
      if (base == GL_INTENSITY) r.v[3] = _mm256_add_ps(cf.v[3], ct.v[3]);
      else if (has_alpha) r.v[3] = _mm256_mul_ps(cf.v[3], ct.v[3]);
      break;
    default: break;
  }
  for (int k = 0; k < 4; ++k) r.v[k] = clamp01x8(r.v[k]);
  return r;
}

// texture_combine on eight lanes (unit_tex[n] and ok[n]: unit n's texture)
SGL_AVX512 __attribute__((always_inline)) inline C8 combine_source8(GLenum src, const C8& tex, const C8& previous,
                                                                    const C8& primary, const Vec4& constant,
                                                                    const C8* unit_tex, const bool* ok) {
  switch (src) {
    case GL_TEXTURE: return tex;
    case GL_PRIMARY_COLOR: return primary;
    case GL_PREVIOUS: return previous;
    default: {
      const int n = int(src) - int(GL_TEXTURE0);
      if (src != GL_CONSTANT && n >= 0 && n < kMaxTextureUnits && ok[n]) return unit_tex[n];
      const Vec4 v = src == GL_CONSTANT ? constant : vec4(1, 1, 1, 1);  // a disabled unit: undefined
      C8 r;
      for (int k = 0; k < 4; ++k) r.v[k] = _mm256_set1_ps(v.v[k]);
      return r;
    }
  }
}

SGL_AVX512 __attribute__((always_inline)) inline __m256 combine_fn8(GLenum fn, __m256 a0, __m256 a1, __m256 a2) {
  switch (fn) {
    case GL_REPLACE: return a0;
    case GL_MODULATE: return _mm256_mul_ps(a0, a1);
    case GL_ADD: return _mm256_add_ps(a0, a1);
    case GL_ADD_SIGNED: return _mm256_sub_ps(_mm256_add_ps(a0, a1), _mm256_set1_ps(0.5f));
    case GL_INTERPOLATE:
      return _mm256_add_ps(_mm256_mul_ps(a0, a2), _mm256_mul_ps(a1, _mm256_sub_ps(_mm256_set1_ps(1.0f), a2)));
    case GL_SUBTRACT: return _mm256_sub_ps(a0, a1);
    default: return a0;
  }
}

inline int combine_args8(GLenum fn) { return fn == GL_REPLACE ? 1 : (fn == GL_INTERPOLATE ? 3 : 2); }

SGL_AVX512 __attribute__((always_inline)) inline C8 texture_combine8(const TexEnvState& env, const C8& tex,
                                                                     const C8& previous, const C8& primary,
                                                                     const C8* unit_tex, const bool* ok) {
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  __m256 arg_rgb[3][3], arg_a[3];
  for (int i = 0; i < 3; ++i) {
    arg_a[i] = zero;
    for (int k = 0; k < 3; ++k) arg_rgb[i][k] = zero;
  }
  const bool dot3_rgba = env.combine_rgb == GL_DOT3_RGBA;
  const int nrgb = combine_args8(env.combine_rgb), na = dot3_rgba ? 0 : combine_args8(env.combine_alpha);
  for (int i = 0; i < nrgb; ++i) {
    const C8 src = combine_source8(env.source_rgb[i], tex, previous, primary, env.color, unit_tex, ok);
    for (int k = 0; k < 3; ++k) {
      switch (env.operand_rgb[i]) {  // operand_rgb
        case GL_ONE_MINUS_SRC_COLOR: arg_rgb[i][k] = _mm256_sub_ps(one, src.v[k]); break;
        case GL_SRC_ALPHA: arg_rgb[i][k] = src.v[3]; break;
        case GL_ONE_MINUS_SRC_ALPHA: arg_rgb[i][k] = _mm256_sub_ps(one, src.v[3]); break;
        default: arg_rgb[i][k] = src.v[k]; break;
      }
    }
  }
  for (int i = 0; i < na; ++i) {
    const C8 src = combine_source8(env.source_alpha[i], tex, previous, primary, env.color, unit_tex, ok);
    arg_a[i] = env.operand_alpha[i] == GL_ONE_MINUS_SRC_ALPHA ? _mm256_sub_ps(one, src.v[3]) : src.v[3];
  }
  C8 r;
  if (env.combine_rgb == GL_DOT3_RGB || dot3_rgba) {
    const __m256 h = _mm256_set1_ps(0.5f);
    __m256 d = zero;
    for (int k = 0; k < 3; ++k)
      d = _mm256_add_ps(d, _mm256_mul_ps(_mm256_sub_ps(arg_rgb[0][k], h), _mm256_sub_ps(arg_rgb[1][k], h)));
    d = _mm256_mul_ps(d, _mm256_set1_ps(4.0f));
    for (int k = 0; k < 4; ++k) r.v[k] = d;
  } else {
    for (int k = 0; k < 3; ++k) r.v[k] = combine_fn8(env.combine_rgb, arg_rgb[0][k], arg_rgb[1][k], arg_rgb[2][k]);
    r.v[3] = zero;
  }
  for (int k = 0; k < 3; ++k) r.v[k] = clamp01x8(_mm256_mul_ps(r.v[k], _mm256_set1_ps(env.rgb_scale)));
  if (dot3_rgba)
    r.v[3] = clamp01x8(_mm256_mul_ps(r.v[3], _mm256_set1_ps(env.alpha_scale)));  // alpha from the dot product
  else
    r.v[3] = clamp01x8(
        _mm256_mul_ps(combine_fn8(env.combine_alpha, arg_a[0], arg_a[1], arg_a[2]), _mm256_set1_ps(env.alpha_scale)));
  return r;
}

// The covered pixels [xa, xb) of row y, eight at a time; false (nothing
// touched) when the edge values would not stay exact in double.
SGL_AVX512 bool textured_span8(const GeneralTri& g, const TexTri& t, const Tex8* x8, int y, int xa, int xb, int64_t e0,
                               int64_t e1, int64_t e2, uint8_t* srow, uint32_t* drow, uint8_t* crow) {
  const TriangleSetup& s = *g.s;
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  if (!edges_exact(e0, e1, e2, st0, st1, st2, xb - xa + 8)) return false;
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  const ColorBufferState& cb = g.cb;
  const __m512d half = _mm512_set1_pd(0.5), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m256 onef = _mm256_set1_ps(1.0f), zerof = _mm256_setzero_ps();
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), xbv = _mm256_set1_epi32(xb);
  const __m512d lanes_d = _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7);
  __m512d ev0 = _mm512_add_pd(_mm512_set1_pd(double(e0)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st0))));
  __m512d ev1 = _mm512_add_pd(_mm512_set1_pd(double(e1)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st1))));
  __m512d ev2 = _mm512_add_pd(_mm512_set1_pd(double(e2)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st2))));
  const __m512d inc0 = _mm512_set1_pd(double(8 * st0)), inc1 = _mm512_set1_pd(double(8 * st1)),
                inc2 = _mm512_set1_pd(double(8 * st2));
  const double py = y + 0.5;
  const Bary8 bary = {_mm512_set1_pd(s.l1a),     _mm512_set1_pd(s.l1x), _mm512_set1_pd(s.l1y * py),
                      _mm512_set1_pd(s.l2a),     _mm512_set1_pd(s.l2x), _mm512_set1_pd(s.l2y * py),
                      _mm512_set1_pd(t.inv_area)};
  const __m512d qa = _mm512_set1_pd(A.q), qb = _mm512_set1_pd(B.q), qc = _mm512_set1_pd(C.q);
  const __m512d dmax = _mm512_set1_pd(double(kDepthMax));
  const __m256i dmaxi = _mm256_set1_epi32(int(kDepthMax));
  const bool depth_on = t.depth_on, depth_write = t.depth_write, alpha_first = t.alpha_first;
  const bool stencil_on = t.stencil_on, fog = g.fs.fog;
  const bool blend_over = blend_is_over(cb);
  const bool dst_alpha = g.fs.buffers[0]->alpha;  // blend_pixel's destination alpha
  const GLenum depth_func = t.depth_func;
  const StencilFace& sf = *t.sf;
  const __m256 alpha_ref = _mm256_set1_ps(cb.alpha_ref);
  const __m256 f255 = _mm256_set1_ps(255.0f), fhalf = _mm256_set1_ps(0.5f);
  const __m256i byte = _mm256_set1_epi32(0xFF);
  for (int x = xa; x < xb; x += 8) {
    const __m256i xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
    __mmask8 pass = _mm256_cmplt_epi32_mask(xi, xbv);
    const __m512d e0v = ev0, e1v = ev1, e2v = ev2;
    ev0 = _mm512_add_pd(ev0, inc0);
    ev1 = _mm512_add_pd(ev1, inc1);
    ev2 = _mm512_add_pd(ev2, inc2);
    const __m512d px = _mm512_add_pd(_mm512_cvtepi32_pd(xi), half);
    __m512d l0, l1, l2;
    barycentrics8(bary, s.z_plane, px, e0v, e1v, e2v, &l0, &l1, &l2);
    C8 c;
    // textured_row's shade() for the lanes of pass
    auto shade = [&]() SGL_AVX512 {
      const __m512d w0 = _mm512_mul_pd(l0, qa), w1 = _mm512_mul_pd(l1, qb), w2 = _mm512_mul_pd(l2, qc);
      const __m512d S = _mm512_add_pd(_mm512_add_pd(w0, w1), w2);
      const __m512d inv = _mm512_div_pd(one, S);
      C8 primary;
      if (!s.flat) {
        const __m256 p1 = _mm512_cvtpd_ps(_mm512_mul_pd(w1, inv)), p2 = _mm512_cvtpd_ps(_mm512_mul_pd(w2, inv));
        for (int k = 0; k < 4; ++k)
          primary.v[k] =
              _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(A.color[k]), _mm256_mul_ps(p1, _mm256_set1_ps(t.dB[k]))),
                            _mm256_mul_ps(p2, _mm256_set1_ps(t.dC[k])));
      } else {
        for (int k = 0; k < 4; ++k) primary.v[k] = _mm256_set1_ps(s.flat_color[k]);
      }
      // W = 0 + w0 + w1 + w2 is S but for the sign of a zero sum: 1 / W where
      // W != 0 is 1 / S, and 0 where it is zero
      const __m512d invW = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(S, zero, _CMP_NEQ_UQ), inv);
      const __m512d q1 = _mm512_mul_pd(w1, invW), q2 = _mm512_mul_pd(w2, invW);
      // apply_texturing: every unit samples, then the environments in unit order
      C8 unit_tex[kMaxTextureUnits];
      bool ok[kMaxTextureUnits] = {};
      for (int n = 0; n < t.nunits; ++n) {
        const TexRead& r = t.tr[n];
        const Tex8& xr = x8[n];
        auto coord = [&](int k) SGL_AVX512 {
          return _mm512_cvtpd_ps(
              _mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(r.ta[k]), _mm512_mul_pd(q1, _mm512_set1_pd(r.tb[k]))),
                            _mm512_mul_pd(q2, _mm512_set1_pd(r.tc[k]))));
        };
        const __m256 tc0 = coord(0), tc1 = coord(1), tc3 = coord(3);
        const __m256 q = _mm256_mask_mov_ps(onef, _mm256_cmp_ps_mask(tc3, zerof, _CMP_NEQ_UQ), tc3);
        // s / q and t / q; where q is 1 in every lane (glTexCoord2's) the
        // quotients are s and t, NaN and -0 included
        const bool q_is_1 = _mm256_cmp_ps_mask(q, onef, _CMP_NEQ_UQ) == 0;
        const __m256 sv = q_is_1 ? tc0 : _mm256_div_ps(tc0, q), tv = q_is_1 ? tc1 : _mm256_div_ps(tc1, q);
        C8& tex = unit_tex[r.unit];
        ok[r.unit] = true;
        if (!r.lod && xr.vector) {
          sample_level8(r, xr.lv[r.level], r.linear, pass, sv, tv, &tex);
        } else if (!r.lod) {  // sample_2d lane by lane
          alignas(32) float sl[8], tl[8], out[4][8];
          _mm256_store_ps(sl, sv);
          _mm256_store_ps(tl, tv);
          for (int l = 0; l < 8; ++l) {
            if (!(pass >> l & 1)) continue;
            const Vec4 v = sample_2d(r, sl[l], tl[l]);
            for (int k = 0; k < 4; ++k) out[k][l] = v[k];
          }
          for (int k = 0; k < 4; ++k) tex.v[k] = _mm256_maskz_load_ps(pass, out[k]);
        } else {  // the derivatives of s/q and t/q
          __m512d N[4];
          for (int k : {0, 1, 3}) {
            N[k] = _mm512_add_pd(zero, _mm512_mul_pd(w0, _mm512_set1_pd(double(A.texcoord[r.unit][k]))));
            N[k] = _mm512_add_pd(N[k], _mm512_mul_pd(w1, _mm512_set1_pd(double(B.texcoord[r.unit][k]))));
            N[k] = _mm512_add_pd(N[k], _mm512_mul_pd(w2, _mm512_set1_pd(double(C.texcoord[r.unit][k]))));
          }
          const __m512d nq = N[3];
          const __mmask8 has_q = _mm512_cmp_pd_mask(nq, zero, _CMP_NEQ_UQ);
          const __m512d inv2 = _mm512_div_pd(one, _mm512_mul_pd(nq, nq));
          __m256 dv[6];
          dv[2] = dv[5] = zerof;
          for (int k = 0; k < 2; ++k) {
            const __m512d dx = _mm512_mul_pd(
                _mm512_sub_pd(_mm512_mul_pd(_mm512_set1_pd(r.nx[k]), nq), _mm512_mul_pd(N[k], _mm512_set1_pd(r.nx[3]))),
                inv2);
            const __m512d dy = _mm512_mul_pd(
                _mm512_sub_pd(_mm512_mul_pd(_mm512_set1_pd(r.ny[k]), nq), _mm512_mul_pd(N[k], _mm512_set1_pd(r.ny[3]))),
                inv2);
            dv[k] = _mm256_maskz_mov_ps(has_q, _mm512_cvtpd_ps(dx));
            dv[3 + k] = _mm256_maskz_mov_ps(has_q, _mm512_cvtpd_ps(dy));
          }
          if (xr.vector) {
            sample_mip8(r, xr, pass, sv, tv, dv, &tex);
          } else {  // texture_lod and sample_texture lane by lane
            alignas(32) float d[6][8], sl[8], tl[8], out[4][8];
            for (int k = 0; k < 6; ++k) _mm256_store_ps(d[k], dv[k]);
            _mm256_store_ps(sl, sv);
            _mm256_store_ps(tl, tv);
            for (int l = 0; l < 8; ++l) {
              if (!(pass >> l & 1)) continue;
              const float dl[6] = {d[0][l], d[1][l], d[2][l], d[3][l], d[4][l], d[5][l]};
              const float lambda = texture_lod(*r.obj, kTex2D, dl, g.env[r.unit].lod_bias);
              const Vec4 v = sample_texture(*r.obj, kTex2D, sl[l], tl[l], 0.0f, lambda);
              for (int k = 0; k < 4; ++k) out[k][l] = v[k];
            }
            for (int k = 0; k < 4; ++k) tex.v[k] = _mm256_maskz_load_ps(pass, out[k]);
          }
        }
      }
      c = primary;
      for (int n = 0; n < t.nunits; ++n) {
        const int u = t.tr[n].unit;
        const TexEnvState& env = g.env[u];
        if (env.mode == GL_COMBINE) c = texture_combine8(env, unit_tex[u], c, primary, unit_tex, ok);
        else c = texture_function8(env.mode, t.tr[n].base, c, unit_tex[u], env.color);
      }
      if (fog) {  // apply_fog lane by lane, at the fog coordinate
        const __m256 fc =
            _mm512_cvtpd_ps(_mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(t.f0), _mm512_mul_pd(q1, _mm512_set1_pd(t.fb))),
                                          _mm512_mul_pd(q2, _mm512_set1_pd(t.fc))));
        alignas(32) float fl[8], cl[4][8];
        _mm256_store_ps(fl, fc);
        for (int k = 0; k < 4; ++k) _mm256_store_ps(cl[k], c.v[k]);
        for (int l = 0; l < 8; ++l) {
          if (!(pass >> l & 1)) continue;
          const Vec4 v = apply_fog(g.fog, fl[l], vec4(cl[0][l], cl[1][l], cl[2][l], cl[3][l]));
          for (int k = 0; k < 4; ++k) cl[k][l] = v[k];
        }
        for (int k = 0; k < 4; ++k) c.v[k] = clamp01x8(_mm256_load_ps(cl[k]));
      }
      // (without fog, textured_row's clamp01 after the environments changes
      // nothing: they clamp)
    };
    if (alpha_first) {
      shade();
      pass &= alpha_mask8(cb.alpha_func, c.v[3], alpha_ref);
      if (!pass) continue;
    }
    __m256i zi = _mm256_setzero_si256();
    if (depth_on) {
      const __m512d z =
          s.z_plane
              ? _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(s.z0),
                                                          _mm512_mul_pd(_mm512_set1_pd(s.dzdx),
                                                                        _mm512_sub_pd(px, _mm512_set1_pd(s.x0)))),
                                            _mm512_set1_pd(s.dzdy * (py - s.y0))),
                              _mm512_set1_pd(s.z_offset))
              : _mm512_add_pd(
                    _mm512_add_pd(_mm512_add_pd(_mm512_set1_pd(A.z), _mm512_mul_pd(l1, _mm512_set1_pd(B.z - A.z))),
                                  _mm512_mul_pd(l2, _mm512_set1_pd(C.z - A.z))),
                    _mm512_set1_pd(s.z_offset));
      // depth_to_u24: <= 0 -> 0, >= 1 -> max, NaN -> 0, else z * max + 0.5 truncated
      zi = _mm512_cvttpd_epi32(_mm512_add_pd(_mm512_mul_pd(z, dmax), half));
      zi = _mm256_maskz_mov_epi32(_mm512_cmp_pd_mask(z, zero, _CMP_GT_OQ), zi);
      zi = _mm256_mask_mov_epi32(zi, _mm512_cmp_pd_mask(z, one, _CMP_GE_OQ), dmaxi);
    }
    if (stencil_on) {  // the stencil, then the depth test, lane by lane in x order (textured_row's)
      alignas(32) uint32_t zl[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(zl), zi);
      __mmask8 kept = 0;
      for (int k = 0; k < 8; ++k) {
        if (!(pass >> k & 1)) continue;
        uint8_t* sp = srow + x + k;
        if (!compare_func(sf.func, t.sref & t.smask, *sp & t.smask)) {
          stencil_write(sp, sf.fail, t.sref, sf.write_mask);
          continue;
        }
        if (depth_on) {
          if (!compare_func(depth_func, zl[k], drow[x + k])) {
            stencil_write(sp, sf.zfail, t.sref, sf.write_mask);
            continue;
          }
          if (depth_write) drow[x + k] = zl[k];
        }
        stencil_write(sp, sf.zpass, t.sref, sf.write_mask);
        kept = __mmask8(kept | (1u << k));
      }
      pass = kept;
    } else if (depth_on) {
      const __m256i d = _mm256_maskz_loadu_epi32(pass, drow + x);
      switch (depth_func) {  // compare_func on unsigned values
        case GL_NEVER: pass = 0; break;
        case GL_LESS: pass &= _mm256_cmplt_epu32_mask(zi, d); break;
        case GL_EQUAL: pass &= _mm256_cmpeq_epu32_mask(zi, d); break;
        case GL_LEQUAL: pass &= _mm256_cmple_epu32_mask(zi, d); break;
        case GL_GREATER: pass &= _mm256_cmpgt_epu32_mask(zi, d); break;
        case GL_NOTEQUAL: pass &= _mm256_cmpneq_epu32_mask(zi, d); break;
        case GL_GEQUAL: pass &= _mm256_cmpge_epu32_mask(zi, d); break;
        default: break;
      }
      if (depth_write) _mm256_mask_storeu_epi32(drow + x, pass, zi);
    }
    if (!pass) continue;
    if (!alpha_first) shade();
    int* out = reinterpret_cast<int*>(crow + 4 * size_t(x));
    if (cb.blend && !blend_over) {  // any other blending: blend_pixel lane by lane
      alignas(32) float cl[4][8];
      for (int k = 0; k < 4; ++k) _mm256_store_ps(cl[k], c.v[k]);
      for (int l = 0; l < 8; ++l) {
        if (!(pass >> l & 1)) continue;
        const float sc[4] = {cl[0][l], cl[1][l], cl[2][l], cl[3][l]};
        uint8_t* p8 = crow + 4 * size_t(x + l);
        blend_pixel(cb, sc, p8, p8, dst_alpha);
      }
      continue;
    }
    if (cb.blend) {  // blend_pixel's operations (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD)
      const __m256i dw = _mm256_maskz_loadu_epi32(pass, out);
      const __m256 sa = c.v[3], da = _mm256_sub_ps(onef, sa);
      for (int k = 0; k < 4; ++k) {
        // the stored component d as d / 255.0f (unorm8_to_float8: the same float)
        const __m256 dk = unorm8_to_float8(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(dw, 8 * k), byte)));
        c.v[k] = clamp01x8(_mm256_add_ps(_mm256_mul_ps(c.v[k], sa), _mm256_mul_ps(dk, da)));  // float_to_u8's clamp
      }
    }
    // float_to_u8 on each channel (clamped: NaN converts to 0 as there)
    __m256i word = _mm256_setzero_si256();
    for (int k = 0; k < 4; ++k) {
      const __m256i u = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(c.v[k], f255), fhalf)), byte);
      word = _mm256_or_si256(word, _mm256_slli_epi32(u, 8 * k));
    }
    _mm256_mask_storeu_epi32(out, pass, word);
  }
  return true;
}

}  // namespace

SGL_AVX512 void textured_rows_avx512(const GeneralTri& g, int x0, int y0, int x1, int y1) {
  TexTri t;
  setup_tex_tri(g, &t);
  Tex8 x8[kMaxTextureUnits];
  for (int n = 0; n < t.nunits; ++n) setup_tex8(g, t.tr[n], &x8[n]);
  for_each_span(g, t, x0, y0, x1, y1,
                [&](int y, int xa, int xb, int64_t e0, int64_t e1, int64_t e2, uint8_t* srow, uint32_t* drow,
                    uint8_t* crow) SGL_AVX512 {
                  if (textured_span8(g, t, x8, y, xa, xb, e0, e1, e2, srow, drow, crow)) return;
                  textured_row(g, t, y, xa, xb, e0, e1, e2, srow, drow, crow);
                });
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace sgl
#endif
