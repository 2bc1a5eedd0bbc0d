// Texture environment state, functions and the texturing stage: see texture_env.h.
#include "texture/texture_env.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "main/display_list.h"
#include "texture/texture_object.h"
#include "texture/texture_sample.h"

namespace sgl {

static Vec4 combine_source(GLenum src, const Vec4& tex, const Vec4& previous, const Vec4& primary, const Vec4& constant,
                           const Vec4* unit_tex, const bool* unit_ok) {
  switch (src) {
    case GL_TEXTURE: return tex;
    case GL_CONSTANT: return constant;
    case GL_PRIMARY_COLOR: return primary;
    case GL_PREVIOUS: return previous;
    default: {
      int n = int(src) - int(GL_TEXTURE0);
      if (n >= 0 && n < kMaxTextureUnits && unit_ok[n]) return unit_tex[n];
      return vec4(1, 1, 1, 1);  // crossbar to a disabled unit: undefined
    }
  }
}

static float operand_rgb(GLenum op, const Vec4& c, int k) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - c[k];
    case GL_SRC_ALPHA: return c[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - c[3];
    default: return c[k];  // GL_SRC_COLOR
  }
}

static float combine_fn(GLenum fn, float a0, float a1, float a2) {
  switch (fn) {
    case GL_REPLACE: return a0;
    case GL_MODULATE: return a0 * a1;
    case GL_ADD: return a0 + a1;
    case GL_ADD_SIGNED: return a0 + a1 - 0.5f;
    case GL_INTERPOLATE: return a0 * a2 + a1 * (1.0f - a2);
    case GL_SUBTRACT: return a0 - a1;
    default: return a0;
  }
}

// How many of Arg0..Arg2 a combine function reads.
static int combine_args(GLenum fn) {
  switch (fn) {
    case GL_REPLACE: return 1;
    case GL_INTERPOLATE: return 3;
    default: return 2;
  }
}

Vec4 texture_combine(const TexEnvState& env, const Vec4& tex, const Vec4& previous, const Vec4& primary,
                     const Vec4* unit_tex, const bool* unit_ok) {
  // the arguments the functions read (REPLACE one, INTERPOLATE three, the
  // others two; DOT3_RGBA none of the alpha ones); the rest stay 0
  Vec4 arg_rgb[3] = {}, arg_a[3] = {};
  const bool dot3_rgba = env.combine_rgb == GL_DOT3_RGBA;
  const int nrgb = combine_args(env.combine_rgb), na = dot3_rgba ? 0 : combine_args(env.combine_alpha);
  for (int i = 0; i < nrgb; ++i) {
    Vec4 s = combine_source(env.source_rgb[i], tex, previous, primary, env.color, unit_tex, unit_ok);
    for (int k = 0; k < 3; ++k) arg_rgb[i][k] = operand_rgb(env.operand_rgb[i], s, k);
  }
  for (int i = 0; i < na; ++i) {
    Vec4 sa = combine_source(env.source_alpha[i], tex, previous, primary, env.color, unit_tex, unit_ok);
    arg_a[i][3] = env.operand_alpha[i] == GL_ONE_MINUS_SRC_ALPHA ? 1.0f - sa[3] : sa[3];
  }
  Vec4 r;
  if (env.combine_rgb == GL_DOT3_RGB || env.combine_rgb == GL_DOT3_RGBA) {
    float d = 0.0f;
    for (int k = 0; k < 3; ++k) d += (arg_rgb[0][k] - 0.5f) * (arg_rgb[1][k] - 0.5f);
    d *= 4.0f;
    r = vec4(d, d, d, d);
  } else {
    for (int k = 0; k < 3; ++k) r[k] = combine_fn(env.combine_rgb, arg_rgb[0][k], arg_rgb[1][k], arg_rgb[2][k]);
  }
  for (int k = 0; k < 3; ++k) r[k] = clamp01(r[k] * env.rgb_scale);
  if (dot3_rgba) {
    r[3] = clamp01(r[3] * env.alpha_scale);  // alpha comes from the dot product
  } else {
    r[3] = clamp01(combine_fn(env.combine_alpha, arg_a[0][3], arg_a[1][3], arg_a[2][3]) * env.alpha_scale);
  }
  return r;
}

