// Triangle rasterization: fixed-point edge equations (8 subpixel bits),
// samples at pixel centres, top-left fill rule, perspective-correct
// attributes, window z interpolated linearly in screen space (a plane
// through the unsnapped vertices, evaluated in double at the pixel centre).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>

#if defined(__x86_64__)
#include <cpuid.h>
#include <immintrin.h>
#endif

#include "raster/fog.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "raster/span.h"
#if defined(__x86_64__)
#include "raster/simd512.h"
#endif
#include "texture/texture_sample.h"

namespace sgl {

// Window coordinates to 1/256 pixel, ties to even (as llvmpipe's SSE
// conversion), computed without the FPU rounding mode so that a program's
// fesetround cannot move a pixel.
static int64_t to_fixed(float v) {
  const double x = double(v) * kSubpixelOne;  // exact: a float times 2^8
  double r = std::floor(x + 0.5);
  if (r - x == 0.5 && std::fmod(r, 2.0) != 0.0) r -= 1.0;
  return static_cast<int64_t>(r);
}

void drawable_rect(const Context* ctx, int* x0, int* y0, int* x1, int* y1) {
  *x0 = 0;
  *y0 = 0;
  *x1 = ctx->fb.width;
  *y1 = ctx->fb.height;
  if (ctx->scissor.enabled) {
    *x0 = std::max(*x0, ctx->scissor.x);
    *y0 = std::max(*y0, ctx->scissor.y);
    *x1 = std::min<int64_t>(*x1, int64_t(ctx->scissor.x) + ctx->scissor.w);
    *y1 = std::min<int64_t>(*y1, int64_t(ctx->scissor.y) + ctx->scissor.h);
  }
}

double triangle_depth_slope(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
  double x1 = b.x - a.x, y1 = b.y - a.y, z1 = b.z - a.z;
  double x2 = c.x - a.x, y2 = c.y - a.y, z2 = c.z - a.z;
  double det = x1 * y2 - x2 * y1;
  if (det == 0.0) return 0.0;
  double dzdx = (z1 * y2 - z2 * y1) / det;
  double dzdy = (z2 * x1 - z1 * x2) / det;
  return std::max(std::fabs(dzdx), std::fabs(dzdy));
}

bool setup_triangle(const Context* ctx, const RasterVertex* v0, const RasterVertex* v1,
                    const RasterVertex* v2, TriangleSetup* s) {
  const RasterVertex* v[3] = {v0, v1, v2};
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = to_fixed(v[i]->x);
    Y[i] = to_fixed(v[i]->y);
  }
  int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return false;
  if (area2 < 0) {  // make counter-clockwise so that inside is E > 0
    std::swap(v[1], v[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;
    int64_t dx = X[k] - X[j], dy = Y[k] - Y[j];
    s->a[i] = -dy;
    s->b[i] = dx;
    s->c[i] = dy * X[j] - dx * Y[j];
    // Fill rule: samples exactly on an edge belong to the triangle when the
    // edge is a left edge (runs downward here) or a horizontal edge with the
    // interior above it. In GL window space (y up) this is the top-left rule
    // of a y-down raster, which is what Mesa's llvmpipe does.
    bool top_left = dy < 0 || (dy == 0 && dx > 0);
    s->bias[i] = top_left ? 0 : -1;
    s->v[i] = v[i];
  }
  s->area2 = area2;
  {
    // z plane from the float positions (GL: z linear in window x, y).
    const double ax = v[0]->x, ay = v[0]->y;
    const double x1 = v[1]->x - ax, y1 = v[1]->y - ay, z1 = v[1]->z - v[0]->z;
    const double x2 = v[2]->x - ax, y2 = v[2]->y - ay, z2 = v[2]->z - v[0]->z;
    const double det = x1 * y2 - x2 * y1;  // same sign as area2 unless a sliver
    const double snapped = double(area2) / double(int64_t(kSubpixelOne) * kSubpixelOne);
    // Use it unless snapping changed the area a lot (a subpixel sliver, whose
    // float plane could be arbitrarily steep): then the barycentrics of the
    // snapped triangle keep z within the vertices' range.
    s->z_plane = det > 0.0 && std::fabs(det - snapped) <= 0.25 * snapped;
    s->x0 = ax;
    s->y0 = ay;
    s->z0 = v[0]->z;
    s->dzdx = s->z_plane ? (z1 * y2 - z2 * y1) / det : 0.0;
    s->dzdy = s->z_plane ? (z2 * x1 - z1 * x2) / det : 0.0;
    if (s->z_plane) {  // l1 = ((px - ax) y2 - x2 (py - ay)) / det, l2 = (x1 (py - ay) - (px - ax) y1) / det
      const double inv = 1.0 / det;
      s->l1x = y2 * inv;
      s->l1y = -x2 * inv;
      s->l1a = -(ax * s->l1x + ay * s->l1y);
      s->l2x = -y1 * inv;
      s->l2y = x1 * inv;
      s->l2a = -(ax * s->l2x + ay * s->l2y);
    } else {
      s->l1a = s->l1x = s->l1y = s->l2a = s->l2x = s->l2y = 0.0;
    }
  }
  int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
  int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  // pixel i is a candidate when its centre i*256+128 lies in [min, max]
  s->minx = static_cast<int>(std::max<int64_t>(rx0, (minX - kSubpixelOne / 2 + kSubpixelOne - 1) >> kSubpixelBits));
  s->miny = static_cast<int>(std::max<int64_t>(ry0, (minY - kSubpixelOne / 2 + kSubpixelOne - 1) >> kSubpixelBits));
  s->maxx = static_cast<int>(std::min<int64_t>(rx1, ((maxX - kSubpixelOne / 2) >> kSubpixelBits) + 1));
  s->maxy = static_cast<int>(std::min<int64_t>(ry1, ((maxY - kSubpixelOne / 2) >> kSubpixelBits) + 1));
  if (ctx->polygon.smooth) {  // partly covered pixels around the edges too
    s->minx = std::max(rx0, s->minx - 1);
    s->miny = std::max(ry0, s->miny - 1);
    s->maxx = std::min(rx1, s->maxx + 1);
    s->maxy = std::min(ry1, s->maxy + 1);
  }
  return s->minx < s->maxx && s->miny < s->maxy;
}

// ---- fast path ---------------------------------------------------------------
// A triangle whose fragments need only the depth test, blending (or not) and
// an RGBA8 write to one buffer takes specialised span loops (templates over
// the depth function, depth writes, shading and blending) instead of
// process_fragment's per-fragment branching. Every value is computed with the
// same operations in the same order as the general path, so the pixels are
// identical (tests/pipeline FastPath.SameBitsAsTheGeneralPath, and the
// corpus goldens).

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
// AVX2 usable: the CPU has it (CPUID leaf 7) and the OS saves the YMM
// registers (OSXSAVE and XCR0 bits 1-2). Read with CPUID directly rather
// than __builtin_cpu_supports, whose libgcc state would be exported from
// executables that link softgl statically.
bool detect_avx2() {
  unsigned a, b, c, d;
  if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & bit_OSXSAVE) || !(c & bit_AVX)) return false;
  unsigned lo, hi;
  __asm__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  if ((lo & 6u) != 6u) return false;
  if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return false;
  return (b & bit_AVX2) != 0;
}
// AVX-512 (F, DQ, BW, VL) usable: the CPU has it and the OS saves the
// opmask and ZMM registers (XCR0 bits 5-7).
bool detect_avx512() {
  unsigned a, b, c, d;
  if (!detect_avx2() || !__get_cpuid_count(7, 0, &a, &b, &c, &d)) return false;
  const unsigned need = (1u << 16) | (1u << 17) | (1u << 30) | (1u << 31);  // F, DQ, BW, VL
  if ((b & need) != need) return false;
  unsigned lo, hi;
  __asm__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
  return (lo & 0xE6u) == 0xE6u;
}
// SOFTGL_SIMD=0 takes the scalar loops everywhere, SOFTGL_SIMD=avx2 the
// AVX2 ones (no AVX-512): the same bits (a machine without AVX-512 or AVX2
// renders what one with it does; the corpus goldens and the fast-path tests
// run so).
const char* simd_setting() {
  const char* e = std::getenv("SOFTGL_SIMD");
  return e ? e : "";
}
const bool g_avx2 = detect_avx2() && std::strcmp(simd_setting(), "0") != 0;
const bool g_avx512 = g_avx2 && detect_avx512() && std::strcmp(simd_setting(), "avx2") != 0;


