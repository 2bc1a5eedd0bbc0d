// The default policy's neighbourhood explanation (colour blends, depth along
// a surface's slope) and its per-frame rounding allowance, on constructed
// images; and the scan of a trace for the operations each frame uses.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include "gltape/conformance/frame_operations.h"
#include "gltape/conformance/image_compare.h"
#include "gltape/conformance/policy.h"
#include "test_trace.h"

using namespace gltape::conformance;

namespace {

FrameImage flat(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b) {
  FrameImage f;
  f.width = w;
  f.height = h;
  f.color.resize(size_t(w) * h * 4);
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    f.color[i * 4] = r;
    f.color[i * 4 + 1] = g;
    f.color[i * 4 + 2] = b;
    f.color[i * 4 + 3] = 255;
  }
  return f;
}

void set(FrameImage& f, uint32_t x, uint32_t y, uint8_t r, uint8_t g, uint8_t b) {
  uint8_t* p = &f.color[(size_t(y) * f.width + x) * 4];
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

// A plane sloped in x (z = 0.3 + 0.004 x) over x < edge, background 1.0 beyond.
FrameImage sloped(uint32_t w, uint32_t h, uint32_t edge) {
  FrameImage f;
  f.width = w;
  f.height = h;
  f.depth.resize(size_t(w) * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) f.depth[size_t(y) * w + x] = x < edge ? 0.3f + 0.004f * float(x) : 1.0f;
  return f;
}

}  // namespace

TEST(PolicyNeighbourhood, SlopedSurfaceWhoseEdgeMovedByOnePixelMatches) {
  // One row of the silhouette ends a pixel further in B: its depth there is
  // the surface continued, 0.004 (262 times the depth tolerance) from any
  // depth A has nearby. Accepted as explained, for depth as for colour.
  FrameImage a = sloped(64, 64, 40), b = sloped(64, 64, 40);
  b.depth[size_t(10) * 64 + 40] = 0.3f + 0.004f * 40;
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(r.matched) << r.summary();
  EXPECT_EQ(r.depth().mismatched, 1u);
  EXPECT_EQ(r.depth().deviating, 1u);
}

TEST(PolicyNeighbourhood, DepthStepInsideASurfaceFails) {
  // A patch of 4x4 pixels 0.01 in front of a flat surface: no neighbour and
  // no slope explains it.
  FrameImage a = sloped(64, 64, 64), b = sloped(64, 64, 64);
  for (uint32_t y = 20; y < 24; ++y)
    for (uint32_t x = 20; x < 24; ++x) b.depth[size_t(y) * 64 + x] -= 0.01f;
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.depth().failing, 16u);
}

TEST(PolicyNeighbourhood, BlendOfTwoNeighboursIsExplained) {
  // A's edge pixel is half red half blue (an edge that moved by half a pixel
  // under filtering); B has red on the left, blue on the right of it.
  FrameImage a = flat(16, 16, 0, 0, 255), b = flat(16, 16, 0, 0, 255);
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      set(a, x, y, 255, 0, 0);
      set(b, x, y, 255, 0, 0);
    }
  set(a, 8, 5, 128, 0, 127);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(r.matched) << r.summary();
  EXPECT_EQ(r.color().deviating, 1u);
}

TEST(PolicyNeighbourhood, ColourThatIsNoBlendOfNeighboursFails) {
  // Magenta between red and blue: inside the per-channel range of the
  // neighbours, but no blend of two of them.
  FrameImage a = flat(16, 16, 0, 0, 255), b = flat(16, 16, 0, 0, 255);
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      set(a, x, y, 255, 0, 0);
      set(b, x, y, 255, 0, 0);
    }
  set(a, 8, 5, 255, 0, 255);
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("isolated=0", &p, &err)) << err;  // one pixel alone would pass (below)
  FrameCompare r = compare_frame(a.view(), b.view(), p);
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.color().failing, 1u);
}

