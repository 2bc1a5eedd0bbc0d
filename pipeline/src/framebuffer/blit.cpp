// glBlitFramebuffer (EXT_framebuffer_blit, ARB_framebuffer_object): a
// rectangle of the read framebuffer's colour (the read buffer), depth and
// stencil copied to a rectangle of the draw framebuffer, scaled and mirrored
// as the two rectangles say (GL 3.0 section 4.3.3).
//
// Each destination pixel takes the source point its centre maps to:
// s = srcX0 + (x + 1/2 - dstX0) * (srcX1 - srcX0) / (dstX1 - dstX0), likewise
// t. GL_NEAREST takes the pixel containing (s, t); GL_LINEAR (colour only)
// the bilinear blend of the four pixels around it, taps clamped to the
// source rectangle. Destination pixels whose source point is outside the
// read framebuffer are not written (their values are undefined in GL; Mesa
// clips them away). Only the scissor test applies (GL 4.6 section 18.3.1:
// the pixel ownership and scissor tests are the only fragment operations
// of a blit): write masks, blending and the other tests do not.
#include <algorithm>
#include <cmath>
#include <vector>

#include "framebuffer/framebuffer_object.h"
#include "main/context.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"

using namespace sgl;

namespace {

// The source rectangle's pixels that lie in the read framebuffer, copied out
// before the draw framebuffer is installed again.
struct SourcePixels {
  int x0 = 0, y0 = 0, w = 0, h = 0;  // in read framebuffer coordinates
  std::vector<uint8_t> color;        // RGBA8, empty without a colour read
  std::vector<uint32_t> depth;
  std::vector<uint8_t> stencil;
  bool inside(int x, int y) const { return x >= x0 && y >= y0 && x < x0 + w && y < y0 + h; }
  size_t at(int x, int y) const { return size_t(y - y0) * w + (x - x0); }
};

void read_source(Context* ctx, int sx0, int sy0, int sx1, int sy1, GLbitfield mask, SourcePixels* src) {
  Framebuffer& fb = ctx->fb;
  src->x0 = std::max(0, std::min(sx0, sx1));
  src->y0 = std::max(0, std::min(sy0, sy1));
  const int x1 = std::min(fb.width, std::max(sx0, sx1)), y1 = std::min(fb.height, std::max(sy0, sy1));
  src->w = std::max(0, x1 - src->x0);
  src->h = std::max(0, y1 - src->y0);
  const size_t n = size_t(src->w) * src->h;
  const GLenum rb = ctx->pixel_mode.read_buffer;
  if ((mask & GL_COLOR_BUFFER_BIT) && rb != GL_NONE && fb.back.data) {
    const ColorBuffer& cb = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? fb.front_buffer() : fb.back;
    src->color.resize(n * 4);
    for (int y = 0; y < src->h; ++y)
      for (int x = 0; x < src->w; ++x) cb.read(src->x0 + x, src->y0 + y, &src->color[(size_t(y) * src->w + x) * 4]);
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) && fb.has_depth()) {
    src->depth.resize(n);
    for (int y = 0; y < src->h; ++y)
      for (int x = 0; x < src->w; ++x) src->depth[size_t(y) * src->w + x] = *fb.depth_at(src->x0 + x, src->y0 + y);
  }
  if ((mask & GL_STENCIL_BUFFER_BIT) && fb.has_stencil()) {
    src->stencil.resize(n);
    for (int y = 0; y < src->h; ++y)
      for (int x = 0; x < src->w; ++x) src->stencil[size_t(y) * src->w + x] = *fb.stencil_at(src->x0 + x, src->y0 + y);
  }
}

// Where destination column (row) d's centre lands in the source.
double source_coord(int d, int d0, int d1, int s0, int s1) {
  return s0 + (d + 0.5 - d0) * double(s1 - s0) / double(d1 - d0);
}

// The bilinear colour at source point (s, t), taps clamped to [lo, hi).
void linear_color(const SourcePixels& src, double s, double t, int lox, int hix, int loy, int hiy, uint8_t out[4]) {
  const double fs = s - 0.5, ft = t - 0.5;
  const int i0 = int(std::floor(fs)), j0 = int(std::floor(ft));
  const double a = fs - i0, b = ft - j0;
  auto tap = [&](int i, int j) {
    i = std::clamp(i, lox, hix - 1);
    j = std::clamp(j, loy, hiy - 1);
    return &src.color[src.at(i, j) * 4];
  };
  const uint8_t *p00 = tap(i0, j0), *p10 = tap(i0 + 1, j0), *p01 = tap(i0, j0 + 1), *p11 = tap(i0 + 1, j0 + 1);
  for (int k = 0; k < 4; ++k) {
    const double v = (1 - a) * (1 - b) * p00[k] + a * (1 - b) * p10[k] + (1 - a) * b * p01[k] + a * b * p11[k];
    out[k] = uint8_t(std::clamp(std::lround(v), 0L, 255L));
  }
}

