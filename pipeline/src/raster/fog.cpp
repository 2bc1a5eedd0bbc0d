// Fog: see fog.h.
#include "raster/fog.h"

#include <cmath>

#include "main/display_list.h"

namespace sgl {

float fog_factor(GLenum mode, float z, float density, float start, float end) {
  float f;
  switch (mode) {
    case GL_LINEAR: f = end != start ? (end - z) / (end - start) : 1.0f; break;
    case GL_EXP: f = std::exp(-density * z); break;
    default: {  // GL_EXP2
      float dz = density * z;
      f = std::exp(-dz * dz);
      break;
    }
  }
  return clamp01(f);
}

Vec4 apply_fog(const FogState& F, float coord, const Vec4& c) {
  float f = fog_factor(F.mode, std::fabs(coord), F.density, F.start, F.end);
  Vec4 r = c;
  for (int k = 0; k < 3; ++k) r[k] = f * c[k] + (1.0f - f) * F.color[k];
  return r;
}

}  // namespace sgl

using namespace sgl;

namespace {

int fog_count(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }

void fog(Context* ctx, GLenum pname, const float* fv, const GLint* iv) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  FogState& F = ctx->fog;
  const float v = fv ? fv[0] : float(iv[0]);
  const GLenum e = fv ? GLenum(GLint(fv[0])) : GLenum(iv[0]);
  switch (pname) {
    case GL_FOG_MODE:
      if (e != GL_LINEAR && e != GL_EXP && e != GL_EXP2) SGL_ERROR(GL_INVALID_ENUM, );
      F.mode = e;
      break;
    case GL_FOG_DENSITY:
      if (v < 0.0f) SGL_ERROR(GL_INVALID_VALUE, );
      F.density = v;
      break;
    case GL_FOG_START: F.start = v; break;
    case GL_FOG_END: F.end = v; break;
    case GL_FOG_INDEX: F.index = v; break;
    case GL_FOG_COLOR:
      for (int i = 0; i < 4; ++i) F.color[i] = clamp01(fv ? fv[i] : float((2.0 * iv[i] + 1.0) / 4294967295.0));
      break;
    case GL_FOG_COORD_SRC:
      if (e != GL_FOG_COORD && e != GL_FRAGMENT_DEPTH) SGL_ERROR(GL_INVALID_ENUM, );
      F.coord_src = e;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

}  // namespace

extern "C" {

void glFogf(GLenum pname, GLfloat p) {
  SGL_DLIST(glFogf(pname, p));
  SGL_GET_CTX();
  if (pname == GL_FOG_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  fog(ctx, pname, &p, nullptr);
}
void glFogi(GLenum pname, GLint p) {
  SGL_DLIST(glFogi(pname, p));
  SGL_GET_CTX();
  if (pname == GL_FOG_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  fog(ctx, pname, nullptr, &p);
}
void glFogfv(GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, fog_count(pname), glFogfv(pname, dl_data_));
  SGL_GET_CTX();
  fog(ctx, pname, p, nullptr);
}
void glFogiv(GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, fog_count(pname), glFogiv(pname, dl_data_));
  SGL_GET_CTX();
  fog(ctx, pname, nullptr, p);
}

}  // extern "C"
