// Texture environments and texture application (GL 1.5 3.8.13): the
// REPLACE/MODULATE/DECAL/BLEND/ADD functions of table 3.22 per base format,
// GL_COMBINE (table 3.23/3.24) with the TEXTUREn crossbar, and the
// per-fragment texturing stage that runs every enabled unit in order.
// DECAL on ALPHA/LUMINANCE/LUMINANCE_ALPHA/INTENSITY textures is undefined
// in GL 1.5; here it passes the incoming fragment colour through.
//
//   Vec4 c = apply_texturing(ops.env, fs, frag, frag.color);  // before colour sum and fog
#pragma once
#include "main/context.h"
#include "raster/fragment_ops.h"

namespace sgl {

// Texturing of one fragment: returns the colour after the last unit.
// env[u]: unit u's environment.
Vec4 apply_texturing(const TexEnvState* const* env, const FragmentState& fs, const Fragment& f, const Vec4& primary);

// Table 3.22: cf incoming, ct texture (expanded per table 3.15), cc env
// colour (inline: the textured span loops inline it).
inline Vec4 clamp4(const Vec4& v) { return vec4(clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])); }

__attribute__((always_inline)) inline Vec4 texture_function(GLenum mode, GLenum base, const Vec4& cf, const Vec4& ct,
                                                            const Vec4& cc) {
  Vec4 r = cf;
  const bool has_rgb = base != GL_ALPHA;
  const bool has_alpha = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY || base == GL_RGBA;
  switch (mode) {
    case GL_REPLACE:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r[k] = ct[k];
      if (has_alpha) r[3] = ct[3];
      break;
    case GL_MODULATE:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r[k] = cf[k] * ct[k];
      if (has_alpha) r[3] = cf[3] * ct[3];
      break;
    case GL_DECAL:
      if (base == GL_RGB) {
        for (int k = 0; k < 3; ++k) r[k] = ct[k];
      } else if (base == GL_RGBA) {
        for (int k = 0; k < 3; ++k) r[k] = cf[k] * (1.0f - ct[3]) + ct[k] * ct[3];
      }
      break;
    case GL_BLEND:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r[k] = cf[k] * (1.0f - ct[k]) + cc[k] * ct[k];
      if (base == GL_INTENSITY) r[3] = cf[3] * (1.0f - ct[3]) + cc[3] * ct[3];
      else if (has_alpha) r[3] = cf[3] * ct[3];
      break;
    case GL_ADD:
      if (has_rgb)
        for (int k = 0; k < 3; ++k) r[k] = cf[k] + ct[k];
      if (base == GL_INTENSITY) r[3] = cf[3] + ct[3];
      else if (has_alpha) r[3] = cf[3] * ct[3];
      break;
    default: break;
  }
  return clamp4(r);
}

// GL_COMBINE. unit_tex[n]/unit_ok[n]: colour of unit n's texture (crossbar).
Vec4 texture_combine(const TexEnvState& env, const Vec4& tex, const Vec4& previous, const Vec4& primary,
                     const Vec4* unit_tex, const bool* unit_ok);

}  // namespace sgl
