// Triangle rasterization: fixed-point edge equations (8 subpixel bits),
// samples at pixel centres, top-left fill rule, perspective-correct
// attributes, window z interpolated linearly in screen space (a plane
// through the unsnapped vertices, evaluated in double at the pixel centre).
// This file: triangle setup, the general path's rows and the choice between
// it and the fast path (triangle_fast.cpp).
#include <algorithm>
#include <cmath>

#include "raster/fog.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"
#include "raster/span.h"
#include "texture/texture_sample.h"

namespace sgl {

// Window coordinates to 1/256 pixel, ties to even (as llvmpipe's SSE
// conversion), computed without the FPU rounding mode so that a program's
// fesetround cannot move a pixel.
static int64_t to_fixed(float v) {
  const double x = double(v) * kSubpixelOne;  // exact: a float times 2^8
  double r = std::floor(x + 0.5);
  if (r - x == 0.5 && std::fmod(r, 2.0) != 0.0) r -= 1.0;
  return static_cast<int64_t>(r);
}

void drawable_rect(const Context* ctx, int* x0, int* y0, int* x1, int* y1) {
  *x0 = 0;
  *y0 = 0;
  *x1 = ctx->fb.width;
  *y1 = ctx->fb.height;
  if (ctx->scissor.enabled) {
    *x0 = std::max(*x0, ctx->scissor.x);
    *y0 = std::max(*y0, ctx->scissor.y);
    *x1 = std::min<int64_t>(*x1, int64_t(ctx->scissor.x) + ctx->scissor.w);
    *y1 = std::min<int64_t>(*y1, int64_t(ctx->scissor.y) + ctx->scissor.h);
  }
}

double triangle_depth_slope(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
  double x1 = b.x - a.x, y1 = b.y - a.y, z1 = b.z - a.z;
  double x2 = c.x - a.x, y2 = c.y - a.y, z2 = c.z - a.z;
  double det = x1 * y2 - x2 * y1;
  if (det == 0.0) return 0.0;
  double dzdx = (z1 * y2 - z2 * y1) / det;
  double dzdy = (z2 * x1 - z1 * x2) / det;
  return std::max(std::fabs(dzdx), std::fabs(dzdy));
}

bool setup_triangle(const Context* ctx, const RasterVertex* v0, const RasterVertex* v1, const RasterVertex* v2,
                    TriangleSetup* s, bool clip_to_scissor) {
  const RasterVertex* v[3] = {v0, v1, v2};
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = to_fixed(v[i]->x);
    Y[i] = to_fixed(v[i]->y);
  }
  int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return false;
  if (area2 < 0) {  // make counter-clockwise so that inside is E > 0
    std::swap(v[1], v[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3, k = (i + 2) % 3;
    int64_t dx = X[k] - X[j], dy = Y[k] - Y[j];
    s->a[i] = -dy;
    s->b[i] = dx;
    s->c[i] = dy * X[j] - dx * Y[j];
    // Fill rule: samples exactly on an edge belong to the triangle when the
    // edge is a left edge (runs downward here) or a horizontal edge with the
    // interior above it. In GL window space (y up) this is the top-left rule
    // of a y-down raster, which is what Mesa's llvmpipe does.
    bool top_left = dy < 0 || (dy == 0 && dx > 0);
    s->bias[i] = top_left ? 0 : -1;
    s->v[i] = v[i];
  }
  s->area2 = area2;
  {
    // z plane from the float positions (GL: z linear in window x, y).
    const double ax = v[0]->x, ay = v[0]->y;
    const double x1 = v[1]->x - ax, y1 = v[1]->y - ay, z1 = v[1]->z - v[0]->z;
    const double x2 = v[2]->x - ax, y2 = v[2]->y - ay, z2 = v[2]->z - v[0]->z;
    const double det = x1 * y2 - x2 * y1;  // same sign as area2 unless a sliver
    const double snapped = double(area2) / double(int64_t(kSubpixelOne) * kSubpixelOne);
    // Use it unless snapping changed the area a lot (a subpixel sliver, whose
    // float plane could be arbitrarily steep): then the barycentrics of the
    // snapped triangle keep z within the vertices' range.
    s->z_plane = det > 0.0 && std::fabs(det - snapped) <= 0.25 * snapped;
    s->x0 = ax;
    s->y0 = ay;
    s->z0 = v[0]->z;
    s->dzdx = s->z_plane ? (z1 * y2 - z2 * y1) / det : 0.0;
    s->dzdy = s->z_plane ? (z2 * x1 - z1 * x2) / det : 0.0;
    if (s->z_plane) {  // l1 = ((px - ax) y2 - x2 (py - ay)) / det, l2 = (x1 (py - ay) - (px - ax) y1) / det
      const double inv = 1.0 / det;
      s->l1x = y2 * inv;
      s->l1y = -x2 * inv;
      s->l1a = -(ax * s->l1x + ay * s->l1y);
      s->l2x = -y1 * inv;
      s->l2y = x1 * inv;
      s->l2a = -(ax * s->l2x + ay * s->l2y);
    } else {
      s->l1a = s->l1x = s->l1y = s->l2a = s->l2x = s->l2y = 0.0;
    }
  }
  int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
  int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
  int rx0 = 0, ry0 = 0, rx1 = ctx->fb.width, ry1 = ctx->fb.height;
  if (clip_to_scissor) drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  // pixel i is a candidate when its centre i*256+128 lies in [min, max]
  s->minx = static_cast<int>(std::max<int64_t>(rx0, (minX - kSubpixelOne / 2 + kSubpixelOne - 1) >> kSubpixelBits));
  s->miny = static_cast<int>(std::max<int64_t>(ry0, (minY - kSubpixelOne / 2 + kSubpixelOne - 1) >> kSubpixelBits));
  s->maxx = static_cast<int>(std::min<int64_t>(rx1, ((maxX - kSubpixelOne / 2) >> kSubpixelBits) + 1));
  s->maxy = static_cast<int>(std::min<int64_t>(ry1, ((maxY - kSubpixelOne / 2) >> kSubpixelBits) + 1));
  if (ctx->polygon.smooth) {  // partly covered pixels around the edges too
    s->minx = std::max(rx0, s->minx - 1);
    s->miny = std::max(ry0, s->miny - 1);
    s->maxx = std::min(rx1, s->maxx + 1);
    s->maxy = std::min(ry1, s->maxy + 1);
  }
  return s->minx < s->maxx && s->miny < s->maxy;
}

void fill_general_job(Context* ctx, const FragmentState& fs, const TriangleSetup& s, RasterJob* j) {
  j->kind = RasterJob::kGeneral;
  j->setup = s;
  for (int i = 0; i < 3; ++i) {
    j->v[i] = *s.v[i];
    j->setup.v[i] = &j->v[i];
  }
  GeneralTri& g = j->gen;
  g.s = &j->setup;
  g.fs = fs;
  g.cb = ctx->color;
  g.depth = ctx->depth;
  g.stencil = ctx->stencil;
  g.fog = ctx->fog;
  g.ops.cb = &g.cb;
  g.ops.depth = &g.depth;
  g.ops.stencil = &g.stencil;
  g.ops.fog = &g.fog;
  for (int u = 0; u < fs.tex_units; ++u) {
    if (fs.tex[u]) g.env[u] = ctx->texture.unit[u].env;
    g.ops.env[u] = &g.env[u];
  }
  g.ops.fb = &ctx->fb;
  g.ops.samples_passed = nullptr;
  g.stipple = ctx->polygon.stipple;
  g.smooth = ctx->polygon.smooth;
  if (g.stipple) std::memcpy(g.stipple_rows, ctx->polygon_stipple.rows, sizeof g.stipple_rows);
  g.textured = !fs.program && textured_rows_eligible(ctx, fs);
  j->x0 = s.minx;
  j->y0 = s.miny;
  j->x1 = s.maxx;
  j->y1 = s.maxy;
}

// The fragment of set-up triangle s at pixel (x, y), whose edge values at
// the pixel centre are ev: position, window z, and (unless flat: the caller
// sets those) colours, then texture coordinates and fog as fs needs them.
__attribute__((always_inline)) static inline void triangle_fragment(const TriangleSetup& s, const FragmentState& fs,
                                                                    double inv_area, unsigned units, const int64_t* ev,
                                                                    int fx, int fy, Fragment* out) {
  const RasterVertex& A = *s.v[0];
  const RasterVertex& B = *s.v[1];
  const RasterVertex& C = *s.v[2];
  double l0, l1, l2;
  barycentrics(s, inv_area, ev[0], ev[1], ev[2], fx, fy, &l0, &l1, &l2);
  out->x = fx;
  out->y = fy;
  if (s.z_plane) out->z = s.z0 + s.dzdx * ((fx + 0.5) - s.x0) + s.dzdy * ((fy + 0.5) - s.y0) + s.z_offset;
  else out->z = A.z + l1 * (B.z - A.z) + l2 * (C.z - A.z) + s.z_offset;
  out->inv_w = float(l0 * A.q + l1 * B.q + l2 * C.q);
  if (!s.flat) {
    // Perspective-correct weights of B and C; attributes as
    // a_A + p1 (a_B - a_A) + p2 (a_C - a_A) so constants stay exact.
    double w0 = l0 * A.q, w1 = l1 * B.q, w2 = l2 * C.q;
    double inv = 1.0 / (w0 + w1 + w2);
    float p1 = float(w1 * inv), p2 = float(w2 * inv);
    for (int k = 0; k < 4; ++k) {
      out->color[k] = A.color[k] + p1 * (B.color[k] - A.color[k]) + p2 * (C.color[k] - A.color[k]);
      out->secondary[k] =
          A.secondary[k] + p1 * (B.secondary[k] - A.secondary[k]) + p2 * (C.secondary[k] - A.secondary[k]);
    }
  }
  if (fs.program) interpolate_triangle_extras(s, l0, l1, l2, (1u << kMaxTextureUnits) - 1, 0, out);
  else if (fs.texturing || fs.fog) interpolate_triangle_extras(s, l0, l1, l2, units, fs.lod_units, out);
}

void rasterize_general_rows(const GeneralTri& g, int x0, int y0, int x1, int y1) {
  if (g.textured) {
    rasterize_textured_rows(g, x0, y0, x1, y1);
    return;
  }
  const TriangleSetup& s = *g.s;
  const FragmentState& fs = g.fs;
  x0 = std::max(x0, s.minx);
  y0 = std::max(y0, s.miny);
  x1 = std::min(x1, s.maxx);
  y1 = std::min(y1, s.maxy);
  if (x0 >= x1 || y0 >= y1) return;
  const bool stipple = g.stipple;
  const bool smooth = g.smooth;
  const double inv_area = 1.0 / double(s.area2);
  Fragment f;
  f.fogcoord = 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = vec4(0, 0, 0, 1);
  if (s.flat) {
    f.color = s.flat_color;
    f.secondary = s.flat_secondary;
  }
  unsigned units = 0;
  for (int u = 0; u < fs.tex_units; ++u)
    if (fs.tex[u]) units |= 1u << u;
  const int64_t px0 = int64_t(x0) * kSubpixelOne + kSubpixelOne / 2;
  for (int y = y0; y < y1; ++y) {
    const int64_t py = int64_t(y) * kSubpixelOne + kSubpixelOne / 2;
    int64_t e[3];
    for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px0 + s.b[i] * py + s.c[i];
    int xa = x0, xb = x1;
    if (!smooth) {  // only the covered span (a smooth polygon also covers pixels partly)
      row_span(s, e, x0, x1, &xa, &xb);
      for (int i = 0; i < 3; ++i) e[i] += s.a[i] * kSubpixelOne * int64_t(xa - x0);
    }
    for (int x = xa; x < xb; ++x) {
      bool inside;
      if (smooth) {
        // GL_POLYGON_SMOOTH: coverage from a 4x4 grid of samples per pixel
        int n = 0;
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const int64_t ox = 32 + 64 * sx - 128, oy = 32 + 64 * sy - 128;
            bool in = true;
            for (int i = 0; i < 3; ++i) in = in && e[i] + s.a[i] * ox + s.b[i] * oy + s.bias[i] >= 0;
            n += in ? 1 : 0;
          }
        inside = n > 0;
        f.coverage = float(n) / 16.0f;
      } else {
        inside = e[0] + s.bias[0] >= 0 && e[1] + s.bias[1] >= 0 && e[2] + s.bias[2] >= 0;
      }
      if (inside && (!stipple || stipple_pass(g.stipple_rows, x, y))) {
        auto interpolate = [&](const int64_t* ev, int fx, int fy, Fragment* out) {
          triangle_fragment(s, fs, inv_area, units, ev, fx, fy, out);
        };
        interpolate(e, x, y, &f);
        Fragment right, up;
        if (fs.program && fs.program_neighbours) {
          // the neighbours of a 2x2 quad, past the edges where they fall outside
          right = f;
          up = f;
          const int64_t er[3] = {e[0] + s.a[0] * kSubpixelOne, e[1] + s.a[1] * kSubpixelOne,
                                 e[2] + s.a[2] * kSubpixelOne};
          const int64_t eu[3] = {e[0] + s.b[0] * kSubpixelOne, e[1] + s.b[1] * kSubpixelOne,
                                 e[2] + s.b[2] * kSubpixelOne};
          interpolate(er, x + 1, y, &right);
          interpolate(eu, x, y + 1, &up);
          f.right = &right;
          f.up = &up;
        }
        process_fragment_ops(g.ops, fs, f);
      }
      for (int i = 0; i < 3; ++i) e[i] += s.a[i] * kSubpixelOne;
    }
  }
}

// Pixel history: the fragment the triangle makes at the watched pixel, if
// any, recorded by a dry run of the general per-fragment path on the
// framebuffer as the triangle finds it (queued work flushed first), before
// the triangle is drawn by whichever path draws it.
static void watch_triangle(Context* ctx, const FragmentState& fs, const RasterVertex* v0, const RasterVertex* v1,
                           const RasterVertex* v2, bool front, const RasterVertex* flat, double z_offset) {
  watch_primitive(ctx, SOFTGL_FRAGMENT_TRIANGLE);
  PixelWatch& w = *ctx->pixel_watch;
  if (ctx->fbo.installed || w.x >= ctx->fb.width || w.y >= ctx->fb.height) return;
  TriangleSetup s;
  if (!setup_triangle(ctx, v0, v1, v2, &s, false)) return;
  if (w.x < s.minx || w.x >= s.maxx || w.y < s.miny || w.y >= s.maxy) return;
  s.front = front;
  s.flat = flat != nullptr;
  s.z_offset = z_offset;
  const int64_t px = int64_t(w.x) * kSubpixelOne + kSubpixelOne / 2,
                py = int64_t(w.y) * kSubpixelOne + kSubpixelOne / 2;
  int64_t e[3];
  for (int i = 0; i < 3; ++i) e[i] = s.a[i] * px + s.b[i] * py + s.c[i];
  Fragment f;
  f.fogcoord = 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = vec4(0, 0, 0, 1);
  if (ctx->polygon.smooth) {
    int n = 0;
    for (int sy = 0; sy < 4; ++sy)
      for (int sx = 0; sx < 4; ++sx) {
        const int64_t ox = 32 + 64 * sx - 128, oy = 32 + 64 * sy - 128;
        bool in = true;
        for (int i = 0; i < 3; ++i) in = in && e[i] + s.a[i] * ox + s.b[i] * oy + s.bias[i] >= 0;
        n += in ? 1 : 0;
      }
    if (n == 0) return;
    f.coverage = float(n) / 16.0f;
  } else if (!(e[0] + s.bias[0] >= 0 && e[1] + s.bias[1] >= 0 && e[2] + s.bias[2] >= 0)) {
    return;
  }
  if (ctx->polygon.stipple && !stipple_pass(ctx->polygon_stipple.rows, w.x, w.y)) return;
  if (flat) {
    f.color = flat->color;
    f.secondary = flat->secondary;
  }
  raster_flush(ctx);  // the pixel as the triangle finds it
  unsigned units = 0;
  for (int u = 0; u < fs.tex_units; ++u)
    if (fs.tex[u]) units |= 1u << u;
  const double inv_area = 1.0 / double(s.area2);
  triangle_fragment(s, fs, inv_area, units, e, w.x, w.y, &f);
  Fragment right = f, up = f;
  if (fs.program && fs.program_neighbours) {
    const int64_t er[3] = {e[0] + s.a[0] * kSubpixelOne, e[1] + s.a[1] * kSubpixelOne, e[2] + s.a[2] * kSubpixelOne};
    const int64_t eu[3] = {e[0] + s.b[0] * kSubpixelOne, e[1] + s.b[1] * kSubpixelOne, e[2] + s.b[2] * kSubpixelOne};
    triangle_fragment(s, fs, inv_area, units, er, w.x + 1, w.y, &right);
    triangle_fragment(s, fs, inv_area, units, eu, w.x, w.y + 1, &up);
    f.right = &right;
    f.up = &up;
  }
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  const FragmentState& state = fs;
  if (w.x < rx0 || w.x >= rx1 || w.y < ry0 || w.y >= ry1)
    record_scissored_fragment(context_fragment_ops(ctx, state), state, f, SOFTGL_FRAGMENT_TRIANGLE, &w);
  else
    record_fragment(context_fragment_ops(ctx, state), state, f, SOFTGL_FRAGMENT_TRIANGLE, ctx->scissor.enabled, false,
                    &w);
}

void rasterize_triangle(Context* ctx, const FragmentState& fs, const RasterVertex* v0, const RasterVertex* v1,
                        const RasterVertex* v2, bool front, const RasterVertex* flat, double z_offset) {
  if (ctx->pixel_watch) [[unlikely]]
    watch_triangle(ctx, fs, v0, v1, v2, front, flat, z_offset);
  TriangleSetup s;
  if (!setup_triangle(ctx, v0, v1, v2, &s)) return;
  s.front = front;
  s.flat = flat != nullptr;
  if (flat) {
    s.flat_color = flat->color;
    s.flat_secondary = flat->secondary;
  }
  s.z_offset = z_offset;
  if (rasterize_fast(ctx, fs, s)) return;
  // An active occlusion query counts fragments in the context: at once, on
  // this thread. Anything else is queued with copies of its state.
  const bool at_once = ctx->queries.active;
  static thread_local RasterJob inline_job;
  RasterJob* j = at_once ? &inline_job : queue_job(ctx);
  if (at_once) raster_flush(ctx);
  fill_general_job(ctx, fs, s, j);
  if (at_once) {
    j->gen.ops.samples_passed = &ctx->queries.samples_passed;
    rasterize_general_rows(j->gen, j->x0, j->y0, j->x1, j->y1);
  } else {
    queue_submit(ctx);
  }
}

}  // namespace sgl
