// The fast path's span loops (triangle_fast.cpp has the whole story): the
// depth modes, the fog terms, the AVX2 helpers and span loop, fast_rows (the
// scalar and AVX2 rows) and the table that picks a loop for a triangle's
// state. Included by triangle_fast.cpp, which instantiates fast_rows, and by
// triangle_fast_avx512.cpp, whose AVX-512 rows take its helpers and fall
// back to fast_rows through pick_rows_portable (fast_rows is instantiated
// in one translation unit only: it is the costliest code of the build).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "raster/fog.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "raster/span.h"
#if defined(__x86_64__)
#include "raster/simd512.h"
#endif

namespace sgl {
namespace {

enum DepthMode { kNever, kLess, kEqual, kLequal, kGreater, kNotequal, kGequal, kAlways, kNoDepth };

template <int M>
inline bool depth_pass(uint32_t z, uint32_t d) {
  if constexpr (M == kNever) return false;
  else if constexpr (M == kLess) return z < d;
  else if constexpr (M == kEqual) return z == d;
  else if constexpr (M == kLequal) return z <= d;
  else if constexpr (M == kGreater) return z > d;
  else if constexpr (M == kNotequal) return z != d;
  else if constexpr (M == kGequal) return z >= d;
  else return true;
}

// GL_FOG in the span loops: the fog coordinate with the perspective weights
// and operations of interpolate_triangle_extras, then apply_fog on the
// unclamped colour, as process_fragment_ops does.
// The span loops' fog terms: the fog coordinate at A, B - A, C - A, and
// GL_LINEAR's (flat: end == start, f = 1); zeros without fog.
struct SpanFog {
  double f0 = 0.0, fb = 0.0, fc = 0.0;
  bool linear = false, flat = false;
  float end = 0.0f, range = 1.0f;
};
inline SpanFog span_fog(const FastTri& t, bool fog) {
  SpanFog f;
  if (!fog) return f;
  f.f0 = t.v[0].fogcoord;
  f.fb = t.v[1].fogcoord - f.f0;
  f.fc = t.v[2].fogcoord - f.f0;
  f.linear = t.fog->mode == GL_LINEAR;
  f.flat = f.linear && t.fog->end == t.fog->start;
  f.end = t.fog->end;
  f.range = t.fog->end - t.fog->start;
  return f;
}

inline Vec4 fogged(const FastTri& t, double w0, double w1, double w2, const float* c) {
  const double W = (w0 + w1) + w2;
  const double invW = W != 0.0 ? 1.0 / W : 0.0;
  const double p1 = w1 * invW, p2 = w2 * invW;
  const double f0 = t.v[0].fogcoord;
  const float coord = float(f0 + p1 * (t.v[1].fogcoord - f0) + p2 * (t.v[2].fogcoord - f0));
  return apply_fog(*t.fog, coord, vec4(c[0], c[1], c[2], c[3]));
}

#if defined(__x86_64__)

// A 4 x 64-bit compare mask as 4 x 32-bit lanes.
__attribute__((target("avx2"))) inline __m128i mask32(__m256d m) {
  return _mm256_castsi256_si128(
      _mm256_permutevar8x32_epi32(_mm256_castpd_si256(m), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

// The AVX2 helpers and span loop below are compiled for AVX2 (each function
// and lambda has the target attribute: GCC and clang alike); they run only
// when the CPU has it (cpu_has_avx2()).
// alpha_test_passes for four lanes (compare_func's predicates: NOTEQUAL is
// true for NaN, the others false), a and ref in alpha_test_units.
__attribute__((target("avx2"))) inline __m128 alpha_mask(GLenum func, __m128 a, __m128 ref) {
  const __m128 scale = _mm_set1_ps(255.0f);
  a = _mm_round_ps(_mm_mul_ps(a, scale), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  ref = _mm_round_ps(_mm_mul_ps(ref, scale), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  switch (func) {
    case GL_NEVER: return _mm_setzero_ps();
    case GL_LESS: return _mm_cmp_ps(a, ref, _CMP_LT_OQ);
    case GL_EQUAL: return _mm_cmp_ps(a, ref, _CMP_EQ_OQ);
    case GL_LEQUAL: return _mm_cmp_ps(a, ref, _CMP_LE_OQ);
    case GL_GREATER: return _mm_cmp_ps(a, ref, _CMP_GT_OQ);
    case GL_NOTEQUAL: return _mm_cmp_ps(a, ref, _CMP_NEQ_UQ);
    case GL_GEQUAL: return _mm_cmp_ps(a, ref, _CMP_GE_OQ);
    default: return _mm_castsi128_ps(_mm_set1_epi32(-1));
  }
}

// clamp01 on four lanes (NaN kept, as clamp01 keeps it)
__attribute__((target("avx2"))) inline __m128 clamp01x4(__m128 c) {
  c = _mm_blendv_ps(c, _mm_set1_ps(1.0f), _mm_cmpgt_ps(c, _mm_set1_ps(1.0f)));
  return _mm_blendv_ps(c, _mm_setzero_ps(), _mm_cmplt_ps(c, _mm_setzero_ps()));
}

// Four 32-bit words at p: whole, or only the lanes of mask m (the others 0).
template <typename T>
__attribute__((target("avx2"))) inline __m128i load4(const T* p, bool full, __m128i m) {
  return full ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(p))
              : _mm_maskload_epi32(reinterpret_cast<const int*>(p), m);
}
// Stores the lanes of v where m is set: whole, with `old` (load4's words)
// in the other lanes, or with a masked store.
template <typename T>
__attribute__((target("avx2"))) inline void store4(T* p, bool full, __m128i m, __m128i v, __m128i old) {
  if (full) _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm_blendv_epi8(old, v, m));
  else _mm_maskstore_epi32(reinterpret_cast<int*>(p), m, v);
}

// The AVX2 span loop of a fast-path triangle with the z plane: four pixels
// per step, each lane computing exactly what fast_rows' scalar loop computes
// (the same IEEE operations in the same order; edge values are exact
// integers in double): colour (smooth or flat, fog), then the alpha test,
// the stencil and depth tests (stencil per lane, in x order), blending and
// the write. Returns false when it cannot take the span (edge values too
// large to be exact in double). With `edges`, [xa, xb) is the bounding box's
// row and each lane tests the three edge functions itself (for narrow
// triangles: cheaper than row_span's divisions; the same pixels).
template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
__attribute__((target("avx2"))) bool span_avx2(const FastTri& t, int y, int xa, int xb, int64_t e0, int64_t e1,
                                               int64_t e2, uint32_t* dp, uint8_t* row, uint8_t* srow, bool edges) {
  constexpr bool kBary = SMOOTH || FOG;  // per-pixel perspective weights
  const TriangleSetup& s = *t.s;
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  if ((kBary || edges) && !edges_exact(e0, e1, e2, st0, st1, st2, xb - xa + 4)) return false;
  const FastVertex& A = t.v[0];
  const FastVertex& B = t.v[1];
  const FastVertex& C = t.v[2];
  const __m256d half = _mm256_set1_pd(0.5), x0v = _mm256_set1_pd(s.x0), dzdx = _mm256_set1_pd(s.dzdx);
  const __m256d z0 = _mm256_set1_pd(s.z0), dy = _mm256_set1_pd(s.dzdy * ((y + 0.5) - s.y0));
  const __m256d zoff = _mm256_set1_pd(s.z_offset), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d dmax = _mm256_set1_pd(double(kDepthMax));
  const __m128i dmaxi = _mm_set1_epi32(int(kDepthMax)), lane = _mm_setr_epi32(0, 1, 2, 3);
  const __m128i xbv = _mm_set1_epi32(xb);
  uint32_t flat_word;
  std::memcpy(&flat_word, t.flat_out, 4);
  const __m128i flat = _mm_set1_epi32(int(flat_word));
  const __m256d ia = _mm256_set1_pd(t.inv_area), qa = _mm256_set1_pd(A.q), qb = _mm256_set1_pd(B.q),
                qc = _mm256_set1_pd(C.q);
  const __m256d lanes_d = _mm256_setr_pd(0, 1, 2, 3);
  const double py = y + 0.5;
  const __m256d l1a = _mm256_set1_pd(s.l1a), l1x = _mm256_set1_pd(s.l1x), l1y_py = _mm256_set1_pd(s.l1y * py);
  const __m256d l2a = _mm256_set1_pd(s.l2a), l2x = _mm256_set1_pd(s.l2x), l2y_py = _mm256_set1_pd(s.l2y * py);
  __m256d ev0 = _mm256_add_pd(_mm256_set1_pd(double(e0)), _mm256_mul_pd(lanes_d, _mm256_set1_pd(double(st0))));
  __m256d ev1 = _mm256_add_pd(_mm256_set1_pd(double(e1)), _mm256_mul_pd(lanes_d, _mm256_set1_pd(double(st1))));
  __m256d ev2 = _mm256_add_pd(_mm256_set1_pd(double(e2)), _mm256_mul_pd(lanes_d, _mm256_set1_pd(double(st2))));
  const __m256d inc0 = _mm256_set1_pd(double(4 * st0)), inc1 = _mm256_set1_pd(double(4 * st1)),
                inc2 = _mm256_set1_pd(double(4 * st2));
  const __m128 onef = _mm_set1_ps(1.0f), f255 = _mm_set1_ps(255.0f), fhalf = _mm_set1_ps(0.5f);
  const __m128i byte = _mm_set1_epi32(0xFF);
  const SpanFog sfog = span_fog(t, FOG);
  const __m256d fog0 = _mm256_set1_pd(sfog.f0), fog1 = _mm256_set1_pd(sfog.fb), fog2 = _mm256_set1_pd(sfog.fc);
  const bool fog_linear = sfog.linear, fog_flat = sfog.flat;
  const __m128 fog_end = _mm_set1_ps(sfog.end), fog_range = _mm_set1_ps(sfog.range);
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
  const __m128 alpha_ref = _mm_set1_ps(t.alpha_test ? t.cb->alpha_ref : 0.0f);
  const bool blend_over = BLEND && t.blend_over;
  // channels (0, 1) and (2, 3) in the low and high halves of 8-lane vectors
  __m256 a2[2], db2[2], dc2[2];
  __m256i shift2[2];
  for (int h = 0; h < 2; ++h) {
    a2[h] = _mm256_set_m128(_mm_set1_ps(t.a_color[2 * h + 1]), _mm_set1_ps(t.a_color[2 * h]));
    db2[h] = _mm256_set_m128(_mm_set1_ps(t.db[2 * h + 1]), _mm_set1_ps(t.db[2 * h]));
    dc2[h] = _mm256_set_m128(_mm_set1_ps(t.dc[2 * h + 1]), _mm_set1_ps(t.dc[2 * h]));
    shift2[h] = _mm256_set_m128i(_mm_set1_epi32(16 * h + 8), _mm_set1_epi32(16 * h));
  }
  const __m256 one8 = _mm256_set1_ps(1.0f), f255x8 = _mm256_set1_ps(255.0f), half8 = _mm256_set1_ps(0.5f);
  const __m256i byte8 = _mm256_set1_epi32(0xFF);
  const __m256d bias0 = _mm256_set1_pd(double(s.bias[0])), bias1 = _mm256_set1_pd(double(s.bias[1])),
                bias2 = _mm256_set1_pd(double(s.bias[2]));
  auto next_group = [&]() __attribute__((target("avx2"), always_inline)) {
    if (kBary || edges) {
      ev0 = _mm256_add_pd(ev0, inc0);
      ev1 = _mm256_add_pd(ev1, inc1);
      ev2 = _mm256_add_pd(ev2, inc2);
    }
  };
  for (int x = xa; x < xb; x += 4, next_group()) {
    // A group of four pixels inside [xa, xb) loads and stores whole (the
    // lanes that do not pass write back what they read: this thread owns
    // the row); the last, partial group uses masked moves (slow on some
    // CPUs, and they must not touch pixels past xb).
    const bool full = x + 4 <= xb;
    const __m128i xi = _mm_add_epi32(_mm_set1_epi32(x), lane);
    __m128i pass = _mm_cmplt_epi32(xi, xbv);  // lanes inside the span
    if (edges) {                              // e + bias >= 0 on all three edges (exact integers in double)
      const __m256d in = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(_mm256_add_pd(ev0, bias0), zero, _CMP_GE_OQ),
                                                     _mm256_cmp_pd(_mm256_add_pd(ev1, bias1), zero, _CMP_GE_OQ)),
                                       _mm256_cmp_pd(_mm256_add_pd(ev2, bias2), zero, _CMP_GE_OQ));
      pass = _mm_and_si128(pass, mask32(in));
      if (_mm_testz_si128(pass, pass)) continue;
    }
    // the colour before the tests, clamped (process_fragment_ops' c), as
    // four channel vectors
    __m128 c[4];
    // the perspective weights of the four pixels
    auto weights = [&](__m256d * w0, __m256d * w1, __m256d * w2) __attribute__((target("avx2"), always_inline)) {
      __m256d l0, l1, l2;
      if (s.z_plane) {  // barycentrics(): the same operations lane by lane
        const __m256d px = _mm256_add_pd(_mm256_cvtepi32_pd(xi), half);
        l1 = _mm256_add_pd(_mm256_add_pd(l1a, _mm256_mul_pd(l1x, px)), l1y_py);
        l2 = _mm256_add_pd(_mm256_add_pd(l2a, _mm256_mul_pd(l2x, px)), l2y_py);
        l0 = _mm256_sub_pd(_mm256_sub_pd(one, l1), l2);
      } else {
        l0 = _mm256_mul_pd(ev0, ia);
        l1 = _mm256_mul_pd(ev1, ia);
        l2 = _mm256_mul_pd(ev2, ia);
      }
      *w0 = _mm256_mul_pd(l0, qa);
      *w1 = _mm256_mul_pd(l1, qb);
      *w2 = _mm256_mul_pd(l2, qc);
    };
    auto color = [&]() __attribute__((target("avx2"), always_inline)) {
      if constexpr (kBary) {
        __m256d w0, w1, w2;
        weights(&w0, &w1, &w2);
        const __m256d W = _mm256_add_pd(_mm256_add_pd(w0, w1), w2);
        if constexpr (SMOOTH) {
          const __m256d inv = _mm256_div_pd(one, W);
          const __m128 p1 = _mm256_cvtpd_ps(_mm256_mul_pd(w1, inv)), p2 = _mm256_cvtpd_ps(_mm256_mul_pd(w2, inv));
          for (int k = 0; k < 4; ++k)
            c[k] = _mm_add_ps(_mm_add_ps(_mm_set1_ps(t.a_color[k]), _mm_mul_ps(p1, _mm_set1_ps(t.db[k]))),
                              _mm_mul_ps(p2, _mm_set1_ps(t.dc[k])));
        } else {
          for (int k = 0; k < 4; ++k) c[k] = _mm_set1_ps(s.flat_color[k]);
        }
        if constexpr (FOG) {  // fogged()
          const __m256d invW = _mm256_and_pd(_mm256_div_pd(one, W), _mm256_cmp_pd(W, zero, _CMP_NEQ_UQ));
          const __m256d p1 = _mm256_mul_pd(w1, invW), p2 = _mm256_mul_pd(w2, invW);
          const __m128 coord =
              _mm256_cvtpd_ps(_mm256_add_pd(_mm256_add_pd(fog0, _mm256_mul_pd(p1, fog1)), _mm256_mul_pd(p2, fog2)));
          const __m128 z = _mm_and_ps(coord, abs_mask);
          __m128 f;
          if (fog_flat) {
            f = onef;
          } else if (fog_linear) {
            f = clamp01x4(_mm_div_ps(_mm_sub_ps(fog_end, z), fog_range));
          } else {
            alignas(16) float zl[4], fl[4];
            _mm_store_ps(zl, z);
            for (int k = 0; k < 4; ++k)
              fl[k] = fog_factor(t.fog->mode, zl[k], t.fog->density, t.fog->start, t.fog->end);
            f = _mm_load_ps(fl);
          }
          const __m128 g = _mm_sub_ps(onef, f);
          for (int k = 0; k < 3; ++k)
            c[k] = _mm_add_ps(_mm_mul_ps(f, c[k]), _mm_mul_ps(g, _mm_set1_ps(t.fog->color[k])));
        }
        for (int k = 0; k < 4; ++k) c[k] = clamp01x4(c[k]);
      } else {
        for (int k = 0; k < 4; ++k) c[k] = _mm_set1_ps(t.flat_c[k]);
      }
    };
    bool have_color = false;
    if (t.alpha_test) {  // first (GL 1.5 4.1): it needs the colour
      color();
      have_color = true;
      pass = _mm_and_si128(pass, _mm_castps_si128(alpha_mask(t.cb->alpha_func, c[3], alpha_ref)));
    }
    __m128i zi = _mm_setzero_si128();
    if constexpr (M != kNoDepth) {
      const __m256d xd = _mm256_add_pd(_mm256_cvtepi32_pd(xi), half);
      const __m256d z =
          _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(z0, _mm256_mul_pd(dzdx, _mm256_sub_pd(xd, x0v))), dy), zoff);
      // depth_to_u24: <= 0 -> 0, >= 1 -> max, NaN -> 0, else z * max + 0.5 truncated
      zi = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(z, dmax), half));
      if (!t.z_inside) {  // else z is in (0, 1) at every pixel of the triangle
        const __m128i le0 = mask32(_mm256_cmp_pd(z, zero, _CMP_NLE_UQ));
        const __m128i ge1 = mask32(_mm256_cmp_pd(z, one, _CMP_GE_OQ));
        const __m128i ord = mask32(_mm256_cmp_pd(z, z, _CMP_ORD_Q));
        // le0 holds "not (z <= 0)" (true for NaN): keep zi there, 0 elsewhere
        zi = _mm_and_si128(zi, _mm_and_si128(le0, ord));
        zi = _mm_blendv_epi8(zi, dmaxi, ge1);
      }
    }
    if (srow) {  // stencil, then depth, lane by lane as the scalar loop
      alignas(16) uint32_t zl[4];
      alignas(16) int32_t pl[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(zl), zi);
      _mm_store_si128(reinterpret_cast<__m128i*>(pl), pass);
      const uint32_t m = t.sface.value_mask & 0xFF;
      for (int k = 0; k < 4; ++k) {
        if (!pl[k]) continue;
        uint8_t* sp = srow + x + k;
        if (!compare_func(t.sface.func, t.sref & m, *sp & m)) {
          stencil_write(sp, t.sface.fail, t.sref, t.sface.write_mask);
          pl[k] = 0;
          continue;
        }
        if constexpr (M != kNoDepth) {
          if (!depth_pass<M>(zl[k], dp[x + k])) {
            stencil_write(sp, t.sface.zfail, t.sref, t.sface.write_mask);
            pl[k] = 0;
            continue;
          }
          if constexpr (DW) dp[x + k] = zl[k];
        }
        stencil_write(sp, t.sface.zpass, t.sref, t.sface.write_mask);
      }
      pass = _mm_load_si128(reinterpret_cast<const __m128i*>(pl));
    } else if constexpr (M != kNoDepth) {
      const __m128i d = load4(dp + x, full, pass);
      __m128i ok;
      if constexpr (M == kNever) ok = _mm_setzero_si128();
      else if constexpr (M == kLess) ok = _mm_cmplt_epi32(zi, d);
      else if constexpr (M == kEqual) ok = _mm_cmpeq_epi32(zi, d);
      else if constexpr (M == kLequal) ok = _mm_xor_si128(_mm_cmpgt_epi32(zi, d), _mm_set1_epi32(-1));
      else if constexpr (M == kGreater) ok = _mm_cmpgt_epi32(zi, d);
      else if constexpr (M == kNotequal) ok = _mm_xor_si128(_mm_cmpeq_epi32(zi, d), _mm_set1_epi32(-1));
      else if constexpr (M == kGequal) ok = _mm_xor_si128(_mm_cmplt_epi32(zi, d), _mm_set1_epi32(-1));
      else ok = _mm_set1_epi32(-1);
      pass = _mm_and_si128(pass, ok);
      if constexpr (DW) store4(dp + x, full, pass, zi, d);
    }
    if (t.no_color || _mm_testz_si128(pass, pass)) continue;
    int* out = reinterpret_cast<int*>(row + 4 * size_t(x));
    if constexpr (!kBary && !BLEND) {
      store4(out, full, pass, flat, load4(out, full, pass));  // float_to_u8 of the flat colour
      continue;
    }
    if constexpr (SMOOTH && !FOG && !BLEND) {
      if (!have_color) {  // color() and the conversion below, two channels per 8-lane vector
        __m256d w0, w1, w2;
        weights(&w0, &w1, &w2);
        const __m256d inv = _mm256_div_pd(one, _mm256_add_pd(_mm256_add_pd(w0, w1), w2));
        const __m128 p1 = _mm256_cvtpd_ps(_mm256_mul_pd(w1, inv)), p2 = _mm256_cvtpd_ps(_mm256_mul_pd(w2, inv));
        const __m256 P1 = _mm256_set_m128(p1, p1), P2 = _mm256_set_m128(p2, p2);
        __m256i acc = _mm256_setzero_si256();
        for (int h = 0; h < 2; ++h) {
          __m256 v = _mm256_add_ps(_mm256_add_ps(a2[h], _mm256_mul_ps(P1, db2[h])), _mm256_mul_ps(P2, dc2[h]));
          v = _mm256_blendv_ps(v, one8, _mm256_cmp_ps(v, one8, _CMP_GT_OQ));  // clamp01x4
          v = _mm256_blendv_ps(v, _mm256_setzero_ps(), _mm256_cmp_ps(v, _mm256_setzero_ps(), _CMP_LT_OQ));
          const __m256i u =
              _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(v, f255x8), half8)), byte8);
          acc = _mm256_or_si256(acc, _mm256_sllv_epi32(u, shift2[h]));
        }
        const __m128i word = _mm_or_si128(_mm256_castsi256_si128(acc), _mm256_extracti128_si256(acc, 1));
        store4(out, full, pass, word, load4(out, full, pass));
        continue;
      }
    }
    if (!have_color) color();
    if constexpr (BLEND) {
      if (blend_over) {  // GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD: blend_pixel's operations
        const __m128i dw = load4(out, full, pass);
        const __m128 sa = c[3], da = _mm_sub_ps(onef, sa);
        for (int k = 0; k < 4; ++k) {
          const __m128 d = _mm_div_ps(_mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(dw, 8 * k), byte)), f255);
          c[k] = _mm_add_ps(_mm_mul_ps(c[k], sa), _mm_mul_ps(d, da));
        }
      } else {  // any other blending: blend_pixel lane by lane
        alignas(16) float cl[4][4];
        alignas(16) int32_t pl[4];
        for (int k = 0; k < 4; ++k) _mm_store_ps(cl[k], c[k]);
        _mm_store_si128(reinterpret_cast<__m128i*>(pl), pass);
        for (int l = 0; l < 4; ++l) {
          if (!pl[l]) continue;
          const float sc[4] = {cl[0][l], cl[1][l], cl[2][l], cl[3][l]};
          uint8_t* px = row + 4 * size_t(x + l);
          blend_pixel(*t.cb, sc, px, px, t.buf.alpha);
        }
        continue;
      }
    }
    // float_to_u8 on each channel
    __m128i word = _mm_setzero_si128();
    for (int k = 0; k < 4; ++k) {
      // float_to_u8's clamp (color() has clamped already unless blending came after)
      const __m128 ck = BLEND ? clamp01x4(c[k]) : c[k];
      const __m128i u = _mm_and_si128(_mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(ck, f255), fhalf)), byte);
      word = _mm_or_si128(word, _mm_slli_epi32(u, 8 * k));
    }
    store4(out, full, pass, word, load4(out, full, pass));
  }
  return true;
}
#endif

