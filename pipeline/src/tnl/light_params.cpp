// glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries.
#include <cmath>
#include <type_traits>

#include "main/context.h"
#include "tnl/vertex.h"
#include "main/display_list.h"

using namespace sgl;

namespace {

int light_param_count(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

void set_light(Context* ctx, GLenum light, GLenum pname, const float* p, bool vector_call) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) SGL_ERROR(GL_INVALID_ENUM, );
  int n = light_param_count(pname);
  if (n == 0 || (!vector_call && n != 1)) SGL_ERROR(GL_INVALID_ENUM, );
  Light& L = ctx->lighting.light[light - GL_LIGHT0];
  const Mat4& mv = ctx->modelview.top();
  switch (pname) {
    case GL_AMBIENT: L.ambient = vec4(p[0], p[1], p[2], p[3]); break;
    case GL_DIFFUSE: L.diffuse = vec4(p[0], p[1], p[2], p[3]); break;
    case GL_SPECULAR: L.specular = vec4(p[0], p[1], p[2], p[3]); break;
    case GL_POSITION: L.position = mat_apply(mv, vec4(p[0], p[1], p[2], p[3])); break;
    case GL_SPOT_DIRECTION: {
      Vec4 d = vec4(p[0], p[1], p[2], 0.0f);  // upper 3x3 of the modelview
      Vec4 e = mat_apply(mv, d);
      L.spot_direction = vec4(e[0], e[1], e[2], 0.0f);
      break;
    }
    case GL_SPOT_EXPONENT:
      if (p[0] < 0.0f || p[0] > 128.0f) SGL_ERROR(GL_INVALID_VALUE, );
      L.spot_exponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0.0f || p[0] > 90.0f) && p[0] != 180.0f) SGL_ERROR(GL_INVALID_VALUE, );
      L.spot_cutoff = p[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0.0f) SGL_ERROR(GL_INVALID_VALUE, );
      L.attenuation[pname - GL_CONSTANT_ATTENUATION] = p[0];
      break;
    default: break;
  }
}

void set_light_model(Context* ctx, GLenum pname, const float* p, bool vector_call) {
  LightingState& L = ctx->lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      if (!vector_call) SGL_ERROR(GL_INVALID_ENUM, );
      L.model_ambient = vec4(p[0], p[1], p[2], p[3]);
      break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: L.local_viewer = p[0] != 0.0f; break;
    case GL_LIGHT_MODEL_TWO_SIDE: L.two_side = p[0] != 0.0f; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      GLenum v = static_cast<GLenum>(p[0]);
      if (v != GL_SINGLE_COLOR && v != GL_SEPARATE_SPECULAR_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
      L.color_control = v;
      break;
    }
    default: set_error(ctx, GL_INVALID_ENUM);
  }
}

void set_material(Context* ctx, GLenum face, GLenum pname, const float* p, bool vector_call) {
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) SGL_ERROR(GL_INVALID_ENUM, );
  if (!vector_call && pname != GL_SHININESS) SGL_ERROR(GL_INVALID_ENUM, );
  for (int f = 0; f < 2; ++f) {
    if (face == (f == 0 ? GL_BACK : GL_FRONT)) continue;
    Material& m = ctx->lighting.material[f];
    Vec4 v = vector_call && pname != GL_SHININESS ? vec4(p[0], p[1], p[2], p[3]) : Vec4{};
    switch (pname) {
      case GL_AMBIENT: m.ambient = v; break;
      case GL_DIFFUSE: m.diffuse = v; break;
      case GL_SPECULAR: m.specular = v; break;
      case GL_EMISSION: m.emission = v; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = v; break;
      case GL_SHININESS:
        if (p[0] < 0.0f || p[0] > 128.0f) SGL_ERROR(GL_INVALID_VALUE, );
        m.shininess = p[0];
        break;
      case GL_COLOR_INDEXES:
        for (int i = 0; i < 3; ++i) m.color_indexes[i] = p[i];
        break;
      default: SGL_ERROR(GL_INVALID_ENUM, );
    }
  }
  // While GL_COLOR_MATERIAL is enabled the properties it names track the
  // current colour (GL 2.1 2.14.3): a glMaterial of one of them is overridden.
  apply_color_material(ctx);
}

template <typename T>
void get_light(Context* ctx, GLenum light, GLenum pname, T* out) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) SGL_ERROR(GL_INVALID_ENUM, );
  const Light& L = ctx->lighting.light[light - GL_LIGHT0];
  const float* src = nullptr;
  int n = light_param_count(pname);
  bool color = false;
  float tmp[4];
  switch (pname) {
    case GL_AMBIENT:
      src = L.ambient.v;
      color = true;
      break;
    case GL_DIFFUSE:
      src = L.diffuse.v;
      color = true;
      break;
    case GL_SPECULAR:
      src = L.specular.v;
      color = true;
      break;
    case GL_POSITION: src = L.position.v; break;
    case GL_SPOT_DIRECTION: src = L.spot_direction.v; break;
    case GL_SPOT_EXPONENT:
      tmp[0] = L.spot_exponent;
      src = tmp;
      break;
    case GL_SPOT_CUTOFF:
      tmp[0] = L.spot_cutoff;
      src = tmp;
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      tmp[0] = L.attenuation[pname - GL_CONSTANT_ATTENUATION];
      src = tmp;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  for (int i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLint>) {
      // colours map linearly [-1,1] -> integer range; others round
      out[i] =
          color ? static_cast<GLint>(((src[i] * 4294967295.0) - 1.0) / 2.0) : static_cast<GLint>(std::lround(src[i]));
    } else {
      out[i] = src[i];
    }
  }
}

