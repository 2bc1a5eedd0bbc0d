// Policies on constructed images: what each accepts and refuses, and the
// statistics reported per buffer.
#include <gtest/gtest.h>

#include "gltape/conformance/image_compare.h"
#include "gltape/conformance/policy.h"

namespace gltape::conformance {
namespace {

// A frame with a flat background and a filled rectangle [x0,x1) x [y0,y1)
// drawn in colour, depth and stencil.
FrameImage scene(uint32_t w, uint32_t h, int x0, int y0, int x1, int y1) {
  FrameImage f;
  f.width = w;
  f.height = h;
  f.color.assign(size_t(w) * h * 4, 0);
  f.depth.assign(size_t(w) * h, 1.0f);
  f.stencil.assign(size_t(w) * h, 0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      size_t i = size_t(y) * w + x;
      uint8_t* c = &f.color[i * 4];
      c[0] = 20;
      c[1] = 40;
      c[2] = 60;
      c[3] = 255;
      if (int(x) >= x0 && int(x) < x1 && int(y) >= y0 && int(y) < y1) {
        c[0] = 200;
        c[1] = 100;
        c[2] = 50;
        f.depth[i] = 0.25f;
        f.stencil[i] = 1;
      }
    }
  return f;
}

uint8_t* pixel(FrameImage& f, uint32_t x, uint32_t y) { return &f.color[(size_t(y) * f.width + x) * 4]; }

TEST(Policy, IdenticalImagesMatchUnderEveryPolicy) {
  FrameImage a = scene(64, 64, 10, 10, 30, 30), b = a;
  EXPECT_TRUE(compare_frame(a.view(), b.view(), Policy::exact()).matched);
  EXPECT_TRUE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
  EXPECT_EQ(compare_frame(a.view(), b.view(), Policy::exact()).summary(), "match");
}

TEST(Policy, OnePixelEdgeShiftPassesDefaultFailsExact) {
  FrameImage a = scene(128, 128, 10, 10, 30, 30);
  FrameImage b = scene(128, 128, 11, 10, 31, 30);  // moved right by one pixel
  FrameCompare ex = compare_frame(a.view(), b.view(), Policy::exact());
  EXPECT_FALSE(ex.matched);
  for (const BufferCompare& buf : ex.buffers) {
    EXPECT_TRUE(buf.compared);
    EXPECT_EQ(buf.mismatched, 40u);  // the left and right columns, 20 px each
    EXPECT_EQ(buf.failing, 40u);
    EXPECT_EQ(buf.bbox.x0, 10);
    EXPECT_EQ(buf.bbox.x1, 30);
    EXPECT_EQ(buf.bbox.y0, 10);
    EXPECT_EQ(buf.bbox.y1, 29);
  }
  FrameCompare def = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(def.matched) << def.summary();
  EXPECT_EQ(def.color().deviating, 40u);
  EXPECT_EQ(def.color().failing, 0u);
  EXPECT_EQ(def.stencil().deviating, 40u);
  EXPECT_EQ(def.depth().deviating, 40u);
}

TEST(Policy, DiagonalShiftAlsoPassesDefault) {
  FrameImage a = scene(128, 128, 10, 10, 30, 30);
  FrameImage b = scene(128, 128, 11, 11, 31, 31);
  EXPECT_TRUE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
}

TEST(Policy, TwoPixelShiftFailsDefault) {
  FrameImage a = scene(128, 128, 10, 10, 30, 30);
  FrameImage b = scene(128, 128, 12, 10, 32, 30);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched);
  EXPECT_GT(r.color().failing, 0u);
  // ... but a radius-2 policy accepts it.
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("deviation=2", &p, &err)) << err;
  EXPECT_TRUE(compare_frame(a.view(), b.view(), p).matched);
}

// The default policy without its allowance for lone pixels (isolated=0):
// for the tests of one pixel's tolerance.
Policy no_isolated() {
  Policy p;
  p.isolated = 0;
  return p;
}

TEST(Policy, ThreeLsbColourErrorFailsDefaultTwoPasses) {
  FrameImage a = scene(64, 64, 10, 10, 30, 30);
  FrameImage b = a;
  pixel(b, 5, 5)[1] += 2;  // background pixel: 40 -> 42
  FrameCompare r2 = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_TRUE(r2.matched);
  EXPECT_EQ(r2.color().mismatched, 0u);
  EXPECT_EQ(r2.color().max_diff, 2.0);
  EXPECT_FALSE(compare_frame(a.view(), b.view(), Policy::exact()).matched);

  pixel(b, 5, 5)[1] += 1;  // 43: three LSB off
  FrameCompare r3 = compare_frame(a.view(), b.view(), no_isolated());
  EXPECT_FALSE(r3.matched);
  EXPECT_EQ(r3.color().mismatched, 1u);
  EXPECT_EQ(r3.color().failing, 1u);
  EXPECT_EQ(r3.color().max_diff, 3.0);
  EXPECT_EQ(r3.color().bbox.x0, 5);
  EXPECT_EQ(r3.color().bbox.y1, 5);
  EXPECT_TRUE(r3.depth().matched);
  EXPECT_TRUE(r3.stencil().matched);

  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("color=3,isolated=0", &p, &err));
  EXPECT_TRUE(compare_frame(a.view(), b.view(), p).matched);
}

