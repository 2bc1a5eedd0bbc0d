// The pixel path shared by glDrawPixels, glReadPixels, glCopyPixels and
// glBitmap (GL 1.5 sections 3.6, 3.7, 4.3): unpacking client memory with the
// unpack state into components, pixel transfer (scale and bias, index shift
// and offset, pixel maps), and packing components into client memory with
// the pack state (both through pixel_pack.h).
//
//   PixelImage img;
//   GLenum err = validate_pixel_format_type(format, type);
//   unpack_image(ctx->pixel_store.unpack, w, h, format, type, data, &img);
//   apply_pixel_transfer(ctx, &img);          // colour rows now RGBA in [0, 1]
#pragma once
#include <cstdint>
#include <vector>

#include "main/context.h"
#include "pixel/pixel_pack.h"

namespace sgl {

enum class PixelKind { Color, Index, Depth, Stencil, DepthStencil };

// A rectangle of pixel groups, row 0 first (the bottom row when drawn).
// Color: 4 floats per pixel (R, G, B, A); Index/Depth/Stencil: 1 float;
// DepthStencil (GL_DEPTH_STENCIL, EXT_packed_depth_stencil): 2, the depth
// then the stencil index.
struct PixelImage {
  int w = 0, h = 0;
  PixelKind kind = PixelKind::Color;
  std::vector<float> v;
  int stride() const { return kind == PixelKind::Color ? 4 : kind == PixelKind::DepthStencil ? 2 : 1; }
};

PixelKind pixel_kind(GLenum format);

// unpack_pixels/pack_pixels (pixel_pack.h) for the pixel path's images.
void unpack_image(const PixelStore& ps, int w, int h, GLenum format, GLenum type, const void* data, PixelImage* out);
// Packs img (kind must fit format) as format/type; colour is clamped to [0, 1]
// and converted (LUMINANCE = R + G + B, clamped) here.
void pack_image(const PixelStore& ps, const PixelImage& img, GLenum format, GLenum type, void* data);

// Pixel transfer of section 3.6.5 for every kind: colour scale/bias and
// MAP_COLOR; index shift/offset, then (RGBA context) I_TO_R.. maps, turning
// Index into Color; stencil shift/offset and MAP_STENCIL; depth scale/bias.
// Colour is clamped to [0, 1] at the end (to_fragments) unless keep_range.
void apply_pixel_transfer(const Context* ctx, PixelImage* img, bool clamp_color);

// Colour part of the above for n RGBA pixels (scale, bias, MAP_COLOR; not
// clamped: the texture's internal format clamps as it stores, to [0, 1],
// [-1, 1] or not at all for float formats, GL 3.0 3.8.1): for texture
// uploads and glCopyTex* (GL 1.5 3.8.1 applies the pixel transfer of 3.6.5
// to texture images too).
void apply_color_transfer(const Context* ctx, float* rgba, size_t n);
// A client image of format GL_COLOR_INDEX (any index type, GL_BITMAP
// included) as n RGBA groups for a texture image: each index shifted and
// offset, then looked up in the I_TO_R, I_TO_G, I_TO_B, I_TO_A maps, as
// 3.6.5 converts colour indices in an RGBA context (GL 2.1 3.8.1: texture
// images take that format).
void unpack_index_as_rgba(const Context* ctx, const ClientImage& im, const void* data, float* rgba, size_t n);
// Whether apply_color_transfer leaves every colour as it is (scale 1, bias 0,
// no colour map).
bool color_transfer_is_identity(const Context* ctx);

}  // namespace sgl
