// Primitive assembly for the ten glBegin modes, then per-primitive work:
// clipping, window transform, facing, culling, polygon mode and offset.
//
// Provoking vertex for flat shading (GL 1.5 table 2.12): the last vertex of
// each point, line, triangle, quad and strip/fan element; the first vertex
// of a polygon; for a line loop's closing segment, the first vertex. Under
// ARB/EXT_provoking_vertex's GL_FIRST_VERTEX_CONVENTION: the first vertex of
// each line and triangle, vertex i of strip triangle i, vertex i + 1 of fan
// triangle i, a line loop's last vertex for its closing segment; quads and
// polygons as before (GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION is false).
// Edge flags matter for independent triangles, quads and polygons only;
// strips and fans draw every edge in GL_LINE/GL_POINT mode.
#include "tnl/primitive.h"

#include <cmath>
#include <memory>

#include "tnl/clip.h"
#include "tnl/lighting.h"
#include "raster/raster.h"
#include "main/select_feedback.h"
#include "main/shader_state.h"
namespace sgl {

void prim_begin(Context* ctx, GLenum mode) {
  prepare_vertex_program(ctx);  // the program's state uniforms, fixed until glEnd
  ctx->in_begin = true;
  ctx->prim_mode = mode;
  ctx->prim_begun_in_called_list = ctx->lists.call_depth > 0;
  ctx->prim_indexed = false;
  ctx->prim_quads_outside = false;
  ctx->prim_verts.clear();
  ctx->prim_count = 0;
  ctx->line_stipple_counter = 0;
  ctx->lit_cache.valid = false;
  ctx->lit_cache.usable = ctx->lighting.enabled && !lighting_reads_position(ctx->lighting);
}

static bool first_vertex_provokes(const Context* ctx) {
  return ctx->lighting.provoking_vertex == GL_FIRST_VERTEX_CONVENTION;
}

bool provoking_next(const Context* ctx) {
  const int n = ctx->prim_count + 1;
  if (first_vertex_provokes(ctx)) {  // whether a primitive may start here (strips: whether more come is not known)
    switch (ctx->prim_mode) {
      case GL_LINES: return n % 2 == 1;
      case GL_TRIANGLES: return n % 3 == 1;
      case GL_TRIANGLE_FAN: return n >= 2;
      case GL_QUADS: return n % 4 == 0;
      case GL_QUAD_STRIP: return n >= 4 && n % 2 == 0;
      case GL_POLYGON: return n == 1;
      default: return true;  // points, line strips and loops, triangle strips
    }
  }
  switch (ctx->prim_mode) {
    case GL_LINES: return n % 2 == 0;
    case GL_LINE_STRIP: return n >= 2;
    case GL_TRIANGLES: return n % 3 == 0;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: return n >= 3;
    case GL_QUADS: return n % 4 == 0;
    case GL_QUAD_STRIP: return n >= 4 && n % 2 == 0;
    case GL_POLYGON: return n == 1;
    default: return true;  // points; a line loop's first vertex closes it
  }
}

int primitive_number(const Context* ctx) {
  if (!ctx->in_begin) return 0;
  const int n = ctx->prim_count;  // the vertices so far: the primitive's last is the latest
  int id = 0;
  switch (ctx->prim_mode) {
    case GL_POINTS: id = n - 1; break;
    case GL_LINES: id = n / 2 - 1; break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: id = n - 2; break;
    case GL_TRIANGLES: id = n / 3 - 1; break;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: id = n - 3; break;
    case GL_QUADS: id = n / 4 - 1; break;
    case GL_QUAD_STRIP: id = (n - 4) / 2; break;
    default: break;  // a polygon
  }
  return id < 0 ? 0 : id;
}

// Polygons, and quads wholly inside the clip volume, are drawn as a fan from
// the first vertex of the (clipped) polygon; a quad that needs clipping, one
// of a glBegin/glEnd run from a display list, or one of glDrawElements, is
// split first (below).
// These are Mesa's choices, so smooth-shaded, lit quads interpolate alike in
// both (GL 2.1 section 3.5.1 asks only for a convex combination of the
// vertices' values over a polygon of more than three edges).
static void draw_quad(Context* ctx, const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
  if (ctx->prim_quads_outside || ctx->prim_begun_in_called_list || ctx->prim_indexed) {
    // Mesa clips a quad that crosses the view volume as the triangles
    // (a, b, d) and (b, c, d) (its draw module's split with the last vertex
    // provoking), and its display lists store GL_QUADS as those triangles
    // too (Mesa 22: a list's glBegin/glEnd become indexed triangles when the
    // list is compiled; GL_COMPILE_AND_EXECUTE draws them at once through
    // the immediate path, unsplit), and so are the quads of an indexed draw
    // (its index translation into triangles); only the other quads reach its
    // rasterizer as (a, b, c), (a, c, d). The diagonal b-d is not a
    // boundary edge.
    const Vertex* t1[3] = {&a, &b, &d};
    const Vertex* t2[3] = {&b, &c, &d};
    draw_polygon(ctx, t1, 3, 0b010, d);
    draw_polygon(ctx, t2, 3, 0b100, d);
    return;
  }
  const Vertex* q[4] = {&a, &b, &c, &d};
  draw_polygon(ctx, q, 4, 0, d);
}

// GL_QUADS are held until glEnd (or kQuadBatch vertices), then drawn: Mesa
// draws a whole glBegin/glEnd or glDrawArrays/glDrawElements of quads
// through its clipping stage, with that stage's split, as soon as one of its
// vertices lies outside the clip volume (piglit's quad-invariance), and
// every quad of it alike. Its immediate mode also joins consecutive
// glBegin/glEnd pairs into one draw until a state change; soft's batch is
// one glBegin/glEnd or one draw command.
constexpr size_t kQuadBatch = 4096;
static void draw_held_quads(Context* ctx) {
  std::vector<Vertex>& pv = ctx->prim_verts;
  const size_t quads = pv.size() / 4;
  // each quad drawn as its last vertex's arrival would (primitive_number)
  const int count = ctx->prim_count, first = count - int(pv.size());
  for (size_t q = 0; q < quads; ++q) {
    ctx->prim_count = first + 4 * int(q + 1);
    draw_quad(ctx, pv[4 * q], pv[4 * q + 1], pv[4 * q + 2], pv[4 * q + 3]);
  }
  ctx->prim_count = count;
  pv.erase(pv.begin(), pv.begin() + std::ptrdiff_t(4 * quads));
  ctx->prim_quads_outside = false;
}

// The vertices are kept in ctx->prim_verts: strips and fans in fixed slots
// (one copy per vertex), the independent primitives until they are complete.
// The primitives are drawn from pointers to them.
void prim_vertex(Context* ctx, const Vertex& v) {
  std::vector<Vertex>& pv = ctx->prim_verts;
  int n = ++ctx->prim_count;
  const bool first = first_vertex_provokes(ctx);
  switch (ctx->prim_mode) {
    case GL_POINTS: draw_point(ctx, v); break;
    case GL_LINES:
      pv.push_back(v);
      if (pv.size() == 2) {
        ctx->line_stipple_counter = 0;
        draw_line(ctx, pv[0], pv[1], first ? pv[0] : pv[1]);
        pv.clear();
      }
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      if (n == 1) {
        pv.assign(2, v);  // [0] first, [1] previous
      } else {
        draw_line(ctx, pv[1], v, first ? pv[1] : v);
        pv[1] = v;
      }
      break;
    case GL_TRIANGLES:
      pv.push_back(v);
      if (pv.size() == 3) {
        const Vertex* t[3] = {&pv[0], &pv[1], &pv[2]};
        draw_polygon(ctx, t, 3, 0, first ? pv[0] : pv[2]);
        pv.clear();
      }
      break;
    case GL_TRIANGLE_STRIP: {
      // vertex k in slot k & 1; every edge of a strip triangle is drawn
      if (n == 1) pv.resize(2);
      Vertex& slot = pv[size_t(n & 1)];  // vertex n - 2's, the older one
      if (n >= 3) {
        const Vertex& prev = pv[size_t((n - 1) & 1)];
        Vertex cur = v;
        cur.edge = true;
        // odd triangle index (1-based): n-2, n-1, n; even: n-1, n-2, n
        const Vertex* t[3] = {n & 1 ? &slot : &prev, n & 1 ? &prev : &slot, &cur};
        draw_polygon(ctx, t, 3, 0, first ? slot : v);  // vertex n - 2 or n
      }
      slot = v;
      slot.edge = true;
      break;
    }
    case GL_TRIANGLE_FAN:
      if (n <= 2) {
        pv.push_back(v);
        pv.back().edge = true;
      } else {
        Vertex cur = v;
        cur.edge = true;
        const Vertex* t[3] = {&pv[0], &pv[1], &cur};
        draw_polygon(ctx, t, 3, 0, first ? pv[1] : v);  // vertex n - 1 or n
        pv[1] = cur;
      }
      break;
    case GL_QUADS:
      pv.push_back(v);
      ctx->prim_quads_outside = ctx->prim_quads_outside || v.outcode != 0;
      if (pv.size() == kQuadBatch) draw_held_quads(ctx);
      break;
    case GL_QUAD_STRIP: {
      // vertex k in slot (k - 1) & 3
      if (n == 1) pv.resize(4);
      Vertex& slot = pv[size_t((n - 1) & 3)];
      slot = v;
      slot.edge = true;
      if (n >= 4 && n % 2 == 0) {
        // quad (n-3, n-2, n, n-1) as two triangles split along the
        // n-3 .. n diagonal before clipping (as Mesa does for strips).
        const Vertex& a = pv[size_t((n - 4) & 3)];  // n - 3
        const Vertex& b = pv[size_t((n - 3) & 3)];  // n - 2
        const Vertex& c = pv[size_t((n - 2) & 3)];  // n - 1
        const Vertex* t1[3] = {&c, &a, &slot};
        const Vertex* t2[3] = {&a, &b, &slot};
        draw_polygon(ctx, t1, 3, 0b010, slot);
        draw_polygon(ctx, t2, 3, 0b100, slot);
      }
      break;
    }
    case GL_POLYGON: pv.push_back(v); break;
    default: break;
  }
}

void prim_end(Context* ctx) {
  std::vector<Vertex>& pv = ctx->prim_verts;
  if (ctx->prim_mode == GL_QUADS) draw_held_quads(ctx);
  if (ctx->prim_mode == GL_LINE_LOOP && ctx->prim_count >= 2) {
    ++ctx->prim_count;  // the closing segment follows the strip's (primitive_number)
    draw_line(ctx, pv[1], pv[0], first_vertex_provokes(ctx) ? pv[1] : pv[0]);
  }
  if (ctx->prim_mode == GL_POLYGON && pv.size() >= 3) {
    std::vector<const Vertex*> p(pv.size());
    for (size_t i = 0; i < pv.size(); ++i) p[i] = &pv[i];
    draw_polygon(ctx, p.data(), static_cast<int>(p.size()), 0, pv[0]);
  }
  pv.clear();
  ctx->in_begin = false;
}

// ---- per-primitive stages ---------------------------------------------------

static void window_position(const Context* ctx, const Vertex& v, float* x, float* y, double* z, float* q) {
  const ViewportState& vp = ctx->viewport;
  *q = 1.0f / v.clip[3];
  *x = (v.clip[0] * *q + 1.0f) * (vp.w * 0.5f) + vp.x;
  *y = (v.clip[1] * *q + 1.0f) * (vp.h * 0.5f) + vp.y;
  double zn = double(v.clip[2]) / double(v.clip[3]);
  *z = zn * ((vp.far_ - vp.near_) * 0.5) + (vp.far_ + vp.near_) * 0.5;
}

// GLSL 1.30 flat varyings: the provoking vertex's values on each of the
// primitive's window vertices (equal values interpolate to themselves
// exactly, so the rasterizers need nothing more).
static void flat_varyings(Context* ctx, const Vertex& provoking, RasterVertex* rv, int n) {
  if (!ctx->program_flags.fragment) return;
  const ProgramObject* p = active_program(ctx);
  if (!p || !p->exe->flat_varyings) return;
  for (const glsl::VaryingSlot& y : p->exe->varyings) {
    if (!y.flat) continue;
    for (int c = 0; c < y.size; ++c) {
      const int k = y.slot + c;
      for (int i = 0; i < n; ++i) rv[i].texcoord[k / 4][k % 4] = provoking.texcoord[k / 4][k % 4];
    }
  }
}

// GL_VERTEX_PROGRAM_POINT_SIZE with a vertex shader: points take gl_PointSize.
static bool program_point_size(const Context* ctx) {
  return ctx->program_flags.vertex && ctx->vertex_program.point_size;
}

void vertex_window(const Context* ctx, Vertex* v) {
  v->outcode = clip_outcode(ctx, *v);
  v->win_valid = v->outcode == 0;
  if (v->win_valid) window_position(ctx, *v, &v->win_x, &v->win_y, &v->win_z, &v->win_q);
}

// units: the coordinates to carry (texcoord_units)
static void to_window(const Context* ctx, const Vertex& v, int face, int units, RasterVertex* r) {
  if (v.win_valid) {
    r->x = v.win_x;
    r->y = v.win_y;
    r->z = v.win_z;
    r->q = v.win_q;
  } else {
    window_position(ctx, v, &r->x, &r->y, &r->z, &r->q);
  }
  int f = (face == 1 && v.back_valid) ? 1 : 0;
  r->color = v.color[f];
  r->secondary = v.secondary[f];
  for (int u = 0; u < units; ++u) r->texcoord[u] = v.texcoord[u];
  r->fogcoord = v.fogcoord;
}

// Vertices with w_clip <= 0 survive clipping only when degenerate (x=y=z=w=0);
// such primitives are dropped rather than rasterized from infinities.
static bool window_ok(const RasterVertex& r) {
  return std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z) && std::fabs(r.x) < 1e7f &&
         std::fabs(r.y) < 1e7f;
}

