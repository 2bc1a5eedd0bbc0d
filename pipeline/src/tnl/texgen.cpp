// Texture coordinate generation: see texgen.h.
#include "tnl/texgen.h"

#include <cmath>
#include <type_traits>

#include "main/display_list.h"

namespace sgl {

static float dot4(const Vec4& a, const Vec4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

void apply_texgen(Context* ctx, int unit, const Vertex& v, Vec4* tc) {
  const TextureUnitState& tu = ctx->texture.unit[unit];
  const bool on[4] = {tu.gen_s, tu.gen_t, tu.gen_r, tu.gen_q};
  if (!on[0] && !on[1] && !on[2] && !on[3]) return;
  bool need_normal = false;
  for (int c = 0; c < 4; ++c)
    if (on[c] && tu.gen.coord[c].mode != GL_OBJECT_LINEAR && tu.gen.coord[c].mode != GL_EYE_LINEAR) need_normal = true;
  float n[3] = {0, 0, 1}, r[3] = {0, 0, 0}, sphere[2] = {0, 0};
  if (need_normal) {
    update_derived(ctx);
    const Vec4& cn = ctx->current.normal;
    const Mat4& nm = ctx->normal_matrix;
    for (int k = 0; k < 3; ++k) n[k] = nm.at(k, 0) * cn[0] + nm.at(k, 1) * cn[1] + nm.at(k, 2) * cn[2];
    if (ctx->transform.rescale_normal)
      for (float& x : n) x *= ctx->rescale_factor;
    if (ctx->transform.normalize) normalize3(n);
    float u[3] = {v.eye[0], v.eye[1], v.eye[2]};
    if (v.eye[3] != 0.0f && v.eye[3] != 1.0f)
      for (float& x : u) x /= v.eye[3];
    normalize3(u);
    float nu = dot3(n, u);
    for (int k = 0; k < 3; ++k) r[k] = u[k] - 2.0f * n[k] * nu;
    float m = 2.0f * std::sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0f) * (r[2] + 1.0f));
    if (m != 0.0f) {
      sphere[0] = r[0] / m + 0.5f;
      sphere[1] = r[1] / m + 0.5f;
    }
  }
  for (int c = 0; c < 4; ++c) {
    if (!on[c]) continue;
    const TexGenCoord& g = tu.gen.coord[c];
    switch (g.mode) {
      case GL_OBJECT_LINEAR: (*tc)[c] = dot4(g.object_plane, v.obj); break;
      case GL_EYE_LINEAR: (*tc)[c] = dot4(g.eye_plane, v.eye); break;
      case GL_SPHERE_MAP:
        if (c < 2) (*tc)[c] = sphere[c];
        break;
      case GL_REFLECTION_MAP:
        if (c < 3) (*tc)[c] = r[c];
        break;
      case GL_NORMAL_MAP:
        if (c < 3) (*tc)[c] = n[c];
        break;
      default: break;
    }
  }
}

}  // namespace sgl

using namespace sgl;

namespace {

int gen_count(GLenum pname) { return pname == GL_TEXTURE_GEN_MODE ? 1 : 4; }

void tex_gen(Context* ctx, GLenum coord, GLenum pname, const double* p) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!active_unit_has_coordinates(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (coord < GL_S || coord > GL_Q) SGL_ERROR(GL_INVALID_ENUM, );
  const int c = int(coord - GL_S);
  TexGenCoord& g = ctx->texture.unit[ctx->texture.active].gen.coord[c];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      GLenum m = GLenum(GLint(p[0]));
      bool ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR || (m == GL_SPHERE_MAP && c < 2) ||
                ((m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) && c < 3);
      if (!ok) SGL_ERROR(GL_INVALID_ENUM, );
      g.mode = m;
      break;
    }
    case GL_OBJECT_PLANE: g.object_plane = vec4(float(p[0]), float(p[1]), float(p[2]), float(p[3])); break;
    case GL_EYE_PLANE: {
      // p' = p * M^-1 (row vector times the inverse modelview)
      Mat4 inv;
      mat_inverse(ctx->modelview.top(), &inv);
      for (int k = 0; k < 4; ++k) {
        double s = 0.0;
        for (int r = 0; r < 4; ++r) s += p[r] * inv.at(r, k);
        g.eye_plane[k] = float(s);
      }
      break;
    }
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

template <typename T>
void tex_gen_v(GLenum coord, GLenum pname, const T* p) {
  SGL_GET_CTX();
  double d[4] = {0, 0, 0, 0};
  int n = gen_count(pname);
  for (int i = 0; i < n; ++i) d[i] = double(p[i]);
  tex_gen(ctx, coord, pname, d);
}

template <typename T>
void get_tex_gen(GLenum coord, GLenum pname, T* out) {
  SGL_OUTSIDE_BEGIN();
  if (!active_unit_has_coordinates(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (coord < GL_S || coord > GL_Q) SGL_ERROR(GL_INVALID_ENUM, );
  const TexGenCoord& g = ctx->texture.unit[ctx->texture.active].gen.coord[coord - GL_S];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: out[0] = static_cast<T>(g.mode); break;
    case GL_OBJECT_PLANE:
      for (int i = 0; i < 4; ++i) out[i] = static_cast<T>(g.object_plane[i]);
      break;
    case GL_EYE_PLANE:
      for (int i = 0; i < 4; ++i) out[i] = static_cast<T>(g.eye_plane[i]);
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

}  // namespace

extern "C" {

void glTexGend(GLenum coord, GLenum pname, GLdouble p) {
  SGL_DLIST(glTexGend(coord, pname, p));
  SGL_OUTSIDE_BEGIN();  // glBegin's error before the pname's, as every command checks it first
  if (pname != GL_TEXTURE_GEN_MODE) SGL_ERROR(GL_INVALID_ENUM, );
  tex_gen(ctx, coord, pname, &p);
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat p) { glTexGend(coord, pname, p); }
void glTexGeni(GLenum coord, GLenum pname, GLint p) { glTexGend(coord, pname, p); }
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* p) {
  SGL_DLIST_COPY(GLdouble, p, gen_count(pname), glTexGendv(coord, pname, dl_data_));
  tex_gen_v(coord, pname, p);
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, gen_count(pname), glTexGenfv(coord, pname, dl_data_));
  tex_gen_v(coord, pname, p);
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, gen_count(pname), glTexGeniv(coord, pname, dl_data_));
  tex_gen_v(coord, pname, p);
}
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* out) { get_tex_gen(coord, pname, out); }
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* out) { get_tex_gen(coord, pname, out); }
void glGetTexGeniv(GLenum coord, GLenum pname, GLint* out) { get_tex_gen(coord, pname, out); }

}  // extern "C"
