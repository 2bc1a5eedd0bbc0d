// Aliased line rasterization as llvmpipe does it (LineQuad): each segment is
// a parallelogram whose long edges run round(width) / 2 either side of it
// along the minor axis and whose ends cross the major axis at the
// endpoints, an end moved to a pixel boundary when the diamond-exit rule
// (GL 1.5 3.4.1) decides the endpoint's own pixel otherwise than the plain
// edge would; its edges in 1/256 pixel fixed point with the triangles' fill
// convention, in the rasterizer's coordinates (a window-system framebuffer's
// rows top first). Strips hit no shared vertex twice. Attributes are
// perspective correct along the major axis, z is linear in screen space.
#include <algorithm>
#include <climits>
#include <cmath>

#include "raster/raster.h"
#include "texture/texture_sample.h"

namespace sgl {

// GL_LINE_SMOOTH: the segment is a rectangle of the (unrounded) line width;
// each pixel's coverage comes from a 4x4 grid of samples and multiplies the
// fragment's alpha. Attributes are taken at the pixel centre's projection
// onto the segment; the stipple pattern advances one bit per pixel of length.
static void rasterize_line_smooth(Context* ctx, const FragmentState& fs, const RasterVertex& a, const RasterVertex& b,
                                  const RasterVertex* flat, double z_offset, uint32_t* stipple_counter) {
  const double dx = double(b.x) - a.x, dy = double(b.y) - a.y;
  const double len = std::sqrt(dx * dx + dy * dy);
  const double ux = dx / len, uy = dy / len;
  const double hw = std::max(1.0, double(std::min(ctx->line.width, kMaxLineWidth))) * 0.5;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  FragmentSink put(ctx, fs);
  const int x0 = std::max<int>(rx0, int(std::floor(std::min(a.x, b.x) - hw)));
  const int x1 = std::min<int>(rx1, int(std::ceil(std::max(a.x, b.x) + hw)) + 1);
  const int y0 = std::max<int>(ry0, int(std::floor(std::min(a.y, b.y) - hw)));
  const int y1 = std::min<int>(ry1, int(std::ceil(std::max(a.y, b.y) + hw)) + 1);
  const uint32_t repeat = static_cast<uint32_t>(std::max(1, ctx->line.repeat));
  Fragment f;
  f.fogcoord = 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = vec4(0, 0, 0, 1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      int n = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          double px = x + (sx + 0.5) / 4 - a.x, py = y + (sy + 0.5) / 4 - a.y;
          double along = px * ux + py * uy, across = px * uy - py * ux;
          n += (along >= 0 && along < len && std::fabs(across) <= hw) ? 1 : 0;
        }
      if (n == 0) continue;
      double along = (x + 0.5 - a.x) * ux + (y + 0.5 - a.y) * uy;
      double t = std::clamp(along / len, 0.0, 1.0);
      if (ctx->line.stipple) {
        uint32_t bit = ((*stipple_counter + uint32_t(t * len)) / repeat) & 15u;
        if (!((ctx->line.pattern >> bit) & 1u)) continue;
      }
      f.x = x;
      f.y = y;
      f.z = a.z + t * (b.z - a.z) + z_offset;
      if (flat) {
        f.color = flat->color;
        f.secondary = flat->secondary;
      } else {
        double wa = (1.0 - t) * a.q, wb = t * b.q;
        float p = float(wb / (wa + wb));
        for (int k = 0; k < 4; ++k) {
          f.color[k] = a.color[k] + p * (b.color[k] - a.color[k]);
          f.secondary[k] = a.secondary[k] + p * (b.secondary[k] - a.secondary[k]);
        }
      }
      f.coverage = float(n) / 16.0f;
      put(f);
    }
  *stipple_counter += static_cast<uint32_t>(std::lround(len));
}

