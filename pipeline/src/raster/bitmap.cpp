// glBitmap (GL 1.5 section 3.7): each set bit becomes a fragment at
// (floor(xr - xo) + i, floor(yr - yo) + j) with the raster position's z,
// colour, texture coordinates and distance, through the per-fragment
// operations; then the raster position moves by (xmove, ymove). Nothing
// happens at all when the raster position is invalid.
//
// The floor gets a 1e-4 allowance: a raster position computed through the
// matrices as 9.99999 for an intended 10 would otherwise draw GLUT's glyphs
// one pixel off (Mesa rounds the same way).
#include <cmath>

#include "main/display_list.h"
#include "raster/fragment_ops.h"
#include "pixel/pixel_pack.h"
#include "pixel/pixel_transfer.h"
#include "raster/raster.h"
#include "main/select_feedback.h"

using namespace sgl;

static void bitmap_unpacked(GLsizei w, GLsizei h, float xo, float yo, float xm, float ym,
                            const std::vector<uint8_t>& bits) {
  SGL_OUTSIDE_BEGIN();  // also when a display list runs it inside glBegin
  RasterPos& rp = ctx->current.raster;
  if (!rp.valid) return;
  if (ctx->render_mode.mode == GL_FEEDBACK) {
    feedback_raster_token(ctx, GL_BITMAP_TOKEN);
  } else if (ctx->render_mode.mode == GL_RENDER && ctx->fb.back.data && w > 0 && h > 0) {
    constexpr float kEps = 1e-4f;
    const float fx = std::floor(rp.win[0] - xo + kEps), fy = std::floor(rp.win[1] - yo + kEps);
    // a corner beyond +-2^30 (or NaN: a huge or invalid origin) covers no
    // pixel of any drawable, and would not convert to int
    constexpr float kFar = 1073741824.0f;
    if (!(std::fabs(fx) < kFar && std::fabs(fy) < kFar)) {
      rp.win[0] += xm;
      rp.win[1] += ym;
      return;
    }
    const int bx = static_cast<int>(fx);
    const int by = static_cast<int>(fy);
    int rx0, ry0, rx1, ry1;
    drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
    FragmentState fs = make_fragment_state(ctx, false);
    watch_primitive(ctx, SOFTGL_FRAGMENT_BITMAP);
    FragmentSink put(ctx, fs);
    Fragment f;
    f.z = rp.win[2];
    f.color = rp.color;
    f.secondary = rp.secondary;
    for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = rp.texcoord[u];
    f.fogcoord = rp.distance;
    for (int j = 0; j < h; ++j) {
      int y = by + j;
      if (y < ry0 || y >= ry1) continue;
      for (int i = 0; i < w; ++i) {
        int x = bx + i;
        if (x < rx0 || x >= rx1 || !bits[size_t(j) * w + i]) continue;
        f.x = x;
        f.y = y;
        put(f);
      }
    }
  }
  rp.win[0] += xm;
  rp.win[1] += ym;
}

extern "C" {

void glBitmap(GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym, const GLubyte* bitmap) {
  SGL_GET_CTX();
  if (ctx->in_begin && !dlist_active(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ClientImage source{ctx->pixel_store.unpack, w, h, 1, GL_COLOR_INDEX, GL_BITMAP};
  source.store.skip_images = 0;
  const void* data = bitmap;
  if (!unpack_source(ctx, source, &data)) return;
  bitmap = static_cast<const GLubyte*>(data);
  // The bitmap is unpacked now, also when compiling into a list.
  std::vector<uint8_t> bits = unpack_bitmap(ctx->pixel_store.unpack, w, h, bitmap);
  if (dlist_active(ctx)) {
    dlist_record(ctx, [=]() { bitmap_unpacked(w, h, xo, yo, xm, ym, bits); });
    return;
  }
  bitmap_unpacked(w, h, xo, yo, xm, ym, bits);
}

}  // extern "C"
