// Primitive assembly for the ten glBegin modes, then per-primitive work:
// clipping, window transform, facing, culling, polygon mode and offset.
//
// Provoking vertex for flat shading (GL 1.5 table 2.12): the last vertex of
// each point, line, triangle, quad and strip/fan element; the first vertex
// of a polygon; for a line loop's closing segment, the first vertex.
// Edge flags matter for independent triangles, quads and polygons only;
// strips and fans draw every edge in GL_LINE/GL_POINT mode.
#include "primitive.h"

#include <cmath>

#include "clip.h"
#include "lighting.h"
#include "raster.h"
#include "select_feedback.h"  // part 3

namespace sgl {

void prim_begin(Context* ctx, GLenum mode) {
  ctx->in_begin = true;
  ctx->prim_mode = mode;
  ctx->prim_verts.clear();
  ctx->prim_count = 0;
  ctx->line_stipple_counter = 0;
  ctx->lit_cache.valid = false;
  ctx->lit_cache.usable = ctx->lighting.enabled && !lighting_reads_position(ctx->lighting);
}

bool provoking_next(const Context* ctx) {
  const int n = ctx->prim_count + 1;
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

static Vertex with_edge(const Vertex& v) {
  Vertex r = v;
  r.edge = true;
  return r;
}

// Polygons, and quads wholly inside the clip volume, are drawn as a fan from
// the first vertex of the (clipped) polygon; a quad that needs clipping is
// split first (below). Both are Mesa's choices, so smooth-shaded, lit quads
// interpolate alike in both (GL 1.5 leaves quad interpolation open).
static void draw_quad(Context* ctx, const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d,
                      const Vertex& provoking) {
  if (clip_outcode(ctx, a) | clip_outcode(ctx, b) | clip_outcode(ctx, c) | clip_outcode(ctx, d)) {
    // Mesa clips a quad that crosses the view volume as the triangles
    // (a, b, d) and (b, c, d) (its draw module's split with the last vertex
    // provoking); only unclipped quads reach its rasterizer as (a, b, c),
    // (a, c, d). The diagonal b-d is not a boundary edge.
    Vertex t1[3] = {a, b, d}, t2[3] = {b, c, d};
    t1[1].edge = false;
    t2[2].edge = false;
    draw_polygon(ctx, t1, 3, provoking);
    draw_polygon(ctx, t2, 3, provoking);
    return;
  }
  Vertex q[4] = {a, b, c, d};
  draw_polygon(ctx, q, 4, provoking);
}

void prim_vertex(Context* ctx, const Vertex& v) {
  std::vector<Vertex>& pv = ctx->prim_verts;
  int n = ++ctx->prim_count;
  switch (ctx->prim_mode) {
    case GL_POINTS: draw_point(ctx, v); break;
    case GL_LINES:
      pv.push_back(v);
      if (pv.size() == 2) {
        ctx->line_stipple_counter = 0;
        draw_line(ctx, pv[0], pv[1], pv[1]);
        pv.clear();
      }
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      if (n == 1) {
        pv.assign(2, v);  // [0] first, [1] previous
      } else {
        draw_line(ctx, pv[1], v, v);
        pv[1] = v;
      }
      break;
    case GL_TRIANGLES:
      pv.push_back(v);
      if (pv.size() == 3) {
        draw_polygon(ctx, pv.data(), 3, pv[2]);
        pv.clear();
      }
      break;
    case GL_TRIANGLE_STRIP:
      if (n <= 2) {
        pv.push_back(with_edge(v));
      } else {
        Vertex t[3];
        if (n & 1) {  // odd triangle index (1-based): i, i+1, i+2
          t[0] = pv[0];
          t[1] = pv[1];
        } else {  // even: i+1, i, i+2
          t[0] = pv[1];
          t[1] = pv[0];
        }
        t[2] = with_edge(v);
        draw_polygon(ctx, t, 3, v);
        pv[0] = pv[1];
        pv[1] = t[2];
      }
      break;
    case GL_TRIANGLE_FAN:
      if (n <= 2) {
        pv.push_back(with_edge(v));
      } else {
        Vertex t[3] = {pv[0], pv[1], with_edge(v)};
        draw_polygon(ctx, t, 3, v);
        pv[1] = t[2];
      }
      break;
    case GL_QUADS:
      pv.push_back(v);
      if (pv.size() == 4) {
        draw_quad(ctx, pv[0], pv[1], pv[2], pv[3], pv[3]);
        pv.clear();
      }
      break;
    case GL_QUAD_STRIP:
      pv.push_back(with_edge(v));
      if (pv.size() == 4) {
        // quad (2i-1, 2i, 2i+2, 2i+1) as two triangles split along the
        // 2i-1 .. 2i+2 diagonal before clipping (as Mesa does for strips).
        Vertex t1[3] = {pv[2], pv[0], pv[3]};
        t1[1].edge = false;
        Vertex t2[3] = {pv[0], pv[1], pv[3]};
        t2[2].edge = false;
        draw_polygon(ctx, t1, 3, pv[3]);
        draw_polygon(ctx, t2, 3, pv[3]);
        pv.erase(pv.begin(), pv.begin() + 2);
      }
      break;
    case GL_POLYGON: pv.push_back(v); break;
    default: break;
  }
}

void prim_end(Context* ctx) {
  std::vector<Vertex>& pv = ctx->prim_verts;
  if (ctx->prim_mode == GL_LINE_LOOP && ctx->prim_count >= 2) draw_line(ctx, pv[1], pv[0], pv[0]);
  if (ctx->prim_mode == GL_POLYGON && pv.size() >= 3) draw_polygon(ctx, pv.data(), static_cast<int>(pv.size()), pv[0]);
  pv.clear();
  ctx->in_begin = false;
}

// ---- per-primitive stages ---------------------------------------------------

static void to_window(const Context* ctx, const Vertex& v, int face, RasterVertex* r) {
  const ViewportState& vp = ctx->viewport;
  float q = 1.0f / v.clip[3];
  r->x = (v.clip[0] * q + 1.0f) * (vp.w * 0.5f) + vp.x;
  r->y = (v.clip[1] * q + 1.0f) * (vp.h * 0.5f) + vp.y;
  double zn = double(v.clip[2]) / double(v.clip[3]);
  r->z = zn * ((vp.far_ - vp.near_) * 0.5) + (vp.far_ + vp.near_) * 0.5;
  r->q = q;
  int f = (face == 1 && v.back_valid) ? 1 : 0;
  r->color = v.color[f];
  r->secondary = v.secondary[f];
  for (int u = 0; u < kMaxTextureUnits; ++u) r->texcoord[u] = v.texcoord[u];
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

void draw_polygon(Context* ctx, const Vertex* verts, int n, const Vertex& provoking) {
  uint32_t and_code = 0xFFFFFFFFu, or_code = 0;
  for (int i = 0; i < n; ++i) {
    uint32_t c = clip_outcode(ctx, verts[i]);
    and_code &= c;
    or_code |= c;
  }
  if (and_code) return;
  std::vector<Vertex> clipped;
  const Vertex* pv = verts;
  int m = n;
  if (or_code) {
    clip_polygon(ctx, verts, n, &clipped);
    pv = clipped.data();
    m = static_cast<int>(clipped.size());
  }
  if (m < 3) return;
  // Facing from the signed area in window coordinates (GL 1.5 eq. 2.6).
  // The window vertices: on the stack for up to 16 (a clipped triangle or
  // quad), no heap allocation per polygon.
  RasterVertex rv_small[16];
  std::vector<RasterVertex> rv_big;
  RasterVertex* rv = rv_small;
  if (m > 16) {
    rv_big.resize(size_t(m));
    rv = rv_big.data();
  }
  for (int i = 0; i < m; ++i) {
    to_window(ctx, pv[i], 0, &rv[i]);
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
  if (!front && ctx->lighting.enabled && ctx->lighting.two_side)
    for (int i = 0; i < m; ++i) to_window(ctx, pv[i], 1, &rv[i]);
  RasterVertex flat_v;
  const bool flat = ctx->lighting.shade_model == GL_FLAT;
  if (flat) {
    int f = (face == 1 && provoking.back_valid) ? 1 : 0;
    flat_v.color = provoking.color[f];
    flat_v.secondary = provoking.secondary[f];
  }
  if (ctx->p3.render_mode != GL_RENDER) {  // part 3: selection / feedback
    select_feedback_polygon(ctx, pv, rv, m, P.mode[face], flat ? &flat_v : nullptr);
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
      if (!pv[i].edge) continue;
      int j = (i + 1) % m;
      rasterize_line(ctx, fs, rv[i], rv[j], flat ? &flat_v : nullptr, off, &counter);
    }
  } else {
    double off = P.offset_point ? offset_amount(ctx, slope) : 0.0;
    for (int i = 0; i < m; ++i) {
      if (!pv[i].edge) continue;
      RasterVertex p = rv[i];
      if (flat) {
        p.color = flat_v.color;
        p.secondary = flat_v.secondary;
      }
      rasterize_point(ctx, fs, p, ctx->point.size, off);
    }
  }
}

void draw_line(Context* ctx, const Vertex& a0, const Vertex& b0, const Vertex& provoking) {
  Vertex a = a0, b = b0;
  if (!clip_line(ctx, &a, &b)) return;
  RasterVertex ra, rb;
  to_window(ctx, a, 0, &ra);
  to_window(ctx, b, 0, &rb);
  if (!window_ok(ra) || !window_ok(rb)) return;
  RasterVertex flat_v;
  const bool flat = ctx->lighting.shade_model == GL_FLAT;
  if (flat) {
    flat_v.color = provoking.color[0];
    flat_v.secondary = provoking.secondary[0];
  }
  if (ctx->p3.render_mode != GL_RENDER) {  // part 3: selection / feedback
    select_feedback_line(ctx, ra, rb, flat ? &flat_v : nullptr);
    return;
  }
  FragmentState fs = make_fragment_state(ctx, false);
  rasterize_line(ctx, fs, ra, rb, flat ? &flat_v : nullptr, 0.0, &ctx->line_stipple_counter);
}

void draw_point(Context* ctx, const Vertex& v) {
  if (clip_outcode(ctx, v)) return;
  RasterVertex r;
  to_window(ctx, v, 0, &r);
  if (!window_ok(r)) return;
  float size = ctx->point.size;
  const float* att = ctx->point.distance_attenuation;
  if (att[0] != 1.0f || att[1] != 0.0f || att[2] != 0.0f) {
    float d = std::sqrt(v.eye[0] * v.eye[0] + v.eye[1] * v.eye[1] + v.eye[2] * v.eye[2]);
    float k = att[0] + att[1] * d + att[2] * d * d;
    size = k > 0.0f ? size * std::sqrt(1.0f / k) : size;
    size = std::fmin(std::fmax(size, ctx->point.size_min), ctx->point.size_max);
  }
  if (size > kMaxPointSize) size = kMaxPointSize;
  if (ctx->p3.render_mode != GL_RENDER) {  // part 3: selection / feedback
    select_feedback_point(ctx, r);
    return;
  }
  FragmentState fs = make_fragment_state(ctx, false);
  rasterize_point(ctx, fs, r, size, 0.0);
}

}  // namespace sgl
