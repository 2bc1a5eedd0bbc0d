// Rasterization interface: window-space vertices in, fragments out to the
// per-fragment stage. Triangles are set up once (fixed-point edge equations,
// 8 subpixel bits, top-left rule) and then rasterized per rectangle, so the
// framebuffer can be split into tiles rasterized independently.
#pragma once
#include <cstdint>

#include "main/context.h"
#include "raster/fragment_ops.h"

namespace sgl {

constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;

struct RasterVertex {
  float x, y;  // window coordinates
  double z;    // window z in [0, 1]
  float q;     // 1 / w_clip, for perspective-correct interpolation
  Vec4 color;
  Vec4 secondary;
  Vec4 texcoord[kMaxTextureUnits];
  float fogcoord;
};

struct TriangleSetup {
  const RasterVertex* v[3];
  // Edge i is opposite vertex i; E_i(X, Y) = a*X + b*Y + c over fixed-point
  // pixel-centre coordinates. A sample is inside when E_i + bias_i >= 0 for
  // all i (bias -1 excludes samples exactly on non-top-left edges).
  int64_t a[3], b[3], c[3], bias[3];
  int64_t area2;               // twice the area, in fixed point squared (> 0)
  int minx, miny, maxx, maxy;  // pixel bounding box, max exclusive
  // Window z plane, z = z0 + dzdx * (x - x0) + dzdy * (y - y0), from the
  // unsnapped float window coordinates in double (the snapped fixed-point
  // vertices would tilt the plane by up to slope / 512). z_plane false:
  // the float triangle is (nearly) degenerate; z comes from the fixed-point
  // barycentrics instead.
  bool z_plane;
  double z0, x0, y0, dzdx, dzdy;
  // With z_plane, the barycentric weights of v[1] and v[2] come from the same
  // unsnapped plane: l1 = l1a + l1x * x + l1y * y at the pixel centre (x, y)
  // (and l2 alike, l0 = 1 - l1 - l2), so colours and coordinates agree with
  // z and do not jump with the 1/256-pixel snapping of a sliver's vertices.
  double l1a, l1x, l1y, l2a, l2x, l2y;
  double z_offset;  // polygon offset, window z units
  bool front;
  bool flat;
  Vec4 flat_color, flat_secondary;
};

// Returns false for degenerate (zero-area) or off-screen triangles.
// clip_to_scissor false: the bounding box is clipped to the drawable only.
bool setup_triangle(const Context* ctx, const RasterVertex* v0, const RasterVertex* v1, const RasterVertex* v2,
                    TriangleSetup* s, bool clip_to_scissor = true);
// Setup + rasterize over the whole drawable (scissor applied).
void rasterize_triangle(Context* ctx, const FragmentState& fs, const RasterVertex* v0, const RasterVertex* v1,
                        const RasterVertex* v2, bool front, const RasterVertex* flat, double z_offset);
// The fast path of a set-up triangle (triangle_fast.cpp): when its fragments
// need only the depth and stencil tests, blending and an RGBA8 write, queues
// its job and returns true.
bool rasterize_fast(Context* ctx, const FragmentState& fs, const TriangleSetup& s);

// Line segment a -> b. stipple_counter carries the line-stipple position
// across the segments of a strip.
void rasterize_line(Context* ctx, const FragmentState& fs, const RasterVertex& a, const RasterVertex& b,
                    const RasterVertex* flat, double z_offset, uint32_t* stipple_counter);

void rasterize_point(Context* ctx, const FragmentState& fs, const RasterVertex& v, float size, double z_offset);

// Pixel rectangle that fragments may touch (drawable intersected with scissor).
void drawable_rect(const Context* ctx, int* x0, int* y0, int* x1, int* y1);

// Depth slope of a triangle for polygon offset: max(|dz/dx|, |dz/dy|).
double triangle_depth_slope(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c);

// Whether the CPU and OS support AVX2 (CPUID, read once).
bool cpu_has_avx2();

}  // namespace sgl