template <typename T>
void get_material(Context* ctx, GLenum face, GLenum pname, T* out) {
  if (face != GL_FRONT && face != GL_BACK) SGL_ERROR(GL_INVALID_ENUM, );
  const Material& m = ctx->lighting.material[face == GL_FRONT ? 0 : 1];
  const float* src;
  int n = 4;
  bool color = true;
  switch (pname) {
    case GL_AMBIENT: src = m.ambient.v; break;
    case GL_DIFFUSE: src = m.diffuse.v; break;
    case GL_SPECULAR: src = m.specular.v; break;
    case GL_EMISSION: src = m.emission.v; break;
    case GL_SHININESS:
      src = &m.shininess;
      n = 1;
      color = false;
      break;
    case GL_COLOR_INDEXES:
      src = m.color_indexes;
      n = 3;
      color = false;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  for (int i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, GLint>) {
      out[i] =
          color ? static_cast<GLint>(((src[i] * 4294967295.0) - 1.0) / 2.0) : static_cast<GLint>(std::lround(src[i]));
    } else {
      out[i] = src[i];
    }
  }
}

}  // namespace

extern "C" {

void glLightf(GLenum l, GLenum pname, GLfloat p) {
  SGL_DLIST(glLightf(l, pname, p));
  SGL_OUTSIDE_BEGIN();
  set_light(ctx, l, pname, &p, false);
}
void glLighti(GLenum l, GLenum pname, GLint p) {
  SGL_DLIST(glLighti(l, pname, p));
  SGL_OUTSIDE_BEGIN();
  float f = float(p);
  set_light(ctx, l, pname, &f, false);
}
void glLightfv(GLenum l, GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, light_param_count(pname), glLightfv(l, pname, dl_data_));
  SGL_OUTSIDE_BEGIN();
  set_light(ctx, l, pname, p, true);
}
void glLightiv(GLenum l, GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, light_param_count(pname), glLightiv(l, pname, dl_data_));
  SGL_OUTSIDE_BEGIN();
  float f[4] = {0, 0, 0, 0};
  int n = light_param_count(pname);
  bool color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  for (int i = 0; i < n; ++i) f[i] = color ? float((2.0 * p[i] + 1.0) / 4294967295.0) : float(p[i]);
  set_light(ctx, l, pname, f, true);
}
void glLightModelf(GLenum pname, GLfloat p) {
  SGL_DLIST(glLightModelf(pname, p));
  SGL_OUTSIDE_BEGIN();
  set_light_model(ctx, pname, &p, false);
}
void glLightModeli(GLenum pname, GLint p) {
  SGL_DLIST(glLightModeli(pname, p));
  SGL_OUTSIDE_BEGIN();
  float f = float(p);
  set_light_model(ctx, pname, &f, false);
}
void glLightModelfv(GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1, glLightModelfv(pname, dl_data_));
  SGL_OUTSIDE_BEGIN();
  set_light_model(ctx, pname, p, true);
}
void glLightModeliv(GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1, glLightModeliv(pname, dl_data_));
  SGL_OUTSIDE_BEGIN();
  float f[4] = {float(p[0]), 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    for (int i = 0; i < 4; ++i) f[i] = float((2.0 * p[i] + 1.0) / 4294967295.0);
  set_light_model(ctx, pname, f, true);
}

// glMaterial is allowed between glBegin and glEnd.
void glMaterialf(GLenum face, GLenum pname, GLfloat p) {
  SGL_DLIST(glMaterialf(face, pname, p));
  SGL_GET_CTX();
  set_material(ctx, face, pname, &p, false);
}
void glMateriali(GLenum face, GLenum pname, GLint p) {
  SGL_DLIST(glMateriali(face, pname, p));
  SGL_GET_CTX();
  float f = float(p);
  set_material(ctx, face, pname, &f, false);
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, pname == GL_SHININESS ? 1 : (pname == GL_COLOR_INDEXES ? 3 : 4),
                 glMaterialfv(face, pname, dl_data_));
  SGL_GET_CTX();
  set_material(ctx, face, pname, p, true);
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, pname == GL_SHININESS ? 1 : (pname == GL_COLOR_INDEXES ? 3 : 4),
                 glMaterialiv(face, pname, dl_data_));
  SGL_GET_CTX();
  float f[4] = {0, 0, 0, 0};
  int n = pname == GL_SHININESS ? 1 : (pname == GL_COLOR_INDEXES ? 3 : 4);
  bool color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
  for (int i = 0; i < n; ++i) f[i] = color ? float((2.0 * p[i] + 1.0) / 4294967295.0) : float(p[i]);
  set_material(ctx, face, pname, f, true);
}

void glColorMaterial(GLenum face, GLenum mode) {
  SGL_DLIST(glColorMaterial(face, mode));
  SGL_OUTSIDE_BEGIN();
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) SGL_ERROR(GL_INVALID_ENUM, );
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    SGL_ERROR(GL_INVALID_ENUM, );
  ctx->lighting.color_material_face = face;
  ctx->lighting.color_material_mode = mode;
  apply_color_material(ctx);
}

void glGetLightfv(GLenum l, GLenum pname, GLfloat* out) {
  SGL_OUTSIDE_BEGIN();
  get_light(ctx, l, pname, out);
}
void glGetLightiv(GLenum l, GLenum pname, GLint* out) {
  SGL_OUTSIDE_BEGIN();
  get_light(ctx, l, pname, out);
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* out) {
  SGL_OUTSIDE_BEGIN();
  get_material(ctx, face, pname, out);
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* out) {
  SGL_OUTSIDE_BEGIN();
  get_material(ctx, face, pname, out);
}

}  // extern "C"
