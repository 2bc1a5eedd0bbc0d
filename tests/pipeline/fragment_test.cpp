// Per-fragment operation tables: stencil operations, comparison functions,
// blend factors and equations, logic ops; and their effect through GL.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <vector>

#include "raster/fragment_ops.h"

using namespace sgl;

namespace {

TEST(Fragment, StencilOpTable) {
  struct Row {
    GLenum op;
    uint8_t in, ref, out;
  } rows[] = {
      {GL_KEEP, 7, 3, 7},      {GL_ZERO, 7, 3, 0},        {GL_REPLACE, 7, 3, 3},   {GL_INCR, 7, 3, 8},
      {GL_INCR, 255, 3, 255},  {GL_DECR, 7, 3, 6},        {GL_DECR, 0, 3, 0},      {GL_INCR_WRAP, 255, 3, 0},
      {GL_INCR_WRAP, 4, 3, 5}, {GL_DECR_WRAP, 0, 3, 255}, {GL_DECR_WRAP, 4, 3, 3}, {GL_INVERT, 0x0F, 3, 0xF0},
  };
  for (const Row& r : rows) EXPECT_EQ(stencil_op(r.op, r.in, r.ref), r.out) << std::hex << r.op << " " << int(r.in);
}

TEST(Fragment, CompareFunctions) {
  const GLenum f[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  // fragment 1 vs stored 2, 2 vs 2, 3 vs 2
  const bool expect[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  for (int i = 0; i < 8; ++i)
    for (int a = 1; a <= 3; ++a) EXPECT_EQ(compare_func(f[i], a, 2), expect[i][a - 1]) << i << " " << a;
}

TEST(Fragment, BlendFactorTable) {
  const float s[4] = {0.2f, 0.4f, 0.6f, 0.8f}, d[4] = {0.5f, 0.25f, 0.75f, 0.3f}, c[4] = {0.1f, 0.9f, 0.3f, 0.7f};
  struct Row {
    GLenum f;
    float rgb0, alpha;
  } rows[] = {
      {GL_ZERO, 0, 0},
      {GL_ONE, 1, 1},
      {GL_SRC_COLOR, 0.2f, 0.8f},
      {GL_ONE_MINUS_SRC_COLOR, 0.8f, 0.2f},
      {GL_DST_COLOR, 0.5f, 0.3f},
      {GL_ONE_MINUS_DST_COLOR, 0.5f, 0.7f},
      {GL_SRC_ALPHA, 0.8f, 0.8f},
      {GL_ONE_MINUS_SRC_ALPHA, 0.2f, 0.2f},
      {GL_DST_ALPHA, 0.3f, 0.3f},
      {GL_ONE_MINUS_DST_ALPHA, 0.7f, 0.7f},
      {GL_CONSTANT_COLOR, 0.1f, 0.7f},
      {GL_ONE_MINUS_CONSTANT_COLOR, 0.9f, 0.3f},
      {GL_CONSTANT_ALPHA, 0.7f, 0.7f},
      {GL_ONE_MINUS_CONSTANT_ALPHA, 0.3f, 0.3f},
      {GL_SRC_ALPHA_SATURATE, 0.7f, 1.0f},  // min(As, 1 - Ad) = min(.8, .7)
  };
  for (const Row& r : rows) {
    EXPECT_NEAR(blend_factor_rgb(r.f, s, d, c, 0), r.rgb0, 1e-6) << std::hex << r.f;
    EXPECT_NEAR(blend_factor_alpha(r.f, s, d, c), r.alpha, 1e-6) << std::hex << r.f;
  }
}

TEST(Fragment, BlendEquations) {
  EXPECT_FLOAT_EQ(blend_equation(GL_FUNC_ADD, 0.5f, 0.5f, 0.4f, 0.5f), 0.45f);
  EXPECT_FLOAT_EQ(blend_equation(GL_FUNC_SUBTRACT, 0.5f, 1, 0.2f, 1), 0.3f);
  EXPECT_FLOAT_EQ(blend_equation(GL_FUNC_REVERSE_SUBTRACT, 0.2f, 1, 0.5f, 1), 0.3f);
  EXPECT_FLOAT_EQ(blend_equation(GL_MIN, 0.2f, 0, 0.5f, 0), 0.2f);  // factors ignored
  EXPECT_FLOAT_EQ(blend_equation(GL_MAX, 0.2f, 0, 0.5f, 0), 0.5f);
}

TEST(Fragment, LogicOpTable) {
  const uint8_t s = 0xCC, d = 0xAA;
  struct Row {
    GLenum op;
    uint8_t out;
  } rows[] = {{GL_CLEAR, 0x00},         {GL_AND, 0x88},         {GL_AND_REVERSE, 0x44}, {GL_COPY, 0xCC},
              {GL_AND_INVERTED, 0x22},  {GL_NOOP, 0xAA},        {GL_XOR, 0x66},         {GL_OR, 0xEE},
              {GL_NOR, 0x11},           {GL_EQUIV, 0x99},       {GL_INVERT, 0x55},      {GL_OR_REVERSE, 0xDD},
              {GL_COPY_INVERTED, 0x33}, {GL_OR_INVERTED, 0xBB}, {GL_NAND, 0x77},        {GL_SET, 0xFF}};
  for (const Row& r : rows) EXPECT_EQ(logic_op(r.op, s, d), r.out) << std::hex << r.op;
}

struct Pixel1 {
  std::vector<uint8_t> buf = std::vector<uint8_t>(4 * 4 * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  Pixel1() {
    OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 4, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  ~Pixel1() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

TEST(Fragment, BlendThroughGL) {
  Pixel1 p;
  glClearColor(0.4f, 0.2f, 1.0f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  glColor4f(1.0f, 0.0f, 0.0f, 0.25f);
  glRectf(0, 0, 4, 4);
  // rgb = s*a + d*(1-a): 0.25 + 102/255*0.75, 51/255*.75, 1*.75; alpha = .25
  glFinish();
  EXPECT_EQ(p.buf[0], uint8_t(0.25f * 255 + 102 * 0.75f + 0.5f));
  EXPECT_EQ(p.buf[1], uint8_t(51 * 0.75f + 0.5f));
  EXPECT_EQ(p.buf[2], uint8_t(255 * 0.75f + 0.5f));
  EXPECT_EQ(p.buf[3], 64);
  glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
  glBlendFunc(GL_CONSTANT_COLOR, GL_ZERO);
  glBlendEquation(GL_FUNC_ADD);
  glColor4f(1, 1, 1, 1);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(p.buf[0], 128);
  glBlendEquation(GL_MAX);
  glColor4f(0.9f, 0.1f, 0.1f, 0.1f);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(p.buf[0], 230);
  EXPECT_EQ(p.buf[1], 128);
}

TEST(Fragment, StencilAndDepthThroughGL) {
  Pixel1 p;
  glClearStencil(5);
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glStencilFunc(GL_EQUAL, 5, 0xFF);
  glStencilOp(GL_ZERO, GL_INCR, GL_DECR);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);  // z = -0.5 -> window 0.75: fails LESS against 0.5 -> zfail: INCR
  glVertex3f(0, 0, -0.5f);
  glVertex3f(4, 0, -0.5f);
  glVertex3f(4, 4, -0.5f);
  glVertex3f(0, 4, -0.5f);
  glEnd();
  GLubyte s[16];
  glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_EQ(s[0], 6);
  EXPECT_EQ(p.buf[0], 0);
  glStencilFunc(GL_EQUAL, 6, 0xFF);
  glStencilMask(0x0F);
  glBegin(GL_QUADS);  // window z 0.25: passes both: DECR to 5
  glVertex3f(0, 0, 0.5f);
  glVertex3f(4, 0, 0.5f);
  glVertex3f(4, 4, 0.5f);
  glVertex3f(0, 4, 0.5f);
  glEnd();
  glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_EQ(s[0], 5);
  EXPECT_EQ(p.buf[0], 255);
  glStencilFunc(GL_NOTEQUAL, 5, 0xFF);  // fails: sfail ZERO, masked with 0x0F -> 0
  glRectf(0, 0, 4, 4);
  glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_EQ(s[0], 0);
  GLuint z = 0;
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
  EXPECT_NEAR(double(z) / 4294967295.0, 0.25, 1e-6);
}

TEST(Fragment, AlphaTestAndColorMaskAndLogicOp) {
  Pixel1 p;
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1, 1, 1, 0.5f);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(p.buf[0], 0);
  glColor4f(1, 1, 1, 0.6f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(p.buf[0], 255);
  EXPECT_EQ(p.buf[1], 0);
  EXPECT_EQ(p.buf[3], 0);
  glDisable(GL_ALPHA_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor4ub(0x0F, 0xF0, 0x00, 0xFF);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(p.buf[0], 0xF0);
  EXPECT_EQ(p.buf[1], 0xF0);
}

TEST(Fragment, ClearHonoursScissorAndMasks) {
  Pixel1 p;
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 1, 2, 2);
  glClearColor(0, 0, 0, 0);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(p.buf[0], 255);                    // (0,0) outside the scissor
  EXPECT_EQ(p.buf[(1 * 4 + 1) * 4 + 0], 255);  // red masked
  EXPECT_EQ(p.buf[(1 * 4 + 1) * 4 + 1], 0);
}

}  // namespace