TEST(Policy, ThreeLsbErrorOverAWholeRegionFailsDefault) {
  // A systematic offset is not excused by the position search.
  FrameImage a = scene(64, 64, 10, 10, 30, 30);
  FrameImage b = a;
  for (uint32_t i = 0; i < 64 * 64; ++i) b.color[i * 4 + 2] = uint8_t(b.color[i * 4 + 2] + 3);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.color().failing, 64u * 64u);
}

TEST(Policy, OneStencilValueOffFails) {
  FrameImage a = scene(64, 64, 10, 10, 30, 30);
  FrameImage b = a;
  b.stencil[20 * 64 + 20] = 2;  // inside the rectangle, where the neighbours are all 1
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched);
  EXPECT_TRUE(r.color().matched);
  EXPECT_TRUE(r.depth().matched);
  EXPECT_FALSE(r.stencil().matched);
  EXPECT_EQ(r.stencil().failing, 1u);
  EXPECT_EQ(r.stencil().max_diff, 1.0);
  // Also at an edge, where a neighbour has the other value, it still fails:
  // B's value 2 exists nowhere in A.
  FrameImage c = a;
  c.stencil[20 * 64 + 10] = 2;
  EXPECT_FALSE(compare_frame(a.view(), c.view(), Policy::default_policy()).matched);
  EXPECT_FALSE(compare_frame(a.view(), c.view(), Policy::exact()).matched);
}

TEST(Policy, DepthWithinTwoToTheMinus16) {
  FrameImage a = scene(32, 32, 4, 4, 20, 20);
  FrameImage b = a;
  b.depth[8 * 32 + 8] += 1.0f / 131072.0f;  // 2^-17
  EXPECT_TRUE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
  EXPECT_FALSE(compare_frame(a.view(), b.view(), Policy::exact()).matched);
  b.depth[8 * 32 + 8] = a.depth[8 * 32 + 8] + 1.0f / 16384.0f;  // 2^-14
  FrameCompare r = compare_frame(a.view(), b.view(), no_isolated());
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.depth().failing, 1u);
  EXPECT_NEAR(r.depth().max_diff, 1.0 / 16384.0, 1e-9);
}

TEST(Policy, PixelMissingFromOneImageFails) {
  // A one-pixel dot in A only: A's dot finds nothing in B's neighbourhood
  // (the default accepts it only as a lone pixel, isolated=8).
  FrameImage a = scene(32, 32, 0, 0, 0, 0);
  FrameImage b = a;
  uint8_t* p = pixel(a, 16, 16);
  p[0] = 255;
  p[1] = 255;
  p[2] = 255;
  FrameCompare r = compare_frame(a.view(), b.view(), no_isolated());
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.color().failing, 1u);
  // Reverse direction: the dot only in B.
  EXPECT_FALSE(compare_frame(b.view(), a.view(), no_isolated()).matched);
  EXPECT_TRUE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
  // a dot of two pixels is no lone pixel
  p = pixel(a, 17, 16);
  p[0] = p[1] = p[2] = 255;
  EXPECT_FALSE(compare_frame(a.view(), b.view(), Policy::default_policy()).matched);
}

TEST(Policy, CapOnDeviatingPixels) {
  FrameImage a = scene(128, 128, 10, 10, 30, 30);
  FrameImage b = scene(128, 128, 11, 10, 31, 30);  // 40 deviating pixels per buffer
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("max-deviating=39", &p, &err)) << err;
  FrameCompare r = compare_frame(a.view(), b.view(), p);
  EXPECT_FALSE(r.matched);
  EXPECT_EQ(r.color().deviating, 40u);
  EXPECT_EQ(r.color().failing, 0u);
  EXPECT_EQ(r.color().deviating_cap, 39u);
  ASSERT_TRUE(parse_policy("max-deviating=40", &p, &err));
  EXPECT_TRUE(compare_frame(a.view(), b.view(), p).matched);
  // Percent: 0.2% of 16384 pixels = 32 < 40.
  ASSERT_TRUE(parse_policy("max-deviating=0.2%", &p, &err));
  EXPECT_EQ(p.deviating_cap(128, 128), 32u);
  EXPECT_FALSE(compare_frame(a.view(), b.view(), p).matched);
  // deviation=0 turns the search off.
  ASSERT_TRUE(parse_policy("deviation=0", &p, &err));
  EXPECT_FALSE(compare_frame(a.view(), b.view(), p).matched);
}

