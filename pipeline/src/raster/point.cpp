// Aliased points: a square of round(size) pixels. Odd sizes are centred on
// the pixel holding the point, even sizes on the nearest pixel corner
// (GL 1.5 section 3.3).
#include <algorithm>
#include <cmath>

#include "raster/raster.h"

namespace sgl {

// GL_POINT_SMOOTH: a disc of diameter size (unrounded); coverage from a 4x4
// grid of samples per pixel multiplies the fragment's alpha.
static void rasterize_point_smooth(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size,
                                   double z_offset) {
  const double r = std::max(1.0f, size) * 0.5;
  int rx0, ry0, rx1, ry1;
  drawable_rect(ctx, &rx0, &ry0, &rx1, &ry1);
  Fragment f;
  f.z = v.z + z_offset;
  f.color = v.color;
  f.secondary = v.secondary;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = v.texcoord[u];
  f.fogcoord = v.fogcoord;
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
      process_fragment(ctx, fs, f);
    }
}

void rasterize_point(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size, double z_offset) {
  watch_primitive(ctx, SOFTGL_FRAGMENT_POINT);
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
  Fragment f;
  f.z = v.z + z_offset;
  f.color = v.color;
  f.secondary = v.secondary;
  for (int u = 0; u < kMaxTextureUnits; ++u) f.texcoord[u] = v.texcoord[u];
  f.fogcoord = v.fogcoord;
  for (long y = std::max<long>(y0, ry0); y < std::min<long>(y0 + s, ry1); ++y)
    for (long x = std::max<long>(x0, rx0); x < std::min<long>(x0 + s, rx1); ++x) {
      f.x = static_cast<int>(x);
      f.y = static_cast<int>(y);
      process_fragment(ctx, fs, f);
    }
}

}  // namespace sgl