template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
void fast_rows(const FastTri& t, int x0, int y0, int x1, int y1) {
  const TriangleSetup& s = *t.s;
  const FastVertex& A = t.v[0];
  const FastVertex& B = t.v[1];
  const FastVertex& C = t.v[2];
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
#if defined(__x86_64__)
  const bool simd = cpu_has_avx2() && (M == kNoDepth || s.z_plane);
  const bool narrow = simd && x1 - x0 <= 16;
#endif
  for (int y = y0; y < y1; ++y) {
    const int64_t py = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
    int64_t e[3];
    for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * py + s.c[i];
    uint8_t* srow = t.stencil ? t.stencil_buf + static_cast<size_t>(y) * t.width : nullptr;
    uint32_t* dp = (M != kNoDepth) ? t.depth + static_cast<size_t>(y) * t.width : nullptr;
    uint8_t* row = t.buf.pixel(0, y);
#if defined(__x86_64__)
    // a narrow triangle: the lanes test the edges (no row_span)
    if (narrow) {
      if (span_avx2<M, DW, SMOOTH, BLEND, FOG>(t, y, x0, x1, e[0], e[1], e[2], dp, row, srow, true)) continue;
    }
#endif
    int xa, xb;
    row_span(s, e, x0, x1, &xa, &xb);
    if (xa >= xb) continue;
    const int64_t k0 = xa - x0;
    int64_t e0 = e[0] + s.a[0] * kSubpixelOne * k0, e1 = e[1] + s.a[1] * kSubpixelOne * k0,
            e2 = e[2] + s.a[2] * kSubpixelOne * k0;
    const int64_t s0 = s.a[0] * kSubpixelOne, s1 = s.a[1] * kSubpixelOne, s2 = s.a[2] * kSubpixelOne;
    const double yc = (y + 0.5) - s.y0;
#if defined(__x86_64__)
    if (simd && span_avx2<M, DW, SMOOTH, BLEND, FOG>(t, y, xa, xb, e0, e1, e2, dp, row, srow, false)) continue;
#endif
    // The colour of pixel x as process_fragment_ops has it before its tests:
    // interpolated (perspective weights), fogged, clamped.
    auto color_at = [&](int x, int64_t e0, int64_t e1, int64_t e2, float* c) {
      if constexpr (FOG || SMOOTH) {
        double l0, l1, l2;
        barycentrics(s, t.inv_area, e0, e1, e2, x, y, &l0, &l1, &l2);
        const double w0 = l0 * A.q, w1 = l1 * B.q, w2 = l2 * C.q;
        if constexpr (SMOOTH) {
          const double inv = 1.0 / (w0 + w1 + w2);
          const float p1 = float(w1 * inv), p2 = float(w2 * inv);
          for (int k = 0; k < 4; ++k) c[k] = t.a_color[k] + p1 * t.db[k] + p2 * t.dc[k];
        } else {
          for (int k = 0; k < 4; ++k) c[k] = s.flat_color[k];
        }
        if constexpr (FOG) {
          const Vec4 f = fogged(t, w0, w1, w2, c);
          for (int k = 0; k < 4; ++k) c[k] = f[k];
        }
        for (int k = 0; k < 4; ++k) c[k] = clamp01(c[k]);
      } else {
        for (int k = 0; k < 4; ++k) c[k] = t.flat_c[k];
      }
    };
    for (int x = xa; x < xb; ++x, e0 += s0, e1 += s1, e2 += s2) {
      float c[4];  // the fragment's colour, clamped (process_fragment_ops' c)
      bool have_color = false;
      if (t.alpha_test) {  // the alpha test comes first (GL 1.5 4.1): it needs the colour
        color_at(x, e0, e1, e2, c);
        have_color = true;
        if (!alpha_test_passes(*t.cb, c[3])) continue;
      }
      if (srow) {  // the stencil test comes before the depth test
        const uint32_t m = t.sface.value_mask & 0xFF;
        if (!compare_func(t.sface.func, t.sref & m, srow[x] & m)) {
          stencil_write(&srow[x], t.sface.fail, t.sref, t.sface.write_mask);
          continue;
        }
      }
      if constexpr (M != kNoDepth) {
        double z;
        if (s.z_plane) {
          z = s.z0 + s.dzdx * ((x + 0.5) - s.x0) + s.dzdy * yc + s.z_offset;
        } else {
          const double l1 = double(e1) * t.inv_area, l2 = double(e2) * t.inv_area;
          z = A.z + l1 * (B.z - A.z) + l2 * (C.z - A.z) + s.z_offset;
        }
        const uint32_t zi = depth_to_u24(z);
        if (!depth_pass<M>(zi, dp[x])) {
          if (srow) stencil_write(&srow[x], t.sface.zfail, t.sref, t.sface.write_mask);
          continue;
        }
        if constexpr (DW) dp[x] = zi;
      }
      if (srow) stencil_write(&srow[x], t.sface.zpass, t.sref, t.sface.write_mask);
      if (t.no_color) continue;
      uint8_t* px = row + x * 4;
      if constexpr (!FOG && !SMOOTH && !BLEND) {
        std::memcpy(px, t.flat_out, 4);  // float_to_u8 of the flat colour
        continue;
      }
      if (!have_color) color_at(x, e0, e1, e2, c);
      if constexpr (BLEND) {
        blend_pixel(*t.cb, c, px, px, t.buf.alpha);
      } else {
        for (int k = 0; k < 4; ++k) px[k] = float_to_u8(c[k]);
      }
    }
  }
}

