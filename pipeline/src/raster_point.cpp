// Aliased points: a square of round(size) pixels. Odd sizes are centred on
// the pixel holding the point, even sizes on the nearest pixel corner
// (GL 1.5 section 3.3).
#include <algorithm>
#include <cmath>

#include "raster.h"

namespace sgl {

void rasterize_point(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size,
                     double z_offset) {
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
