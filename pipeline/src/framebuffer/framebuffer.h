// The window-system framebuffer of a context: the caller's RGBA8 buffer is the
// back colour buffer, the front colour buffer, depth (24 bits kept in a
// uint32), stencil (uint8) and accumulation (int16 RGBA) are owned here.
// Pixel (x, y) is in GL window coordinates (y = 0 is the bottom row).
//
// A window framebuffer may have no alpha bits (SOFTGL_ALPHA_BITS 0 in
// OSMesaCreateContextAttribs): its colour buffers keep 4 bytes a pixel and
// everything writes them as usual, but the stored alpha byte is "don't care"
// and every read of such a buffer sees alpha 1.0 (ColorBuffer::read,
// blend_pixel's dst_alpha argument, glAccum's source rows), as on a visual
// without alpha. The rasterizers' writes are unchanged, so no span loop pays.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framebuffer/pixel_alloc.h"

namespace sgl {

constexpr uint32_t kDepthMax = 0xFFFFFFu;  // 24-bit depth

struct ColorBuffer {
  uint8_t* data = nullptr;  // RGBA8
  int stride = 0;           // bytes per row
  bool y_up = true;         // true: row 0 in memory is y = 0
  bool alpha = true;        // false: no alpha bits, the stored alpha is don't care, reads give 255
  // The base format of a framebuffer object's texture attachment of base
  // ALPHA, LUMINANCE, LUMINANCE_ALPHA or INTENSITY (0 otherwise): L and I
  // are kept in R, and reads see them as Mesa's do (read, read_as_pixels).
  // Drawing writes the four bytes as usual: the components the format lacks
  // are don't care, as alpha is without alpha bits (L and I have none).
  uint16_t base = 0;
  int height = 0;
  uint8_t* pixel(int x, int y) const {
    int row = y_up ? y : (height - 1 - y);
    return data + static_cast<ptrdiff_t>(row) * stride + x * 4;
  }
  // The pixel as a read of the buffer sees it (glReadPixels, glCopyPixels,
  // glCopyTexImage*): the stored bytes, alpha 255 without alpha bits.
  // A luminance, intensity or alpha attachment reads as a texture of its
  // format samples: (L, L, L, 1), (I, I, I, I), (0, 0, 0, A), (L, L, L, A)
  // (glCopyPixels, glCopyTexImage*, glBlitFramebuffer, as Mesa).
  void read(int x, int y, uint8_t out[4]) const {
    const uint8_t* p = pixel(x, y);
    out[0] = p[0];
    out[1] = p[1];
    out[2] = p[2];
    out[3] = alpha ? p[3] : 255;
    if (base) expand_base(out, false);
  }
  // The pixel as glReadPixels sees it: L and I in R, G and B 0 ((L, 0, 0, 1),
  // (0, 0, 0, A), (L, 0, 0, A); GL 3.0 table 4.? of Mesa's readpixels).
  void read_as_pixels(int x, int y, uint8_t out[4]) const {
    const uint8_t* p = pixel(x, y);
    out[0] = p[0];
    out[1] = p[1];
    out[2] = p[2];
    out[3] = alpha ? p[3] : 255;
    if (base) expand_base(out, true);
  }
  void expand_base(uint8_t out[4], bool as_pixels) const;
};

struct Framebuffer {
  int width = 0, height = 0;
  ColorBuffer back;  // the caller's buffer
  PixelVector<uint8_t> front_store;
  ColorBuffer front;             // internal: use front_buffer()
  bool front_lazy = false;       // front_store not allocated yet (a window framebuffer's front)
  PixelVector<uint32_t> depth;   // empty when there is no depth buffer
  PixelVector<uint8_t> stencil;  // empty when there is no stencil buffer
  PixelVector<int16_t> accum;    // empty when there is no accumulation buffer

  bool has_depth() const { return !depth.empty(); }
  bool has_stencil() const { return !stencil.empty(); }
  uint32_t* depth_at(int x, int y) { return &depth[static_cast<size_t>(y) * width + x]; }
  uint8_t* stencil_at(int x, int y) { return &stencil[static_cast<size_t>(y) * width + x]; }

  // The front colour buffer, allocated (black) at its first use: most
  // programs never draw to it, and fresh memory costs page faults.
  ColorBuffer& front_buffer() {
    if (front_lazy) {
      front_store.assign(static_cast<size_t>(width) * height * 4, 0);
      front.data = front_store.data();
      front_lazy = false;
    }
    return front;
  }

  // (Re)binds the caller's buffer; reallocates owned buffers when the size
  // changes. want_alpha false: back and front have no alpha bits (above).
  void bind(void* user, int w, int h, int row_length, bool y_up, bool want_alpha, bool want_depth, bool want_stencil,
            bool want_accum);
  void set_layout(int row_length, bool y_up);
};

}  // namespace sgl
