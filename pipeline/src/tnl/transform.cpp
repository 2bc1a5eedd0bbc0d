// Per-vertex transform (object -> eye -> clip), normals, texture matrices,
// and the matrix-stack, viewport and clip-plane entry points.
#include <cmath>
#include <cstring>

#include "main/shader_state.h"
#include "tnl/lighting.h"
#include "tnl/primitive.h"
#include "tnl/texgen.h"
#include "tnl/vertex.h"
#include "main/display_list.h"

namespace sgl {

MatrixStack* Context::current_stack() {
  switch (transform.matrix_mode) {
    case GL_PROJECTION: return &projection;
    // an image unit beyond the coordinate sets has no texture matrix (GL 2.1 2.11.2)
    case GL_TEXTURE: return texture.active < GLuint(kMaxTextureUnits) ? &texture_matrix[texture.active] : nullptr;
    default: return &modelview;
  }
}

void update_derived(Context* ctx) {
  if (!ctx->derived_dirty) return;
  const Mat4& mv = ctx->modelview.top();
  ctx->mvp = mat_mul(ctx->projection.top(), mv);
  Mat4 inv;
  Mat4 mv3 = mv;
  for (int k = 0; k < 3; ++k) {
    mv3.at(3, k) = 0.0f;
    mv3.at(k, 3) = 0.0f;
  }
  mv3.at(3, 3) = 1.0f;
  mat_inverse(mv3, &inv);
  ctx->normal_matrix = mat_transpose(inv);
  // GL_RESCALE_NORMAL: 1 / length of the third row of the inverse (3x3).
  float r = std::sqrt(inv.at(2, 0) * inv.at(2, 0) + inv.at(2, 1) * inv.at(2, 1) + inv.at(2, 2) * inv.at(2, 2));
  ctx->rescale_factor = r != 0.0f ? 1.0f / r : 1.0f;
  ctx->derived_dirty = false;
}

static bool same_material(const Material& a, const Material& b) { return std::memcmp(&a, &b, sizeof(Material)) == 0; }

static void light_vertex(Context* ctx, Vertex* v) {
  const LightingState& L = ctx->lighting;
  const Vec4& cn = ctx->current.normal;
  Context::LitCache& lc = ctx->lit_cache;
  if (lc.valid && std::memcmp(lc.normal, cn.v, sizeof lc.normal) == 0 && same_material(lc.material[0], L.material[0]) &&
      (!L.two_side || same_material(lc.material[1], L.material[1]))) {
    v->color[0] = lc.color[0];
    v->secondary[0] = lc.secondary[0];
    if (L.two_side) {
      v->color[1] = lc.color[1];
      v->secondary[1] = lc.secondary[1];
      v->back_valid = true;
    }
    return;
  }
  const Mat4& nm = ctx->normal_matrix;
  float n[3];
  for (int r = 0; r < 3; ++r) n[r] = nm.at(r, 0) * cn[0] + nm.at(r, 1) * cn[1] + nm.at(r, 2) * cn[2];
  if (ctx->transform.rescale_normal)
    for (float& x : n) x *= ctx->rescale_factor;
  if (ctx->transform.normalize) normalize3(n);
  light_face(L, L.material[0], v->eye, n, &v->color[0], &v->secondary[0]);
  if (L.two_side) {
    float nb[3] = {-n[0], -n[1], -n[2]};
    light_face(L, L.material[1], v->eye, nb, &v->color[1], &v->secondary[1]);
    v->back_valid = true;
  }
  if (!lc.usable) return;
  lc.valid = true;
  std::memcpy(lc.normal, cn.v, sizeof lc.normal);
  lc.material[0] = L.material[0];
  lc.color[0] = v->color[0];
  lc.secondary[0] = v->secondary[0];
  if (L.two_side) {
    lc.material[1] = L.material[1];
    lc.color[1] = v->color[1];
    lc.secondary[1] = v->secondary[1];
  }
}

void process_vertex(Context* ctx, Vertex* v, VertexUse use) {
  update_derived(ctx);
  if (ctx->program_flags.vertex) {  // the vertex shader replaces transform, lighting and texgen
    if (use == VertexUse::kRasterPos) prepare_vertex_program(ctx);
    run_vertex_program(ctx, v);
    return;
  }
  v->eye = mat_apply(ctx->modelview.top(), v->obj);
  v->clip = mat_apply(ctx->projection.top(), v->eye);
  const LightingState& L = ctx->lighting;
  v->back_valid = false;
  if (L.enabled) {
    if (use == VertexUse::kOnce && L.shade_model == GL_FLAT && ctx->render_mode.mode == GL_RENDER && ctx->in_begin &&
        !provoking_next(ctx)) {
      v->color[0] = v->secondary[0] = Vec4{};
    } else {
      light_vertex(ctx, v);
    }
  } else {
    const Vec4& c = ctx->current.color;
    v->color[0] = vec4(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(c[3]));
    const Vec4& s = ctx->current.secondary;
    v->secondary[0] = vec4(clamp01(s[0]), clamp01(s[1]), clamp01(s[2]), clamp01(s[3]));
  }
  const bool all_units = use == VertexUse::kRasterPos || ctx->program_flags.fragment;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    // a unit nothing reads keeps no coordinates (texcoord_units, context.h)
    if (!all_units && !unit_target_enabled(ctx->texture.unit[u]) && !(u == 0 && ctx->render_mode.mode == GL_FEEDBACK))
      continue;
    Vec4 tc = ctx->current.texcoord[u];
    apply_texgen(ctx, u, *v, &tc);  // texgen before the texture matrix
    v->texcoord[u] = mat_apply(ctx->texture_matrix[u].top(), tc);
  }
  if (ctx->fog.coord_src == GL_FRAGMENT_DEPTH) v->fogcoord = std::fabs(v->eye[2]);  // fog distance
}

