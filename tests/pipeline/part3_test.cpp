// Part 3 unit tests against hand-computed values and the spec's formulas:
// raster position, bitmaps, pixel transfer and zoom, packed types,
// accumulation, selection hit records, feedback tokens, evaluators,
// occlusion queries, buffer objects. Calls go straight to softgl_core.
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "gl_api.h"

namespace {

class P3 : public ::testing::Test {
 protected:
  static constexpr int W = 64, H = 64;
  void SetUp() override {
    buf_.assign(W * H * 4, 0);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    ASSERT_TRUE(ctx_);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, W, H));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  void TearDown() override {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  const uint8_t* px(int x, int y) const {
    glFinish();  // OSMesa: rendering reaches the buffer by glFinish/glFlush
    return &buf_[(size_t(y) * W + x) * 4];
  }
  std::vector<uint8_t> buf_;
  OSMesaContext ctx_ = nullptr;
};

TEST_F(P3, RasterPositionTransformedAndValid) {
  glTranslatef(3, 4, 0);
  glRasterPos3f(10, 20, 0.5f);
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_FLOAT_EQ(p[0], 13.0f);
  EXPECT_FLOAT_EQ(p[1], 24.0f);
  EXPECT_FLOAT_EQ(p[2], 0.25f);  // z_ndc = -0.5 under glOrtho(.., -1, 1)
  EXPECT_FLOAT_EQ(p[3], 1.0f);
  GLboolean valid = GL_FALSE;
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_TRUE(valid);
  glRasterPos2f(-10, 0);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_FALSE(valid);
  glWindowPos3f(5, 6, 0.5f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_FLOAT_EQ(p[0], 5.0f);
  EXPECT_FLOAT_EQ(p[2], 0.5f);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_TRUE(valid);
}

TEST_F(P3, RasterColourIsLitAndLatched) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat amb[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  const GLfloat diff[4] = {0.5f, 0.25f, 1.0f, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
  glNormal3f(0, 0, 1);
  glRasterPos2f(1, 1);  // light (0,0,1,0): N.L = 1, colour = diffuse
  glColor3f(0, 0, 0);
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  EXPECT_NEAR(c[0], 0.5f, 1e-6);
  EXPECT_NEAR(c[1], 0.25f, 1e-6);
  EXPECT_NEAR(c[2], 1.0f, 1e-6);
}

TEST_F(P3, BitmapDrawsSetBitsAndAdvances) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 0, 0);
  glRasterPos2i(10, 10);
  const GLubyte bits[2] = {0xA0, 0x40};  // row 0: x=0, x=2; row 1: x=1
  glBitmap(3, 2, 1.0f, 0.0f, 5.0f, 1.0f, bits);
  EXPECT_EQ(px(9, 10)[0], 255);
  EXPECT_EQ(px(10, 10)[0], 0);
  EXPECT_EQ(px(11, 10)[0], 255);
  EXPECT_EQ(px(10, 11)[0], 255);
  EXPECT_EQ(px(9, 11)[0], 0);
  GLfloat p[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_FLOAT_EQ(p[0], 15.0f);
  EXPECT_FLOAT_EQ(p[1], 11.0f);
  // invalid raster position: nothing drawn, no advance
  glRasterPos2i(-1, 0);
  glBitmap(3, 2, 0, 0, 5, 0, bits);
  glWindowPos2i(0, 0);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  EXPECT_FLOAT_EQ(p[0], 0.0f);
}

TEST_F(P3, DrawPixelsScaleBiasAndZoom) {
  const GLubyte img[2 * 2 * 4] = {200, 100, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255};
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelZoom(2, 3);
  glRasterPos2i(4, 4);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
  // pixel (0,0) covers x 4..5, y 4..6: R = 200/255*0.5, G = 100/255 + 0.25
  for (int y = 4; y < 7; ++y)
    for (int x = 4; x < 6; ++x) {
      EXPECT_EQ(px(x, y)[0], 100) << x << "," << y;
      EXPECT_EQ(px(x, y)[1], 164) << x << "," << y;  // round((100/255 + .25) * 255) = 163.75
    }
  EXPECT_EQ(px(6, 4)[1], 64);  // pixel (1,0): G = 0.25
  EXPECT_EQ(px(4, 7)[1], 64);  // pixel (0,1) starts at y = 7
  EXPECT_EQ(px(4, 10)[1], 0);  // above the zoomed rectangle
  // negative zoom mirrors to the left of the raster position
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
  glPixelZoom(-1, 1);
  glRasterPos2i(30, 30);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
  EXPECT_EQ(px(29, 30)[0], 200);
  EXPECT_EQ(px(30, 30)[0], 0);
  EXPECT_EQ(px(28, 30)[3], 255);
  EXPECT_EQ(px(28, 30)[0], 0);
}

TEST_F(P3, ColorMapLookup) {
  const GLfloat map[2] = {1.0f, 0.0f};  // inverts red
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, map);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  const GLubyte img[4] = {255, 10, 20, 255};
  glRasterPos2i(1, 1);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  EXPECT_EQ(px(1, 1)[0], 0);
  EXPECT_EQ(px(1, 1)[1], 0);  // G_TO_G is still the initial one-entry map {0}
  GLint size = 0;
  glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
  EXPECT_EQ(size, 2);
  GLfloat back[2];
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
  EXPECT_EQ(back[0], 1.0f);
}

TEST_F(P3, ReadPixelsPackedAndBgra) {
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);  // red
  glClear(GL_COLOR_BUFFER_BIT);
  GLushort p565 = 0;
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &p565);
  EXPECT_EQ(p565, 0xF800);
  GLushort p4444r = 0;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, &p4444r);
  EXPECT_EQ(p4444r, 0xF00F);  // R in the low nibble, A in the high one
  GLubyte bgra[4];
  glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
  EXPECT_EQ(bgra[0], 0);
  EXPECT_EQ(bgra[2], 255);
  GLuint p8888 = 0;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &p8888);
  EXPECT_EQ(p8888, 0xFF0000FFu);
  GLfloat lum = 0;
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_FLOAT, &lum);
  EXPECT_FLOAT_EQ(lum, 1.0f);
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, &p565);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  // pack state: skip pixels and row length
  GLubyte out[3 * 4] = {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
  glReadPixels(0, 0, 1, 1, GL_RED, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(out[2], 255);
  EXPECT_EQ(out[0], 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
}

TEST_F(P3, StencilDrawPixelsAndReadBitmap) {
  const GLubyte s[4] = {1, 2, 3, 4};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  GLubyte back[4] = {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
  EXPECT_EQ(back[1], 2);
  EXPECT_EQ(back[3], 4);
  GLubyte bits[4] = {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_BITMAP, bits);  // odd indices -> 1
  EXPECT_EQ(bits[0], 0x80);
  EXPECT_EQ(bits[1], 0x80);
}

// accum.cpp's AVX-512 rows multiply in double where the scalar loops divide
// in float: the same float for every value they divide.
TEST(AccumDivisions, DoubleReciprocalsRoundAsTheFloatDivisions) {
  int differ = 0;
  for (int a = -32768; a <= 32767; ++a)
    differ += float(double(a) * (1.0 / 32767.0)) != float(a) / 32767.0f;
  for (int p = 0; p <= 255; ++p) differ += float(double(p) * (1.0 / 255.0)) != float(p) / 255.0f;
  EXPECT_EQ(differ, 0);
  // (a float reciprocal would not do: 1536 and 126 values differ)
  int float_rcp = 0;
  const volatile float r = 1.0f / 255.0f;
  for (int p = 0; p <= 255; ++p) float_rcp += float(p) * r != float(p) / 255.0f;
  EXPECT_GT(float_rcp, 0);
}

// A bitmap origin far beyond any drawable (found by fuzz_replay: the corner
// did not convert to int) draws nothing and still moves the raster position.
TEST_F(P3, BitmapWithAFarOffOriginDrawsNothingAndAdvances) {
  glRasterPos2i(1, 1);
  GLfloat before[4], after[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, before);
  const GLubyte bits[1] = {0xFF};
  glBitmap(8, 1, 1.5e11f, 0.0f, 2.0f, 0.0f, bits);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, after);
  EXPECT_EQ(after[0], before[0] + 2.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(P3, AccumMotionBlurAverages) {
  glClearAccum(0, 0, 0, 0);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int i = 0; i < 4; ++i) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glRectf(float(i * 4), 0, float(i * 4 + 16), 8);
    glAccum(GL_ACCUM, 0.25f);
  }
  glAccum(GL_RETURN, 1.0f);
  // x in [0,4): 1 frame; [4,8): 2; [8,12): 3; [12,16): 4; [16,20): 3 ...
  EXPECT_NEAR(px(1, 1)[0], 64, 1);
  EXPECT_NEAR(px(5, 1)[0], 128, 1);
  EXPECT_NEAR(px(9, 1)[0], 191, 1);
  EXPECT_EQ(px(13, 1)[0], 255);
  EXPECT_NEAR(px(17, 1)[0], 191, 1);
  glAccum(GL_MULT, 0.5f);
  glAccum(GL_ADD, 0.1f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_NEAR(px(13, 1)[0], 153, 1);  // (1 * 0.5 + 0.1) * 255
  glAccum(GL_LOAD + 100, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(P3, SelectionHitRecordsAsTheSpecScales) {
  GLuint sel[32];
  glSelectBuffer(32, sel);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  glInitNames();
  glPushName(5);
  glBegin(GL_TRIANGLES);  // ortho: window z = (1 - z) / 2
  glVertex3f(1, 1, 0.5f);   // 0.25
  glVertex3f(10, 1, 0.0f);  // 0.5
  glVertex3f(1, 10, -0.5f); // 0.75
  glEnd();
  glLoadName(6);  // writes record 1
  glBegin(GL_POINTS);
  glVertex3f(100, 100, 0);  // clipped: no hit
  glEnd();
  glPushName(9);
  glBegin(GL_LINES);
  glVertex3f(2, 2, 1.0f);   // 0
  glVertex3f(3, 3, -1.0f);  // 1
  glEnd();
  GLint hits = glRenderMode(GL_RENDER);
  ASSERT_EQ(hits, 2);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_EQ(sel[1], GLuint(std::llround(0.25 * 4294967295.0)));
  EXPECT_EQ(sel[2], GLuint(std::llround(0.75 * 4294967295.0)));
  EXPECT_EQ(sel[3], 5u);
  EXPECT_EQ(sel[4], 2u);
  EXPECT_EQ(sel[5], 0u);
  EXPECT_EQ(sel[6], 0xFFFFFFFFu);
  EXPECT_EQ(sel[7], 6u);
  EXPECT_EQ(sel[8], 9u);
  // overflow: a 2-word buffer cannot take a record
  GLuint small[2];
  glSelectBuffer(2, small);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRectf(1, 1, 5, 5);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  // name stack errors
  glRenderMode(GL_SELECT);
  glInitNames();
  glLoadName(1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glPopName();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  glRenderMode(GL_RENDER);
}

TEST_F(P3, FeedbackTokens) {
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(7.0f);
  glColor4f(1, 0.5f, 0.25f, 1);
  glBegin(GL_TRIANGLES);
  glVertex3f(1, 2, 0);
  glVertex3f(5, 2, 0);
  glVertex3f(1, 6, 0);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(3, 4);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, 2 + 2 + 3 * 7 + 1 + 7);
  EXPECT_EQ(fb[0], float(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[1], 7.0f);
  EXPECT_EQ(fb[2], float(GL_POLYGON_TOKEN));
  EXPECT_EQ(fb[3], 3.0f);
  EXPECT_FLOAT_EQ(fb[4], 1.0f);
  EXPECT_FLOAT_EQ(fb[5], 2.0f);
  EXPECT_FLOAT_EQ(fb[6], 0.5f);
  EXPECT_FLOAT_EQ(fb[7], 1.0f);
  EXPECT_FLOAT_EQ(fb[8], 0.5f);
  EXPECT_FLOAT_EQ(fb[9], 0.25f);
  EXPECT_EQ(fb[25], float(GL_POINT_TOKEN));
  EXPECT_FLOAT_EQ(fb[26], 3.0f);
  EXPECT_FLOAT_EQ(fb[27], 4.0f);
  // GL_2D overflow
  GLfloat tiny[3];
  glFeedbackBuffer(3, GL_2D, tiny);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(1, 1);
  glVertex2f(2, 2);
  glEnd();
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
}

TEST_F(P3, EvaluatorMatchesBezier) {
  const GLfloat ctrl[4][3] = {{0, 0, 0}, {10, 30, 0}, {40, 30, 0}, {50, 0, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &ctrl[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  GLfloat fb[256];
  glFeedbackBuffer(256, GL_2D, fb);
  glRenderMode(GL_FEEDBACK);
  glMapGrid1f(10, 0, 1);
  glEvalMesh1(GL_POINT, 0, 10);
  GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, 11 * 3);
  for (int i = 0; i <= 10; ++i) {
    double t = i / 10.0, s = 1 - t;
    double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    double x = 0, y = 0;
    for (int k = 0; k < 4; ++k) {
      x += b[k] * ctrl[k][0];
      y += b[k] * ctrl[k][1];
    }
    EXPECT_NEAR(fb[i * 3 + 1], x, 1e-3) << i;
    EXPECT_NEAR(fb[i * 3 + 2], y, 1e-3) << i;
  }
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 4);
  // evaluated colours do not change the current colour
  const GLfloat col[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &col[0][0]);
  glEnable(GL_MAP1_COLOR_4);
  glColor4f(0, 1, 0, 1);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  GLfloat cur[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_EQ(cur[1], 1.0f);
}

TEST_F(P3, Map2AutoNormalOfAPlane) {
  // the plane z = 0 parametrised by u along x and v along y: normal +z
  const GLfloat pts[2][2][3] = {{{0, 0, 0}, {0, 10, 0}}, {{10, 0, 0}, {10, 10, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &pts[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);  // du x dv has length 100
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);  // light along +z: lit only if the normal is +z
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 8);
  EXPECT_FLOAT_EQ(fb[1], 5.0f);
  EXPECT_FLOAT_EQ(fb[2], 5.0f);
  // ambient 0.2*0.2 + diffuse 0.8*1 = 0.84
  EXPECT_NEAR(fb[4], 0.84f, 1e-5);
}

TEST_F(P3, OcclusionQueryCountsWrittenPixels) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLuint q[2];
  glGenQueries(2, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glRectf(0, 0, 10, 20);  // 200 pixels at z = 0.5
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glBegin(GL_QUADS);  // behind (z = 0.75) over x 5..15: only 5..10 x 0..20 hidden
  glVertex3f(5, 0, -0.5f);
  glVertex3f(15, 0, -0.5f);
  glVertex3f(15, 20, -0.5f);
  glVertex3f(5, 20, -0.5f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint r0 = 0, r1 = 0, avail = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &r0);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &r1);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT_AVAILABLE, &avail);
  EXPECT_EQ(r0, 200u);
  EXPECT_EQ(r1, 100u);
  EXPECT_EQ(avail, GLuint(GL_TRUE));
  EXPECT_TRUE(glIsQuery(q[0]));
  glDeleteQueries(2, q);
}

TEST_F(P3, VertexBufferObjectDrawsLikeClientArrays) {
  const GLfloat verts[] = {2, 2, 30, 2, 2, 30};
  const GLushort idx[] = {0, 1, 2};
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  glFinish();
  EXPECT_EQ(px(5, 5)[1], 255);
  EXPECT_EQ(px(40, 40)[1], 0);
  GLint size = 0, binding = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  glFinish();
  EXPECT_EQ(size, GLint(sizeof verts));
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
  glFinish();
  EXPECT_EQ(binding, GLint(b[0]));
  // map, change a vertex, draw again with glDrawArrays
  GLfloat* m = static_cast<GLfloat*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  glFinish();
  ASSERT_TRUE(m);
  m[0] = 40;
  m[1] = 40;
  glFinish();
  EXPECT_TRUE(glUnmapBuffer(GL_ARRAY_BUFFER));
  GLfloat back[2];
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof back, back);
  glFinish();
  EXPECT_EQ(back[0], 40.0f);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  EXPECT_EQ(px(30, 30)[0], 255);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, b);
  glFinish();
  EXPECT_FALSE(glIsBuffer(b[0]));
}

}  // namespace

namespace {

TEST_F(P3, RenderbufferFramebufferCompletenessAndDrawing) {
  GLuint fb = 0, rb[2];
  glGenFramebuffersEXT(1, &fb);
  glGenRenderbuffersEXT(2, rb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFinish();
  EXPECT_EQ(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT));
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[0]);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 16, 8);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[1]);
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 16, 4);
  glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb[0]);
  glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb[1]);
  glFinish();
  EXPECT_EQ(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT));
  glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 16, 8);
  glFinish();
  ASSERT_EQ(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_COMPLETE_EXT));
  glViewport(0, 0, 16, 8);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 32, 64);  // the ortho 0..64 maps onto the 16x8 viewport: x 0..8, all rows
  GLubyte p[4];
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[0], 255);
  glReadPixels(10, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(px(1, 1)[0], 0);  // the window is untouched
  GLint v = 0;
  glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_DEPTH_SIZE_EXT, &v);
  glFinish();
  EXPECT_EQ(v, 24);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING_EXT, &v);
  glFinish();
  EXPECT_EQ(v, GLint(fb));
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 1, 0, 1);
  glViewport(0, 0, W, H);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(px(1, 1)[1], 255);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);  // contents survived the round trip
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[0], 255);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glDeleteFramebuffersEXT(1, &fb);
  glDeleteRenderbuffersEXT(2, rb);
}