// A 4 x 64-bit compare mask as 4 x 32-bit lanes.
__attribute__((target("avx2"))) inline __m128i mask32(__m256d m) {
  return _mm256_castsi256_si128(
      _mm256_permutevar8x32_epi32(_mm256_castpd_si256(m), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

// The AVX2 helpers and span loop below are compiled for AVX2 (each function
// and lambda has the target attribute: GCC and clang alike); they run only
// when the CPU has it (g_avx2).
// alpha_test_passes for four lanes (compare_func's predicates: NOTEQUAL is
// true for NaN, the others false).
__attribute__((target("avx2"))) inline __m128 alpha_mask(GLenum func, __m128 a, __m128 ref) {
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
    if (edges) {  // e + bias >= 0 on all three edges (exact integers in double)
      const __m256d in = _mm256_and_pd(
          _mm256_and_pd(_mm256_cmp_pd(_mm256_add_pd(ev0, bias0), zero, _CMP_GE_OQ),
                        _mm256_cmp_pd(_mm256_add_pd(ev1, bias1), zero, _CMP_GE_OQ)),
          _mm256_cmp_pd(_mm256_add_pd(ev2, bias2), zero, _CMP_GE_OQ));
      pass = _mm_and_si128(pass, mask32(in));
      if (_mm_testz_si128(pass, pass)) continue;
    }
    // the colour before the tests, clamped (process_fragment_ops' c), as
    // four channel vectors
    __m128 c[4];
    // the perspective weights of the four pixels
    auto weights = [&](__m256d* w0, __m256d* w1, __m256d* w2) __attribute__((target("avx2"), always_inline)) {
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
          const __m128 coord = _mm256_cvtpd_ps(
              _mm256_add_pd(_mm256_add_pd(fog0, _mm256_mul_pd(p1, fog1)), _mm256_mul_pd(p2, fog2)));
          const __m128 z = _mm_and_ps(coord, abs_mask);
          __m128 f;
          if (fog_flat) {
            f = onef;
          } else if (fog_linear) {
            f = clamp01x4(_mm_div_ps(_mm_sub_ps(fog_end, z), fog_range));
          } else {
            alignas(16) float zl[4], fl[4];
            _mm_store_ps(zl, z);
            for (int k = 0; k < 4; ++k) fl[k] = fog_factor(t.fog->mode, zl[k], t.fog->density, t.fog->start, t.fog->end);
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
          const __m256i u = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(v, f255x8), half8)), byte8);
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

// The AVX-512 span loop of the commonest fast-path triangles (no fog, no
// blending but GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA; the alpha and stencil
// tests; the z plane): span_avx2's operations lane by
// lane, eight pixels per step, with mask registers for the span's ends and
// the tests (masked loads and stores: no pixel outside the passing lanes is
// read or written).
// (GCC 12 warns about its own _mm512_undefined_* inside the conversion
// intrinsics: a known false positive.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
void fast_rows(const FastTri& t, int x0, int y0, int x1, int y1);

// fast_rows with the AVX-512 spans (BLEND: GL_SRC_ALPHA,
// GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD only): the triangle's constants once, then each
// row's covered span (or, for a triangle at most 16 pixels wide, the whole
// width with the edges tested in the lanes) eight pixels per step. A row
// whose edge values could stop being exact in double, a triangle without
// its z plane, and blending but blend_over take fast_rows (the AVX2 and
// scalar loops).
template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
SGL_AVX512 void rows_avx512(const FastTri& t, int x0, int y0, int x1, int y1) {
  constexpr bool kBary = SMOOTH || FOG;  // per-pixel perspective weights
  const TriangleSetup& s = *t.s;
  if ((M != kNoDepth && !s.z_plane) || (BLEND && !t.blend_over)) {
    fast_rows<M, DW, SMOOTH, BLEND, FOG>(t, x0, y0, x1, y1);
    return;
  }
  const FastVertex& A = t.v[0];
  const FastVertex& B = t.v[1];
  const FastVertex& C = t.v[2];
  const int64_t st0 = s.a[0] * kSubpixelOne, st1 = s.a[1] * kSubpixelOne, st2 = s.a[2] * kSubpixelOne;
  const __m512d half = _mm512_set1_pd(0.5), x0v = _mm512_set1_pd(s.x0), dzdx = _mm512_set1_pd(s.dzdx);
  const __m512d z0 = _mm512_set1_pd(s.z0);
  const __m512d zoff = _mm512_set1_pd(s.z_offset), zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d dmax = _mm512_set1_pd(double(kDepthMax));
  const __m256i dmaxi = _mm256_set1_epi32(int(kDepthMax)), lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  uint32_t flat_word;
  std::memcpy(&flat_word, t.flat_out, 4);
  const __m256i flat = _mm256_set1_epi32(int(flat_word));
  const __m512d qa = _mm512_set1_pd(A.q), qb = _mm512_set1_pd(B.q), qc = _mm512_set1_pd(C.q);
  const __m512d lanes_d = _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7);
  // the barycentrics' terms (the row's l1y_py, l2y_py set per row)
  Bary8 bary = {_mm512_set1_pd(s.l1a), _mm512_set1_pd(s.l1x), _mm512_setzero_pd(), _mm512_set1_pd(s.l2a),
                _mm512_set1_pd(s.l2x), _mm512_setzero_pd(), _mm512_set1_pd(t.inv_area)};
  const __m512d inc0 = _mm512_set1_pd(double(8 * st0)), inc1 = _mm512_set1_pd(double(8 * st1)),
                inc2 = _mm512_set1_pd(double(8 * st2));
  const __m512d bias0 = _mm512_set1_pd(double(s.bias[0])), bias1 = _mm512_set1_pd(double(s.bias[1])),
                bias2 = _mm512_set1_pd(double(s.bias[2]));
  const __m256 onef = _mm256_set1_ps(1.0f), zerof = _mm256_setzero_ps(), f255 = _mm256_set1_ps(255.0f),
               fhalf = _mm256_set1_ps(0.5f);
  const __m256i byte = _mm256_set1_epi32(0xFF);
  __m256 a_color[4], db[4], dc[4], flat_c[4], flat_color[4], fog_color[4];
  for (int k = 0; k < 4; ++k) {
    a_color[k] = _mm256_set1_ps(t.a_color[k]);
    db[k] = _mm256_set1_ps(t.db[k]);
    dc[k] = _mm256_set1_ps(t.dc[k]);
    flat_c[k] = _mm256_set1_ps(t.flat_c[k]);
    flat_color[k] = _mm256_set1_ps(s.flat_color[k]);
    fog_color[k] = _mm256_set1_ps(FOG ? t.fog->color[k] : 0.0f);
  }
  const SpanFog sfog = span_fog(t, FOG);
  const __m512d fog0 = _mm512_set1_pd(sfog.f0), fog1 = _mm512_set1_pd(sfog.fb), fog2 = _mm512_set1_pd(sfog.fc);
  const bool fog_linear = sfog.linear, fog_flat = sfog.flat;
  const __m256 fog_end = _mm256_set1_ps(sfog.end), fog_range = _mm256_set1_ps(sfog.range);
  // (locals: the stores below could alias t as far as the compiler knows)
  const bool alpha_test = t.alpha_test, no_color = t.no_color, z_plane = s.z_plane, z_inside = t.z_inside;
  const bool narrow = x1 - x0 <= 16;
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
  // the loop four times, with and without the alpha and the stencil tests:
  // the commonest, without either, as lean as it can be
  auto loop = [&](auto alpha_tag, auto stencil_tag) SGL_AVX512 {
    constexpr bool kAlpha = decltype(alpha_tag)::value, kStencil = decltype(stencil_tag)::value;
    // the alpha and stencil tests' state, read only by the loops with them
    GLenum alpha_func = GL_ALWAYS;
    __m256 alpha_ref = zerof;
    if constexpr (kAlpha) {
      alpha_func = t.cb->alpha_func;
      alpha_ref = _mm256_set1_ps(t.cb->alpha_ref);
    }
    StencilFace sface;
    uint8_t sref = 0;
    uint32_t smask = 0;
    if constexpr (kStencil) {
      sface = t.sface;
      sref = t.sref;
      smask = sface.value_mask & 0xFF;
    }
    alignas(32) uint32_t zl[8];  // the lanes' depth values, for the stencil loop
    for (int y = y0; y < y1; ++y) {
      const int64_t pyi = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
      int64_t e[3];
      for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * pyi + s.c[i];
      int xa = x0, xb = x1;
      const bool edges = narrow;  // a narrow triangle: the lanes test the edges (no row_span)
      if (!edges) {
        row_span(s, e, x0, x1, &xa, &xb);
        if (xa >= xb) continue;
      }
      const int64_t e0 = e[0] + st0 * int64_t(xa - x0), e1 = e[1] + st1 * int64_t(xa - x0),
                    e2 = e[2] + st2 * int64_t(xa - x0);
      if ((kBary || edges) && !edges_exact(e0, e1, e2, st0, st1, st2, xb - xa + 8)) {
        fast_rows<M, DW, SMOOTH, BLEND, FOG>(t, x0, y, x1, y + 1);
        continue;
      }
      uint8_t* srow = kStencil ? t.stencil_buf + static_cast<size_t>(y) * t.width : nullptr;
      uint32_t* dp = (M != kNoDepth) ? t.depth + static_cast<size_t>(y) * t.width : nullptr;
      uint8_t* row = t.buf.pixel(0, y);
      const __m512d dy = _mm512_set1_pd(s.dzdy * ((y + 0.5) - s.y0));
      const __m256i xbv = _mm256_set1_epi32(xb);
      const double py = y + 0.5;
      bary.l1y_py = _mm512_set1_pd(s.l1y * py);
      bary.l2y_py = _mm512_set1_pd(s.l2y * py);
      __m512d ev0 = _mm512_add_pd(_mm512_set1_pd(double(e0)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st0))));
      __m512d ev1 = _mm512_add_pd(_mm512_set1_pd(double(e1)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st1))));
      __m512d ev2 = _mm512_add_pd(_mm512_set1_pd(double(e2)), _mm512_mul_pd(lanes_d, _mm512_set1_pd(double(st2))));
        for (int x = xa; x < xb; x += 8) {
          const __m256i xi = _mm256_add_epi32(_mm256_set1_epi32(x), lane);
          __mmask8 pass = _mm256_cmplt_epi32_mask(xi, xbv);  // lanes inside the span
          if (edges) {  // e + bias >= 0 on all three edges (exact integers in double)
            pass &= _mm512_cmp_pd_mask(_mm512_add_pd(ev0, bias0), zero, _CMP_GE_OQ) &
                    _mm512_cmp_pd_mask(_mm512_add_pd(ev1, bias1), zero, _CMP_GE_OQ) &
                    _mm512_cmp_pd_mask(_mm512_add_pd(ev2, bias2), zero, _CMP_GE_OQ);
          }
          const __m512d e0v = ev0, e1v = ev1, e2v = ev2;  // this group's edge values
          if (kBary || edges) {
            ev0 = _mm512_add_pd(ev0, inc0);
            ev1 = _mm512_add_pd(ev1, inc1);
            ev2 = _mm512_add_pd(ev2, inc2);
          }
          if (!pass) continue;
          // span_avx2's color(): the colour before the tests, clamped, as eight
          // lanes per channel
          __m256 c[4];
          auto color = [&]() SGL_AVX512 {
            if constexpr (kBary) {
              __m512d l0, l1, l2;
              barycentrics8(bary, z_plane, _mm512_add_pd(_mm512_cvtepi32_pd(xi), half), e0v, e1v, e2v, &l0, &l1, &l2);
              const __m512d w0 = _mm512_mul_pd(l0, qa), w1 = _mm512_mul_pd(l1, qb), w2 = _mm512_mul_pd(l2, qc);
              const __m512d W = _mm512_add_pd(_mm512_add_pd(w0, w1), w2);
              const __m512d inv = _mm512_div_pd(one, W);
              if constexpr (SMOOTH) {
                const __m256 p1 = _mm512_cvtpd_ps(_mm512_mul_pd(w1, inv)), p2 = _mm512_cvtpd_ps(_mm512_mul_pd(w2, inv));
                for (int k = 0; k < 4; ++k)
                  c[k] = _mm256_add_ps(_mm256_add_ps(a_color[k], _mm256_mul_ps(p1, db[k])), _mm256_mul_ps(p2, dc[k]));
              } else {
                for (int k = 0; k < 4; ++k) c[k] = flat_color[k];
              }
              if constexpr (FOG) {  // fogged(): 1 / W where W != 0, else 0
                const __m512d invW = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(W, zero, _CMP_NEQ_UQ), inv);
                const __m512d p1 = _mm512_mul_pd(w1, invW), p2 = _mm512_mul_pd(w2, invW);
                const __m256 z = _mm256_and_ps(  // |coord|
                    _mm512_cvtpd_ps(_mm512_add_pd(_mm512_add_pd(fog0, _mm512_mul_pd(p1, fog1)), _mm512_mul_pd(p2, fog2))),
                    _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF)));
                __m256 fk;
                if (fog_flat) {
                  fk = onef;
                } else if (fog_linear) {  // fog_factor: (end - z) / (end - start), clamped
                  const __m256 v = _mm256_div_ps(_mm256_sub_ps(fog_end, z), fog_range);
                  fk = _mm256_mask_mov_ps(_mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, onef, _CMP_GT_OQ), onef),
                                          _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
                } else {  // GL_EXP, GL_EXP2: fog_factor lane by lane
                  alignas(32) float zl[8], fl[8];
                  _mm256_store_ps(zl, z);
                  for (int k = 0; k < 8; ++k)
                    fl[k] = fog_factor(t.fog->mode, zl[k], t.fog->density, t.fog->start, t.fog->end);
                  fk = _mm256_load_ps(fl);
                }
                const __m256 gk = _mm256_sub_ps(onef, fk);
                for (int k = 0; k < 3; ++k) c[k] = _mm256_add_ps(_mm256_mul_ps(fk, c[k]), _mm256_mul_ps(gk, fog_color[k]));
              }
              for (int k = 0; k < 4; ++k) {  // clamp01 (NaN kept)
                const __m256 v = _mm256_mask_mov_ps(c[k], _mm256_cmp_ps_mask(c[k], onef, _CMP_GT_OQ), onef);
                c[k] = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
              }
            } else {
              for (int k = 0; k < 4; ++k) c[k] = flat_c[k];
            }
          };
          bool have_color = false;
          if constexpr (kAlpha) {  // first (GL 1.5 4.1): it needs the colour
            color();
            have_color = true;
            pass &= alpha_mask8(alpha_func, c[3], alpha_ref);
            if (!pass) continue;
          }
          if constexpr (M != kNoDepth) {
            const __m512d xd = _mm512_add_pd(_mm512_cvtepi32_pd(xi), half);
            const __m512d z =
                _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(z0, _mm512_mul_pd(dzdx, _mm512_sub_pd(xd, x0v))), dy), zoff);
            // depth_to_u24: <= 0 -> 0, >= 1 -> max, NaN -> 0, else z * max + 0.5 truncated
            __m256i zi = _mm512_cvttpd_epi32(_mm512_add_pd(_mm512_mul_pd(z, dmax), half));
            if (!z_inside) {
              const __mmask8 keep = _mm512_cmp_pd_mask(z, zero, _CMP_NLE_UQ) & _mm512_cmp_pd_mask(z, z, _CMP_ORD_Q);
              zi = _mm256_maskz_mov_epi32(keep, zi);
              zi = _mm256_mask_mov_epi32(zi, _mm512_cmp_pd_mask(z, one, _CMP_GE_OQ), dmaxi);
            }
            if constexpr (!kStencil) {
              const __m256i d = _mm256_maskz_loadu_epi32(pass, dp + x);
              if constexpr (M == kNever) pass = 0;
              else if constexpr (M == kLess) pass &= _mm256_cmplt_epi32_mask(zi, d);
              else if constexpr (M == kEqual) pass &= _mm256_cmpeq_epi32_mask(zi, d);
              else if constexpr (M == kLequal) pass &= _mm256_cmple_epi32_mask(zi, d);
              else if constexpr (M == kGreater) pass &= _mm256_cmpgt_epi32_mask(zi, d);
              else if constexpr (M == kNotequal) pass &= _mm256_cmpneq_epi32_mask(zi, d);
              else if constexpr (M == kGequal) pass &= _mm256_cmpge_epi32_mask(zi, d);
              if constexpr (DW) _mm256_mask_storeu_epi32(dp + x, pass, zi);
            } else {
              _mm256_store_si256(reinterpret_cast<__m256i*>(zl), zi);
            }
          }
          if constexpr (kStencil) {  // stencil, then depth, lane by lane in x order (span_avx2's loop)
            __mmask8 kept = 0;
            for (int k = 0; k < 8; ++k) {
              if (!(pass >> k & 1)) continue;
              uint8_t* sp = srow + x + k;
              if (!compare_func(sface.func, sref & smask, *sp & smask)) {
                stencil_write(sp, sface.fail, sref, sface.write_mask);
                continue;
              }
              if constexpr (M != kNoDepth) {
                if (!depth_pass<M>(zl[k], dp[x + k])) {
                  stencil_write(sp, sface.zfail, sref, sface.write_mask);
                  continue;
                }
                if constexpr (DW) dp[x + k] = zl[k];
              }
              stencil_write(sp, sface.zpass, sref, sface.write_mask);
              kept = __mmask8(kept | (1u << k));
            }
            pass = kept;
          }
          if (no_color || !pass) continue;
          int* out = reinterpret_cast<int*>(row + 4 * size_t(x));
          if constexpr (!SMOOTH && !BLEND && !FOG) {
            _mm256_mask_storeu_epi32(out, pass, flat);  // float_to_u8 of the flat colour
            continue;
          }
          if (!have_color) color();
          if constexpr (BLEND) {  // blend_pixel's operations
            const __m256i dw = _mm256_maskz_loadu_epi32(pass, out);
            const __m256 sa = c[3], da = _mm256_sub_ps(onef, sa);
            for (int k = 0; k < 4; ++k) {
              const __m256 d = _mm256_div_ps(_mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(dw, 8 * k), byte)), f255);
              __m256 v = _mm256_add_ps(_mm256_mul_ps(c[k], sa), _mm256_mul_ps(d, da));
              v = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, onef, _CMP_GT_OQ), onef);  // float_to_u8's clamp
              c[k] = _mm256_mask_mov_ps(v, _mm256_cmp_ps_mask(v, zerof, _CMP_LT_OQ), zerof);
            }
          }
          // float_to_u8 on each channel
          __m256i word = _mm256_setzero_si256();
          for (int k = 0; k < 4; ++k) {
            const __m256i u = _mm256_and_si256(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(c[k], f255), fhalf)), byte);
            word = _mm256_or_si256(word, _mm256_slli_epi32(u, 8 * k));
          }
          _mm256_mask_storeu_epi32(out, pass, word);
        }
    }
  };
  using Yes = std::true_type;
  using No = std::false_type;
  if (alpha_test) {
    if (t.stencil) loop(Yes{}, Yes{});
    else loop(Yes{}, No{});
  } else {
    if (t.stencil) loop(No{}, Yes{});
    else loop(No{}, No{});
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif


template <int M, bool DW, bool SMOOTH, bool BLEND, bool FOG>
void fast_rows(const FastTri& t, int x0, int y0, int x1, int y1) {
  const TriangleSetup& s = *t.s;
  const FastVertex& A = t.v[0];
  const FastVertex& B = t.v[1];
  const FastVertex& C = t.v[2];
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
#if defined(__x86_64__)
  const bool simd = g_avx2 && (M == kNoDepth || s.z_plane);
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

template <int M, bool DW, bool FOG>
FastFn pick4(bool smooth, bool blend) {
#if defined(__x86_64__)
  if (g_avx512) {  // the AVX-512 spans
    if (smooth) return blend ? rows_avx512<M, DW, true, true, FOG> : rows_avx512<M, DW, true, false, FOG>;
    return blend ? rows_avx512<M, DW, false, true, FOG> : rows_avx512<M, DW, false, false, FOG>;
  }
#endif
  if (smooth) return blend ? fast_rows<M, DW, true, true, FOG> : fast_rows<M, DW, true, false, FOG>;
  return blend ? fast_rows<M, DW, false, true, FOG> : fast_rows<M, DW, false, false, FOG>;
}

template <int M, bool DW>
FastFn pick3(bool smooth, bool blend, bool fog) {
  return fog ? pick4<M, DW, true>(smooth, blend) : pick4<M, DW, false>(smooth, blend);
}

template <int M>
FastFn pick2(bool dw, bool smooth, bool blend, bool fog) {
  return dw ? pick3<M, true>(smooth, blend, fog) : pick3<M, false>(smooth, blend, fog);
}

FastFn pick_fast(int mode, bool dw, bool smooth, bool blend, bool fog) {
  switch (mode) {
    case kNever: return pick2<kNever>(dw, smooth, blend, fog);
    case kLess: return pick2<kLess>(dw, smooth, blend, fog);
    case kEqual: return pick2<kEqual>(dw, smooth, blend, fog);
    case kLequal: return pick2<kLequal>(dw, smooth, blend, fog);
    case kGreater: return pick2<kGreater>(dw, smooth, blend, fog);
    case kNotequal: return pick2<kNotequal>(dw, smooth, blend, fog);
    case kGequal: return pick2<kGequal>(dw, smooth, blend, fog);
    case kAlways: return pick2<kAlways>(dw, smooth, blend, fog);
    default: return pick3<kNoDepth, false>(smooth, blend, fog);
  }
}

// Whether the fragments of this primitive can take the fast path.
bool fast_eligible(const Context* ctx, const FragmentState& fs) {
  const ColorBufferState& cb = ctx->color;
  const bool all = cb.color_mask[0] && cb.color_mask[1] && cb.color_mask[2] && cb.color_mask[3];
  const bool none = !cb.color_mask[0] && !cb.color_mask[1] && !cb.color_mask[2] && !cb.color_mask[3];
  return fs.nbuffers == 1 && !fs.texturing && !fs.color_sum && !cb.logic_op &&
         !ctx->p3.active_query && !ctx->polygon.smooth && !ctx->polygon.stipple && (all || none);
}

int depth_mode(const Context* ctx) {
  if (!(ctx->depth.test && ctx->fb.has_depth())) return kNoDepth;
  switch (ctx->depth.func) {
    case GL_NEVER: return kNever;
    case GL_LESS: return kLess;
    case GL_EQUAL: return kEqual;
    case GL_LEQUAL: return kLequal;
    case GL_GREATER: return kGreater;
    case GL_NOTEQUAL: return kNotequal;
    case GL_GEQUAL: return kGequal;
    default: return kAlways;
  }
}

}  // namespace

static bool rasterize_fast(Context* ctx, const FragmentState& fs, const TriangleSetup& s) {
  if (!fast_eligible(ctx, fs)) return false;
  RasterJob* j = queue_job(ctx);
  j->setup = s;
  FastTri& t = j->tri;
  for (int i = 0; i < 3; ++i) {
    j->setup.v[i] = nullptr;
    t.v[i] = {s.v[i]->z, s.v[i]->q, s.v[i]->fogcoord};
  }
  if (ctx->color.blend || ctx->color.alpha_test) j->cb = ctx->color;
  if (fs.fog) j->fog = ctx->fog;
  t.s = &j->setup;
  t.inv_area = 1.0 / double(s.area2);
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  for (int k = 0; k < 4; ++k) {
    t.a_color[k] = A.color[k];
    t.db[k] = B.color[k] - A.color[k];
    t.dc[k] = C.color[k] - A.color[k];
    t.flat_c[k] = clamp01(s.flat_color[k]);
    t.flat_out[k] = float_to_u8(t.flat_c[k]);
  }
  t.cb = &j->cb;
  t.blend_over = blend_is_over(ctx->color);
  t.fog = &j->fog;
  t.stencil = ctx->stencil.test && ctx->fb.has_stencil();
  t.sface = ctx->stencil.face[fs.back_face ? 1 : 0];
  t.sref = static_cast<uint8_t>(std::clamp(t.sface.ref, 0, 255));
  t.stencil_buf = ctx->fb.has_stencil() ? ctx->fb.stencil.data() : nullptr;
  t.no_color = !ctx->color.color_mask[0];  // all off (fast_eligible)
  t.alpha_test = ctx->color.alpha_test;
  {
    // z strictly inside (0, 1) at every pixel: the vertices' range, widened
    // by two pixels of the plane's slope (a covered pixel centre lies within
    // a fraction of a pixel of the unsnapped triangle)
    const double zlo = std::min({s.v[0]->z, s.v[1]->z, s.v[2]->z}) + s.z_offset;
    const double zhi = std::max({s.v[0]->z, s.v[1]->z, s.v[2]->z}) + s.z_offset;
    const double margin = 2.0 * (std::fabs(s.dzdx) + std::fabs(s.dzdy)) + 1e-9;
    t.z_inside = s.z_plane && zlo - margin > 0.0 && zhi + margin < 1.0;  // false for NaN
  }
  t.buf = *fs.buffers[0];
  t.depth = ctx->fb.has_depth() ? ctx->fb.depth.data() : nullptr;
  t.width = ctx->fb.width;
  j->kind = RasterJob::kFast;
  j->fn = pick_fast(depth_mode(ctx), ctx->depth.mask, !s.flat, ctx->color.blend, fs.fog);
  j->x0 = s.minx;
  j->y0 = s.miny;
  j->x1 = s.maxx;
  j->y1 = s.maxy;
  queue_submit(ctx, s.minx, s.miny, s.maxx, s.maxy);
  return true;
}

// A general-path triangle's job: the triangle and copies of the state its
// fragments read.
void fill_general_job(Context* ctx, const FragmentState& fs, const TriangleSetup& s, RasterJob* j) {
  j->kind = RasterJob::kGeneral;
  j->setup = s;
  for (int i = 0; i < 3; ++i) {
    j->v[i] = *s.v[i];
    j->setup.v[i] = &j->v[i];
  }
  GeneralTri& g = j->gen;
  g.s = &j->setup;
  g.fs = fs;
  g.cb = ctx->color;
  g.depth = ctx->depth;
  g.stencil = ctx->stencil;
  g.fog = ctx->fog;
  g.ops.cb = &g.cb;
  g.ops.depth = &g.depth;
  g.ops.stencil = &g.stencil;
  g.ops.fog = &g.fog;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (fs.tex[u]) g.env[u] = ctx->texture.unit[u].env;
    g.ops.env[u] = &g.env[u];
  }
  g.ops.fb = &ctx->fb;
  g.ops.samples_passed = nullptr;
  g.stipple = ctx->polygon.stipple;
  g.smooth = ctx->polygon.smooth;
  if (g.stipple) std::memcpy(g.stipple_rows, ctx->polygon_stipple.rows, sizeof g.stipple_rows);
  g.textured = textured_rows_eligible(ctx, fs);
  j->x0 = s.minx;
  j->y0 = s.miny;
  j->x1 = s.maxx;
  j->y1 = s.maxy;
}

