// glAccum (GL 1.5 section 4.2.4). The accumulation buffer keeps signed
// 16-bit components (framebuffer.h) for the range [-1, 1], value v stored as
// round(v * 32767), the scale glClear uses for GL_ACCUM_BUFFER_BIT. Every
// operation is limited to the scissor box; GL_RETURN writes to the draw
// buffers under the colour mask only (no other fragment operation).
#include <algorithm>
#include <cmath>

#include "display_list.h"
#include "raster_queue.h"
#include "fragment.h"
#include "raster.h"

using namespace sgl;

namespace {

constexpr float kAccumScale = 32767.0f;

int16_t to_accum(float v) {
  float s = std::clamp(v, -1.0f, 1.0f) * kAccumScale;
  return static_cast<int16_t>(std::lround(s));
}

}  // namespace

extern "C" {

void glAccum(GLenum op, GLfloat value) {
  SGL_DLIST(glAccum(op, value));
  SGL_OUTSIDE_BEGIN();
  raster_flush(ctx);
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    SGL_ERROR(GL_INVALID_ENUM, );
  Framebuffer& fb = ctx->fb;
  if (fb.accum.empty()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!fb.back.data) return;
  int x0, y0, x1, y1;
  drawable_rect(ctx, &x0, &y0, &x1, &y1);
  GLenum rb = ctx->pixel_mode.read_buffer;
  const ColorBuffer* src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? &fb.front : &fb.back;
  FragmentState fs = make_fragment_state(ctx, false);
  const bool* mask = ctx->color.color_mask;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      int16_t* a = &fb.accum[(static_cast<size_t>(y) * fb.width + x) * 4];
      switch (op) {
        case GL_ACCUM:
        case GL_LOAD: {
          const uint8_t* p = src->pixel(x, y);
          for (int k = 0; k < 4; ++k) {
            float c = value * (p[k] / 255.0f);
            a[k] = to_accum(op == GL_LOAD ? c : a[k] / kAccumScale + c);
          }
          break;
        }
        case GL_ADD:
          for (int k = 0; k < 4; ++k) a[k] = to_accum(a[k] / kAccumScale + value);
          break;
        case GL_MULT:
          for (int k = 0; k < 4; ++k) a[k] = to_accum(a[k] / kAccumScale * value);
          break;
        default:  // GL_RETURN
          for (int bi = 0; bi < fs.nbuffers; ++bi) {
            uint8_t* px = fs.buffers[bi]->pixel(x, y);
            for (int k = 0; k < 4; ++k)
              if (mask[k]) px[k] = float_to_u8(a[k] / kAccumScale * value);
          }
          break;
      }
    }
}

}  // extern "C"
