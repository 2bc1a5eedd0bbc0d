// glClear (honouring scissor, colour mask, depth mask and stencil write mask)
// and glReadPixels (colour, depth and stencil with the pack state).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "main/context.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "main/display_list.h"
#include "pixel/draw_pixels.h"  // part 3

using namespace sgl;

extern "C" {

void glClear(GLbitfield mask) {
  SGL_DLIST(glClear(mask));
  SGL_OUTSIDE_BEGIN();
  if (mask & ~(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
    SGL_ERROR(GL_INVALID_VALUE, );
  Framebuffer& fb = ctx->fb;
  if (!fb.back.data) return;
  int x0, y0, x1, y1;
  drawable_rect(ctx, &x0, &y0, &x1, &y1);
  if (x0 >= x1 || y0 >= y1) return;
  // colour, depth and stencil: one queued job (raster_queue.h), in order
  // with the triangles around it
  const bool do_color = (mask & GL_COLOR_BUFFER_BIT) != 0;
  const bool do_depth = (mask & GL_DEPTH_BUFFER_BIT) && fb.has_depth() && ctx->depth.mask;
  const bool do_stencil = (mask & GL_STENCIL_BUFFER_BIT) && fb.has_stencil();
  if (do_color || do_depth || do_stencil) {
    ClearJob& c = queue_rect_job(ctx, false, x0, y0, x1, y1)->clear;
    c.do_color = do_color;
    c.nbuf = 0;
    if (do_color) {
      FragmentState fs = make_fragment_state(ctx, false);
      for (int i = 0; i < fs.nbuffers; ++i) c.buf[c.nbuf++] = *fs.buffers[i];
      for (int k = 0; k < 4; ++k) {
        c.color[k] = float_to_u8(ctx->color.clear_color[k]);
        c.mask[k] = ctx->color.color_mask[k];
      }
      c.all_channels = c.mask[0] && c.mask[1] && c.mask[2] && c.mask[3];
    }
    c.do_depth = do_depth;
    c.depth = do_depth ? fb.depth.data() : nullptr;
    c.z = depth_to_u24(ctx->depth.clear);
    c.do_stencil = do_stencil;
    c.stencil = do_stencil ? fb.stencil.data() : nullptr;
    c.smask = static_cast<uint8_t>(ctx->stencil.face[0].write_mask);
    c.sval = static_cast<uint8_t>(ctx->stencil.clear) & c.smask;
    c.width = fb.width;
    queue_submit(ctx);
  }
  if ((mask & GL_ACCUM_BUFFER_BIT) && !fb.accum.empty()) {
    raster_flush(ctx);
    int16_t v[4];
    for (int k = 0; k < 4; ++k) v[k] = static_cast<int16_t>(std::lround(ctx->accum.clear[k] * 32767.0f));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (int k = 0; k < 4; ++k) fb.accum[(static_cast<size_t>(y) * fb.width + x) * 4 + k] = v[k];
  }
}

void glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels) {
  SGL_OUTSIDE_BEGIN();
  raster_flush(ctx);
  // part 3: every format/type, pack state and pixel transfer (draw_pixels.cpp)
  if (format != GL_RGBA || type != GL_UNSIGNED_BYTE || ctx->pixel_mode.transfer.map_color ||
      ctx->pixel_mode.transfer.scale[0] != 1.0f || ctx->pixel_mode.transfer.scale[1] != 1.0f ||
      ctx->pixel_mode.transfer.scale[2] != 1.0f || ctx->pixel_mode.transfer.scale[3] != 1.0f ||
      ctx->pixel_mode.transfer.bias[0] != 0.0f || ctx->pixel_mode.transfer.bias[1] != 0.0f ||
      ctx->pixel_mode.transfer.bias[2] != 0.0f || ctx->pixel_mode.transfer.bias[3] != 0.0f) {
    read_pixels(ctx, x, y, w, h, format, type, pixels);
    return;
  }
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  int ncomp = 0;
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: case GL_COLOR_INDEX: ncomp = 1; break;
    case GL_LUMINANCE_ALPHA: ncomp = 2; break;
    case GL_RGB: case GL_BGR: ncomp = 3; break;
    case GL_RGBA: case GL_BGRA: ncomp = 4; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  int tsize = 0;
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: tsize = 1; break;
    case GL_UNSIGNED_SHORT: case GL_SHORT: tsize = 2; break;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: tsize = 4; break;
    case GL_BITMAP:
      if (format != GL_STENCIL_INDEX && format != GL_COLOR_INDEX) SGL_ERROR(GL_INVALID_ENUM, );
      SGL_ERROR(GL_INVALID_OPERATION, );  // bitmap packing: part 3
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      SGL_ERROR(GL_INVALID_OPERATION, );  // packed pixel types: part 3 (pixel path)
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  Framebuffer& fb = ctx->fb;
  if (format == GL_COLOR_INDEX) SGL_ERROR(GL_INVALID_OPERATION, );  // RGBA context
  if (format == GL_DEPTH_COMPONENT && !fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (format == GL_STENCIL_INDEX && !fb.has_stencil()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!fb.back.data || w == 0 || h == 0) return;
  const ColorBuffer* src = nullptr;
  GLenum rb = ctx->pixel_mode.read_buffer;
  src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? &fb.front_buffer() : &fb.back;

  const PixelStore& ps = ctx->pixel_store.pack;
  const int row_pixels = ps.row_length > 0 ? ps.row_length : w;
  size_t row_bytes = static_cast<size_t>(row_pixels) * ncomp * tsize;
  if (tsize < ps.alignment) row_bytes = (row_bytes + ps.alignment - 1) / ps.alignment * ps.alignment;
  uint8_t* base = static_cast<uint8_t*>(pixels) + static_cast<size_t>(ps.skip_rows) * row_bytes +
                  static_cast<size_t>(ps.skip_pixels) * ncomp * tsize;
  const bool is_index = format == GL_STENCIL_INDEX;
  for (int j = 0; j < h; ++j) {
    int sy = y + j;
    if (sy < 0 || sy >= fb.height) continue;
    uint8_t* row = base + static_cast<size_t>(j) * row_bytes;
    for (int i = 0; i < w; ++i) {
      int sx = x + i;
      if (sx < 0 || sx >= fb.width) continue;
      uint8_t* out = row + static_cast<size_t>(i) * ncomp * tsize;
      if (format == GL_RGBA && type == GL_UNSIGNED_BYTE) {
        src->read(sx, sy, out);  // alpha 255 without alpha bits
        continue;
      }
      double comp[4];
      if (format == GL_DEPTH_COMPONENT) {
        comp[0] = double(*fb.depth_at(sx, sy)) / double(kDepthMax);
      } else if (format == GL_STENCIL_INDEX) {
        comp[0] = *fb.stencil_at(sx, sy);
      } else {
        uint8_t p[4];
        src->read(sx, sy, p);
        double r = p[0] / 255.0, g = p[1] / 255.0, b = p[2] / 255.0, a = p[3] / 255.0;
        switch (format) {
          case GL_RED: comp[0] = r; break;
          case GL_GREEN: comp[0] = g; break;
          case GL_BLUE: comp[0] = b; break;
          case GL_ALPHA: comp[0] = a; break;
          case GL_LUMINANCE: comp[0] = std::min(1.0, r + g + b); break;
          case GL_LUMINANCE_ALPHA: comp[0] = std::min(1.0, r + g + b); comp[1] = a; break;
          case GL_RGB: comp[0] = r; comp[1] = g; comp[2] = b; break;
          case GL_BGR: comp[0] = b; comp[1] = g; comp[2] = r; break;
          case GL_RGBA: comp[0] = r; comp[1] = g; comp[2] = b; comp[3] = a; break;
          default: comp[0] = b; comp[1] = g; comp[2] = r; comp[3] = a; break;  // BGRA
        }
      }
      for (int k = 0; k < ncomp; ++k) {
        double c = comp[k];
        uint8_t* o = out + k * tsize;
        union {
          uint8_t u8;
          int8_t s8;
          uint16_t u16;
          int16_t s16;
          uint32_t u32;
          int32_t s32;
          float f;
        } v;
        switch (type) {
          case GL_UNSIGNED_BYTE: v.u8 = is_index ? uint8_t(c) : uint8_t(std::lround(c * 255.0)); break;
          case GL_BYTE: v.s8 = is_index ? int8_t(c) : int8_t(std::lround((c * 255.0 - 1.0) / 2.0)); break;
          case GL_UNSIGNED_SHORT: v.u16 = is_index ? uint16_t(c) : uint16_t(std::lround(c * 65535.0)); break;
          case GL_SHORT: v.s16 = is_index ? int16_t(c) : int16_t(std::lround((c * 65535.0 - 1.0) / 2.0)); break;
          case GL_UNSIGNED_INT: v.u32 = is_index ? uint32_t(c) : uint32_t(std::llround(c * 4294967295.0)); break;
          case GL_INT: v.s32 = is_index ? int32_t(c) : int32_t(std::llround((c * 4294967295.0 - 1.0) / 2.0)); break;
          default: v.f = float(c); break;
        }
        std::memcpy(o, &v, tsize);
        if (ps.swap_bytes && tsize > 1) std::reverse(o, o + tsize);
      }
    }
  }
}

}  // extern "C"