static void load_top(Context* ctx, const Mat4& m) {
  MatrixStack* s = ctx->current_stack();
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  s->top() = m;
  ctx->derived_dirty = true;
}
static void mult_top(Context* ctx, const Mat4& m) {
  MatrixStack* s = ctx->current_stack();
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  Mat4& t = s->top();
  t = mat_mul(t, m);
  ctx->derived_dirty = true;
}
template <typename T>
static Mat4 to_mat(const T* m) {
  Mat4 r;
  for (int i = 0; i < 16; ++i) r.m[i] = static_cast<float>(m[i]);
  return r;
}

}  // namespace sgl

using namespace sgl;

extern "C" {

void glMatrixMode(GLenum mode) {
  SGL_DLIST(glMatrixMode(mode));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->transform.matrix_mode = mode;
}

void glLoadIdentity(void) {
  SGL_DLIST(glLoadIdentity());
  SGL_OUTSIDE_BEGIN();
  load_top(ctx, Mat4::identity());
}
void glLoadMatrixf(const GLfloat* m) {
  SGL_DLIST_COPY(GLfloat, m, 16, glLoadMatrixf(dl_data_));
  SGL_OUTSIDE_BEGIN();
  load_top(ctx, to_mat(m));
}
void glLoadMatrixd(const GLdouble* m) {
  SGL_DLIST_COPY(GLdouble, m, 16, glLoadMatrixd(dl_data_));
  SGL_OUTSIDE_BEGIN();
  load_top(ctx, to_mat(m));
}
void glMultMatrixf(const GLfloat* m) {
  SGL_DLIST_COPY(GLfloat, m, 16, glMultMatrixf(dl_data_));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, to_mat(m));
}
void glMultMatrixd(const GLdouble* m) {
  SGL_DLIST_COPY(GLdouble, m, 16, glMultMatrixd(dl_data_));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, to_mat(m));
}
void glLoadTransposeMatrixf(const GLfloat* m) {
  SGL_DLIST_COPY(GLfloat, m, 16, glLoadTransposeMatrixf(dl_data_));
  SGL_OUTSIDE_BEGIN();
  load_top(ctx, mat_transpose(to_mat(m)));
}
void glLoadTransposeMatrixd(const GLdouble* m) {
  SGL_DLIST_COPY(GLdouble, m, 16, glLoadTransposeMatrixd(dl_data_));
  SGL_OUTSIDE_BEGIN();
  load_top(ctx, mat_transpose(to_mat(m)));
}
void glMultTransposeMatrixf(const GLfloat* m) {
  SGL_DLIST_COPY(GLfloat, m, 16, glMultTransposeMatrixf(dl_data_));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, mat_transpose(to_mat(m)));
}
void glMultTransposeMatrixd(const GLdouble* m) {
  SGL_DLIST_COPY(GLdouble, m, 16, glMultTransposeMatrixd(dl_data_));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, mat_transpose(to_mat(m)));
}

