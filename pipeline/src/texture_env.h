// Texture environments and texture application (GL 1.5 3.8.13): the
// REPLACE/MODULATE/DECAL/BLEND/ADD functions of table 3.22 per base format,
// GL_COMBINE (table 3.23/3.24) with the TEXTUREn crossbar, and the
// per-fragment texturing stage that runs every enabled unit in order.
// DECAL on ALPHA/LUMINANCE/LUMINANCE_ALPHA/INTENSITY textures is undefined
// in GL 1.5; here it passes the incoming fragment colour through.
//
//   Vec4 c = apply_texturing(ops.env, fs, frag, frag.color);  // before colour sum and fog
#pragma once
#include "context.h"
#include "fragment.h"

namespace sgl {

// Chooses each unit's texture once per primitive (null: the unit is off);
// true when any unit textures.
bool choose_textures(Context* ctx, TextureObject** tex, int* target);

// Texturing of one fragment: returns the colour after the last unit.
// env[u]: unit u's environment.
Vec4 apply_texturing(const TexEnvState* const* env, const FragmentState& fs, const Fragment& f, const Vec4& primary);

// Table 3.22: cf incoming, ct texture (expanded per table 3.15), cc env colour.
Vec4 texture_function(GLenum mode, GLenum base_format, const Vec4& cf, const Vec4& ct, const Vec4& cc);

// GL_COMBINE. unit_tex[n]/unit_ok[n]: colour of unit n's texture (crossbar).
Vec4 texture_combine(const TexEnvState& env, const Vec4& tex, const Vec4& previous, const Vec4& primary,
                     const Vec4* unit_tex, const bool* unit_ok);

}  // namespace sgl
