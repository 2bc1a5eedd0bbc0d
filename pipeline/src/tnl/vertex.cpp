#include "tnl/vertex.h"

#include "tnl/primitive.h"
#include "main/display_list.h"

namespace sgl {

void apply_color_material(Context* ctx) {
  LightingState& L = ctx->lighting;
  if (!L.color_material) return;
  const Vec4& c = ctx->current.color;
  for (int f = 0; f < 2; ++f) {
    bool face_on = L.color_material_face == GL_FRONT_AND_BACK ||
                   (f == 0 ? L.color_material_face == GL_FRONT : L.color_material_face == GL_BACK);
    if (!face_on) continue;
    Material& m = L.material[f];
    switch (L.color_material_mode) {
      case GL_EMISSION: m.emission = c; break;
      case GL_AMBIENT: m.ambient = c; break;
      case GL_DIFFUSE: m.diffuse = c; break;
      case GL_SPECULAR: m.specular = c; break;
      case GL_AMBIENT_AND_DIFFUSE:
        m.ambient = c;
        m.diffuse = c;
        break;
      default: break;
    }
  }
}

void emit_vertex(Context* ctx, float x, float y, float z, float w) {
  if (dlist_active(ctx)) {  // array elements compiled into a list
    dlist_record(ctx, [=] { api_vertex(x, y, z, w); });
    return;
  }
  Vertex v;
  make_vertex(ctx, x, y, z, w, &v);
  prim_vertex(ctx, v);
}

void make_vertex(Context* ctx, float x, float y, float z, float w, Vertex* v, VertexUse use) {
  v->obj = vec4(x, y, z, w);
  v->edge = ctx->current.edge_flag;
  v->fogcoord = ctx->current.fogcoord;
  process_vertex(ctx, v, use);
  vertex_window(ctx, v);
}

void api_vertex(float x, float y, float z, float w) {
  SGL_DLIST(api_vertex(x, y, z, w));
  Context* ctx = current_context();
  if (!ctx || !ctx->in_begin) return;  // outside Begin/End: undefined, ignored
  emit_vertex(ctx, x, y, z, w);
}

void api_color(float r, float g, float b, float a) {
  SGL_DLIST(api_color(r, g, b, a));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.color = vec4(r, g, b, a);
  apply_color_material(ctx);
}

void api_secondary_color(float r, float g, float b) {
  SGL_DLIST(api_secondary_color(r, g, b));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.secondary = vec4(r, g, b, ctx->current.secondary[3]);
}

void api_normal(float x, float y, float z) {
  SGL_DLIST(api_normal(x, y, z));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.normal = vec4(x, y, z, 0.0f);
}

void api_texcoord(GLenum unit, float s, float t, float r, float q) {
  SGL_DLIST(api_texcoord(unit, s, t, r, q));
  Context* ctx = current_context();
  if (!ctx) return;
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) {
    set_error(ctx, GL_INVALID_ENUM);
    return;
  }
  ctx->current.texcoord[unit - GL_TEXTURE0] = vec4(s, t, r, q);
}

void api_fogcoord(float f) {
  SGL_DLIST(api_fogcoord(f));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.fogcoord = f;
}

void api_edge_flag(bool flag) {
  SGL_DLIST(api_edge_flag(flag));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.edge_flag = flag;
}

void api_index(float i) {
  SGL_DLIST(api_index(i));
  Context* ctx = current_context();
  if (!ctx) return;
  ctx->current.index = i;  // kept for queries; RGBA contexts only
}

}  // namespace sgl

using namespace sgl;

extern "C" {

void glBegin(GLenum mode) {
  SGL_DLIST(glBegin(mode));
  SGL_OUTSIDE_BEGIN();
  if (mode > GL_POLYGON) SGL_ERROR(GL_INVALID_ENUM, );
  prim_begin(ctx, mode);
}

void glEnd(void) {
  SGL_DLIST(glEnd());
  SGL_GET_CTX();
  if (!ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  prim_end(ctx);
}

void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  SGL_DLIST(glRectf(x1, y1, x2, y2));
  SGL_OUTSIDE_BEGIN();
  glBegin(GL_POLYGON);
  api_vertex(x1, y1, 0, 1);
  api_vertex(x2, y1, 0, 1);
  api_vertex(x2, y2, 0, 1);
  api_vertex(x1, y2, 0, 1);
  glEnd();
}
void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  glRectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2));
}
void glRecti(GLint x1, GLint y1, GLint x2, GLint y2) { glRectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2)); }
void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  glRectf(GLfloat(x1), GLfloat(y1), GLfloat(x2), GLfloat(y2));
}
void glRectfv(const GLfloat* a, const GLfloat* b) { glRectf(a[0], a[1], b[0], b[1]); }
void glRectdv(const GLdouble* a, const GLdouble* b) { glRectd(a[0], a[1], b[0], b[1]); }
void glRectiv(const GLint* a, const GLint* b) { glRecti(a[0], a[1], b[0], b[1]); }
void glRectsv(const GLshort* a, const GLshort* b) { glRects(a[0], a[1], b[0], b[1]); }

}  // extern "C"
