// `gltape history` end to end on a synthetic trace: per frame, a red square
// at the centre (z 0, stencil 1), a green triangle behind it, then a yellow
// half-transparent quad over everything under GL_EQUAL 1 stencil, blended.
// At the centre the history shows the depth test killing the green
// triangle, with both depths, and the blend with its inputs; at a corner the
// stencil test killing the yellow quad.
#include <gtest/gtest.h>

#include "gltape/conformance/pixel_history.h"
#include "gltape_cli.h"

namespace gltape::test {
namespace {

using api::Fn;

// stray_pop: each frame pops the modelview stack at depth 0 before its
// glClear, the program's own GL_STACK_UNDERFLOW, as real programs have.
std::string history_trace(bool stray_pop = false) {
  const std::string path = work_dir() + (stray_pop ? "/history-stray-pop.gltape" : "/history.gltape");
  trace::TraceWriter w;
  trace::Header h;
  h.set("program", "pixel-history");
  trace::WriterOptions wo;
  wo.background = false;
  std::string err;
  EXPECT_TRUE(w.open(path, h, wo, &err)) << err;
  trace::FramebufferConfig cfg;
  cfg.depth = 24;
  cfg.stencil = 8;
  w.context(1, 0, cfg);
  w.make_current(1, 100, kSceneSize, kSceneSize);
  auto quad = [&](double x0, double y0, double x1, double y1, double z) {
    put_call(w, Fn::glBegin, {tu(GL_QUADS)});
    put_call(w, Fn::glVertex3f, {tf(x0), tf(y0), tf(z)});
    put_call(w, Fn::glVertex3f, {tf(x1), tf(y0), tf(z)});
    put_call(w, Fn::glVertex3f, {tf(x1), tf(y1), tf(z)});
    put_call(w, Fn::glVertex3f, {tf(x0), tf(y1), tf(z)});
    put_call(w, Fn::glEnd, {});
  };
  for (int f = 0; f < 2; ++f) {
    put_call(w, Fn::glViewport, {ti(0), ti(0), ti(kSceneSize), ti(kSceneSize)});
    put_call(w, Fn::glClearColor, {tf(0.2), tf(0.4), tf(0.6), tf(1.0)});
    if (stray_pop) put_call(w, Fn::glPopMatrix, {});
    put_call(w, Fn::glClear, {tu(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)});
    put_call(w, Fn::glEnable, {tu(GL_DEPTH_TEST)});
    put_call(w, Fn::glEnable, {tu(GL_STENCIL_TEST)});
    put_call(w, Fn::glStencilFunc, {tu(GL_ALWAYS), ti(1), tu(0xff)});
    put_call(w, Fn::glStencilOp, {tu(GL_KEEP), tu(GL_KEEP), tu(GL_REPLACE)});
    put_call(w, Fn::glColor3f, {tf(1), tf(0), tf(0)});
    quad(-0.5, -0.5, 0.5, 0.5, 0.0);  // window z 0.5
    put_call(w, Fn::glColor3f, {tf(0), tf(1), tf(0)});
    put_call(w, Fn::glBegin, {tu(GL_TRIANGLES)});
    put_call(w, Fn::glVertex3f, {tf(-0.8), tf(-0.8), tf(0.5)});  // window z 0.75: behind
    put_call(w, Fn::glVertex3f, {tf(0.8), tf(-0.8), tf(0.5)});
    put_call(w, Fn::glVertex3f, {tf(0.0), tf(0.8), tf(0.5)});
    put_call(w, Fn::glEnd, {});
    put_call(w, Fn::glStencilFunc, {tu(GL_EQUAL), ti(1), tu(0xff)});
    put_call(w, Fn::glStencilOp, {tu(GL_KEEP), tu(GL_KEEP), tu(GL_KEEP)});
    put_call(w, Fn::glEnable, {tu(GL_BLEND)});
    put_call(w, Fn::glBlendFunc, {tu(GL_SRC_ALPHA), tu(GL_ONE_MINUS_SRC_ALPHA)});
    put_call(w, Fn::glColor4f, {tf(1), tf(1), tf(0), tf(0.5)});
    quad(-1, -1, 1, 1, -0.5);  // window z 0.25: in front
    put_call(w, Fn::glDisable, {tu(GL_BLEND)});
    put_call(w, Fn::glDisable, {tu(GL_STENCIL_TEST)});
    put_call(w, Fn::glFlush, {});
    w.frame_end(1, kSceneSize, kSceneSize);
  }
  EXPECT_TRUE(w.close(&err)) << err;
  return path;
}

TEST(PixelHistory, DepthTestKillsTheSecondPrimitive) {
  const std::string t = history_trace();
  CmdResult r = gltape({"history", t, "--frame", "1", "--pixel", "32,32"});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("pixel 32,32 of frame 1 on soft")) << r.out;
  EXPECT_TRUE(r.has("glClear(")) << r.out;
  EXPECT_TRUE(r.has("after: colour 51,102,153,255  depth 1.000000  stencil 0")) << r.out;
  // the red square: passes, writes depth 0.5 and stencil 1
  EXPECT_TRUE(r.has("depth test passed (0x800000 GL_LESS stored 0xffffff)")) << r.out;
  EXPECT_TRUE(r.has("after: colour 255,0,0,255  depth 0.500000  stencil 1")) << r.out;
  // the green triangle behind it: killed, with the two depths
  EXPECT_TRUE(r.has("depth test FAILED (0xbfffff GL_LESS stored 0x800000)")) << r.out;
  EXPECT_TRUE(r.has("killed: colour stays 255,0,0,255")) << r.out;
  // the yellow quad: stencil passes (ref 1 = stored 1), blended over red
  EXPECT_TRUE(r.has("stencil test passed (ref 1 GL_EQUAL stored 1)")) << r.out;
  EXPECT_TRUE(r.has("blended: source 1 1 0 0.5, destination 255,0,0,255; colour 255,0,0,255 -> 255,128,0,")) << r.out;
  EXPECT_TRUE(r.has("at the frame's end (call 67): colour 255,128,0,191  depth 0.250000  stencil 1")) << r.out;
  EXPECT_FALSE(r.has("the trace ended before the frame did")) << r.out;
}

TEST(PixelHistory, StencilMaskedPixel) {
  const std::string t = history_trace();
  CmdResult r = gltape({"history", t, "--frame", "0", "--pixel", "2,2"});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("stencil test FAILED (ref 1 GL_EQUAL stored 0)")) << r.out;
  EXPECT_TRUE(r.has("depth test not reached")) << r.out;
  EXPECT_TRUE(r.has("at the frame's end (call")) << r.out;
  EXPECT_TRUE(r.has("colour 51,102,153,255  depth 1.000000  stencil 0\n")) << r.out;
}

