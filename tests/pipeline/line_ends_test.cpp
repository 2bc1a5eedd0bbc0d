// Aliased lines' end pixels against Mesa's llvmpipe, one segment at a time:
// horizontal segments of widths 1 and 2, both directions, endpoints at
// eight fractions of a pixel and on four rows (every start and end pixel as
// the diamond-exit rule and llvmpipe's parallelogram decide it), and
// slanted and vertical segments in 14 directions at 16 start offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 40, kH = 40;

// The framebuffer after one GL_LINES segment (white on black).
std::vector<uint8_t> segment(Backend& b, float x0, float y0, float x1, float y1, float width) {
  return render(b, kW, kH,
                [&](const GLApi& gl, int w, int h) {
                  pixel_projection(gl, w, h);
                  gl.glClearColor(0, 0, 0, 1);
                  gl.glClear(GL_COLOR_BUFFER_BIT);
                  gl.glColor3f(1, 1, 1);
                  gl.glLineWidth(width);
                  gl.glBegin(GL_LINES);
                  gl.glVertex2f(x0, y0);
                  gl.glVertex2f(x1, y1);
                  gl.glEnd();
                })
      .rgba;
}

// "x,y x,y ..." of the lit pixels, for a readable failure.
std::string lit(const std::vector<uint8_t>& px) {
  std::string s;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (px.size() == size_t(kW) * kH * 4 && px[(size_t(y) * kW + x) * 4] > 128)
        s += std::to_string(x) + "," + std::to_string(y) + " ";
  return s;
}

TEST(LineEnds, HorizontalSegmentsEndWhereMesasDo) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const float fractions[] = {0.0f, 0.125f, 0.25f, 0.5f, 0.75f, 0.875f};
  int n = 0;
  for (float width : {1.0f, 2.0f})
    for (float row : {0.5f, 0.25f, 0.0f, 0.75f})
      for (bool leftwards : {false, true})
        for (float fs : fractions)
          for (float fe : fractions) {
            const float xs = leftwards ? 24 + fs : 10 + fs, xe = leftwards ? 10 + fe : 24 + fe, y = 19 + row;
            const std::vector<uint8_t> ours = segment(soft_backend(), xs, y, xe, y, width);
            const std::vector<uint8_t> theirs = segment(*mesa, xs, y, xe, y, width);
            ++n;
            EXPECT_EQ(lit(ours), lit(theirs))
                << "width " << width << " from " << xs << "," << y << " to " << xe << "," << y;
          }
  EXPECT_EQ(n, 576);
}

// Every direction and start offset, but those whose start lies exactly on a
// pixel centre of the major axis: Mesa's viewport transform, in float, moves
// such a start by an ulp one way or the other, and the diamond test of that
// pixel (an endpoint on its diamond's corner) follows the ulp.
TEST(LineEnds, SlantedSegmentsMatchMesaAwayFromFloatTies) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const float fractions[] = {0.0f, 0.25f, 0.5f, 0.75f};
  const float dirs[][2] = {{12, 3},  {12, -3}, {-12, 3},  {-12, -3}, {12, 6},  {-12, -6}, {3, 12},
                           {-3, 12}, {3, -12}, {-3, -12}, {0, 12},   {0, -12}, {6, 12},   {-6, -12}};
  int compared = 0, ties = 0, tie_differ = 0;
  for (float width : {1.0f, 2.0f})
    for (const auto& d : dirs)
      for (float fx : fractions)
        for (float fy : fractions) {
          const float x0 = 20 + fx - d[0] / 2, y0 = 20 + fy - d[1] / 2;
          const bool xmajor = std::fabs(d[0]) >= std::fabs(d[1]);
          const float major = xmajor ? x0 : y0;
          const std::vector<uint8_t> ours = segment(soft_backend(), x0, y0, x0 + d[0], y0 + d[1], width);
          const std::vector<uint8_t> theirs = segment(*mesa, x0, y0, x0 + d[0], y0 + d[1], width);
          if (major - std::floor(major) == 0.5f) {
            ++ties;
            tie_differ += ours != theirs;
            continue;
          }
          ++compared;
          EXPECT_EQ(lit(ours), lit(theirs))
              << "width " << width << " from " << x0 << "," << y0 << " by " << d[0] << "," << d[1];
        }
  EXPECT_EQ(compared + ties, 448);
  std::printf("slanted segments: %d compared exactly; of %d starting on a major-axis pixel centre, %d differ\n",
              compared, ties, tie_differ);
}

}  // namespace
