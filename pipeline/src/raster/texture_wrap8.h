// The wrap modes of 2D sampling on eight lanes (AVX-512), for the
// eight-lane textured rows (triangle_textured_avx512.cpp): wrap_nearest and
// wrap_linear of texture_sample.h for GL_REPEAT (power-of-two sizes),
// GL_CLAMP and GL_CLAMP_TO_EDGE, the same operations lane by lane (the
// coordinates in double, floor_i64's NaN and clamps). Where every lane's
// floor fits in 32 bits the indices are computed in 32-bit lanes, the same
// values (tests/pipeline TextureWrap8.*). Include only on x86-64.
#pragma once
#include <cstdint>

#include "raster/simd512.h"

namespace sgl {

// floor_i64 on eight lanes
SGL_AVX512 __attribute__((always_inline)) inline __m512i floor_i64x8(__m512d v) {
  v = _mm512_mask_mov_pd(v, _mm512_cmp_pd_mask(v, v, _CMP_UNORD_Q), _mm512_setzero_pd());
  v = _mm512_roundscale_pd(v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  constexpr double kMax = 4611686018427387904.0;  // 2^62
  v = _mm512_min_pd(_mm512_max_pd(v, _mm512_set1_pd(-kMax)), _mm512_set1_pd(kMax));
  return _mm512_cvttpd_epi64(v);
}

SGL_AVX512 __attribute__((always_inline)) inline __m512i clamp_i64x8(__m512i v, int64_t lo, int64_t hi) {
  return _mm512_min_epi64(_mm512_max_epi64(v, _mm512_set1_epi64(lo)), _mm512_set1_epi64(hi));
}

// floor_i64x8(v) as 32-bit integers where every lane's floor lies in
// [-2^30, 2^30] (there the same values, and one more fits too); false,
// nothing written, where one does not (NaN, infinities, huge coordinates:
// floor_i64x8 takes those)
SGL_AVX512 __attribute__((always_inline)) inline bool floor_i32x8(__m512d v, __m256i* out) {
  const __m512d f = _mm512_roundscale_pd(v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  if (_mm512_cmp_pd_mask(_mm512_abs_pd(f), _mm512_set1_pd(1073741824.0), _CMP_LE_OQ) != 0xFF) return false;
  *out = _mm512_cvttpd_epi32(f);
  return true;
}

SGL_AVX512 __attribute__((always_inline)) inline __m256i clamp_i32x8(__m256i v, int lo, int hi) {
  return _mm256_min_epi32(_mm256_max_epi32(v, _mm256_set1_epi32(lo)), _mm256_set1_epi32(hi));
}

// std::clamp(v, lo, hi) (NaN kept)
SGL_AVX512 __attribute__((always_inline)) inline __m256 clamp_ps8(__m256 v, float lo, float hi) {
  const __m256 l = _mm256_set1_ps(lo), h = _mm256_set1_ps(hi);
  return _mm256_mask_mov_ps(_mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(h, v, _CMP_LT_OQ), h),
                            _mm256_cmp_ps_mask(v, l, _CMP_LT_OQ), l);
}
SGL_AVX512 __attribute__((always_inline)) inline __m512d clamp_pd8(__m512d v, double lo, double hi) {
  const __m512d l = _mm512_set1_pd(lo), h = _mm512_set1_pd(hi);
  return _mm512_mask_mov_pd(_mm512_mask_mov_pd(v, _mm512_cmp_pd_mask(h, v, _CMP_LT_OQ), h),
                            _mm512_cmp_pd_mask(v, l, _CMP_LT_OQ), l);
}

// wrap_nearest for the wrap modes wrap8_supported takes
SGL_AVX512 __attribute__((always_inline)) inline __m256i wrap_nearest8(GLenum wrap, __m256 s, int n) {
  const __m512d v = wrap == GL_REPEAT
                        ? _mm512_mul_pd(_mm512_cvtps_pd(s), _mm512_set1_pd(double(n)))
                        : _mm512_cvtps_pd(_mm256_mul_ps(clamp_ps8(s, 0.0f, 1.0f), _mm256_set1_ps(float(n))));
  __m256i i32;
  if (floor_i32x8(v, &i32))
    return wrap == GL_REPEAT ? _mm256_and_si256(i32, _mm256_set1_epi32(n - 1)) : clamp_i32x8(i32, 0, n - 1);
  __m512i i = floor_i64x8(v);
  i = wrap == GL_REPEAT ? _mm512_and_si512(i, _mm512_set1_epi64(n - 1)) : clamp_i64x8(i, 0, n - 1);
  return _mm512_cvtepi64_epi32(i);
}

// wrap_linear for the wrap modes wrap8_supported takes
SGL_AVX512 __attribute__((always_inline)) inline void wrap_linear8(GLenum wrap, __m256 s, int n, __m256i* i0,
                                                                   __m256i* i1, __m256* alpha) {
  const __m512d sd = _mm512_cvtps_pd(s), nd = _mm512_set1_pd(double(n));
  __m512d u;
  if (wrap == GL_REPEAT) u = _mm512_mul_pd(sd, nd);
  else if (wrap == GL_CLAMP) u = _mm512_mul_pd(clamp_pd8(sd, 0.0, 1.0), nd);
  else u = _mm512_mul_pd(clamp_pd8(sd, 0.5 / n, 1.0 - 0.5 / n), nd);  // CLAMP_TO_EDGE
  const __m512d um = _mm512_sub_pd(u, _mm512_set1_pd(0.5));
  const __m512d f = _mm512_roundscale_pd(um, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  *alpha = _mm512_cvtpd_ps(_mm512_sub_pd(um, f));
  __m256i a32;
  if (floor_i32x8(f, &a32)) {
    __m256i b32 = _mm256_add_epi32(a32, _mm256_set1_epi32(1));
    if (wrap == GL_REPEAT) {
      a32 = _mm256_and_si256(a32, _mm256_set1_epi32(n - 1));
      b32 = _mm256_and_si256(b32, _mm256_set1_epi32(n - 1));
    } else if (wrap == GL_CLAMP_TO_EDGE) {
      a32 = clamp_i32x8(a32, 0, n - 1);
      b32 = clamp_i32x8(b32, 0, n - 1);
    } else {  // CLAMP: -1 and n are border texels
      a32 = clamp_i32x8(a32, -1, n);
      b32 = clamp_i32x8(b32, -1, n);
    }
    *i0 = a32;
    *i1 = b32;
    return;
  }
  __m512i a = floor_i64x8(f);
  __m512i b = _mm512_add_epi64(a, _mm512_set1_epi64(1));
  if (wrap == GL_REPEAT) {
    a = _mm512_and_si512(a, _mm512_set1_epi64(n - 1));
    b = _mm512_and_si512(b, _mm512_set1_epi64(n - 1));
  } else if (wrap == GL_CLAMP_TO_EDGE) {
    a = clamp_i64x8(a, 0, n - 1);
    b = clamp_i64x8(b, 0, n - 1);
  } else {  // CLAMP: -1 and n are border texels
    a = clamp_i64x8(a, -1, n);
    b = clamp_i64x8(b, -1, n);
  }
  *i0 = _mm512_cvtepi64_epi32(a);
  *i1 = _mm512_cvtepi64_epi32(b);
}

}  // namespace sgl
