// Textured triangles' span loops: a general-path triangle whose fragments
// need 2D textures (any units, mipmapped or not), the texture environment,
// fog, the alpha, stencil and depth tests, blending and an RGBA8 write to
// one buffer. It
// computes what rasterize_general_rows and process_fragment_ops compute,
// with the same operations in the same order (the same bits: tests/pipeline
// TexturedPath.*), but:
//   - the stencil and depth tests come before texturing when no alpha test
//     needs the colour (texturing has no side effects: a fragment that fails
//     them is never textured);
//   - a row's interpolation runs four pixels at a time in double vectors
//     (pixel_terms4), then each pixel's tests and texturing in x order;
//   - blending GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA is inlined
//     (blend_pixel_over);
//   - it interpolates only what is read (the units' s, t, q; the fog
//     coordinate with GL_FOG);
//   - an interior sample is inlined (the border and edge cases call
//     sample_level), mipmapped or not; with a level of detail only the
//     derivatives a 2D texture reads are computed, and texture_lod's and
//     sample_texture's choices are made inline (lod_2d, sample_2d_mipmapped);
//   - on a CPU with AVX2 the loop is compiled for it (floor becomes one
//     instruction); the arithmetic is the same IEEE operations;
//   - on a CPU with AVX-512 the rows go eight pixels per step
//     (textured_span8, in triangle_textured_avx512.cpp), the same
//     operations lane by lane.
// The loop itself is in textured_span.h.
#include "raster/textured_span.h"

#if defined(__x86_64__)
#include "raster/simd512.h"
#endif

namespace sgl {

bool textured_rows_eligible(const Context* ctx, const FragmentState& fs) {
  const ColorBufferState& cb = ctx->color;
  if (fs.nbuffers != 1 || fs.color_sum || cb.logic_op || ctx->queries.active || ctx->polygon.smooth ||
      ctx->polygon.stipple || !fs.texturing)
    return false;
  if (!(cb.color_mask[0] && cb.color_mask[1] && cb.color_mask[2] && cb.color_mask[3])) return false;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!fs.tex[u]) continue;
    const TextureObject& t = *fs.tex[u];
    // a bound sampler object: the per-fragment path (the loops read the texture's own params)
    if (fs.tex_params[u] != &t.params) return false;
    const TextureImage& im = t.image[0][t.params.base_level];
    // swizzled lookups go through sample_texture (the loops read texels as stored)
    if (fs.tex_target[u] != kTex2D || im.base_format == GL_DEPTH_COMPONENT || t.params.swizzled()) return false;
  }
  return true;
}

bool textured_rows_gather_eight_lanes() {
#if defined(__x86_64__) && !defined(SOFTGL_NO_AVX512_SPANS)
  return cpu_has_avx512();
#else
  return false;
#endif
}

bool textured_rows_eight_lanes(const Context* ctx, const FragmentState& fs) {
#if defined(__x86_64__) && !defined(SOFTGL_NO_AVX512_SPANS)
  return cpu_has_avx512() && textured_rows_eligible(ctx, fs);
#else
  (void)ctx;
  (void)fs;
  return false;
#endif
}
namespace {

void textured_rows_plain(const GeneralTri& g, int x0, int y0, int x1, int y1) { textured_rows_body(g, x0, y0, x1, y1); }

#if defined(__x86_64__)
__attribute__((target("avx2"))) void textured_rows_avx2(const GeneralTri& g, int x0, int y0, int x1, int y1) {
  textured_rows_body(g, x0, y0, x1, y1);
}
#endif

}  // namespace

void rasterize_textured_rows(const GeneralTri& g, int x0, int y0, int x1, int y1) {
#if defined(__x86_64__)
#if !defined(SOFTGL_NO_AVX512_SPANS)
  if (cpu_has_avx512()) {
    textured_rows_avx512(g, x0, y0, x1, y1);
    return;
  }
#endif
  if (cpu_has_avx2()) {
    textured_rows_avx2(g, x0, y0, x1, y1);
    return;
  }
#endif
  textured_rows_plain(g, x0, y0, x1, y1);
}

}  // namespace sgl