// Aliased points: a square of round(size) pixels. Odd sizes are centred on
// the pixel holding the point, even sizes on the nearest pixel corner
// (GL 1.5 section 3.3). Point sprites (ARB_point_sprite, GL 2.0 3.3): the
// pixels whose centres lie in the square of side size around the point.
#include <algorithm>
#include <cmath>

#include "raster/raster.h"

namespace sgl {

// GL_POINT_SMOOTH: a disc of diameter size (unrounded); coverage from a 4x4
// grid of samples per pixel multiplies the fragment's alpha.
// A point's fragment before its position: the vertex's attributes, its
// depth with the polygon offset.
static Fragment point_fragment(const RasterVertex& v, double z_offset) {
  Fragment f;
  f.z = v.z + z_offset;
  f.color = v.color;
  f.secondary = v.secondary;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = v.texcoord[u];
  f.fogcoord = v.fogcoord;
  return f;
}

static void rasterize_point_smooth(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size,
                                   double z_offset) {
  const double r = std::max(1.0f, size) * 0.5;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  Fragment f = point_fragment(v, z_offset);
  FragmentSink put(ctx, fs);
  const int x0 = std::max<int>(rx0, int(std::floor(v.x - r))), x1 = std::min<int>(rx1, int(std::ceil(v.x + r)) + 1);
  const int y0 = std::max<int>(ry0, int(std::floor(v.y - r))), y1 = std::min<int>(ry1, int(std::ceil(v.y + r)) + 1);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      int n = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          double px = x + (sx + 0.5) / 4 - v.x, py = y + (sy + 0.5) / 4 - v.y;
          n += (px * px + py * py <= r * r) ? 1 : 0;
        }
      if (n == 0) continue;
      f.x = x;
      f.y = y;
      f.coverage = float(n) / 16.0f;
      put(f);
    }
}

// GL_POINT_SPRITE (GL_POINT_SMOOTH is ignored): the pixel centres in
// [x_w - size/2, x_w + size/2) x [y_w - size/2, y_w + size/2); units with
// GL_COORD_REPLACE get s = 1/2 + (x_f + 1/2 - x_w) / size and t likewise
// (1/2 minus that for GL_UPPER_LEFT), r = 0, q = 1, with their screen
// derivatives (1/size) for the level of detail; gl_PointCoord the same s, t.
static void rasterize_point_sprite(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size,
                                   double z_offset) {
  const PointState& P = ctx->point;
  if (!(size > 0.0f)) return;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  const double half = 0.5 * double(size);
  const long x0 = std::max<long>(rx0, long(std::ceil(v.x - half - 0.5)));
  const long x1 = std::min<long>(rx1, long(std::ceil(v.x + half - 0.5)));
  const long y0 = std::max<long>(ry0, long(std::ceil(v.y - half - 0.5)));
  const long y1 = std::min<long>(ry1, long(std::ceil(v.y + half - 0.5)));
  Fragment f = point_fragment(v, z_offset);
  FragmentSink put(ctx, fs);
  const float inv = 1.0f / size;
  const float t_sign = P.sprite_origin == GL_LOWER_LEFT ? 1.0f : -1.0f;
  unsigned replace = 0;  // the units whose coordinates are replaced
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!P.coord_replace[u]) continue;
    replace |= 1u << u;
    float* d = f.tex_deriv[u];
    for (int k = 0; k < 6; ++k) d[k] = 0.0f;
    d[0] = inv;           // ds/dx
    d[4] = t_sign * inv;  // dt/dy
  }
  for (long y = y0; y < y1; ++y) {
    const float t = 0.5f + t_sign * float((double(y) + 0.5 - v.y) * inv);
    for (long x = x0; x < x1; ++x) {
      const float s = 0.5f + float((double(x) + 0.5 - v.x) * inv);
      for (int u = 0; u < kMaxTextureUnits; ++u)
        if (replace & (1u << u)) f.texcoord[u] = vec4(s, t, 0.0f, 1.0f);
      f.point_coord[0] = s;
      f.point_coord[1] = t;
      f.x = static_cast<int>(x);
      f.y = static_cast<int>(y);
      put(f);
    }
  }
}

void rasterize_point(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size, double z_offset) {
  watch_primitive(ctx, SOFTGL_FRAGMENT_POINT);
  if (ctx->point.sprite) {
    rasterize_point_sprite(ctx, fs, v, size, z_offset);
    return;
  }
  if (ctx->point.smooth) {
    rasterize_point_smooth(ctx, fs, v, size, z_offset);
    return;
  }
  int s = static_cast<int>(std::lround(size));
  if (s < 1) s = 1;
  long x0, y0;
  if (s & 1) {
    x0 = static_cast<long>(std::floor(v.x)) - (s - 1) / 2;
    y0 = static_cast<long>(std::floor(v.y)) - (s - 1) / 2;
  } else {
    x0 = static_cast<long>(std::floor(v.x + 0.5)) - s / 2;
    y0 = static_cast<long>(std::floor(v.y + 0.5)) - s / 2;
  }
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  Fragment f = point_fragment(v, z_offset);
  FragmentSink put(ctx, fs);
  for (long y = std::max<long>(y0, ry0); y < std::min<long>(y0 + s, ry1); ++y)
    for (long x = std::max<long>(x0, rx0); x < std::min<long>(x0 + s, rx1); ++x) {
      f.x = static_cast<int>(x);
      f.y = static_cast<int>(y);
      put(f);
    }
}

}  // namespace sgl
