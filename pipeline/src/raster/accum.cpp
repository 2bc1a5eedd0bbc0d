// glAccum (GL 1.5 section 4.2.4). The accumulation buffer keeps signed
// 16-bit components (framebuffer.h) for the range [-1, 1], value v stored as
// round(v * 32767), the scale glClear uses for GL_ACCUM_BUFFER_BIT. Every
// operation is limited to the scissor box; GL_RETURN writes to the draw
// buffers under the colour mask only (no other fragment operation).
#include <algorithm>
#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "main/display_list.h"
#include "raster/raster_queue.h"
#if defined(__x86_64__)
#include "raster/simd512.h"
#endif
#include "raster/fragment_ops.h"
#include "raster/raster.h"

using namespace sgl;

namespace sgl {

namespace {

constexpr float kAccumScale = 32767.0f;

// round(clamp(v) * 32767), halves away from zero as std::lround, without the
// library call: the float product plus 0.5 is exact in double.
inline int16_t to_accum(float v) {
  float s = std::clamp(v, -1.0f, 1.0f) * kAccumScale;
  return s >= 0.0f ? static_cast<int16_t>(static_cast<int>(double(s) + 0.5))
                   : static_cast<int16_t>(-static_cast<int>(double(-s) + 0.5));
}

#if defined(__x86_64__)
// AVX2 rows of GL_ACCUM, GL_LOAD and GL_RETURN (no colour mask), 8
// components per step: the scalar loops' IEEE operations lane by lane
// (divisions stay divisions), so the bits are the same. Returns the number
// of components done; the scalar loop does the rest. Each source pixel is
// ORed with alpha_or (0xFF000000 for a buffer without alpha bits: alpha
// reads 1.0, framebuffer.h; else 0).
__attribute__((target("avx2"))) inline __m256i to_accum8(__m256 v) {
  const __m256 one = _mm256_set1_ps(1.0f), scale = _mm256_set1_ps(kAccumScale);
  v = _mm256_min_ps(_mm256_max_ps(v, _mm256_set1_ps(-1.0f)), one);  // clamp (v not NaN)
  const __m256 s = _mm256_mul_ps(v, scale);
  const __m256 sign = _mm256_cmp_ps(s, _mm256_setzero_ps(), _CMP_LT_OQ);
  const __m256 mag = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), s);  // |s|
  // int(double(|s|) + 0.5) in float, exactly: |s| <= 32767, so its integer
  // part t and fraction |s| - t are exact; round up when the fraction is
  // at least one half (|s| + 0.5f itself could round up to the next integer)
  const __m256i t = _mm256_cvttps_epi32(mag);
  const __m256 frac = _mm256_sub_ps(mag, _mm256_cvtepi32_ps(t));
  __m256i r = _mm256_sub_epi32(t, _mm256_castps_si256(_mm256_cmp_ps(frac, _mm256_set1_ps(0.5f), _CMP_GE_OQ)));
  const __m256i neg = _mm256_sub_epi32(_mm256_setzero_si256(), r);
  return _mm256_blendv_epi8(r, neg, _mm256_castps_si256(sign));
}

__attribute__((target("avx2"))) inline void store_i16x8(int16_t* a, __m256i v) {
  const __m128i packed = _mm_packs_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(a), packed);
}

__attribute__((target("avx2"))) int accum_row_avx2(GLenum op, float value, int16_t* a, const uint8_t* p,
                                                   uint32_t alpha_or, uint8_t* const* dst, int ndst, int n) {
  const __m256 scale = _mm256_set1_ps(kAccumScale), f255 = _mm256_set1_ps(255.0f), val = _mm256_set1_ps(value);
  const __m128i aor = _mm_set1_epi32(int(alpha_or));
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 av =
        _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a + i))));
    if (op == GL_RETURN) {
      // float_to_u8(a / 32767 * value): NaN and <= 0 give 0
      __m256 c = _mm256_mul_ps(_mm256_div_ps(av, scale), val);
      const __m256 pos = _mm256_cmp_ps(c, _mm256_setzero_ps(), _CMP_GT_OQ);
      c = _mm256_min_ps(c, _mm256_set1_ps(1.0f));
      c = _mm256_add_ps(_mm256_mul_ps(c, f255), _mm256_set1_ps(0.5f));
      __m256i u = _mm256_and_si256(_mm256_cvttps_epi32(c), _mm256_castps_si256(pos));
      const __m128i w = _mm_packs_epi32(_mm256_castsi256_si128(u), _mm256_extracti128_si256(u, 1));
      const __m128i b = _mm_packus_epi16(w, w);
      for (int k = 0; k < ndst; ++k) _mm_storel_epi64(reinterpret_cast<__m128i*>(dst[k] + i), b);
      continue;
    }
    const __m128i p8 = _mm_or_si128(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + i)), aor);
    const __m256 pv = _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(p8));
    const __m256 term = _mm256_mul_ps(val, _mm256_div_ps(pv, f255));
    const __m256 v = op == GL_ACCUM ? _mm256_add_ps(_mm256_div_ps(av, scale), term) : term;
    store_i16x8(a + i, to_accum8(v));
  }
  return i;
}