Vec4 apply_texturing(const TexEnvState* const* env_of, const FragmentState& fs, const Fragment& f,
                     const Vec4& primary) {
  Vec4 tex[kMaxTextureUnits];
  bool ok[kMaxTextureUnits];
  GLenum base[kMaxTextureUnits];
  for (int u = fs.tex_units; u < kMaxTextureUnits; ++u) ok[u] = false;
  for (int u = 0; u < fs.tex_units; ++u) {
    const int target = fs.tex_target[u];
    const TextureObject* t = fs.tex[u];
    ok[u] = t != nullptr;
    if (!t) continue;
    const TextureParams& sp = *fs.tex_params[u];
    const Vec4& tc = f.texcoord[u];
    float q = tc[3] != 0.0f ? tc[3] : 1.0f;
    float s = tc[0] / q, tt = tc[1] / q, r = tc[2] / q;
    if (target == kTexCube) {  // the cube map direction is not divided by q
      s = tc[0];
      tt = tc[1];
      r = tc[2];
    }
    if (target == kTexRect) {  // ARB_texture_rectangle: texel coordinates, sampled as 2D
      const TextureImage& im = t->image[0][0];
      const float w = float(im.width), h = float(im.height);
      s /= w;
      tt /= h;
      float d[6];
      for (int k = 0; k < 6; ++k) d[k] = f.tex_deriv[u][k] / (k % 3 == 0 ? w : k % 3 == 1 ? h : 1.0f);
      float lambda = (fs.lod_units & (1u << u)) ? texture_lod(*t, sp, kTex2D, d, env_of[u]->lod_bias) : 0.0f;
      tex[u] = sample_texture(*t, sp, kTex2D, s, tt, r, lambda);
      base[u] = texture_env_base_format(*t);
      continue;
    }
    // lambda only matters with mipmaps or differing min/mag filters
    float lambda = (fs.lod_units & (1u << u)) ? texture_lod(*t, sp, target, f.tex_deriv[u], env_of[u]->lod_bias) : 0.0f;
    tex[u] = sample_texture(*t, sp, target, s, tt, r, lambda);
    base[u] = texture_env_base_format(*t);
  }
  Vec4 c = primary;
  for (int u = 0; u < fs.tex_units; ++u) {
    if (!ok[u]) continue;
    const TexEnvState& env = *env_of[u];
    if (env.mode == GL_COMBINE) c = texture_combine(env, tex[u], c, primary, tex, ok);
    else c = texture_function(env.mode, base[u], c, tex[u], env.color);
  }
  return c;
}

}  // namespace sgl

using namespace sgl;

namespace {

bool valid_combine_fn(GLenum f, bool rgb) {
  switch (f) {
    case GL_REPLACE:
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_INTERPOLATE:
    case GL_SUBTRACT: return true;
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA: return rgb;
    default: return false;
  }
}

bool valid_source(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
         (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + kMaxTextureUnits);
}

int env_count(GLenum pname) { return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1; }

void tex_env(Context* ctx, GLenum target, GLenum pname, const float* fv, const GLint* iv) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!active_unit_has_coordinates(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  TexEnvState& env = ctx->texture.unit[ctx->texture.active].env;
  const float f0 = fv ? fv[0] : float(iv[0]);
  const GLenum e = fv ? GLenum(GLint(fv[0])) : GLenum(iv[0]);
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) SGL_ERROR(GL_INVALID_ENUM, );
    env.lod_bias = f0;
    return;
  }
  if (target == GL_POINT_SPRITE) {  // ARB_point_sprite: the active unit's coordinate replacement
    if (pname != GL_COORD_REPLACE) SGL_ERROR(GL_INVALID_ENUM, );
    if (f0 != 0.0f && f0 != 1.0f) SGL_ERROR(GL_INVALID_VALUE, );
    ctx->point.coord_replace[ctx->texture.active] = f0 != 0.0f;
    return;
  }
  if (target != GL_TEXTURE_ENV) SGL_ERROR(GL_INVALID_ENUM, );
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (e != GL_MODULATE && e != GL_DECAL && e != GL_BLEND && e != GL_REPLACE && e != GL_ADD && e != GL_COMBINE)
        SGL_ERROR(GL_INVALID_ENUM, );
      env.mode = e;
      break;
    case GL_TEXTURE_ENV_COLOR:
      for (int i = 0; i < 4; ++i) env.color[i] = clamp01(fv ? fv[i] : float((2.0 * iv[i] + 1.0) / 4294967295.0));
      break;
    case GL_COMBINE_RGB:
    case GL_COMBINE_ALPHA:
      if (!valid_combine_fn(e, pname == GL_COMBINE_RGB)) SGL_ERROR(GL_INVALID_ENUM, );
      (pname == GL_COMBINE_RGB ? env.combine_rgb : env.combine_alpha) = e;
      break;
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB:
      if (!valid_source(e)) SGL_ERROR(GL_INVALID_ENUM, );
      env.source_rgb[pname - GL_SOURCE0_RGB] = e;
      break;
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA:
      if (!valid_source(e)) SGL_ERROR(GL_INVALID_ENUM, );
      env.source_alpha[pname - GL_SOURCE0_ALPHA] = e;
      break;
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB:
      if (e != GL_SRC_COLOR && e != GL_ONE_MINUS_SRC_COLOR && e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA)
        SGL_ERROR(GL_INVALID_ENUM, );
      env.operand_rgb[pname - GL_OPERAND0_RGB] = e;
      break;
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA:
      if (e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA) SGL_ERROR(GL_INVALID_ENUM, );
      env.operand_alpha[pname - GL_OPERAND0_ALPHA] = e;
      break;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (f0 != 1.0f && f0 != 2.0f && f0 != 4.0f) SGL_ERROR(GL_INVALID_VALUE, );
      (pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale) = f0;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