// A backend that reports no fragments gives the values read back.
TEST(PixelHistory, ValuesReadBackOnOsmesa) {
  if (!have("osmesa")) GTEST_SKIP() << "no libOSMesa";
  const std::string t = history_trace();
  CmdResult r = gltape({"history", t, "--frame", "1", "--pixel", "32,32", "--backend", "osmesa"});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("reports no fragments")) << r.out;
  EXPECT_TRUE(r.has("after: colour 255,0,0,255  depth 0.500000  stencil 1")) << r.out;
  EXPECT_FALSE(r.has("depth test")) << r.out;
}

// After the program's own GL error the values are still read back: the
// readback drains the trace's pending errors first (before, the read after
// the call that followed the error failed on osmesa, so the history left
// out gl-117's glClear after its stray glEnd and glPopMatrix errors, and
// bisection found no call).
TEST(PixelHistory, ValuesReadBackAfterTheProgramsOwnError) {
  if (!have("osmesa")) GTEST_SKIP() << "no libOSMesa";
  const std::string t = history_trace(true);
  CmdResult r = gltape({"history", t, "--frame", "1", "--pixel", "32,32", "--backend", "osmesa"});
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("glClear(")) << r.out;
  EXPECT_TRUE(r.has("after: colour 51,102,153,255  depth 1.000000  stencil 0")) << r.out;
  EXPECT_TRUE(r.has("after: colour 255,0,0,255  depth 0.500000  stencil 1")) << r.out;
}

// soft and Mesa side by side, each in its own process: they agree on this
// pixel after every call; a side that crashes is reported with the call.
TEST(PixelHistory, SideBySideAndACrashingSide) {
  if (!have("osmesa")) GTEST_SKIP() << "no libOSMesa";
  const std::string t = history_trace();
  CmdResult r = gltape({"history", t, "--frame", "1", "--pixel", "32,32", "--a", "soft", "--b", "osmesa"});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("A and B agree after every call listed")) << r.out;
  EXPECT_TRUE(r.has("  B colour 255,0,0,255  depth 0.500000  stencil 1")) << r.out;
  // side B crashes at call 40 (frame 1): A's history is whole, B's up to there
  CmdResult c = gltape(
      {"history", t, "--frame", "1", "--pixel", "32,32", "--a", "soft", "--b", "soft:env.GLTAPE_TEST_CRASH_AT=40"});
  // (signal 11, or 6 where a sanitizer's handler takes the fault and aborts)
  EXPECT_TRUE(c.has("B stopped: the soft:env.GLTAPE_TEST_CRASH_AT=40 side's process crashed (signal ")) << c.out;
  EXPECT_TRUE(c.has(") in frame 1, after call 36")) << c.out;
}

TEST(PixelHistory, BadArguments) {
  const std::string t = history_trace();
  CmdResult r = gltape({"history", t, "--frame", "0", "--pixel", "64,2"});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(r.has("pixel 64,2 is outside frame 0's 64x64 drawable")) << r.out;
  r = gltape({"history", t, "--frame", "5", "--pixel", "1,1"});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(r.has("frame 5 is past the trace's 2 frames")) << r.out;
  r = gltape({"history", t, "--frame", "0", "--pixel", "1;1"});
  EXPECT_EQ(r.status, 2) << r.out;
  r = gltape({"history", work_dir() + "/missing.gltape", "--frame", "0", "--pixel", "1,1"});
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(r.has("no such file")) << r.out;
}

// The first disagreement of two histories is the first call after which
// their values differ beyond the tolerance.
TEST(PixelHistory, FirstDisagreement) {
  conformance::PixelHistory a, b;
  a.have_start = b.have_start = true;
  auto step = [](uint64_t call, uint8_t red) {
    conformance::HistoryStep s;
    s.call = call;
    s.text = std::to_string(call) + " glEnd()";
    s.read = true;
    s.after.color[0] = red;
    s.after.color[3] = 255;
    return s;
  };
  a.steps = {step(3, 10), step(7, 200)};
  b.steps = {step(3, 12), step(5, 12), step(7, 190)};
  uint64_t call = 0;
  EXPECT_TRUE(conformance::first_disagreement(a, b, 2, &call));
  EXPECT_EQ(call, 7u);
  EXPECT_FALSE(conformance::first_disagreement(a, b, 10, &call));
  const std::string text = conformance::format_histories(a, b, 2);
  EXPECT_NE(text.find("7 glEnd()    <- the first call after which A and B disagree"), std::string::npos) << text;
}

}  // namespace
}  // namespace gltape::test