// Single pixels that no neighbourhood explains (a sample point at a vertex
// or on a sliver, covered by one implementation only) pass while they are
// few and alone; two side by side, or more than `isolated` failing pixels,
// fail; exact and isolated=0 accept none.
TEST(PolicyIsolated, FewLonePixelsPassClustersAndManyFail) {
  FrameImage a = flat(32, 32, 0, 0, 255), b = flat(32, 32, 0, 0, 255);
  set(a, 3, 3, 255, 255, 0);
  set(a, 20, 9, 255, 255, 0);
  set(a, 11, 27, 255, 255, 0);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(r.matched) << r.summary();
  EXPECT_EQ(r.color().isolated, 3u);
  EXPECT_EQ(r.color().failing, 0u);
  EXPECT_NE(r.summary().find("(3 isolated)"), std::string::npos) << r.summary();
  EXPECT_FALSE(compare_frame(a.view(), b.view(), Policy::exact()).matched);
  Policy off;
  std::string err;
  ASSERT_TRUE(parse_policy("isolated=0", &off, &err)) << err;
  EXPECT_FALSE(compare_frame(a.view(), b.view(), off).matched);
  EXPECT_NE(Policy::default_policy().describe().find(",isolated=8"), std::string::npos);
  // two neighbours: a cluster, not a lone pixel
  FrameImage c = a;
  set(c, 21, 10, 255, 255, 0);
  r = compare_frame(c.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched) << r.summary();
  EXPECT_EQ(r.color().failing, 4u);
  // nine lone pixels: more failing than `isolated` allows
  FrameImage d = flat(32, 32, 0, 0, 255);
  for (uint32_t k = 0; k < 9; ++k) set(d, 1 + 3 * k, 1 + 3 * k, 255, 255, 0);
  r = compare_frame(d.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched) << r.summary();
  EXPECT_EQ(r.color().failing, 9u);
}

// A lone pixel counts as alone when none of its 8 neighbours is mismatched,
// explained or not: beside a moved edge elsewhere in the frame it passes
// (a molecule's label edges moved by filtering, and one pixel where two
// surfaces meet at equal depth under GL_EQUAL), next to the edge it is part
// of the changed region and fails.
TEST(PolicyIsolated, LonePixelPassesBesideMovedEdgesElsewhere) {
  FrameImage a = flat(32, 32, 0, 0, 255), b = flat(32, 32, 0, 0, 255);
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 10; ++x) {
      if (x < 9) set(a, x, y, 255, 0, 0);
      if (x < 9 || y < 8) set(b, x, y, 255, 0, 0);
    }
  set(a, 25, 20, 255, 255, 0);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(r.matched) << r.summary();
  EXPECT_EQ(r.color().deviating, 8u);  // the edge moved at x = 9, y < 8
  EXPECT_EQ(r.color().isolated, 1u);
  // the same pixel beside the moved edge: one changed region with it
  FrameImage c = a;
  set(c, 25, 20, 0, 0, 255);
  set(c, 10, 5, 255, 255, 0);
  r = compare_frame(c.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched) << r.summary();
  EXPECT_EQ(r.color().failing, 1u);
}

TEST(PolicyRounding, TexturedBlendedFrameAllowsFourMoreSteps) {
  FrameImage a = flat(32, 32, 100, 100, 100), b = flat(32, 32, 105, 96, 100);
  EXPECT_FALSE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
  FrameOperations ops{kOpTexture | kOpBlend};
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy(), false, ops);
  EXPECT_EQ(r.color_tolerance, 5);
  EXPECT_TRUE(r.matched) << r.summary();
  EXPECT_EQ(ops.describe(), "texture+blend");
}

TEST(PolicyRounding, EightLevelsOverSixteenPixelsAlwaysFail) {
  // Whatever the frame does, the tolerance stays below 8/255: a change of
  // 8/255 over a 4x4 patch is detected.
  FrameImage a = flat(32, 32, 100, 100, 100), b = a;
  for (uint32_t y = 10; y < 14; ++y)
    for (uint32_t x = 10; x < 14; ++x) set(b, x, y, 108, 100, 100);
  FrameOperations all{kOpTexture | kOpBlend | kOpFog | kOpProgram};
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy(), false, all);
  EXPECT_EQ(r.color_tolerance, 6);
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.color().failing, 16u);
}