namespace {

// An aliased line as llvmpipe covers it: a parallelogram with two edges
// parallel to the major axis at round(width) / 2 on either side of the
// segment and two ends perpendicular to it, the ends moved to a pixel
// boundary where the diamond-exit rule (GL 1.5 3.4.1) wants the endpoint's
// own pixel and the plain edge would not give it (or the reverse). Its four
// edges are planes in 1/256 pixel fixed point with the fill convention of
// the triangles (left edges and, with bottom_edge_rule, bottom edges
// inclusive). Coordinates are those of the rasterizer: GL window
// coordinates, y flipped when flip_y (window-system framebuffers, whose rows
// Mesa's state tracker stores top first), pixel centres at integers.
struct LineQuad {
  int64_t c[4], dcdx[4], dcdy[4];
  int x_lo, x_hi, y_lo, y_hi;                       // bounding box, inclusive
  static int64_t floor_div(int64_t a, int64_t b) {  // b > 0
    return a >= 0 ? a / b : -((-a + b - 1) / b);
  }
};

// The pixels a LineQuad covers along the minor axis in each row or column of
// the major axis (x-major: column px = major, rows py; y-major: row py =
// major, columns px), walked one major step at a time without a division:
// each plane's c + dcdy * 256 py - dcdx * 256 px > 0 is k + s * minor > 0,
// k linear in major; for the planes with s != 0 the bound floor(-k / |s|)
// is carried as a quotient and remainder.
class LineQuadWalk {
 public:
  LineQuadWalk(const LineQuad& q, bool xmajor, int64_t major, int64_t major_step) {
    for (int p = 0; p < 4; ++p) {
      const int64_t A = q.dcdy[p] * kSubpixelOne, B = q.dcdx[p] * kSubpixelOne;
      Plane& e = plane_[p];
      e.k = xmajor ? q.c[p] - B * major : q.c[p] + A * major;
      e.dk = (xmajor ? -B : A) * major_step;
      const int64_t s = xmajor ? A : -B;
      e.kind = s == 0 ? 0 : s > 0 ? 1 : -1;
      if (e.kind == 0) continue;
      e.d = s > 0 ? s : -s;
      e.q = LineQuad::floor_div(-e.k, e.d);
      e.r = -e.k - e.q * e.d;
      e.dq = LineQuad::floor_div(-e.dk, e.d);
      e.dr = -e.dk - e.dq * e.d;
    }
  }
  // The minor range [*lo, *hi] at the current major position; false: none.
  bool range(int64_t* lo, int64_t* hi) const {
    int64_t l = INT64_MIN / 4, h = INT64_MAX / 4;
    for (const Plane& e : plane_) {
      if (e.kind == 0) {
        if (e.k <= 0) return false;
      } else if (e.kind > 0) {
        l = std::max(l, e.q + 1);
      } else {
        h = std::min(h, -e.q - 1);
      }
    }
    *lo = l;
    *hi = h;
    return l <= h;
  }
  void step() {
    for (Plane& e : plane_) {
      e.k += e.dk;
      if (e.kind == 0) continue;
      e.q += e.dq;
      e.r += e.dr;
      if (e.r >= e.d) {
        e.r -= e.d;
        ++e.q;
      }
    }
  }