template <typename T>
void get_tex_env(Context* ctx, GLenum target, GLenum pname, T* out) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!active_unit_has_coordinates(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  const TexEnvState& env = ctx->texture.unit[ctx->texture.active].env;
  auto put = [&](double v) { out[0] = static_cast<T>(v); };
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) SGL_ERROR(GL_INVALID_ENUM, );
    put(env.lod_bias);
    return;
  }
  if (target == GL_POINT_SPRITE) {
    if (pname != GL_COORD_REPLACE) SGL_ERROR(GL_INVALID_ENUM, );
    put(ctx->point.coord_replace[ctx->texture.active] ? GL_TRUE : GL_FALSE);
    return;
  }
  if (target != GL_TEXTURE_ENV) SGL_ERROR(GL_INVALID_ENUM, );
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: put(env.mode); break;
    case GL_TEXTURE_ENV_COLOR:
      for (int i = 0; i < 4; ++i) {
        if constexpr (std::is_same_v<T, GLint>)
          out[i] = static_cast<GLint>((double(env.color[i]) * 4294967295.0 - 1.0) / 2.0);
        else out[i] = env.color[i];
      }
      break;
    case GL_COMBINE_RGB: put(env.combine_rgb); break;
    case GL_COMBINE_ALPHA: put(env.combine_alpha); break;
    case GL_SOURCE0_RGB:
    case GL_SOURCE1_RGB:
    case GL_SOURCE2_RGB: put(env.source_rgb[pname - GL_SOURCE0_RGB]); break;
    case GL_SOURCE0_ALPHA:
    case GL_SOURCE1_ALPHA:
    case GL_SOURCE2_ALPHA: put(env.source_alpha[pname - GL_SOURCE0_ALPHA]); break;
    case GL_OPERAND0_RGB:
    case GL_OPERAND1_RGB:
    case GL_OPERAND2_RGB: put(env.operand_rgb[pname - GL_OPERAND0_RGB]); break;
    case GL_OPERAND0_ALPHA:
    case GL_OPERAND1_ALPHA:
    case GL_OPERAND2_ALPHA: put(env.operand_alpha[pname - GL_OPERAND0_ALPHA]); break;
    case GL_RGB_SCALE: put(env.rgb_scale); break;
    case GL_ALPHA_SCALE: put(env.alpha_scale); break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

}  // namespace

extern "C" {

void glTexEnvf(GLenum target, GLenum pname, GLfloat p) {
  SGL_DLIST(glTexEnvf(target, pname, p));
  SGL_GET_CTX();
  if (pname == GL_TEXTURE_ENV_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  tex_env(ctx, target, pname, &p, nullptr);
}
void glTexEnvi(GLenum target, GLenum pname, GLint p) {
  SGL_DLIST(glTexEnvi(target, pname, p));
  SGL_GET_CTX();
  if (pname == GL_TEXTURE_ENV_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  tex_env(ctx, target, pname, nullptr, &p);
}
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, env_count(pname), glTexEnvfv(target, pname, dl_data_));
  SGL_GET_CTX();
  tex_env(ctx, target, pname, p, nullptr);
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, env_count(pname), glTexEnviv(target, pname, dl_data_));
  SGL_GET_CTX();
  tex_env(ctx, target, pname, nullptr, p);
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* out) {
  SGL_GET_CTX();
  get_tex_env(ctx, target, pname, out);
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* out) {
  SGL_GET_CTX();
  get_tex_env(ctx, target, pname, out);
}

}  // extern "C"
