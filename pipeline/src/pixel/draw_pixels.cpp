// glDrawPixels, glCopyPixels and glReadPixels (every format and type, the
// pixel transfer; a direct path for GL_RGBA/GL_UNSIGNED_BYTE without transfer).
#include "pixel/draw_pixels.h"
#include "raster/raster_queue.h"

#include <algorithm>
#include <cmath>

#include "framebuffer/framebuffer_object.h"
#include "main/display_list.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "main/select_feedback.h"

namespace sgl {

// Pixel columns [first, last) whose centres lie in the zoomed span of source
// column i: between r + z*i and r + z*(i+1), either way round.
static void zoom_span(float r, float z, int i, int* first, int* last) {
  float a = r + z * float(i), b = r + z * float(i + 1);
  if (a > b) std::swap(a, b);
  *first = int(std::ceil(a - 0.5f));
  *last = int(std::ceil(b - 0.5f));
}

void draw_pixel_image(Context* ctx, const PixelImage& img) {
  const RasterPos& rp = ctx->current.raster;
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  raster_flush(ctx);
  Framebuffer& fb = ctx->fb;
  if (!fb.back.data) return;
  FragmentState fs = make_fragment_state(ctx, false);
  watch_primitive(ctx, SOFTGL_FRAGMENT_PIXELS);
  FragmentSink put(ctx, fs);
  Fragment f;
  f.z = rp.win[2];
  f.color = rp.color;
  f.secondary = rp.secondary;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = rp.texcoord[u];
  f.fogcoord = rp.distance;
  const uint8_t swm = static_cast<uint8_t>(ctx->stencil.face[0].write_mask);
  for (int j = 0; j < img.h; ++j) {
    int y0, y1;
    zoom_span(rp.win[1], t.zoom_y, j, &y0, &y1);
    y0 = std::max(y0, ry0);
    y1 = std::min(y1, ry1);
    if (y0 >= y1) continue;
    for (int i = 0; i < img.w; ++i) {
      int x0, x1;
      zoom_span(rp.win[0], t.zoom_x, i, &x0, &x1);
      x0 = std::max(x0, rx0);
      x1 = std::min(x1, rx1);
      if (x0 >= x1) continue;
      const float* v = &img.v[(size_t(j) * img.w + i) * img.stride()];
      switch (img.kind) {
        case PixelKind::Color: f.color = vec4(v[0], v[1], v[2], v[3]); break;
        case PixelKind::Depth:
        case PixelKind::DepthStencil: f.z = v[0]; break;
        default: break;
      }
      // GL_DEPTH_STENCIL: the stencil index written as GL_STENCIL_INDEX writes
      // it, the depth as a GL_DEPTH_COMPONENT fragment
      const float* stencil = img.kind == PixelKind::Stencil ? v : img.kind == PixelKind::DepthStencil ? v + 1 : nullptr;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          if (stencil && fb.has_stencil()) {
            uint8_t s = static_cast<uint8_t>(static_cast<long>(std::floor(*stencil)) & 0xFF);
            uint8_t* sp = fb.stencil_at(x, y);
            *sp = static_cast<uint8_t>((*sp & ~swm) | (s & swm));
          }
          if (img.kind == PixelKind::Stencil) continue;
          f.x = x;
          f.y = y;
          put(f);
        }
    }
  }
}

void read_framebuffer(Context* ctx, int x, int y, int w, int h, PixelKind kind, PixelImage* img, bool as_pixels) {
  raster_flush(ctx);
  Framebuffer& fb = ctx->fb;
  img->w = w;
  img->h = h;
  img->kind = kind;
  const int st = img->stride();
  img->v.assign(size_t(w) * h * st, 0.0f);
  GLenum rb = ctx->pixel_mode.read_buffer;
  const ColorBuffer* src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? &fb.front_buffer() : &fb.back;
  for (int j = 0; j < h; ++j) {
    int sy = y + j;
    if (sy < 0 || sy >= fb.height) continue;
    for (int i = 0; i < w; ++i) {
      int sx = x + i;
      if (sx < 0 || sx >= fb.width) continue;
      float* o = &img->v[(size_t(j) * w + i) * st];
      switch (kind) {
        case PixelKind::Depth: o[0] = fb.has_depth() ? float(double(*fb.depth_at(sx, sy)) / kDepthMax) : 0.0f; break;
        case PixelKind::Stencil: o[0] = fb.has_stencil() ? float(*fb.stencil_at(sx, sy)) : 0.0f; break;
        case PixelKind::DepthStencil:
          o[0] = fb.has_depth() ? float(double(*fb.depth_at(sx, sy)) / kDepthMax) : 0.0f;
          o[1] = fb.has_stencil() ? float(*fb.stencil_at(sx, sy)) : 0.0f;
          break;
        default: {
          uint8_t p[4];
          if (as_pixels) src->read_as_pixels(sx, sy, p);  // alpha 1.0 without alpha bits
          else src->read(sx, sy, p);
          for (int k = 0; k < 4; ++k) o[k] = p[k] / 255.0f;
        }
      }
    }
  }
}

