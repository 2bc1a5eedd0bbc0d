// What the AVX-512 span loops share (triangle_fast_avx512.cpp's untextured spans,
// triangle_textured_avx512.cpp's textured ones): the target attribute and the alpha
// test on eight lanes. Include only on x86-64.
#pragma once
#include <GL/gl.h>
#include <immintrin.h>

#define SGL_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2")))

namespace sgl {

// Whether the CPU has AVX-512 (F, DQ, BW, VL) and SOFTGL_SIMD allows it.
bool cpu_has_avx512();

// alpha_test_passes on eight lanes: the lanes whose alpha passes func
// against ref (the same comparisons in alpha_test_units: NaN passes only
// GL_NOTEQUAL and GL_ALWAYS).
SGL_AVX512 inline __mmask8 alpha_mask8(GLenum func, __m256 a, __m256 ref) {
  const __m256 scale = _mm256_set1_ps(255.0f);
  a = _mm256_round_ps(_mm256_mul_ps(a, scale), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  ref = _mm256_round_ps(_mm256_mul_ps(ref, scale), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  switch (func) {
    case GL_NEVER: return 0;
    case GL_LESS: return _mm256_cmp_ps_mask(a, ref, _CMP_LT_OQ);
    case GL_EQUAL: return _mm256_cmp_ps_mask(a, ref, _CMP_EQ_OQ);
    case GL_LEQUAL: return _mm256_cmp_ps_mask(a, ref, _CMP_LE_OQ);
    case GL_GREATER: return _mm256_cmp_ps_mask(a, ref, _CMP_GT_OQ);
    case GL_NOTEQUAL: return _mm256_cmp_ps_mask(a, ref, _CMP_NEQ_UQ);
    case GL_GEQUAL: return _mm256_cmp_ps_mask(a, ref, _CMP_GE_OQ);
    default: return 0xFF;
  }
}

// barycentrics() on eight lanes: with the z plane, l1 = l1a + l1x * px +
// (l1y * py) at the pixel centres px (l1y_py: the row's term) and l2 alike,
// l0 = 1 - l1 - l2; else the edge values e0..e2 times 1 / area (ia).
struct Bary8 {
  __m512d l1a, l1x, l1y_py, l2a, l2x, l2y_py, ia;
};
SGL_AVX512 __attribute__((always_inline)) inline void barycentrics8(const Bary8& b, bool z_plane, __m512d px,
                                                                    __m512d e0, __m512d e1, __m512d e2, __m512d* l0,
                                                                    __m512d* l1, __m512d* l2) {
  if (z_plane) {
    *l1 = _mm512_add_pd(_mm512_add_pd(b.l1a, _mm512_mul_pd(b.l1x, px)), b.l1y_py);
    *l2 = _mm512_add_pd(_mm512_add_pd(b.l2a, _mm512_mul_pd(b.l2x, px)), b.l2y_py);
    *l0 = _mm512_sub_pd(_mm512_sub_pd(_mm512_set1_pd(1.0), *l1), *l2);
  } else {
    *l0 = _mm512_mul_pd(e0, b.ia);
    *l1 = _mm512_mul_pd(e1, b.ia);
    *l2 = _mm512_mul_pd(e2, b.ia);
  }
}

}  // namespace sgl