// Samples of the framebuffer object bound to `name` (0: the window), the
// largest of its renderbuffers'.
int framebuffer_samples(Context* ctx, GLuint name) {
  auto it = ctx->fbo.framebuffers.find(name);
  if (!name || it == ctx->fbo.framebuffers.end() || !it->second) return 0;
  int samples = 0;
  const FramebufferObject& f = *it->second;
  for (const FboAttachment* a : {&f.color[0], &f.color[1], &f.color[2], &f.color[3], &f.depth, &f.stencil})
    if (a->type == GL_RENDERBUFFER_EXT) {
      auto rb = ctx->fbo.renderbuffers.find(a->name);
      if (rb != ctx->fbo.renderbuffers.end() && rb->second) samples = std::max(samples, rb->second->samples);
    }
  return samples;
}

}  // namespace

extern "C" {

void glBlitFramebuffer(GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,
                       GLbitfield mask, GLenum filter) {
  SGL_OUTSIDE_BEGIN();
  // Mesa's order of checks: completeness, filter, mask, filter against mask
  if (!draw_framebuffer_complete(ctx) || !read_framebuffer_complete(ctx)) return;
  if (filter != GL_NEAREST && filter != GL_LINEAR) SGL_ERROR(GL_INVALID_ENUM, );
  if (mask & ~GLbitfield(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT))
    SGL_ERROR(GL_INVALID_VALUE, );
  if ((mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) && filter != GL_NEAREST) SGL_ERROR(GL_INVALID_OPERATION, );
  const int read_samples = framebuffer_samples(ctx, ctx->fbo.read_framebuffer_binding);
  if (framebuffer_samples(ctx, ctx->fbo.framebuffer_binding) > 0) SGL_ERROR(GL_INVALID_OPERATION, );
  if (read_samples > 0 && (sx0 != dx0 || sy0 != dy0 || sx1 != dx1 || sy1 != dy1)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!mask || sx0 == sx1 || sy0 == sy1 || dx0 == dx1 || dy0 == dy1) return;
  raster_flush(ctx);
  SourcePixels src;
  {
    ReadFramebufferScope read_scope(ctx);
    read_source(ctx, sx0, sy0, sx1, sy1, mask, &src);
  }
  if (src.w == 0 || src.h == 0) return;
  Framebuffer& fb = ctx->fb;
  int x0, y0, x1, y1;
  drawable_rect(ctx, &x0, &y0, &x1, &y1);
  x0 = std::max(x0, std::min(dx0, dx1));
  y0 = std::max(y0, std::min(dy0, dy1));
  x1 = std::min(x1, std::max(dx0, dx1));
  y1 = std::min(y1, std::max(dy0, dy1));
  if (x0 >= x1 || y0 >= y1) return;
  ColorBuffer* buffers[2];
  const int nbuffers = src.color.empty() ? 0 : draw_color_buffers(ctx, buffers);
  const bool depth = !src.depth.empty() && fb.has_depth(), stencil = !src.stencil.empty() && fb.has_stencil();
  // the source rectangle's pixels inside the read framebuffer: the linear filter's taps
  const int lox = std::max(src.x0, std::min(sx0, sx1)), hix = std::min(src.x0 + src.w, std::max(sx0, sx1));
  const int loy = std::max(src.y0, std::min(sy0, sy1)), hiy = std::min(src.y0 + src.h, std::max(sy0, sy1));
  for (int y = y0; y < y1; ++y) {
    const double t = source_coord(y, dy0, dy1, sy0, sy1);
    const int j = int(std::floor(t));
    for (int x = x0; x < x1; ++x) {
      const double s = source_coord(x, dx0, dx1, sx0, sx1);
      const int i = int(std::floor(s));
      if (!src.inside(i, j)) continue;
      const size_t at = src.at(i, j);
      if (nbuffers) {
        uint8_t c[4];
        if (filter == GL_LINEAR) linear_color(src, s, t, lox, hix, loy, hiy, c);
        else std::copy_n(&src.color[at * 4], 4, c);
        for (int b = 0; b < nbuffers; ++b) std::copy_n(c, 4, buffers[b]->pixel(x, y));
      }
      if (depth) *fb.depth_at(x, y) = src.depth[at];
      if (stencil) *fb.stencil_at(x, y) = src.stencil[at];
    }
  }
}

}  // extern "C"