using FastFn = void (*)(const FastTri&, int, int, int, int);

// The rows of each combination of state a fast-path triangle's loops are
// specialised on: Rows<M, DW, SMOOTH, BLEND, FOG>::fn.
template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
struct FastRows {
  static constexpr FastFn fn = fast_rows<M, DW, SMOOTH, BLEND, FOG>;
};

template <template <int, bool, bool, bool, bool> class Rows, int M, bool DW, bool FOG>
FastFn pick_rows4(bool smooth, bool blend) {
  if (smooth) return blend ? Rows<M, DW, true, true, FOG>::fn : Rows<M, DW, true, false, FOG>::fn;
  return blend ? Rows<M, DW, false, true, FOG>::fn : Rows<M, DW, false, false, FOG>::fn;
}

template <template <int, bool, bool, bool, bool> class Rows, int M, bool DW>
FastFn pick_rows3(bool smooth, bool blend, bool fog) {
  return fog ? pick_rows4<Rows, M, DW, true>(smooth, blend) : pick_rows4<Rows, M, DW, false>(smooth, blend);
}

template <template <int, bool, bool, bool, bool> class Rows, int M>
FastFn pick_rows2(bool dw, bool smooth, bool blend, bool fog) {
  return dw ? pick_rows3<Rows, M, true>(smooth, blend, fog) : pick_rows3<Rows, M, false>(smooth, blend, fog);
}