TEST_F(P3, RenderToTexture) {
  GLuint tex = 0, fb = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffersEXT(1, &fb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
  ASSERT_EQ(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_COMPLETE_EXT));
  glClearColor(1, 0.5f, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  GLubyte t[8 * 8 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  EXPECT_EQ(t[0], 255);
  EXPECT_EQ(t[1], 128);
  EXPECT_EQ(t[2], 0);
  glDeleteFramebuffersEXT(1, &fb);
  glDeleteTextures(1, &tex);
}

}  // namespace

namespace {

// Part 3's listable commands compiled into a display list draw what the
// direct calls draw (the bitmap and image are unpacked at compile time).
TEST_F(P3, DisplayListedPixelCommandsMatchDirect) {
  auto draw = [](bool listed) {
    GLuint list = 0;
    if (listed) {
      list = glGenLists(1);
      glNewList(list, GL_COMPILE);
    }
    const GLubyte bits[4] = {0xF0, 0x90, 0x90, 0xF0};
    const GLubyte img[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1, 1, 0);
    glRasterPos2i(5, 5);
    glBitmap(4, 4, 0, 0, 6, 0, bits);
    glBitmap(4, 4, 0, 0, 6, 0, bits);
    glPixelZoom(3, 3);
    glRasterPos2i(20, 20);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glRasterPos2i(40, 40);
    glCopyPixels(20, 20, 6, 6, GL_COLOR);
    glClearAccum(0, 0, 0, 0);
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    if (listed) {
      glEndList();
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // compile-time unpack state is what counts
      glCallList(list);
      glDeleteLists(list, 1);
    }
  };
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  draw(false);
  std::vector<uint8_t> direct = buf_;
  glClear(GL_COLOR_BUFFER_BIT);
  draw(true);
  EXPECT_EQ(direct, buf_);
  EXPECT_EQ(px(5, 5)[0], 128);  // halved by the accumulation buffer
}

}  // namespace

#include <gltape/api_model.h>
#include <softgl/softgl.h>

#include <string>

namespace {

// Features of the API model that softgl does not implement yet (issue 23:
// the extensions GL 1.x programs use on today's drivers). The model records
// and replays them on system GL; a replay on soft reports them as not
// provided, or reaches their EXT twins (Function::fallback).
const char* const kNotInSoftgl[] = {
    "GL_VERSION_2_0", "GL_VERSION_2_1", "GL_VERSION_3_0", "GL_ARB_framebuffer_object", "GL_EXT_framebuffer_blit",
    "GL_EXT_framebuffer_multisample", "GL_EXT_stencil_two_side", "GL_ATI_separate_stencil", "GL_ARB_texture_storage",
    "GL_ARB_texture_multisample", "GL_ARB_texture_storage_multisample", "GL_ARB_sampler_objects",
};
bool not_in_softgl(const char* feature) {
  for (const char* f : kNotInSoftgl)
    if (std::string(f) == feature) return true;
  return false;
}

// Every GL entry point of the API model (format/gen/glapi.py: GL 1.0-1.5 and
// the extensions softgl implements) resolves through softgl_get_proc_address;
// those of kNotInSoftgl either resolve or have a twin that does.
TEST(P3Coverage, EveryApiModelEntryPointResolves) {
  std::vector<std::string> missing;
  int total = 0, pending = 0;
  for (const gltape::api::Function& f : gltape::api::functions()) {
    if (f.api != gltape::api::Api::GL) continue;
    ++total;
    if (softgl_get_proc_address(f.name)) continue;
    if (not_in_softgl(f.feature)) {
      ++pending;
      continue;
    }
    missing.push_back(f.name);
  }
  std::string list;
  for (const auto& m : missing) list += m + " ";
  EXPECT_TRUE(missing.empty()) << missing.size() << " of " << total << " missing: " << list;
  EXPECT_GT(total - pending, 500);
}

// ARB_map_buffer_range: the pointer is the range's first byte, its writes
// land at the range's offset, and the spec's errors are raised.
TEST_F(P3, MapBufferRangeWritesAtItsOffsetAndRaisesTheSpecsErrors) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STREAM_DRAW);
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 8, 12, GL_MAP_WRITE_BIT), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, 0), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  auto* p = static_cast<uint8_t*>(glMapBufferRange(GL_ARRAY_BUFFER, 8, 4, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT));
  ASSERT_NE(p, nullptr);
  GLint v = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_OFFSET, &v);
  EXPECT_EQ(v, 8);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH, &v);
  EXPECT_EQ(v, 4);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS, &v);
  EXPECT_EQ(v, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(10 + i);
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 2, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GLboolean(GL_TRUE));
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  uint8_t back[16] = {};
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back);
  EXPECT_EQ(back[7], 0);
  EXPECT_EQ(back[8], 10);
  EXPECT_EQ(back[11], 13);
  glDeleteBuffers(1, &b);
}

TEST_F(P3, SampleCoverageAndLockArrays) {
  glSampleCoverage(0.5f, GL_TRUE);
  GLfloat v = 0;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
  EXPECT_EQ(v, 0.5f);
  glLockArraysEXT(0, 4);
  glLockArraysEXT(0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUnlockArraysEXT();
}

}  // namespace

namespace {

TEST_F(P3, PushPopEvalBit) {
  glMapGrid1f(5, 0, 2);
  glEnable(GL_MAP1_VERTEX_3);
  glPushAttrib(GL_EVAL_BIT);
  glMapGrid1f(9, 1, 3);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glPopAttrib();
  GLint n = 0;
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &n);
  EXPECT_EQ(n, 5);
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
}

}  // namespace
