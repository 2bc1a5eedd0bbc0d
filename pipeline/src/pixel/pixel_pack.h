// The one packer and unpacker of client pixel memory: every format and type
// of GL 2.1 (tables 3.5-3.11, the packed types and their _REV forms, BGR/BGRA,
// GL_BITMAP), GL_RG (ARB_texture_rg), GL_ABGR_EXT, GL_HALF_FLOAT and the
// packed float types of EXT_packed_float and EXT_texture_shared_exponent, under the whole pixel-store state (3.6.4 unpacking, 4.3.2
// packing). glTexImage*/glTexSubImage*/glGetTexImage (texture_image.cpp),
// glDrawPixels/glReadPixels (pixel_transfer.cpp's unpack_image/pack_image) and
// glBitmap all go through it.
//
//   ClientImage im{ctx->pixel_store.unpack, w, h, 1, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV};
//   unpack_pixels(im, data, 4, rgba);                         // RGBA floats
//   pack_pixels(im, rgba, 4, LuminanceFrom::kRgbSum, out);    // and back
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "main/context.h"

namespace sgl {

int format_components(GLenum format);  // 0: not a pixel format
// GL_NO_ERROR, GL_INVALID_ENUM (unknown format/type) or GL_INVALID_OPERATION
// (packed type with a format of the wrong size, GL_BITMAP with a non-index format).
GLenum validate_pixel_format_type(GLenum format, GLenum type);

// The integer pixel formats of EXT_texture_integer and GL 3.0 (table 3.6:
// GL_RED_INTEGER ... GL_BGRA_INTEGER, GL_RG_INTEGER, GL_LUMINANCE_INTEGER_EXT,
// GL_LUMINANCE_ALPHA_INTEGER_EXT): the colour format of the same components,
// 0 for every other format. Only the texture image commands take them
// (validate_pixel_format_type, the rule of glDrawPixels/glReadPixels,
// refuses them: soft has no integer colour buffers).
GLenum integer_format_color_format(GLenum format);
// GL_NO_ERROR, GL_INVALID_ENUM (not an integer format, or a float, half,
// packed float or depth-stencil type: GL 3.0 3.7.2) or GL_INVALID_OPERATION
// (a packed type with a format of the wrong size).
GLenum validate_integer_format_type(GLenum format, GLenum type);

// Bytes from one row to the next, per GL 2.1 section 3.6.4 (row length,
// alignment; GL_BITMAP rows in bits).
size_t pixel_row_bytes(const PixelStore& ps, int w, GLenum format, GLenum type);

// width x height x depth groups of format/type in client memory, addressed
// by store (row length, alignment, skips; image height and skip images step
// from one image to the next and are applied whatever the depth: callers
// that must ignore them clear them in their copy).
struct ClientImage {
  PixelStore store;
  int width = 0, height = 0, depth = 1;
  GLenum format = 0, type = 0;
};

// Client memory -> `stride` floats a group (1 or 4), groups in memory order
// (x fastest, then y, then z). Colour formats give R, G, B, A in a 4-float
// group, normalized (table 2.9), missing components 0, 0, 0, 1 and luminance
// copied to R, G and B. DEPTH_COMPONENT gives the normalized depth, the index
// formats (COLOR_INDEX, STENCIL_INDEX, GL_BITMAP too) the integer index, in
// the group's first float (the rest of a 4-float group: 0, 0, 1).
void unpack_pixels(const ClientImage& im, const void* data, int stride, float* out);
// The same in doubles: every integer element of the client's 32-bit types
// is kept exactly (c / (2^32 - 1) in a float is not).
void unpack_pixels(const ClientImage& im, const void* data, int stride, double* out);

// The groups of an integer pixel format (not normalized): 4 integers a
// group, R G B A, missing components 0, 0, 0, 1, luminance copied to R, G, B.
void unpack_integer_pixels(const ClientImage& im, const void* data, int64_t* out);
// The reverse (L from R): each component clamped to the type's range (the
// packed types': 0 to the field's largest value).
void pack_integer_pixels(const ClientImage& im, const int64_t* in, void* data);

// How a colour group becomes the L of LUMINANCE/LUMINANCE_ALPHA when packing:
// glReadPixels sums R + G + B (clamped, GL 2.1 4.3.2 "Conversion to L");
// glGetTexImage takes R, the component a luminance texture keeps (table 6.1).
enum class LuminanceFrom { kRgbSum, kRed };

// Whether colour components are clamped to [0, 1] before conversion
// (glReadPixels of a fixed-point framebuffer) or keep their range, each type
// saturating as it converts (glGetTexImage: float and signed normalized
// textures, GL 3.0 4.3.2 / 6.1.4).
enum class ColorClamp { kToUnit, kByType };

// The reverse: `stride` floats a group -> client memory. Colour components
// are clamped to [0, 1] and converted (table 4.7 for the normalized types,
// rounded to the nearest); depth is converted without clamping (integer
// types saturate), indices are floored and wrap to the type. GL_BITMAP
// writes bit 0 of the index. Bytes of client memory outside the groups are
// left as they were.
void pack_pixels(const ClientImage& im, const float* in, int stride, LuminanceFrom lum, void* data,
                 ColorClamp clamp = ColorClamp::kToUnit);

// The encodings of GL_HALF_FLOAT (to nearest even, infinity past the largest
// half), GL_UNSIGNED_INT_10F_11F_11F_REV (R11F_G11F_B10F) and
// GL_UNSIGNED_INT_5_9_9_9_REV (RGB9_E5), also the storage of those texture
// formats (texture/texture_format.cpp).
uint16_t float_to_half(float f);
float half_to_float(uint16_t h);
uint32_t pack_r11g11b10f(const float rgb[3]);
void unpack_r11g11b10f(uint32_t word, float rgb[3]);
uint32_t pack_rgb9e5(const float rgb[3]);
void unpack_rgb9e5(uint32_t word, float rgb[3]);

// Bytes of client memory from the start of the data to the end of im's last
// group (0 for an empty image): what a pixel buffer must hold.
size_t client_image_bytes(const ClientImage& im);
// The client memory a command reads im from: `*pixels`, or, while a buffer
// is bound to GL_PIXEL_UNPACK_BUFFER, that offset in the buffer; false (and
// GL_INVALID_OPERATION) when the buffer is mapped or too small.
bool unpack_source(Context* ctx, const ClientImage& im, const void** pixels);
// The same for a command that writes im (GL_PIXEL_PACK_BUFFER).
bool pack_destination(Context* ctx, const ClientImage& im, void** pixels);

// Bitmap (GL_BITMAP, one bit per pixel) to one byte (0/1) per pixel, for glBitmap.
std::vector<uint8_t> unpack_bitmap(const PixelStore& ps, int w, int h, const void* data);

}  // namespace sgl
