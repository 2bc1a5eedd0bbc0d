// Texture objects and image uploads (GL 1.5 sections 3.8.1-3.8.12):
// glGen/Bind/DeleteTextures, glTexImage*/glTexSubImage*/glCopyTex*,
// glTexParameter, glGetTex{Image,Parameter,LevelParameter}, and the pixel
// unpack/pack conversions they use (every GL 1.5 format and type, packed
// types included, the full pixel-store state). The colour pixel transfer of
// 3.6.5 (scale, bias, MAP_COLOR: part 3's apply_color_transfer) is applied
// to uploads and copies; depth scale/bias is not.
//
//   TextureObject* t = effective_texture(ctx, unit, &target); // null: unit off
//   unpack_image(ps, w, h, d, GL_RGB, GL_UNSIGNED_BYTE, data, rgba_out);
#pragma once
#include "main/context.h"

namespace sgl {

// GL_TEXTURE_1D.. -> kTex1D..; cube faces and proxies map to their target.
int texture_target_index(GLenum target);

// The object bound to target index t on unit u (the default object for 0).
TextureObject* bound_texture(Context* ctx, int unit, int t);

// The texture that unit u samples, or null when no target is enabled or the
// enabled one is incomplete (GL 1.5 3.8.10: texturing is then disabled).
// *target gets the target index (cube > 3D > 2D > 1D).
TextureObject* effective_texture(Context* ctx, int unit, int* target);

// Recomputes t->complete and t->max_level_used if t->dirty.
void update_completeness(TextureObject* t);

// Base internal format of an internal format (1..4, base and sized, the
// generic compressed names), 0 if not a GL 1.5 internal format.
GLenum base_internal_format(GLenum internal_format);

// Client memory <-> RGBA floats. format/type validated by check_format_type.
GLenum check_format_type(GLenum format, GLenum type);  // GL_NO_ERROR or the error
void unpack_image(const PixelStore& ps, int w, int h, int d, GLenum format, GLenum type, const void* data,
                  float* rgba);
void pack_image(const PixelStore& ps, int w, int h, int d, GLenum format, GLenum type, const float* rgba,
                void* data);

// Regenerates levels base+1..q from the base level (GL_GENERATE_MIPMAP),
// 2x2(x2) box filter.
void generate_mipmaps(TextureObject* t, int face);

}  // namespace sgl
