// Wide aliased lines against Mesa's llvmpipe: separate GL_LINES segments of
// widths 2 to 5, axis-aligned and at 45 degrees in both directions, with
// endpoints on pixel centres, corners and between, so that many pixel centres
// lie exactly on the long edges of llvmpipe's parallelogram, each drawn with
// GL_XOR over a grey background. Along each segment (more than width / 2 + 1
// pixels from its ends) every pixel covered must be one Mesa covers; the end
// caps still differ by a few pixels (llvmpipe moves a wide line's ends by
// its diamond-exit decisions in ways soft does not follow), which the test
// counts and reports but does not require.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 96, kH = 96;

struct Segment {
  float x0, y0, x1, y1;
  int width;
};

std::vector<uint8_t> render(Backend& b, float offset, std::vector<Segment>* segments) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  pixel_projection(gl, kW, kH);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_COLOR_LOGIC_OP);
  gl.glLogicOp(GL_XOR);
  gl.glColor3f(1, 1, 1);
  // (dx, dy) directions: 45 degrees both ways, shallow and steep, both signs
  const float dirs[][2] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}, {2, 2}, {-2, 2}};
  int k = 0;
  for (int width = 2; width <= 5; ++width) {
    gl.glLineWidth(float(width));
    gl.glBegin(GL_LINES);
    for (const auto& d : dirs) {
      const float cx = 12.0f + 18.0f * float(k % 5) + offset, cy = 8.0f + 11.0f * float(k / 5) + offset;
      gl.glVertex2f(cx - 2.0f * d[0], cy - 2.0f * d[1]);
      gl.glVertex2f(cx + 2.0f * d[0], cy + 2.0f * d[1]);
      if (segments)
        segments->push_back({cx - 2.0f * d[0], cy - 2.0f * d[1], cx + 2.0f * d[0], cy + 2.0f * d[1], width});
      ++k;
    }
    gl.glEnd();
  }
  gl.glFinish();
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return buf;
}

// Whether pixel (x, y)'s centre lies within width / 2 + 1.5 of a segment's end.
bool near_an_end(const std::vector<Segment>& segments, int x, int y) {
  const float px = float(x) + 0.5f, py = float(y) + 0.5f;
  for (const Segment& s : segments) {
    const float r = float(s.width) * 0.5f + 1.5f;
    if (std::fabs(px - s.x0) <= r && std::fabs(py - s.y0) <= r) return true;
    if (std::fabs(px - s.x1) <= r && std::fabs(py - s.y1) <= r) return true;
  }
  return false;
}

TEST(WideLines, MatchMesaAlongTheLineOnEdgeTies) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (float offset : {0.5f, 0.0f, 0.25f}) {
    std::vector<Segment> segments;
    std::vector<uint8_t> ours = render(soft_backend(), offset, &segments), theirs = render(*mesa, offset, nullptr);
    int along = 0, ends = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const size_t i = (size_t(y) * kW + x) * 4;
        if (ours[i] == theirs[i] && ours[i + 1] == theirs[i + 1] && ours[i + 2] == theirs[i + 2]) continue;
        ++(near_an_end(segments, x, y) ? ends : along);
      }
    EXPECT_EQ(along, 0) << "endpoints offset by " << offset;
    std::printf("endpoints offset by %.2f: %d end-cap pixels differ from Mesa's\n", offset, ends);
  }
}

}  // namespace