TEST(PolicyRounding, ExactPolicyIgnoresOperations) {
  FrameImage a = flat(8, 8, 100, 100, 100), b = flat(8, 8, 101, 100, 100);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::exact(), false, FrameOperations{kOpTexture});
  EXPECT_EQ(r.color_tolerance, 0);
  EXPECT_FALSE(r.matched);
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("rounding=0", &p, &err)) << err;
  EXPECT_EQ(p.rounding, 0);
  EXPECT_FALSE(parse_policy("rounding=x", &p, &err));
}

namespace {

using gltape::api::Fn;
using gltape::test::put_call;
using gltape::test::tu;

std::string temp_path(const char* name) {
  return std::string(::testing::TempDir()) + "/" + name + "-" + std::to_string(::getpid()) + ".gltape";
}

}  // namespace

TEST(FrameOperations, FollowsEnablesUnitsAttribStackAndDisplayLists) {
  std::string path = temp_path("frame-ops");
  gltape::trace::TraceWriter w;
  gltape::trace::Header h;
  h.set("program", "frame-ops");
  gltape::trace::WriterOptions wo;
  wo.background = false;
  std::string err;
  ASSERT_TRUE(w.open(path, h, wo, &err)) << err;
  gltape::trace::FramebufferConfig cfg;
  w.context(1, 0, cfg);
  w.make_current(1, 100, 16, 16);
  auto draw = [&] {
    put_call(w, Fn::glBegin, {tu(GL_TRIANGLES)});
    put_call(w, Fn::glEnd, {});
  };
  // Frame 0: blend enabled, drawn; texture enabled on unit 1 only after the draw.
  put_call(w, Fn::glEnable, {tu(GL_BLEND)});
  draw();
  put_call(w, Fn::glActiveTexture, {tu(GL_TEXTURE0 + 1)});
  put_call(w, Fn::glEnable, {tu(GL_TEXTURE_2D)});
  w.frame_end(1, 16, 16);
  // Frame 1: unit 1 still textures; blend pushed, disabled, drawn, popped.
  put_call(w, Fn::glPushAttrib, {tu(GL_ENABLE_BIT)});
  put_call(w, Fn::glDisable, {tu(GL_BLEND)});
  put_call(w, Fn::glDisable, {tu(GL_TEXTURE_2D)});
  draw();
  put_call(w, Fn::glPopAttrib, {});
  w.frame_end(1, 16, 16);
  // Frame 2: a list compiled (not executed) that enables fog and draws; then
  // everything off and the list called.
  put_call(w, Fn::glNewList, {tu(7), tu(GL_COMPILE)});
  put_call(w, Fn::glEnable, {tu(GL_FOG)});
  draw();
  put_call(w, Fn::glEndList, {});
  put_call(w, Fn::glDisable, {tu(GL_BLEND)});
  put_call(w, Fn::glDisable, {tu(GL_TEXTURE_2D)});
  draw();
  w.frame_end(1, 16, 16);
  // Frame 3: the list again: fog is on (its enable stayed), nothing else.
  put_call(w, Fn::glCallList, {tu(7)});
  w.frame_end(1, 16, 16);
  ASSERT_TRUE(w.close(&err)) << err;

  std::vector<FrameOperations> ops;
  ASSERT_TRUE(scan_frame_operations(path, &ops, &err)) << err;
  ASSERT_EQ(ops.size(), 4u);
  EXPECT_EQ(ops[0].describe(), "blend");
  EXPECT_EQ(ops[1].describe(), "");
  EXPECT_EQ(ops[2].describe(), "");
  EXPECT_EQ(ops[3].describe(), "fog");
  EXPECT_EQ(frame_operations_at(ops, 9).describe(), "texture+blend+fog+program");
  std::remove(path.c_str());
}

TEST(FrameOperations, MissingTraceFailsWithItsPath) {
  std::vector<FrameOperations> ops;
  std::string err;
  EXPECT_FALSE(scan_frame_operations("/nonexistent/x.gltape", &ops, &err));
  EXPECT_NE(err.find("/nonexistent/x.gltape"), std::string::npos) << err;
}
