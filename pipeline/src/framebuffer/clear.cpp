// glClear (honouring scissor, colour mask, depth mask and stencil write mask).
// glReadPixels is in pixel/draw_pixels.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "framebuffer/framebuffer_object.h"
#include "main/context.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "main/display_list.h"

using namespace sgl;

extern "C" {

void glClear(GLbitfield mask) {
  SGL_DLIST(glClear(mask));
  SGL_OUTSIDE_BEGIN();
  if (mask & ~(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
    SGL_ERROR(GL_INVALID_VALUE, );
  if (!draw_framebuffer_complete(ctx)) return;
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

}  // extern "C"