// The read of GL_RGBA/GL_UNSIGNED_BYTE without pixel transfer, the one replay
// makes every frame: the stored bytes straight into client memory (pack row
// length, alignment and skips; bytes of groups outside the window untouched).
static bool is_rgba8_read(const Context* ctx, GLenum format, GLenum type) {
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  if (format != GL_RGBA || type != GL_UNSIGNED_BYTE || t.map_color) return false;
  for (int k = 0; k < 4; ++k)
    if (t.scale[k] != 1.0f || t.bias[k] != 0.0f) return false;
  return true;
}

static void read_rgba8(Context* ctx, int x, int y, int w, int h, GLvoid* pixels) {
  Framebuffer& fb = ctx->fb;
  GLenum rb = ctx->pixel_mode.read_buffer;
  const ColorBuffer* src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? &fb.front_buffer() : &fb.back;
  const PixelStore& ps = ctx->pixel_store.pack;
  const size_t row = pixel_row_bytes(ps, w, GL_RGBA, GL_UNSIGNED_BYTE);
  uint8_t* base = static_cast<uint8_t*>(pixels) + size_t(ps.skip_rows) * row + size_t(ps.skip_pixels) * 4;
  const int x0 = std::max(0, x), x1 = std::min(fb.width, x + w);
  for (int j = 0; j < h; ++j) {
    const int sy = y + j;
    if (sy < 0 || sy >= fb.height) continue;
    uint8_t* out = base + size_t(j) * row;
    for (int sx = x0; sx < x1; ++sx)
      src->read_as_pixels(sx, sy, out + size_t(sx - x) * 4);  // alpha 255 without alpha bits
  }
}

