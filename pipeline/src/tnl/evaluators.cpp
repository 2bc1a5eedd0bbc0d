// Evaluators (GL 1.5 section 5.1): glMap1/glMap2 store control points per
// target, glEvalCoord evaluates every enabled map with the Bernstein form
// and issues the vertex with the evaluated colour/index/normal/texture
// coordinates for this vertex only (current values are not changed).
// GL_AUTO_NORMAL: the normal of a MAP2 vertex map is dp/du x dp/dv.
// glMapGrid/glEvalMesh/glEvalPoint step over the grid as the spec's
// equivalent glBegin/glEvalCoord sequences.
#include <cmath>
#include <type_traits>
#include <vector>

#include "main/display_list.h"
#include "tnl/evaluators.h"
#include "tnl/vertex.h"

namespace sgl {

namespace {

// Components of each map target, in order COLOR_4, INDEX, NORMAL,
// TEXTURE_COORD_1..4, VERTEX_3, VERTEX_4 (targets are consecutive enums).
constexpr int kMapComponents[9] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

int map_slot(GLenum target, GLenum base) {
  if (target < base || target > base + 8) return -1;
  return int(target - base);
}

void init_maps(Context* ctx) {
  EvaluatorState& p = ctx->eval;
  if (p.maps_initialized) return;
  p.maps_initialized = true;
  // Initial control point of each map (GL 1.5 table 6.28): order 1.
  const float defaults[9][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
                                {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
  for (int i = 0; i < 9; ++i) {
    for (EvalMap* m : {&p.map1[i], &p.map2[i]}) {
      m->k = kMapComponents[i];
      m->points.assign(defaults[i], defaults[i] + m->k);
    }
  }
}

bool enabled(Context* ctx, GLenum cap) {
  bool v = false;
  get_enable(ctx, cap, &v);
  return v;
}

// Bernstein polynomials B_i^n(t) for i = 0..n (n = order - 1) and their
// derivatives.
void bernstein(int order, float t, float* b, float* db) {
  const int n = order - 1;
  std::vector<double> c(order);
  for (int i = 0; i <= n; ++i) {
    double binom = 1;
    for (int k = 1; k <= i; ++k) binom = binom * (n - k + 1) / k;
    b[i] = float(binom * std::pow(double(t), i) * std::pow(1.0 - t, n - i));
    if (db) {
      double d = 0;
      if (n > 0) {
        if (i > 0) d += i * std::pow(double(t), i - 1) * std::pow(1.0 - t, n - i);
        if (i < n) d -= (n - i) * std::pow(double(t), i) * std::pow(1.0 - t, n - i - 1);
      }
      db[i] = float(binom * d);
    }
  }
}

void eval1(const EvalMap& m, float u, float* out) {
  float t = m.u2 != m.u1 ? (u - m.u1) / (m.u2 - m.u1) : 0.0f;
  float b[kMaxEvalOrder];
  bernstein(m.uorder, t, b, nullptr);
  for (int k = 0; k < m.k; ++k) {
    double s = 0;
    for (int i = 0; i < m.uorder; ++i) s += double(b[i]) * m.points[size_t(i) * m.k + k];
    out[k] = float(s);
  }
}

// points: [i][j] with i the u index (uorder), j the v index (vorder).
void eval2(const EvalMap& m, float u, float v, float* out, float* du, float* dv) {
  float s = m.u2 != m.u1 ? (u - m.u1) / (m.u2 - m.u1) : 0.0f;
  float t = m.v2 != m.v1 ? (v - m.v1) / (m.v2 - m.v1) : 0.0f;
  float bu[kMaxEvalOrder], dbu[kMaxEvalOrder], bv[kMaxEvalOrder], dbv[kMaxEvalOrder];
  bernstein(m.uorder, s, bu, dbu);
  bernstein(m.vorder, t, bv, dbv);
  for (int k = 0; k < m.k; ++k) {
    double p = 0, pu = 0, pv = 0;
    for (int i = 0; i < m.uorder; ++i)
      for (int j = 0; j < m.vorder; ++j) {
        double c = m.points[(size_t(i) * m.vorder + j) * m.k + k];
        p += double(bu[i]) * bv[j] * c;
        pu += double(dbu[i]) * bv[j] * c;
        pv += double(bu[i]) * dbv[j] * c;
      }
    out[k] = float(p);
    if (du) du[k] = float(m.u2 != m.u1 ? pu / (m.u2 - m.u1) : 0.0);
    if (dv) dv[k] = float(m.v2 != m.v1 ? pv / (m.v2 - m.v1) : 0.0);
  }
}

// Issues the vertex with evaluated attributes, restoring the current ones.
void emit_evaluated(Context* ctx, const float* vtx, int vk, const float* color, const float* index, const float* normal,
                    const float* tex, int tk) {
  CurrentState saved = ctx->current;
  if (color) {
    ctx->current.color = vec4(color[0], color[1], color[2], color[3]);
    apply_color_material(ctx);
  }
  if (index) ctx->current.index = index[0];
  if (normal) ctx->current.normal = vec4(normal[0], normal[1], normal[2], 0);
  if (tex) {
    float t[4] = {0, 0, 0, 1};
    for (int k = 0; k < tk; ++k) t[k] = tex[k];
    ctx->current.texcoord[0] = vec4(t[0], t[1], t[2], t[3]);
  }
  if (ctx->in_begin) emit_vertex(ctx, vtx[0], vtx[1], vtx[2], vk == 4 ? vtx[3] : 1.0f);
  RasterPos raster = ctx->current.raster;
  ctx->current = saved;
  ctx->current.raster = raster;
  if (color) apply_color_material(ctx);
}

}  // namespace

static void eval_coord1(Context* ctx, float u) {
  init_maps(ctx);
  EvaluatorState& p = ctx->eval;
  int vs = enabled(ctx, GL_MAP1_VERTEX_4) ? 8 : enabled(ctx, GL_MAP1_VERTEX_3) ? 7 : -1;
  if (vs < 0) return;
  float vtx[4], col[4], idx[1], nrm[3], tex[4];
  eval1(p.map1[vs], u, vtx);
  bool c = enabled(ctx, GL_MAP1_COLOR_4), i = enabled(ctx, GL_MAP1_INDEX), n = enabled(ctx, GL_MAP1_NORMAL);
  if (c) eval1(p.map1[0], u, col);
  if (i) eval1(p.map1[1], u, idx);
  if (n) eval1(p.map1[2], u, nrm);
  int tk = 0;
  for (int t = 4; t >= 1 && !tk; --t)
    if (enabled(ctx, GL_MAP1_TEXTURE_COORD_1 + t - 1)) tk = t;
  if (tk) eval1(p.map1[2 + tk], u, tex);
  emit_evaluated(ctx, vtx, p.map1[vs].k, c ? col : nullptr, i ? idx : nullptr, n ? nrm : nullptr, tk ? tex : nullptr,
                 tk);
}

static void eval_coord2(Context* ctx, float u, float v) {
  init_maps(ctx);
  EvaluatorState& p = ctx->eval;
  int vs = enabled(ctx, GL_MAP2_VERTEX_4) ? 8 : enabled(ctx, GL_MAP2_VERTEX_3) ? 7 : -1;
  if (vs < 0) return;
  float vtx[4], du[4], dv[4], col[4], idx[1], nrm[3], tex[4];
  const bool autonorm = enabled(ctx, GL_AUTO_NORMAL);
  eval2(p.map2[vs], u, v, vtx, autonorm ? du : nullptr, autonorm ? dv : nullptr);
  bool c = enabled(ctx, GL_MAP2_COLOR_4), i = enabled(ctx, GL_MAP2_INDEX), n = enabled(ctx, GL_MAP2_NORMAL);
  if (c) eval2(p.map2[0], u, v, col, nullptr, nullptr);
  if (i) eval2(p.map2[1], u, v, idx, nullptr, nullptr);
  if (autonorm) {
    if (p.map2[vs].k == 4) {
      // p = (x, y, z) / w: derivative of the projected point
      float w = vtx[3];
      for (int k = 0; k < 3; ++k) {
        du[k] = (du[k] * w - vtx[k] * du[3]) / (w * w);
        dv[k] = (dv[k] * w - vtx[k] * dv[3]) / (w * w);
      }
    }
    nrm[0] = du[1] * dv[2] - du[2] * dv[1];
    nrm[1] = du[2] * dv[0] - du[0] * dv[2];
    nrm[2] = du[0] * dv[1] - du[1] * dv[0];
    n = true;
  } else if (n) {
    eval2(p.map2[2], u, v, nrm, nullptr, nullptr);
  }
  int tk = 0;
  for (int t = 4; t >= 1 && !tk; --t)
    if (enabled(ctx, GL_MAP2_TEXTURE_COORD_1 + t - 1)) tk = t;
  if (tk) eval2(p.map2[2 + tk], u, v, tex, nullptr, nullptr);
  emit_evaluated(ctx, vtx, p.map2[vs].k, c ? col : nullptr, i ? idx : nullptr, n ? nrm : nullptr, tk ? tex : nullptr,
                 tk);
}

static void map1(Context* ctx, GLenum target, float u1, float u2, int stride, int order, const float* pts) {
  init_maps(ctx);
  int s = map_slot(target, GL_MAP1_COLOR_4);
  if (s < 0) SGL_ERROR(GL_INVALID_ENUM, );
  const int k = kMapComponents[s];
  if (u1 == u2 || stride < k || order < 1 || order > kMaxEvalOrder) SGL_ERROR(GL_INVALID_VALUE, );
  EvalMap& m = ctx->eval.map1[s];
  m.k = k;
  m.uorder = order;
  m.vorder = 1;
  m.u1 = u1;
  m.u2 = u2;
  m.points.resize(size_t(order) * k);
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) m.points[size_t(i) * k + c] = pts[size_t(i) * stride + c];
}

static void map2(Context* ctx, GLenum target, float u1, float u2, int ustride, int uorder, float v1, float v2,
                 int vstride, int vorder, const float* pts) {
  init_maps(ctx);
  int s = map_slot(target, GL_MAP2_COLOR_4);
  if (s < 0) SGL_ERROR(GL_INVALID_ENUM, );
  const int k = kMapComponents[s];
  if (u1 == u2 || v1 == v2 || ustride < k || vstride < k || uorder < 1 || uorder > kMaxEvalOrder || vorder < 1 ||
      vorder > kMaxEvalOrder)
    SGL_ERROR(GL_INVALID_VALUE, );
  EvalMap& m = ctx->eval.map2[s];
  m.k = k;
  m.uorder = uorder;
  m.vorder = vorder;
  m.u1 = u1;
  m.u2 = u2;
  m.v1 = v1;
  m.v2 = v2;
  m.points.resize(size_t(uorder) * vorder * k);
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        m.points[(size_t(i) * vorder + j) * k + c] = pts[size_t(i) * ustride + size_t(j) * vstride + c];
}

// Number of floats a glMap call reads (for display-list copies).
static size_t map_extent(int ustride, int uorder, int vstride, int vorder, int k) {
  if (uorder < 1 || vorder < 1) return 0;
  return size_t(uorder - 1) * ustride + size_t(vorder - 1) * vstride + size_t(k);
}

static int target_components(GLenum target) {
  int s = map_slot(target, GL_MAP1_COLOR_4);
  if (s < 0) s = map_slot(target, GL_MAP2_COLOR_4);
  return s < 0 ? 0 : kMapComponents[s];
}

template <typename T>
static void get_map(GLenum target, GLenum query, T* v) {
  SGL_OUTSIDE_BEGIN();
  init_maps(ctx);
  const EvalMap* m = nullptr;
  bool two = false;
  int s = map_slot(target, GL_MAP1_COLOR_4);
  if (s >= 0) {
    m = &ctx->eval.map1[s];
  } else if ((s = map_slot(target, GL_MAP2_COLOR_4)) >= 0) {
    m = &ctx->eval.map2[s];
    two = true;
  } else {
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  auto conv = [](double d) -> T {
    if constexpr (std::is_integral_v<T>) return T(std::lround(d));
    return T(d);
  };
  switch (query) {
    case GL_COEFF:
      for (size_t i = 0; i < m->points.size(); ++i) v[i] = conv(m->points[i]);
      break;
    case GL_ORDER:
      v[0] = T(m->uorder);
      if (two) v[1] = T(m->vorder);
      break;
    case GL_DOMAIN:
      v[0] = conv(m->u1);
      v[1] = conv(m->u2);
      if (two) {
        v[2] = conv(m->v1);
        v[3] = conv(m->v2);
      }
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void push_eval_state(Context* ctx, EvalGrid* out) {
  *out = ctx->eval.grid;
  out->pushed_enables.clear();
  for (GLenum cap = GL_MAP1_COLOR_4; cap <= GL_MAP1_VERTEX_4; ++cap)
    out->pushed_enables.push_back({cap, enabled(ctx, cap)});
  for (GLenum cap = GL_MAP2_COLOR_4; cap <= GL_MAP2_VERTEX_4; ++cap)
    out->pushed_enables.push_back({cap, enabled(ctx, cap)});
  out->pushed_enables.push_back({GL_AUTO_NORMAL, enabled(ctx, GL_AUTO_NORMAL)});
}

void pop_eval_state(Context* ctx, const EvalGrid& saved) {
  ctx->eval.grid = saved;
  ctx->eval.grid.pushed_enables.clear();
  for (const auto& e : saved.pushed_enables) set_enable(ctx, e.first, e.second);
}

}  // namespace sgl

using namespace sgl;

static void eval_mesh1(GLenum mode, GLint i1, GLint i2) {
  SGL_DLIST(eval_mesh1(mode, i1, i2));
  SGL_OUTSIDE_BEGIN();
  GLenum prim;
  switch (mode) {
    case GL_POINT: prim = GL_POINTS; break;
    case GL_LINE: prim = GL_LINE_STRIP; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  const EvalGrid& g = ctx->eval.grid;
  float du = (g.u2_1 - g.u1_1) / float(g.un1);
  glBegin(prim);
  for (GLint i = i1; i <= i2; ++i) eval_coord1(ctx, i == g.un1 ? g.u2_1 : g.u1_1 + float(i) * du);
  glEnd();
}

static void eval_mesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  SGL_DLIST(eval_mesh2(mode, i1, i2, j1, j2));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) SGL_ERROR(GL_INVALID_ENUM, );
  const EvalGrid& g = ctx->eval.grid;
  float du = (g.u2_2 - g.u1_2) / float(g.un2), dv = (g.v2_2 - g.v1_2) / float(g.vn2);
  auto U = [&](GLint i) { return i == g.un2 ? g.u2_2 : g.u1_2 + float(i) * du; };
  auto V = [&](GLint j) { return j == g.vn2 ? g.v2_2 : g.v1_2 + float(j) * dv; };
  if (mode == GL_FILL) {
    // The spec's equivalent is a GL_QUAD_STRIP per row; a triangle strip of
    // the same vertices is the same quads split on the other diagonal (as
    // Mesa does), which the spec leaves to the implementation.
    for (GLint j = j1; j < j2; ++j) {
      glBegin(GL_TRIANGLE_STRIP);
      for (GLint i = i1; i <= i2; ++i) {
        eval_coord2(ctx, U(i), V(j));
        eval_coord2(ctx, U(i), V(j + 1));
      }
      glEnd();
    }
  } else if (mode == GL_LINE) {
    for (GLint j = j1; j <= j2; ++j) {
      glBegin(GL_LINE_STRIP);
      for (GLint i = i1; i <= i2; ++i) eval_coord2(ctx, U(i), V(j));
      glEnd();
    }
    for (GLint i = i1; i <= i2; ++i) {
      glBegin(GL_LINE_STRIP);
      for (GLint j = j1; j <= j2; ++j) eval_coord2(ctx, U(i), V(j));
      glEnd();
    }
  } else {
    glBegin(GL_POINTS);
    for (GLint j = j1; j <= j2; ++j)
      for (GLint i = i1; i <= i2; ++i) eval_coord2(ctx, U(i), V(j));
    glEnd();
  }
}

static void eval1_entry(float u) {
  SGL_DLIST(eval1_entry(u));
  SGL_GET_CTX();
  eval_coord1(ctx, u);
}
static void eval2_entry(float u, float v) {
  SGL_DLIST(eval2_entry(u, v));
  SGL_GET_CTX();
  eval_coord2(ctx, u, v);
}

extern "C" {

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  SGL_DLIST_COPY(GLfloat, points, map_extent(stride, order, 0, 1, target_components(target)),
                 glMap1f(target, u1, u2, stride, order, dl_data_));
  SGL_OUTSIDE_BEGIN();
  map1(ctx, target, u1, u2, stride, order, points);
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  SGL_GET_CTX();
  size_t n = map_extent(stride, order, 0, 1, target_components(target));
  std::vector<float> f(points ? n : 0);
  for (size_t i = 0; i < f.size(); ++i) f[i] = float(points[i]);
  glMap1f(target, float(u1), float(u2), stride, order, f.data());
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride,
             GLint vorder, const GLfloat* points) {
  SGL_DLIST_COPY(GLfloat, points, map_extent(ustride, uorder, vstride, vorder, target_components(target)),
                 glMap2f(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, dl_data_));
  SGL_OUTSIDE_BEGIN();
  map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
             GLint vstride, GLint vorder, const GLdouble* points) {
  SGL_GET_CTX();
  size_t n = map_extent(ustride, uorder, vstride, vorder, target_components(target));
  std::vector<float> f(points ? n : 0);
  for (size_t i = 0; i < f.size(); ++i) f[i] = float(points[i]);
  glMap2f(target, float(u1), float(u2), ustride, uorder, float(v1), float(v2), vstride, vorder, f.data());
}

void glGetMapfv(GLenum target, GLenum query, GLfloat* v) { get_map(target, query, v); }
void glGetMapdv(GLenum target, GLenum query, GLdouble* v) { get_map(target, query, v); }
void glGetMapiv(GLenum target, GLenum query, GLint* v) { get_map(target, query, v); }

void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  SGL_DLIST(glMapGrid1f(un, u1, u2));
  SGL_OUTSIDE_BEGIN();
  if (un < 1) SGL_ERROR(GL_INVALID_VALUE, );
  ctx->eval.grid.un1 = un;
  ctx->eval.grid.u1_1 = u1;
  ctx->eval.grid.u2_1 = u2;
}
void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { glMapGrid1f(un, float(u1), float(u2)); }
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  SGL_DLIST(glMapGrid2f(un, u1, u2, vn, v1, v2));
  SGL_OUTSIDE_BEGIN();
  if (un < 1 || vn < 1) SGL_ERROR(GL_INVALID_VALUE, );
  EvalGrid& g = ctx->eval.grid;
  g.un2 = un;
  g.u1_2 = u1;
  g.u2_2 = u2;
  g.vn2 = vn;
  g.v1_2 = v1;
  g.v2_2 = v2;
}
void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  glMapGrid2f(un, float(u1), float(u2), vn, float(v1), float(v2));
}

