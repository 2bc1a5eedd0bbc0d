// What the AVX-512 span loops share (raster_triangle.cpp's untextured spans,
// raster_textured.cpp's textured ones): the target attribute and the alpha
// test on eight lanes. Include only on x86-64.
#pragma once
#include <GL/gl.h>
#include <immintrin.h>

#define SGL_AVX512 __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2")))

namespace sgl {

// Whether the CPU has AVX-512 (F, DQ, BW, VL) and SOFTGL_SIMD allows it.
bool cpu_has_avx512();

// alpha_test_passes on eight lanes: the lanes whose alpha passes func
// against ref (the same comparisons: NaN passes only GL_NOTEQUAL and
// GL_ALWAYS).
SGL_AVX512 inline __mmask8 alpha_mask8(GLenum func, __m256 a, __m256 ref) {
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

}  // namespace sgl