static double offset_amount(const Context* ctx, double slope) {
  return slope * ctx->polygon.offset_factor + double(ctx->polygon.offset_units) / double(kDepthMax);
}

void draw_polygon(Context* ctx, const Vertex* const* verts, int n, uint32_t not_edge, const Vertex& provoking) {
  uint32_t and_code = 0xFFFFFFFFu, or_code = 0;
  for (int i = 0; i < n; ++i) {
    uint32_t c = verts[i]->outcode;
    and_code &= c;
    or_code |= c;
  }
  if (and_code) return;
  // The polygon as pointers to its vertices and its edge flags: on the stack
  // for up to 16 (a clipped triangle or quad), no heap allocation per polygon.
  const Vertex* pv_small[16];
  bool edge_small[16];
  std::vector<const Vertex*> pv_big;
  std::unique_ptr<bool[]> edge_big;
  std::vector<Vertex> clipped;
  const Vertex* const* pv = verts;
  int m = n;
  if (or_code) {
    std::vector<Vertex> in(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      in[size_t(i)] = *verts[i];
      if (i < 32 && (not_edge >> i & 1)) in[size_t(i)].edge = false;
    }
    clip_polygon(ctx, in.data(), n, &clipped);
    m = static_cast<int>(clipped.size());
    not_edge = 0;
  }
  if (m < 3) return;
  const Vertex** pw = pv_small;
  bool* edge = edge_small;
  if (m > 16) {
    pv_big.resize(size_t(m));
    edge_big = std::make_unique<bool[]>(size_t(m));
    pw = pv_big.data();
    edge = edge_big.get();
  }
  for (int i = 0; i < m; ++i) {
    pw[i] = or_code ? &clipped[size_t(i)] : pv[i];
    edge[i] = pw[i]->edge && !(i < 32 && (not_edge >> i & 1));
  }
  // Facing from the signed area in window coordinates (GL 1.5 eq. 2.6).
  RasterVertex rv_small[16];
  std::vector<RasterVertex> rv_big;
  RasterVertex* rv = rv_small;
  if (m > 16) {
    rv_big.resize(size_t(m));
    rv = rv_big.data();
  }
  const int units = texcoord_units(ctx);
  for (int i = 0; i < m; ++i) {
    to_window(ctx, *pw[i], 0, units, &rv[i]);
    if (!window_ok(rv[i])) return;
  }
  double area = 0.0;
  for (int i = 0; i < m; ++i) {
    int j = (i + 1) % m;
    area += double(rv[i].x) * rv[j].y - double(rv[j].x) * rv[i].y;
  }
  bool front = ctx->polygon.front_face == GL_CCW ? area > 0.0 : area < 0.0;
  const PolygonState& P = ctx->polygon;
  if (P.cull && (P.cull_face == GL_FRONT_AND_BACK || (P.cull_face == GL_FRONT) == front)) return;
  int face = front ? 0 : 1;
  // two-sided colours: the lighting's, or with a vertex shader GL_VERTEX_PROGRAM_TWO_SIDE's
  const bool two_side =
      ctx->program_flags.vertex ? ctx->vertex_program.two_side : ctx->lighting.enabled && ctx->lighting.two_side;
  if (!front && two_side)
    for (int i = 0; i < m; ++i) to_window(ctx, *pw[i], 1, units, &rv[i]);
  flat_varyings(ctx, provoking, rv, m);
  RasterVertex flat_v;
  const bool flat = ctx->lighting.shade_model == GL_FLAT;
  if (flat) {
    int f = (face == 1 && provoking.back_valid) ? 1 : 0;
    flat_v.color = provoking.color[f];
    flat_v.secondary = provoking.secondary[f];
  }
  if (ctx->render_mode.mode != GL_RENDER) {  // selection / feedback
    select_feedback_polygon(ctx, edge, rv, m, P.mode[face], flat ? &flat_v : nullptr);
    return;
  }
  FragmentState fs = make_fragment_state(ctx, !front);
  GLenum mode = P.mode[face];
  if (mode == GL_FILL) {  // a fan from the first vertex
    for (int i = 1; i + 1 < m; ++i) {
      double off = P.offset_fill ? offset_amount(ctx, triangle_depth_slope(rv[0], rv[i], rv[i + 1])) : 0.0;
      rasterize_triangle(ctx, fs, &rv[0], &rv[i], &rv[i + 1], front, flat ? &flat_v : nullptr, off);
    }
    return;
  }
  double slope = triangle_depth_slope(rv[0], rv[1], rv[2]);
  if (mode == GL_LINE) {
    double off = P.offset_line ? offset_amount(ctx, slope) : 0.0;
    uint32_t counter = 0;
    for (int i = 0; i < m; ++i) {
      if (!edge[i]) continue;
      int j = (i + 1) % m;
      rasterize_line(ctx, fs, rv[i], rv[j], flat ? &flat_v : nullptr, off, &counter);
    }
  } else {
    double off = P.offset_point ? offset_amount(ctx, slope) : 0.0;
    for (int i = 0; i < m; ++i) {
      if (!edge[i]) continue;
      RasterVertex p = rv[i];
      if (flat) {
        p.color = flat_v.color;
        p.secondary = flat_v.secondary;
      }
      rasterize_point(ctx, fs, p,
                      program_point_size(ctx) ? std::min(pw[i]->point_size, kMaxPointSize) : ctx->point.size, off);
    }
  }
}