void rasterize_general_rows(const GeneralTri& g, int x0, int y0, int x1, int y1) {
  if (g.textured) {
    rasterize_textured_rows(g, x0, y0, x1, y1);
    return;
  }
  const TriangleSetup& s = *g.s;
  const FragmentState& fs = g.fs;
  x0 = std::max(x0, s.minx);
  y0 = std::max(y0, s.miny);
  x1 = std::min(x1, s.maxx);
  y1 = std::min(y1, s.maxy);
  if (x0 >= x1 || y0 >= y1) return;
  const bool stipple = g.stipple;
  const bool smooth = g.smooth;
  const double inv_area = 1.0 / double(s.area2);
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  Fragment f;
  f.fogcoord = 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = vec4(0, 0, 0, 1);
  if (s.flat) {
    f.color = s.flat_color;
    f.secondary = s.flat_secondary;
  }
  unsigned units = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (fs.tex[u]) units |= 1u << u;
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
  for (int y = y0; y < y1; ++y) {
    const int64_t py = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
    int64_t e[3];
    for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * py + s.c[i];
    int xa = x0, xb = x1;
    if (!smooth) {  // only the covered span (a smooth polygon also covers pixels partly)
      row_span(s, e, x0, x1, &xa, &xb);
      for (int i = 0; i < 3; ++i) e[i] += s.a[i] * kSubpixelOne * int64_t(xa - x0);
    }
    for (int x = xa; x < xb; ++x) {
      bool inside;
      if (smooth) {
        // GL_POLYGON_SMOOTH: coverage from a 4x4 grid of samples per pixel
        int n = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const int64_t ox = 32 + 64 * sx - 128, oy = 32 + 64 * sy - 128;
            bool in = true;
            for (int i = 0; i < 3; ++i) in = in && e[i] + s.a[i] * ox + s.b[i] * oy + s.bias[i] >= 0;
            n += in ? 1 : 0;
          }
        inside = n > 0;
        f.coverage = float(n) / 16.0f;
      } else {
        inside = e[0] + s.bias[0] >= 0 && e[1] + s.bias[1] >= 0 && e[2] + s.bias[2] >= 0;
      }
      if (inside && (!stipple || stipple_pass(g.stipple_rows, x, y))) {
        double l0, l1, l2;
        barycentrics(s, inv_area, e[0], e[1], e[2], x, y, &l0, &l1, &l2);
        f.x = x;
        f.y = y;
        if (s.z_plane)
          f.z = s.z0 + s.dzdx * ((x + 0.5) - s.x0) + s.dzdy * ((y + 0.5) - s.y0) + s.z_offset;
        else
          f.z = A.z + l1 * (B.z - A.z) + l2 * (C.z - A.z) + s.z_offset;
        if (!s.flat) {
          // Perspective-correct weights of B and C; attributes as
          // a_A + p1 (a_B - a_A) + p2 (a_C - a_A) so constants stay exact.
          double w0 = l0 * A.q, w1 = l1 * B.q, w2 = l2 * C.q;
          double inv = 1.0 / (w0 + w1 + w2);
          float p1 = float(w1 * inv), p2 = float(w2 * inv);
          for (int k = 0; k < 4; ++k) {
            f.color[k] = A.color[k] + p1 * (B.color[k] - A.color[k]) + p2 * (C.color[k] - A.color[k]);
            f.secondary[k] =
                A.secondary[k] + p1 * (B.secondary[k] - A.secondary[k]) + p2 * (C.secondary[k] - A.secondary[k]);
          }
        }
        if (fs.texturing || fs.fog) interpolate_triangle_extras(s, l0, l1, l2, units, fs.lod_units, &f);  // part 2
        process_fragment_ops(g.ops, fs, f);
      }
      for (int i = 0; i < 3; ++i) e[i] += s.a[i] * kSubpixelOne;
    }
  }
}