TEST(Policy, AlphaCanBeIgnored) {
  FrameImage a = scene(16, 16, 2, 2, 8, 8), b = a;
  pixel(b, 3, 3)[3] = 0;
  EXPECT_FALSE(compare_frame(a.view(), b.view(), no_isolated()).matched);
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("alpha=0,isolated=0", &p, &err));
  EXPECT_TRUE(compare_frame(a.view(), b.view(), p).matched);
}

TEST(Policy, SizeDifferenceIsADifference) {
  FrameImage a = scene(16, 16, 2, 2, 8, 8), b = scene(17, 16, 2, 2, 8, 8);
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy());
  EXPECT_FALSE(r.matched);
  EXPECT_TRUE(r.size_differs);
  EXPECT_EQ(r.summary(), "size differs");
}

TEST(Policy, MissingBufferIsSkipped) {
  FrameImage a = scene(16, 16, 2, 2, 8, 8), b = a;
  b.depth.clear();
  b.stencil.clear();
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::exact());
  EXPECT_TRUE(r.matched);
  EXPECT_TRUE(r.color().compared);
  EXPECT_FALSE(r.depth().compared);
  EXPECT_FALSE(r.stencil().compared);
}

TEST(Policy, ClassesMarkDeviatingAndFailingPixels) {
  FrameImage a = scene(64, 64, 10, 10, 30, 30);
  FrameImage b = scene(64, 64, 11, 10, 31, 30);
  pixel(b, 50, 50)[0] = 255;  // two side by side: no lone pixels
  pixel(b, 51, 50)[0] = 255;
  FrameCompare r = compare_frame(a.view(), b.view(), Policy::default_policy(), true);
  ASSERT_EQ(r.color().classes.size(), 64u * 64u);
  EXPECT_EQ(r.color().classes[15 * 64 + 10], kPixelDeviating);
  EXPECT_EQ(r.color().classes[50 * 64 + 50], kPixelFailing);
  EXPECT_EQ(r.color().classes[0], kPixelOk);
}

TEST(PolicyParse, IssueExample) {
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("color=3,depth=1e-5,deviation=1,max-deviating=0.5%", &p, &err)) << err;
  EXPECT_EQ(p.color, 3);
  EXPECT_DOUBLE_EQ(p.depth, 1e-5);
  EXPECT_EQ(p.deviation, 1);
  EXPECT_DOUBLE_EQ(p.max_deviating, 0.5);
  EXPECT_TRUE(p.max_deviating_percent);
  EXPECT_EQ(p.stencil, 0);
  EXPECT_EQ(p.base, "custom");
}

TEST(PolicyParse, NamedPoliciesAndRoundTrip) {
  Policy p;
  std::string err;
  ASSERT_TRUE(parse_policy("exact", &p, &err));
  EXPECT_EQ(p.color, 0);
  EXPECT_EQ(p.depth, 0);
  EXPECT_EQ(p.deviation, 0);
  EXPECT_EQ(p.deviating_cap(100, 100), 0u);
  ASSERT_TRUE(parse_policy("default", &p, &err));
  EXPECT_EQ(p.color, 2);
  EXPECT_DOUBLE_EQ(p.depth, 1.0 / 65536.0);
  EXPECT_EQ(p.deviation, 1);
  Policy q;
  ASSERT_TRUE(parse_policy(p.describe(), &q, &err)) << err;
  EXPECT_EQ(q.describe(), p.describe());
  ASSERT_TRUE(parse_policy("exact,color=1", &p, &err));
  EXPECT_EQ(p.color, 1);
  EXPECT_EQ(p.deviation, 0);
}

TEST(PolicyParse, Errors) {
  Policy p;
  std::string err;
  EXPECT_FALSE(parse_policy("fuzzy", &p, &err));
  EXPECT_NE(err.find("unknown tolerance policy"), std::string::npos);
  EXPECT_FALSE(parse_policy("color=300", &p, &err));
  EXPECT_FALSE(parse_policy("color=-1", &p, &err));
  EXPECT_FALSE(parse_policy("depth=abc", &p, &err));
  EXPECT_FALSE(parse_policy("hue=3", &p, &err));
  EXPECT_FALSE(parse_policy("color=2,,depth=0", &p, &err));
  EXPECT_FALSE(parse_policy("color=2,exact", &p, &err));
  EXPECT_FALSE(parse_policy("max-deviating=200%", &p, &err));
  EXPECT_FALSE(parse_policy("", &p, &err));
}

}  // namespace
}  // namespace gltape::conformance
