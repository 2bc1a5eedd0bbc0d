// Span helpers shared by the triangle loops (triangle_fast_spans.h,
// textured_span.h): barycentric weights at a pixel centre, the covered
// pixels of a row, the polygon stipple bit.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "raster/raster.h"

namespace sgl {

// Barycentric weights at the centre of pixel (x, y): from the unsnapped
// plane (z_plane), else from the edge functions e (fixed point).
inline void barycentrics(const TriangleSetup& s, double inv_area, int64_t e0, int64_t e1, int64_t e2, int x, int y,
                         double* l0, double* l1, double* l2) {
  if (s.z_plane) {
    const double px = x + 0.5, py = y + 0.5;
    *l1 = s.l1a + s.l1x * px + s.l1y * py;
    *l2 = s.l2a + s.l2x * px + s.l2y * py;
    *l0 = 1.0 - *l1 - *l2;
  } else {
    *l0 = double(e0) * inv_area;
    *l1 = double(e1) * inv_area;
    *l2 = double(e2) * inv_area;
  }
}

// Whether the edge values of n steps from (e0, e1, e2) by (st0, st1, st2)
// stay exact integers in double (the SIMD spans step them as doubles).
inline bool edges_exact(int64_t e0, int64_t e1, int64_t e2, int64_t st0, int64_t st1, int64_t st2, int64_t n) {
  constexpr int64_t kExact = int64_t(1) << 52;
  return std::llabs(e0) + n * std::llabs(st0) < kExact && std::llabs(e1) + n * std::llabs(st1) < kExact &&
         std::llabs(e2) + n * std::llabs(st2) < kExact;
}

inline bool stipple_pass(const uint32_t* rows, int x, int y) { return (rows[y & 31] >> (31 - (x & 31))) & 1u; }

// The pixels [*xa, *xb) of a row, within [x0, x1), whose centres pass all
// three edge functions; e[i] is edge i at the centre of pixel x0. Exact
// integer arithmetic: the same pixels as testing each one.
inline void row_span(const TriangleSetup& s, const int64_t e[3], int x0, int x1, int* xa, int* xb) {
  int64_t lo = 0, hi = int64_t(x1) - x0;  // k in [lo, hi)
  for (int i = 0; i < 3; ++i) {
    const int64_t v = e[i] + s.bias[i];       // inside: v + A k >= 0
    const int64_t A = s.a[i] * kSubpixelOne;  // step per pixel
    if (A == 0) {
      if (v < 0) hi = lo;
    } else if (A > 0) {
      if (v < 0) lo = std::max(lo, (-v + A - 1) / A);
    } else {
      if (v < 0) hi = lo;
      else hi = std::min(hi, v / -A + 1);
    }
  }
  *xa = x0 + static_cast<int>(lo);
  *xb = x0 + static_cast<int>(std::max(lo, hi));
}

}  // namespace sgl