void glEvalCoord1f(GLfloat u) { eval1_entry(u); }
void glEvalCoord1d(GLdouble u) { eval1_entry(float(u)); }
void glEvalCoord1fv(const GLfloat* u) { eval1_entry(u[0]); }
void glEvalCoord1dv(const GLdouble* u) { eval1_entry(float(u[0])); }
void glEvalCoord2f(GLfloat u, GLfloat v) { eval2_entry(u, v); }
void glEvalCoord2d(GLdouble u, GLdouble v) { eval2_entry(float(u), float(v)); }
void glEvalCoord2fv(const GLfloat* u) { eval2_entry(u[0], u[1]); }
void glEvalCoord2dv(const GLdouble* u) { eval2_entry(float(u[0]), float(u[1])); }

void glEvalPoint1(GLint i) {
  SGL_GET_CTX();
  const EvalGrid& g = ctx->eval.grid;
  eval1_entry(i == g.un1 ? g.u2_1 : g.u1_1 + float(i) * (g.u2_1 - g.u1_1) / float(g.un1));
}
void glEvalPoint2(GLint i, GLint j) {
  SGL_GET_CTX();
  const EvalGrid& g = ctx->eval.grid;
  eval2_entry(i == g.un2 ? g.u2_2 : g.u1_2 + float(i) * (g.u2_2 - g.u1_2) / float(g.un2),
              j == g.vn2 ? g.v2_2 : g.v1_2 + float(j) * (g.v2_2 - g.v1_2) / float(g.vn2));
}
void glEvalMesh1(GLenum mode, GLint i1, GLint i2) { eval_mesh1(mode, i1, i2); }
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) { eval_mesh2(mode, i1, i2, j1, j2); }

}  // extern "C"