void read_pixels(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels) {
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  GLenum err = validate_pixel_format_type(format, type);
  if (err != GL_NO_ERROR) SGL_ERROR(err, );
  raster_flush(ctx);
  ReadFramebufferScope read_scope(ctx);  // the framebuffer GL_READ_FRAMEBUFFER names
  if (!read_framebuffer_complete(ctx)) return;
  Framebuffer& fb = ctx->fb;
  if (format == GL_COLOR_INDEX) SGL_ERROR(GL_INVALID_OPERATION, );  // RGBA context
  if (format == GL_DEPTH_COMPONENT && !fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (format == GL_STENCIL_INDEX && !fb.has_stencil()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (format == GL_DEPTH_STENCIL && !(fb.has_depth() && fb.has_stencil())) SGL_ERROR(GL_INVALID_OPERATION, );
  ClientImage dest{ctx->pixel_store.pack, w, h, 1, format, type};
  dest.store.skip_images = 0;
  if (!pack_destination(ctx, dest, &pixels)) return;
  if (!fb.back.data || w == 0 || h == 0 || !pixels) return;
  if (is_rgba8_read(ctx, format, type)) {
    read_rgba8(ctx, x, y, w, h, pixels);
    return;
  }
  PixelKind kind = pixel_kind(format);
  PixelImage img;
  {
    ReadFramebufferScope read_scope(ctx);  // read from GL_READ_FRAMEBUFFER, drawn to GL_DRAW_FRAMEBUFFER
    read_framebuffer(ctx, x, y, w, h, kind, &img, true);
  }
  apply_pixel_transfer(ctx, &img, true);
  // Pixels outside the window are undefined: keep the client's memory there.
  // Pack into a scratch copy of the rows, then copy only in-window groups.
  const PixelStore& ps = ctx->pixel_store.pack;
  if (x >= 0 && y >= 0 && x + w <= fb.width && y + h <= fb.height) {
    pack_image(ps, img, format, type, pixels);
    return;
  }
  int x0 = std::max(0, x), y0 = std::max(0, y), x1 = std::min(fb.width, x + w), y1 = std::min(fb.height, y + h);
  if (x0 >= x1 || y0 >= y1) return;
  PixelImage sub;
  sub.w = x1 - x0;
  sub.h = y1 - y0;
  sub.kind = img.kind;
  const int st = img.stride();
  sub.v.resize(size_t(sub.w) * sub.h * st);
  for (int j = 0; j < sub.h; ++j)
    std::copy_n(&img.v[(size_t(j + y0 - y) * w + (x0 - x)) * st], size_t(sub.w) * st, &sub.v[size_t(j) * sub.w * st]);
  PixelStore ps2 = ps;
  ps2.row_length = ps.row_length > 0 ? ps.row_length : w;
  ps2.skip_pixels += x0 - x;
  ps2.skip_rows += y0 - y;
  pack_image(ps2, sub, format, type, pixels);
}

}  // namespace sgl

using namespace sgl;

static void draw_pixels_unpacked(const PixelImage& img) {
  SGL_OUTSIDE_BEGIN();  // also when a display list runs it inside glBegin
  if (!ctx->current.raster.valid) return;
  if (ctx->render_mode.mode != GL_RENDER) {
    feedback_raster_token(ctx, GL_DRAW_PIXEL_TOKEN);
    return;
  }
  PixelImage t = img;
  apply_pixel_transfer(ctx, &t, true);
  draw_pixel_image(ctx, t);
}

extern "C" {

void glDrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const GLvoid* pixels) {
  SGL_GET_CTX();
  if (ctx->in_begin && !dlist_active(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  GLenum err = validate_pixel_format_type(format, type);
  if (err != GL_NO_ERROR) SGL_ERROR(err, );
  if (!dlist_active(ctx)) {
    if (!draw_framebuffer_complete(ctx)) return;
    if (format == GL_STENCIL_INDEX && !ctx->fb.has_stencil()) SGL_ERROR(GL_INVALID_OPERATION, );
    if (format == GL_DEPTH_COMPONENT && !ctx->fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
    if (format == GL_DEPTH_STENCIL && !(ctx->fb.has_depth() && ctx->fb.has_stencil()))
      SGL_ERROR(GL_INVALID_OPERATION, );
  }
  ClientImage source{ctx->pixel_store.unpack, w, h, 1, format, type};
  source.store.skip_images = 0;
  if (!unpack_source(ctx, source, &pixels)) return;
  PixelImage img;
  // The unpack happens now, also when compiling (GL 1.5 section 5.4).
  if (pixels) unpack_image(ctx->pixel_store.unpack, w, h, format, type, pixels, &img);
  else {
    img.w = 0;
    img.h = 0;
  }
  if (dlist_active(ctx)) {
    dlist_record(ctx, [img]() { draw_pixels_unpacked(img); });
    return;
  }
  draw_pixels_unpacked(img);
}

void glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels) {
  SGL_OUTSIDE_BEGIN();
  read_pixels(ctx, x, y, w, h, format, type, pixels);
}

void glCopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
  SGL_DLIST(glCopyPixels(x, y, w, h, type));
  SGL_OUTSIDE_BEGIN();
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  PixelKind kind;
  switch (type) {
    case GL_COLOR: kind = PixelKind::Color; break;
    case GL_DEPTH: kind = PixelKind::Depth; break;
    case GL_STENCIL: kind = PixelKind::Stencil; break;
    case GL_DEPTH_STENCIL: kind = PixelKind::DepthStencil; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  if (!draw_framebuffer_complete(ctx) || !read_framebuffer_complete(ctx)) return;
  if (kind == PixelKind::DepthStencil && !(ctx->fb.has_depth() && ctx->fb.has_stencil()))
    SGL_ERROR(GL_INVALID_OPERATION, );
  if (kind == PixelKind::Depth && !ctx->fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (kind == PixelKind::Stencil && !ctx->fb.has_stencil()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!ctx->current.raster.valid || !ctx->fb.back.data) return;
  if (ctx->render_mode.mode != GL_RENDER) {
    feedback_raster_token(ctx, GL_COPY_PIXEL_TOKEN);
    return;
  }
  PixelImage img;
  {
    ReadFramebufferScope read_scope(ctx);  // read from GL_READ_FRAMEBUFFER, drawn to GL_DRAW_FRAMEBUFFER
    read_framebuffer(ctx, x, y, w, h, kind, &img, false);
  }
  apply_pixel_transfer(ctx, &img, true);
  draw_pixel_image(ctx, img);
}

}  // extern "C"