void draw_line(Context* ctx, const Vertex& a0, const Vertex& b0, const Vertex& provoking) {
  RasterVertex ra, rb;
  const int units = texcoord_units(ctx);
  if (a0.outcode | b0.outcode) {
    Vertex a = a0, b = b0;
    if (!clip_line(ctx, &a, &b)) return;
    to_window(ctx, a, 0, units, &ra);
    to_window(ctx, b, 0, units, &rb);
  } else {
    to_window(ctx, a0, 0, units, &ra);
    to_window(ctx, b0, 0, units, &rb);
  }
  if (!window_ok(ra) || !window_ok(rb)) return;
  flat_varyings(ctx, provoking, &ra, 1);
  flat_varyings(ctx, provoking, &rb, 1);
  RasterVertex flat_v;
  const bool flat = ctx->lighting.shade_model == GL_FLAT;
  if (flat) {
    flat_v.color = provoking.color[0];
    flat_v.secondary = provoking.secondary[0];
  }
  if (ctx->render_mode.mode != GL_RENDER) {  // selection / feedback
    select_feedback_line(ctx, ra, rb, flat ? &flat_v : nullptr);
    return;
  }
  FragmentState fs = make_fragment_state(ctx, false);
  rasterize_line(ctx, fs, ra, rb, flat ? &flat_v : nullptr, 0.0, &ctx->line_stipple_counter);
}