// The same rows on AVX-512, 16 components per step. The two divisions
// become multiplications in double: for every accumulation value a
// (int16) float(double(a) * (1.0 / 32767)) is a / 32767.0f, and for every
// 8-bit colour p float(double(p) * (1.0 / 255)) is p / 255.0f, both
// correctly rounded (checked for every value: tests/pipeline
// AccumDivisions.*), so the bits are those of the loops above.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
// x / d for 16 integers x as the division by d of their float values (see above)
SGL_AVX512 inline __m512 div16(__m512i x, double inv) {
  const __m512d r = _mm512_set1_pd(inv);
  const __m256 lo = _mm512_cvtpd_ps(_mm512_mul_pd(_mm512_cvtepi32_pd(_mm512_castsi512_si256(x)), r));
  const __m256 hi = _mm512_cvtpd_ps(_mm512_mul_pd(_mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(x, 1)), r));
  return _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
}

// to_accum8 on 16 lanes
SGL_AVX512 inline __m256i to_accum16(__m512 v) {
  const __m512 one = _mm512_set1_ps(1.0f), scale = _mm512_set1_ps(kAccumScale);
  v = _mm512_min_ps(_mm512_max_ps(v, _mm512_set1_ps(-1.0f)), one);  // clamp (v not NaN)
  const __m512 s = _mm512_mul_ps(v, scale);
  const __mmask16 sign = _mm512_cmp_ps_mask(s, _mm512_setzero_ps(), _CMP_LT_OQ);
  const __m512 mag = _mm512_abs_ps(s);
  const __m512i t = _mm512_cvttps_epi32(mag);
  const __m512 frac = _mm512_sub_ps(mag, _mm512_cvtepi32_ps(t));
  __m512i r =
      _mm512_mask_add_epi32(t, _mm512_cmp_ps_mask(frac, _mm512_set1_ps(0.5f), _CMP_GE_OQ), t, _mm512_set1_epi32(1));
  r = _mm512_mask_sub_epi32(r, sign, _mm512_setzero_si512(), r);
  return _mm512_cvtsepi32_epi16(r);
}

SGL_AVX512 int accum_row_avx512(GLenum op, float value, int16_t* a, const uint8_t* p, uint32_t alpha_or,
                                uint8_t* const* dst, int ndst, int n) {
  const __m512 f255 = _mm512_set1_ps(255.0f), val = _mm512_set1_ps(value);
  const __m128i aor = _mm_set1_epi32(int(alpha_or));
  const double inv_scale = 1.0 / 32767.0, inv_255 = 1.0 / 255.0;
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 av =
        div16(_mm512_cvtepi16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + i))), inv_scale);
    if (op == GL_RETURN) {
      // float_to_u8(a / 32767 * value): NaN and <= 0 give 0
      __m512 c = _mm512_mul_ps(av, val);
      const __mmask16 pos = _mm512_cmp_ps_mask(c, _mm512_setzero_ps(), _CMP_GT_OQ);
      c = _mm512_min_ps(c, _mm512_set1_ps(1.0f));
      c = _mm512_add_ps(_mm512_mul_ps(c, f255), _mm512_set1_ps(0.5f));
      const __m128i b = _mm512_cvtepi32_epi8(_mm512_maskz_mov_epi32(pos, _mm512_cvttps_epi32(c)));
      for (int k = 0; k < ndst; ++k) _mm_storeu_si128(reinterpret_cast<__m128i*>(dst[k] + i), b);
      continue;
    }
    const __m128i p8 = _mm_or_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)), aor);
    const __m512 pv = div16(_mm512_cvtepu8_epi32(p8), inv_255);
    const __m512 term = _mm512_mul_ps(val, pv);
    const __m512 v = op == GL_ACCUM ? _mm512_add_ps(av, term) : term;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(a + i), to_accum16(v));
  }
  return i;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace

void run_accum(const AccumJob& j, int x0, int y0, int x1, int y1) {
  const float value = j.value;
#if defined(__x86_64__)
  // NaN and infinite values keep the scalar loops (what a NaN converts to is theirs)
  const bool all_mask = j.mask[0] && j.mask[1] && j.mask[2] && j.mask[3];
  const bool simd = cpu_has_avx2() && std::isfinite(value) &&
                    (j.op == GL_ACCUM || j.op == GL_LOAD || (j.op == GL_RETURN && all_mask));
#endif
  const int n = (x1 - x0) * 4;  // components of a row
  // GL_ACCUM and GL_LOAD read alpha 1.0 from a buffer without alpha bits
  // (framebuffer.h): each source component is ORed with aor[component & 3]
  const uint8_t aor[4] = {0, 0, 0, uint8_t(j.src.alpha ? 0 : 255)};
  for (int y = y0; y < y1; ++y) {
    int16_t* a = &j.accum[(static_cast<size_t>(y) * j.width + x0) * 4];
    int start = 0;  // components done by the SIMD row; the scalar loops do the rest
#if defined(__x86_64__)
    if (simd) {
      uint8_t* dst[2] = {nullptr, nullptr};
      if (j.op == GL_RETURN)
        for (int bi = 0; bi < j.ndst; ++bi) dst[bi] = j.dst[bi].pixel(x0, y);
      const uint8_t* p = j.op == GL_RETURN ? nullptr : j.src.pixel(x0, y);
      const uint32_t alpha_or = j.src.alpha ? 0u : 0xFF000000u;
      start = cpu_has_avx512() ? accum_row_avx512(j.op, value, a, p, alpha_or, dst, j.ndst, n)
                               : accum_row_avx2(j.op, value, a, p, alpha_or, dst, j.ndst, n);
    }
#endif
    switch (j.op) {
      case GL_ACCUM: {
        const uint8_t* p = j.src.pixel(x0, y);
        for (int i = start; i < n; ++i) a[i] = to_accum(a[i] / kAccumScale + value * ((p[i] | aor[i & 3]) / 255.0f));
        break;
      }
      case GL_LOAD: {
        const uint8_t* p = j.src.pixel(x0, y);
        for (int i = start; i < n; ++i) a[i] = to_accum(value * ((p[i] | aor[i & 3]) / 255.0f));
        break;
      }
      case GL_ADD:
        for (int i = 0; i < n; ++i) a[i] = to_accum(a[i] / kAccumScale + value);
        break;
      case GL_MULT:
        for (int i = 0; i < n; ++i) a[i] = to_accum(a[i] / kAccumScale * value);
        break;
      default:  // GL_RETURN
        for (int bi = 0; bi < j.ndst; ++bi) {
          uint8_t* px = j.dst[bi].pixel(x0, y);
          for (int i = start; i < n; ++i)
            if (j.mask[i & 3]) px[i] = float_to_u8(a[i] / kAccumScale * value);
        }
        break;
    }
  }
}

}  // namespace sgl

using namespace sgl;

extern "C" {

void glAccum(GLenum op, GLfloat value) {
  SGL_DLIST(glAccum(op, value));
  SGL_OUTSIDE_BEGIN();
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD) SGL_ERROR(GL_INVALID_ENUM, );
  Framebuffer& fb = ctx->fb;
  if (fb.accum.empty()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!fb.back.data) return;
  int x0, y0, x1, y1;
  drawable_rect(ctx, &x0, &y0, &x1, &y1);
  if (x0 >= x1 || y0 >= y1) return;
  GLenum rb = ctx->pixel_mode.read_buffer;
  FragmentState fs = make_fragment_state(ctx, false);
  // queued like a clear, in order with the triangles (raster_queue.h)
  AccumJob& j = queue_rect_job(ctx, true, x0, y0, x1, y1)->accum;
  j.op = op;
  j.value = value;
  j.accum = fb.accum.data();
  j.width = fb.width;
  j.src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? fb.front_buffer() : fb.back;
  j.ndst = fs.nbuffers;
  for (int i = 0; i < fs.nbuffers; ++i) j.dst[i] = *fs.buffers[i];
  for (int k = 0; k < 4; ++k) j.mask[k] = ctx->color.color_mask[k];
  queue_submit(ctx);
}

}  // extern "C"