 private:
  struct Plane {
    int64_t k = 0, dk = 0;        // k at the current major position, its change per step
    int kind = 0;                 // the sign of s: 0 a test of the major position alone
    int64_t d = 1, q = 0, r = 0;  // floor(-k / |s|) as q, remainder r in [0, d)
    int64_t dq = 0, dr = 0;       // the change of -k per step, as quotient and remainder of d
  };
  Plane plane_[4];
};

LineQuad line_quad(float x1, float y1, float x2, float y2, int width, bool bottom_edge_rule) {
  auto pos = [](float v) { return v >= 0.0f; };
  auto frac = [](float v) { return v - std::floor(v); };
  auto fixed = [](float v) { return int(std::lrint(v * float(kSubpixelOne))); };
  const float dx = x1 - x2, dy = y1 - y2;  // start minus end
  const float x1d = x1 - std::floor(x1) - 0.5f, y1d = y1 - std::floor(y1) - 0.5f;
  float x2d = x2 - std::floor(x2) - 0.5f, y2d = y2 - std::floor(y2) - 0.5f;
  const bool start_inside = std::fabs(x1d) + std::fabs(y1d) < 0.5f;
  const int half = width * kSubpixelOne / 2;
  float xo = 0, yo = 0, xo_end = 0, yo_end = 0;  // the moves of the first and second corner pair
  float ax = x1, ay = y1, bx = x2, by = y2;      // the corner pairs' points
  int x[4], y[4];
  bool draw_start, draw_end;
  if (std::fabs(dx) >= std::fabs(dy)) {
    const float dydx = dy / dx;
    if (y2d == -0.5f && dy < 0.0f) y2d = 0.5f;
    if (start_inside) draw_start = true;
    else if (pos(x1d) == pos(-dx)) draw_start = false;
    else if (pos(-y1d) != pos(dy)) draw_start = true;
    else draw_start = frac(y1) + x1d * dydx < 1.0f && frac(y1) + x1d * dydx > 0.0f;
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) draw_end = false;
    else if (pos(x2d) != pos(-dx)) draw_end = false;
    else if (pos(-y2d) == pos(dy)) draw_end = true;
    else draw_end = frac(y2) + x2d * dydx < 1.0f && frac(y2) + x2d * dydx > 0.0f;
    if (dx < 0.0f) {  // the start is the left end: the pairs swap
      std::swap(ax, bx);
      std::swap(ay, by);
      if ((x1d <= 0.0f) != draw_start) yo_end = (xo_end = -x1d - 0.5f) * dydx;
      if ((x2d > 0.0f) != draw_end) yo = (xo = -x2d - 0.5f) * dydx;
    } else {
      if ((x1d > 0.0f) != draw_start) yo = (xo = -x1d + 0.5f) * dydx;
      if ((x2d <= 0.0f) != draw_end) yo_end = (xo_end = -x2d + 0.5f) * dydx;
    }
    x[0] = x[3] = fixed(ax + xo - 0.5f);
    x[1] = x[2] = fixed(bx + xo_end - 0.5f);
    y[0] = fixed(ay + yo - 0.5f) - half;
    y[3] = fixed(ay + yo - 0.5f) + half;
    y[1] = fixed(by + yo_end - 0.5f) - half;
    y[2] = fixed(by + yo_end - 0.5f) + half;
  } else {
    const float dxdy = dx / dy;
    if (x2d == -0.5f && dx < 0.0f) x2d = 0.5f;
    if (start_inside) draw_start = true;
    else if (pos(-y1d) == pos(dy)) draw_start = false;
    else if (pos(x1d) != pos(-dx)) draw_start = true;
    else draw_start = frac(x1) + y1d * dxdy < 1.0f && frac(x1) + y1d * dxdy > 0.0f;
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) draw_end = false;
    else if (pos(-y2d) != pos(dy)) draw_end = false;
    else if (pos(x2d) == pos(-dx)) draw_end = true;
    else draw_end = frac(x2) + y2d * dxdy < 1.0f && frac(x2) + y2d * dxdy >= 0.0f;
    if (dy > 0.0f) {  // the start is the upper end: the pairs swap
      std::swap(ax, bx);
      std::swap(ay, by);
      const bool will_start = bottom_edge_rule ? y1d >= 0.0f : y1d > 0.0f;
      const bool will_end = bottom_edge_rule ? y2d < 0.0f : y2d <= 0.0f;
      if (will_start != draw_start) xo_end = (yo_end = -y1d + 0.5f) * dxdy;
      if (will_end != draw_end) xo = (yo = -y2d + 0.5f) * dxdy;
    } else {
      const bool will_start = bottom_edge_rule ? y1d < 0.0f : y1d <= 0.0f;
      const bool will_end = bottom_edge_rule ? y2d >= 0.0f : y2d > 0.0f;
      if (will_start != draw_start) xo = (yo = -y1d - 0.5f) * dxdy;
      if (will_end != draw_end) xo_end = (yo_end = -y2d - 0.5f) * dxdy;
    }
    x[0] = fixed(ax + xo - 0.5f) - half;
    x[3] = fixed(ax + xo - 0.5f) + half;
    x[1] = fixed(bx + xo_end - 0.5f) - half;
    x[2] = fixed(bx + xo_end - 0.5f) + half;
    y[0] = y[3] = fixed(ay + yo - 0.5f);
    y[1] = y[2] = fixed(by + yo_end - 0.5f);
  }
  LineQuad q;
  for (int i = 0; i < 4; ++i) {
    const int n = (i + 1) % 4;
    q.dcdy[i] = int64_t(x[i]) - x[n];
    q.dcdx[i] = int64_t(y[i]) - y[n];
    q.c[i] = q.dcdx[i] * x[i] - q.dcdy[i] * y[i];
    if (q.dcdx[i] < 0) ++q.c[i];  // left edges
    else if (q.dcdx[i] == 0 && (bottom_edge_rule ? q.dcdy[i] < 0 : q.dcdy[i] > 0)) ++q.c[i];
  }
  const int adj = bottom_edge_rule ? 1 : 0;
  auto lo = [](const int* v) { return std::min(std::min(v[0], v[1]), std::min(v[2], v[3])); };
  auto hi = [](const int* v) { return std::max(std::max(v[0], v[1]), std::max(v[2], v[3])); };
  q.x_lo = (lo(x) + kSubpixelOne - 1) >> kSubpixelBits;
  q.x_hi = ((hi(x) + kSubpixelOne - 1) >> kSubpixelBits) - 1;
  q.y_lo = (lo(y) + kSubpixelOne - 1 + adj) >> kSubpixelBits;
  q.y_hi = ((hi(y) + kSubpixelOne - 1 + adj) >> kSubpixelBits) - 1;
  return q;
}

}  // namespace