void draw_point(Context* ctx, const Vertex& v) {
  if (v.outcode) return;
  RasterVertex r;
  const int units = texcoord_units(ctx);
  to_window(ctx, v, 0, units, &r);
  if (!window_ok(r)) return;
  float size = ctx->point.size;
  const float* att = ctx->point.distance_attenuation;
  // GL 2.0 3.3: with a vertex shader the shader's size (GL_VERTEX_PROGRAM_POINT_SIZE)
  // or glPointSize's, clamped to the implementation's range only: no attenuation
  if (program_point_size(ctx)) {
    size = v.point_size;
  } else if (!ctx->program_flags.vertex && (att[0] != 1.0f || att[1] != 0.0f || att[2] != 0.0f)) {
    float d = std::sqrt(v.eye[0] * v.eye[0] + v.eye[1] * v.eye[1] + v.eye[2] * v.eye[2]);
    float k = att[0] + att[1] * d + att[2] * d * d;
    size = k > 0.0f ? size * std::sqrt(1.0f / k) : size;
    size = std::fmin(std::fmax(size, ctx->point.size_min), ctx->point.size_max);
  }
  if (size > kMaxPointSize) size = kMaxPointSize;
  if (ctx->render_mode.mode != GL_RENDER) {  // selection / feedback
    select_feedback_point(ctx, r);
    return;
  }
  FragmentState fs = make_fragment_state(ctx, false);
  rasterize_point(ctx, fs, r, size, 0.0);
}

}  // namespace sgl
