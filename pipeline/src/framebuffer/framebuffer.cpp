#include "framebuffer/framebuffer.h"

#include <GL/gl.h>

namespace sgl {

void ColorBuffer::expand_base(uint8_t out[4], bool as_pixels) const {
  const uint8_t l = out[0];
  switch (base) {
    case GL_ALPHA: out[0] = out[1] = out[2] = 0; break;
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:  // alpha: 255 for L (no alpha bits), the stored one for LA
      out[1] = out[2] = as_pixels ? 0 : l;
      break;
    case GL_INTENSITY:
      out[1] = out[2] = as_pixels ? 0 : l;
      out[3] = as_pixels ? 255 : l;
      break;
    default: break;
  }
}

void Framebuffer::bind(void* user, int w, int h, int row_length, bool y_up, bool want_alpha, bool want_depth,
                       bool want_stencil, bool want_accum) {
  bool resized = (w != width || h != height);
  width = w;
  height = h;
  back.data = static_cast<uint8_t*>(user);
  back.height = h;
  set_layout(row_length, y_up);
  size_t n = static_cast<size_t>(w) * h;
  if (resized || (!front_lazy && front_store.size() != n * 4)) {
    PixelVector<uint8_t>().swap(front_store);
    front_lazy = true;
    depth.assign(want_depth ? n : 0, 0);
    stencil.assign(want_stencil ? n : 0, 0);
    accum.assign(want_accum ? n * 4 : 0, 0);
  }
  front.data = front_lazy ? nullptr : front_store.data();
  front.stride = w * 4;
  front.y_up = true;
  front.height = h;
  back.alpha = front.alpha = want_alpha;
}

void Framebuffer::set_layout(int row_length, bool y_up) {
  back.stride = (row_length > 0 ? row_length : width) * 4;
  back.y_up = y_up;
}

}  // namespace sgl