void rasterize_line(Context* ctx, const FragmentState& fs, const RasterVertex& a, const RasterVertex& b,
                    const RasterVertex* flat, double z_offset, uint32_t* stipple_counter) {
  watch_primitive(ctx, SOFTGL_FRAGMENT_LINE);
  double dx = double(b.x) - a.x, dy = double(b.y) - a.y;
  if (dx == 0.0 && dy == 0.0) return;
  if (ctx->line.smooth) {
    rasterize_line_smooth(ctx, fs, a, b, flat, z_offset, stipple_counter);
    return;
  }
  const bool xmajor = std::fabs(dx) >= std::fabs(dy);
  // Major axis coordinate u.
  const double ua = xmajor ? a.x : a.y, ub = xmajor ? b.x : b.y;
  const double du = ub - ua;
  if (du == 0.0) return;
  int width = static_cast<int>(std::lrint(std::max(1.0f, ctx->line.width)));
  // llvmpipe rasterizes in the state tracker's coordinates: a window-system
  // framebuffer's rows top first (y flipped), a framebuffer object's as GL's;
  // with the bottom-edge fill convention in the first case
  const bool flip = !ctx->fbo.installed;
  const float H = float(ctx->fb.height);
  const LineQuad q = line_quad(a.x, flip ? H - a.y : a.y, b.x, flip ? H - b.y : b.y, width, flip);
  // the major-axis pixels of the bounding box, from the start's side
  long lo_m, hi_m;
  if (xmajor) {
    lo_m = q.x_lo;
    hi_m = q.x_hi;
  } else {
    lo_m = flip ? long(ctx->fb.height) - 1 - q.y_hi : q.y_lo;
    hi_m = flip ? long(ctx->fb.height) - 1 - q.y_lo : q.y_hi;
  }
  if (lo_m > hi_m) return;
  const long step = du > 0 ? 1 : -1;
  const long first = step > 0 ? lo_m : hi_m, last = step > 0 ? hi_m : lo_m;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  const bool stipple = ctx->line.stipple;
  const uint32_t repeat = static_cast<uint32_t>(std::max(1, ctx->line.repeat));
  Fragment f;
  f.fogcoord = 0.0f;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = vec4(0, 0, 0, 1);
  if (flat) {
    f.color = flat->color;
    f.secondary = flat->secondary;
  }
  unsigned units = 0;  // the units whose coordinates are read
  for (int u = 0; u < fs.tex_units; ++u)
    if (fs.tex[u]) units |= 1u << u;
  FragmentSink put(ctx, fs);
  // the major position in the rasterizer's coordinates (a y-major line's
  // rows run the other way when y is flipped)
  const bool major_flipped = !xmajor && flip;
  LineQuadWalk walk(q, xmajor, major_flipped ? int64_t(ctx->fb.height) - 1 - first : first,
                    major_flipped ? -step : step);
  for (long i = first;; i += step) {
    double uc = i + 0.5;
    // the minor-axis pixels this major one covers, in GL window coordinates
    int64_t r_lo, r_hi;
    const bool any = walk.range(&r_lo, &r_hi);
    walk.step();
    if (!any) {
      if (i == last) break;
      continue;
    }
    const bool minor_flipped = xmajor && flip;
    const long cover_lo = long(minor_flipped ? int64_t(ctx->fb.height) - 1 - r_hi : r_lo);
    const long cover_hi = long(minor_flipped ? int64_t(ctx->fb.height) - 1 - r_lo : r_hi);
    // z follows 3.4.1's formula at the pixel centre's projection, t not
    // clamped (the end fragments' centres lie beyond the endpoints); the
    // colours and coordinates stay clamped to the segment
    const double t_z = (uc - ua) / du;
    double t = std::clamp(t_z, 0.0, 1.0);
    bool draw = true;
    if (stipple) {
      uint32_t bit = (*stipple_counter / repeat) & 15u;
      draw = (ctx->line.pattern >> bit) & 1u;
      ++*stipple_counter;
    }
    if (draw) {
      f.z = a.z + t_z * (b.z - a.z) + z_offset;
      if (!flat) {
        double wa = (1.0 - t) * a.q, wb = t * b.q;
        float p = float(wb / (wa + wb));
        for (int k = 0; k < 4; ++k) {
          f.color[k] = a.color[k] + p * (b.color[k] - a.color[k]);
          f.secondary[k] = a.secondary[k] + p * (b.secondary[k] - a.secondary[k]);
        }
      }
      if (fs.program) interpolate_line_extras(a, b, t, 1.0 / std::fabs(du), xmajor, (1u << kMaxTextureUnits) - 1, &f);
      else if (fs.texturing || fs.fog) interpolate_line_extras(a, b, t, 1.0 / std::fabs(du), xmajor, units, &f);
      for (long v = cover_lo; v <= cover_hi; ++v) {
        long px = xmajor ? i : v;
        long py = xmajor ? v : i;
        if (px < rx0 || px >= rx1 || py < ry0 || py >= ry1) continue;
        f.x = static_cast<int>(px);
        f.y = static_cast<int>(py);
        put(f);
      }
    }
    if (i == last) break;
  }
}

}  // namespace sgl
