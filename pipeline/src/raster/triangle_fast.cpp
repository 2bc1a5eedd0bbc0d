// The fast path of triangle rasterization.
// A triangle whose fragments need only the depth test, blending (or not) and
// an RGBA8 write to one buffer takes specialised span loops (templates over
// the depth function, depth writes, shading and blending) instead of
// process_fragment's per-fragment branching. Every value is computed with the
// same operations in the same order as the general path, so the pixels are
// identical (tests/pipeline FastPath.SameBitsAsTheGeneralPath, and the
// corpus goldens).
// This file: the CPU's SIMD level, the choice of a triangle's loop and its
// job; the loops are in triangle_fast_spans.h (scalar, AVX2) and
// triangle_fast_avx512.cpp.
#if defined(__x86_64__)
#include <cpuid.h>
#endif

#include "raster/triangle_fast_spans.h"

namespace sgl {
namespace {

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

#endif

FastFn pick_fast(int mode, bool dw, bool smooth, bool blend, bool fog) {
#if defined(__x86_64__) && !defined(SOFTGL_NO_AVX512_SPANS)
  if (g_avx512) return pick_rows_avx512(mode, dw, smooth, blend, fog);  // the AVX-512 spans
#endif
  return pick_rows_portable(mode, dw, smooth, blend, fog);
}

// Whether the fragments of this primitive can take the fast path.
bool fast_eligible(const Context* ctx, const FragmentState& fs) {
  const ColorBufferState& cb = ctx->color;
  const bool all = cb.color_mask[0] && cb.color_mask[1] && cb.color_mask[2] && cb.color_mask[3];
  const bool none = !cb.color_mask[0] && !cb.color_mask[1] && !cb.color_mask[2] && !cb.color_mask[3];
  return fs.nbuffers == 1 && !fs.program && !fs.texturing && !fs.color_sum && !cb.logic_op && !ctx->queries.active &&
         !ctx->polygon.smooth && !ctx->polygon.stipple && (all || none);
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

FastFn pick_rows_portable(int mode, bool dw, bool smooth, bool blend, bool fog) {
  return pick_rows<FastRows>(mode, dw, smooth, blend, fog);
}

bool rasterize_fast(Context* ctx, const FragmentState& fs, const TriangleSetup& s) {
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
  t.sface = ctx->stencil.face[fs.back_face ? ctx->stencil.back_index() : 0];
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