void glPushMatrix(void) {
  SGL_DLIST(glPushMatrix());
  SGL_OUTSIDE_BEGIN();
  MatrixStack* s = ctx->current_stack();
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  if (static_cast<int>(s->stack.size()) >= s->max_depth) SGL_ERROR(GL_STACK_OVERFLOW, );
  s->stack.push_back(s->top());
}
void glPopMatrix(void) {
  SGL_DLIST(glPopMatrix());
  SGL_OUTSIDE_BEGIN();
  MatrixStack* s = ctx->current_stack();
  if (!s) SGL_ERROR(GL_INVALID_OPERATION, );
  if (s->stack.size() <= 1) SGL_ERROR(GL_STACK_UNDERFLOW, );
  s->stack.pop_back();
  ctx->derived_dirty = true;
}

void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  SGL_DLIST(glRotatef(a, x, y, z));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, mat_rotate(a, x, y, z));
}
void glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  glRotatef(GLfloat(a), GLfloat(x), GLfloat(y), GLfloat(z));
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  SGL_DLIST(glTranslatef(x, y, z));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, mat_translate(x, y, z));
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { glTranslatef(GLfloat(x), GLfloat(y), GLfloat(z)); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
  SGL_DLIST(glScalef(x, y, z));
  SGL_OUTSIDE_BEGIN();
  mult_top(ctx, mat_scale(x, y, z));
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) { glScalef(GLfloat(x), GLfloat(y), GLfloat(z)); }

void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  SGL_DLIST(glFrustum(l, r, b, t, n, f));
  SGL_OUTSIDE_BEGIN();
  if (n <= 0 || f <= 0 || l == r || b == t || n == f) SGL_ERROR(GL_INVALID_VALUE, );
  mult_top(ctx, mat_frustum(l, r, b, t, n, f));
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  SGL_DLIST(glOrtho(l, r, b, t, n, f));
  SGL_OUTSIDE_BEGIN();
  if (l == r || b == t || n == f) SGL_ERROR(GL_INVALID_VALUE, );
  mult_top(ctx, mat_ortho(l, r, b, t, n, f));
}

void glViewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  SGL_DLIST(glViewport(x, y, w, h));
  SGL_OUTSIDE_BEGIN();
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ctx->viewport.x = x;
  ctx->viewport.y = y;
  ctx->viewport.w = w < kMaxViewportDim ? w : kMaxViewportDim;
  ctx->viewport.h = h < kMaxViewportDim ? h : kMaxViewportDim;
}

void glDepthRange(GLclampd n, GLclampd f) {
  SGL_DLIST(glDepthRange(n, f));
  SGL_OUTSIDE_BEGIN();
  ctx->viewport.near_ = n < 0 ? 0 : (n > 1 ? 1 : n);
  ctx->viewport.far_ = f < 0 ? 0 : (f > 1 ? 1 : f);
}

void glClipPlane(GLenum plane, const GLdouble* eq) {
  SGL_DLIST_COPY(GLdouble, eq, 4, glClipPlane(plane, dl_data_));
  SGL_OUTSIDE_BEGIN();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) SGL_ERROR(GL_INVALID_ENUM, );
  // Stored in eye coordinates: p_eye = p * inverse(modelview).
  Mat4 inv;
  mat_inverse(ctx->modelview.top(), &inv);
  Vec4 p;
  for (int c = 0; c < 4; ++c) {
    double s = 0;
    for (int r = 0; r < 4; ++r) s += eq[r] * inv.at(r, c);
    p[c] = float(s);
  }
  ctx->transform.clip_plane[plane - GL_CLIP_PLANE0] = p;
}

void glGetClipPlane(GLenum plane, GLdouble* eq) {
  SGL_OUTSIDE_BEGIN();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) SGL_ERROR(GL_INVALID_ENUM, );
  for (int i = 0; i < 4; ++i) eq[i] = ctx->transform.clip_plane[plane - GL_CLIP_PLANE0][i];
}

void glActiveTexture(GLenum unit) {
  SGL_DLIST(glActiveTexture(unit));
  SGL_OUTSIDE_BEGIN();
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureImageUnits) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->texture.active = unit - GL_TEXTURE0;
}

}  // extern "C"
