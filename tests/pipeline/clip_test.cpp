// Clipping in clip space: outcodes, polygon and line clipping, attribute
// interpolation, edge flags, user planes.
#include <gtest/gtest.h>

#include "tnl/clip.h"

using namespace sgl;

namespace {

Vertex vert(float x, float y, float z, float w, float r) {
  Vertex v{};
  v.clip = vec4(x, y, z, w);
  v.eye = vec4(x, y, z, w);
  v.color[0] = vec4(r, 0, 0, 1);
  v.edge = true;
  return v;
}

TEST(Clip, Outcodes) {
  Context ctx;
  EXPECT_EQ(clip_outcode(&ctx, vert(0, 0, 0, 1, 0)), 0u);
  EXPECT_EQ(clip_outcode(&ctx, vert(2, 0, 0, 1, 0)), 1u << 1);
  EXPECT_EQ(clip_outcode(&ctx, vert(0, -2, 0, 1, 0)), 1u << 2);
  EXPECT_EQ(clip_outcode(&ctx, vert(0, 0, -2, 1, 0)), 1u << 4);
}

TEST(Clip, TriangleAgainstRightPlane) {
  Context ctx;
  Vertex t[3] = {vert(0, 0, 0, 1, 0), vert(3, 0, 0, 1, 1), vert(0, 1, 0, 1, 0)};
  std::vector<Vertex> out;
  clip_polygon(&ctx, t, 3, &out);
  ASSERT_EQ(out.size(), 4u);
  // the cut at x = 1 on edge 0-1 has colour 1/3
  bool found = false;
  for (const Vertex& v : out)
    if (std::abs(v.clip[0] - 1) < 1e-6 && std::abs(v.clip[1]) < 1e-6) {
      EXPECT_NEAR(v.color[0][0], 1.0f / 3.0f, 1e-6);
      found = true;
    }
  EXPECT_TRUE(found);
  for (const Vertex& v : out) EXPECT_LE(v.clip[0], v.clip[3] + 1e-6);
}

TEST(Clip, NewEdgeOnPlaneIsNotBoundary) {
  Context ctx;
  Vertex t[3] = {vert(0, 0, 0, 1, 0), vert(3, 0, 0, 1, 0), vert(0, 1, 0, 1, 0)};
  std::vector<Vertex> out;
  clip_polygon(&ctx, t, 3, &out);
  ASSERT_EQ(out.size(), 4u);
  int hidden = 0;
  for (const Vertex& v : out) hidden += v.edge ? 0 : 1;
  EXPECT_EQ(hidden, 1);
}

TEST(Clip, FullyOutside) {
  Context ctx;
  Vertex t[3] = {vert(2, 0, 0, 1, 0), vert(3, 0, 0, 1, 0), vert(2, 1, 0, 1, 0)};
  std::vector<Vertex> out;
  clip_polygon(&ctx, t, 3, &out);
  EXPECT_TRUE(out.empty());
}

TEST(Clip, SharedEdgeCutIdentically) {
  // the same edge clipped in either direction gives bit-identical points
  Context ctx;
  Vertex a = vert(-0.3f, -0.7f, 0.1f, 1, 0.2f), b = vert(2.7f, 0.9f, -0.4f, 1, 0.9f);
  Vertex c1 = vert(-0.5f, 0.8f, 0, 1, 0), c2 = vert(0.4f, -0.9f, 0, 1, 0);
  Vertex t1[3] = {a, b, c1}, t2[3] = {b, a, c2};
  std::vector<Vertex> o1, o2;
  clip_polygon(&ctx, t1, 3, &o1);
  clip_polygon(&ctx, t2, 3, &o2);
  // the cut of the shared edge a-b on x = w appears bit-identically in both
  int same = 0;
  for (const Vertex& p : o1)
    for (const Vertex& q : o2)
      if (p.clip[0] == q.clip[0] && p.clip[1] == q.clip[1] && p.clip[2] == q.clip[2] && p.clip[3] == q.clip[3] &&
          p.color[0][0] == q.color[0][0])
        ++same;
  EXPECT_EQ(same, 2);  // vertex a itself and the cut point
}

TEST(Clip, LineNearPlane) {
  Context ctx;
  Vertex a = vert(0, 0, -3, 1, 0), b = vert(0, 0, 0.5f, 1, 1);
  ASSERT_TRUE(clip_line(&ctx, &a, &b));
  EXPECT_NEAR(a.clip[2], -1, 1e-6);
  EXPECT_NEAR(a.color[0][0], 2.0f / 3.5f, 1e-6);
  Vertex c = vert(0, 2, 0, 1, 0), d = vert(0, 3, 0, 1, 0);
  EXPECT_FALSE(clip_line(&ctx, &c, &d));
}

TEST(Clip, UserPlane) {
  Context ctx;
  ctx.transform.clip_enabled[0] = true;
  ctx.transform.clip_plane[0] = vec4(0, -1, 0, 0);  // keep y <= 0
  EXPECT_NE(clip_outcode(&ctx, vert(0, 0.5f, 0, 1, 0)), 0u);
  Vertex t[3] = {vert(-0.5f, -0.5f, 0, 1, 0), vert(0.5f, -0.5f, 0, 1, 0), vert(0, 0.5f, 0, 1, 0)};
  std::vector<Vertex> out;
  clip_polygon(&ctx, t, 3, &out);
  ASSERT_EQ(out.size(), 4u);
  for (const Vertex& v : out) EXPECT_LE(v.eye[1], 1e-6);
}

}  // namespace