void rasterize_triangle(Context* ctx, const FragmentState& fs, const RasterVertex* v0,
                        const RasterVertex* v1, const RasterVertex* v2, bool front,
                        const RasterVertex* flat, double z_offset) {
  TriangleSetup s;
  if (!setup_triangle(ctx, v0, v1, v2, &s)) return;
  s.front = front;
  s.flat = flat != nullptr;
  if (flat) {
    s.flat_color = flat->color;
    s.flat_secondary = flat->secondary;
  }
  s.z_offset = z_offset;
  if (rasterize_fast(ctx, fs, s)) return;
  // An active occlusion query counts fragments in the context: at once, on
  // this thread. Anything else is queued with copies of its state.
  const bool at_once = ctx->p3.active_query;
  static thread_local RasterJob inline_job;
  RasterJob* j = at_once ? &inline_job : queue_job(ctx);
  if (at_once) raster_flush(ctx);
  fill_general_job(ctx, fs, s, j);
  if (at_once) {
    j->gen.ops.samples_passed = &ctx->p3.samples_passed;
    rasterize_general_rows(j->gen, j->x0, j->y0, j->x1, j->y1);
  } else {
    queue_submit(ctx);
  }
}

bool cpu_has_avx2() {
#if defined(__x86_64__)
  return g_avx2;
#else
  return false;
#endif
}

#if defined(__x86_64__)
bool cpu_has_avx512() { return g_avx512; }
#endif

}  // namespace sgl
