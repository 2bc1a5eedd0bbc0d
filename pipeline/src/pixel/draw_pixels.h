// glDrawPixels / glCopyPixels / glReadPixels (draw_pixels.cpp).
#pragma once
#include "pixel/pixel_transfer.h"

namespace sgl {

// Rasterizes a transferred pixel rectangle at the raster position with the
// pixel zoom (GL 1.5 section 3.6.5 "Final Conversion" and 3.6.4
// rasterization): colour and depth images become fragments through
// texturing, fog and the per-fragment operations; stencil images are written
// under the scissor and the stencil write mask.
void draw_pixel_image(Context* ctx, const PixelImage& img);

// glReadPixels in full (validation, transfer, pack; GL_RGBA/GL_UNSIGNED_BYTE
// without pixel transfer copied directly).
void read_pixels(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels);

// Reads a rectangle of the read buffer (colour), depth or stencil into img
// without pixel transfer; pixels outside the window are left 0.
// as_pixels: as glReadPixels reads colour (ColorBuffer::read_as_pixels),
// else as glCopyPixels does (ColorBuffer::read).
void read_framebuffer(Context* ctx, int x, int y, int w, int h, PixelKind kind, PixelImage* img, bool as_pixels);

}  // namespace sgl