// The loop of a triangle: its depth mode (DepthMode), depth writes,
// smooth shading, blending and fog.
template <template <int, bool, bool, bool, bool> class Rows>
FastFn pick_rows(int mode, bool dw, bool smooth, bool blend, bool fog) {
  switch (mode) {
    case kNever: return pick_rows2<Rows, kNever>(dw, smooth, blend, fog);
    case kLess: return pick_rows2<Rows, kLess>(dw, smooth, blend, fog);
    case kEqual: return pick_rows2<Rows, kEqual>(dw, smooth, blend, fog);
    case kLequal: return pick_rows2<Rows, kLequal>(dw, smooth, blend, fog);
    case kGreater: return pick_rows2<Rows, kGreater>(dw, smooth, blend, fog);
    case kNotequal: return pick_rows2<Rows, kNotequal>(dw, smooth, blend, fog);
    case kGequal: return pick_rows2<Rows, kGequal>(dw, smooth, blend, fog);
    case kAlways: return pick_rows2<Rows, kAlways>(dw, smooth, blend, fog);
    default: return pick_rows3<Rows, kNoDepth, false>(smooth, blend, fog);
  }
}

}  // namespace

// The scalar and AVX2 rows (fast_rows) of the table, whichever the CPU
// takes (triangle_fast.cpp): the AVX-512 rows' fallback.
FastFn pick_rows_portable(int mode, bool dw, bool smooth, bool blend, bool fog);

#if defined(__x86_64__)
// The AVX-512 rows of the same table (triangle_fast_avx512.cpp).
FastFn pick_rows_avx512(int mode, bool dw, bool smooth, bool blend, bool fog);
#endif

}  // namespace sgl
