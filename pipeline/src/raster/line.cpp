// Aliased line rasterization with the diamond-exit rule. A line is x-major
// when |dx| >= |dy|; it covers one pixel in each column whose centre lies in
// the half-open interval from the first to the last endpoint, corrected at
// the ends: a start point inside its pixel's diamond adds that pixel, an end
// point inside its pixel's diamond removes it (so strips never hit a shared
// vertex twice). A line exactly on a pixel boundary belongs to the lower
// pixel (the spec's tie rule). This matches llvmpipe pixel for pixel on the
// tests here.
// Wide lines are columns (rows) of round(width) fragments: the pixels whose
// centres lie within width / 2 of the line through the endpoints snapped to
// 1/256 pixel, as llvmpipe's parallelogram covers them (its fill convention
// on the edges). Attributes are perspective correct, z is linear in screen
// space.
#include <algorithm>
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
      process_fragment(ctx, fs, f);
    }
  *stipple_counter += static_cast<uint32_t>(std::lround(len));
}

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
  // Major axis coordinate u, minor v.
  double ua = xmajor ? a.x : a.y, ub = xmajor ? b.x : b.y;
  double va = xmajor ? a.y : a.x;
  double du = ub - ua, dv = xmajor ? dy : dx;
  long first, last;  // inclusive range of major-axis pixels
  if (du > 0) {
    first = static_cast<long>(std::ceil(ua - 0.5));
    last = static_cast<long>(std::ceil(ub - 0.5)) - 1;
  } else {
    first = static_cast<long>(std::floor(ua - 0.5));
    last = static_cast<long>(std::floor(ub - 0.5)) + 1;
  }
  const long step = du > 0 ? 1 : -1;
  // Diamond exit (GL 1.5 3.4.1): a start point inside (or on) its pixel's
  // diamond is left by the line, so that pixel is drawn; an end point inside
  // its pixel's diamond never leaves it, so that pixel is not.
  // decided on positions snapped to the 1/256 subpixel grid, so that
  // endpoints on a diamond's edge do not flip with rounding noise
  auto snap = [](double c) { return std::floor(c * kSubpixelOne + 0.5) / kSubpixelOne; };
  const double sua = snap(ua), sva = snap(va), sub = snap(ub), svb = snap(xmajor ? b.y : b.x);
  {
    long ma = static_cast<long>(std::floor(sua)), mb = static_cast<long>(std::floor(sub));
    double da = std::fabs(sua - (ma + 0.5)) + std::fabs(sva - (std::floor(sva) + 0.5));
    double db = std::fabs(sub - (mb + 0.5)) + std::fabs(svb - (std::floor(svb) + 0.5));
    if (da <= 0.5 && first == ma + step) first = ma;
    if (db < 0.5 && last == mb) last = mb - step;
  }
  int width = static_cast<int>(std::lround(ctx->line.width));
  if (width < 1) width = 1;
  // A wide x-major line of positive slope gives a pixel centre exactly on
  // an edge to the upper span (llvmpipe's plane fill convention for its
  // parallelogram); other lines to the lower one.
  const bool upper_tie = xmajor && du * dv > 0;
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
  if ((du > 0 && first > last) || (du < 0 && first < last)) return;
  unsigned units = 0;  // the units whose coordinates are read
  for (int u = 0; u < fs.tex_units; ++u)
    if (fs.tex[u]) units |= 1u << u;
  for (long i = first;; i += step) {
    double uc = i + 0.5;
    // z follows 3.4.1's formula at the pixel centre's projection, t not
    // clamped (the end fragments' centres lie beyond the endpoints); the
    // colours and coordinates stay clamped to the segment
    const double t_z = (uc - ua) / du;
    double t = std::clamp(t_z, 0.0, 1.0);
    double vc = va + t * dv;
    // A line exactly on a pixel boundary goes to the lower pixel: 3.4.1
    // resolves the tie by perturbing the endpoints by (-eps, -eps^2).
    long j = static_cast<long>(std::ceil(vc)) - 1;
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
      if (fs.texturing || fs.fog) interpolate_line_extras(a, b, t, 1.0 / std::fabs(du), xmajor, units, &f);
      // wide lines: the width pixels whose centres lie within width / 2 of
      // the line through the snapped endpoints, extended past them in the end
      // columns (llvmpipe's parallelogram), a centre on an edge as upper_tie says
      const double vs = sub != sua ? sva + (uc - sua) * (svb - sva) / (sub - sua) : sva;
      const double lo = vs - width * 0.5 - 0.5;
      long j0 = width == 1 ? j : static_cast<long>(upper_tie ? std::floor(lo) + 1 : std::ceil(lo));
      for (int w = 0; w < width; ++w) {
        long px = xmajor ? i : j0 + w;
        long py = xmajor ? j0 + w : i;
        if (px < rx0 || px >= rx1 || py < ry0 || py >= ry1) continue;
        f.x = static_cast<int>(px);
        f.y = static_cast<int>(py);
        process_fragment(ctx, fs, f);
      }
    }
    if (i == last) break;
  }
}

}  // namespace sgl
