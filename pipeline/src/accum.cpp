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

}  // namespace

void run_accum(const AccumJob& j, int x0, int y0, int x1, int y1) {
  const float value = j.value;
  for (int y = y0; y < y1; ++y) {
    int16_t* a = &j.accum[(static_cast<size_t>(y) * j.width + x0) * 4];
    switch (j.op) {
      case GL_ACCUM: {
        const uint8_t* p = j.src.pixel(x0, y);
        for (int i = 0; i < (x1 - x0) * 4; ++i) a[i] = to_accum(a[i] / kAccumScale + value * (p[i] / 255.0f));
        break;
      }
      case GL_LOAD: {
        const uint8_t* p = j.src.pixel(x0, y);
        for (int i = 0; i < (x1 - x0) * 4; ++i) a[i] = to_accum(value * (p[i] / 255.0f));
        break;
      }
      case GL_ADD:
        for (int i = 0; i < (x1 - x0) * 4; ++i) a[i] = to_accum(a[i] / kAccumScale + value);
        break;
      case GL_MULT:
        for (int i = 0; i < (x1 - x0) * 4; ++i) a[i] = to_accum(a[i] / kAccumScale * value);
        break;
      default:  // GL_RETURN
        for (int bi = 0; bi < j.ndst; ++bi) {
          uint8_t* px = j.dst[bi].pixel(x0, y);
          for (int i = 0; i < (x1 - x0) * 4; ++i)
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
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    SGL_ERROR(GL_INVALID_ENUM, );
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
  j.src = (rb == GL_FRONT || rb == GL_FRONT_LEFT || rb == GL_LEFT) ? fb.front : fb.back;
  j.ndst = fs.nbuffers;
  for (int i = 0; i < fs.nbuffers; ++i) j.dst[i] = *fs.buffers[i];
  for (int k = 0; k < 4; ++k) j.mask[k] = ctx->color.color_mask[k];
  queue_submit(ctx);
}

}  // extern "C"
