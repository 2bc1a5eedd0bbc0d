// Texture sampling (GL 1.5 3.8.7-3.8.9, 3.8.14): wrap modes, NEAREST and
// LINEAR filtering, the level of detail and the four mipmap filters, cube
// map face selection, depth comparison. Also the rasterizer-side helpers
// that interpolate texture and fog coordinates per fragment and their
// screen-space derivatives.
//
// Level of detail is computed per pixel (GL 1.5 eq. 3.18 with the exact
// derivatives of the perspective-correct s/q, t/q, r/q at the pixel centre:
// rho = max(|d(u,v,w)/dx|, |d(u,v,w)/dy|)). Lines use the derivative along
// the line; points have rho = 0 (magnification).
//
//   float lambda = texture_lod(*obj, target, frag.tex_deriv[u], bias);
//   Vec4 c = sample_texture(*obj, target, s, t, r, lambda);
#pragma once
#include "context.h"
#include "raster.h"

namespace sgl {

// Base format the environment sees: the image's, or for depth textures
// GL_DEPTH_TEXTURE_MODE (LUMINANCE, INTENSITY or ALPHA).
GLenum texture_env_base_format(const TextureObject& t);

// lambda of 3.8.8, bias = env bias (texture bias added inside), clamped
// to [MIN_LOD, MAX_LOD]. deriv = d(s,t,r)/dx then d(s,t,r)/dy.
float texture_lod(const TextureObject& t, int target, const float deriv[6], float env_bias);

// RGBA of the texture at (s, t, r) (already divided by q) for lambda.
// Components the base format lacks follow table 3.15 (L -> (L, L, L, 1) ...).
Vec4 sample_texture(const TextureObject& t, int target, float s, float tc, float r, float lambda);

// Filters at one level (exposed for tests). filter = GL_NEAREST or GL_LINEAR.
Vec4 sample_level(const TextureObject& t, int face, int level, GLenum filter, float s, float tc, float r, int dims,
                  bool compare, float ref);

// Cube map: face (0..5 = +X..-Z) and 2D coordinates in [0, 1] (table 3.19).
void cube_face_coords(float rx, float ry, float rz, int* face, float* s, float* t);

// Wraps a texel index for one axis (NEAREST case of table 3.19 / 3.8.7).
// Returns an index in [-1, size] (-1 and size: the border).
int wrap_nearest(GLenum wrap, float coord, int size);
// LINEAR case: i0, i1 and the weight of i1.
void wrap_linear(GLenum wrap, float coord, int size, int* i0, int* i1, float* alpha);

// Rasterizer hooks: fill f->texcoord, f->tex_deriv and f->fogcoord.
// Texture coordinates (with their screen derivatives) of the units in
// unit_mask (bit u: unit u samples a texture), derivatives only for the
// units in lod_mask, and the fog coordinate.
void interpolate_triangle_extras(const TriangleSetup& s, double l0, double l1, double l2, unsigned unit_mask,
                                 unsigned lod_mask, Fragment* f);
// Whether sampling depends on the level of detail: false when the minifying
// filter is GL_NEAREST or GL_LINEAR and equals the magnifying filter.
bool texture_needs_lod(const TextureObject& t);
void interpolate_line_extras(const RasterVertex& a, const RasterVertex& b, double t, double dt, bool xmajor,
                             Fragment* f);

}  // namespace sgl
