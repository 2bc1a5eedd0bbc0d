// The raster position, bitmaps, glDrawPixels with pixel transfer and zoom,
// colour maps, packed glReadPixels, stencil images, accumulation, and the
// pixel commands compiled into display lists, against hand-computed values
// and the spec's formulas. Calls go straight to softgl_core.
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "soft_context.h"

namespace {

TEST_F(SoftGLTest, RasterPositionTransformedAndValid) {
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

TEST_F(SoftGLTest, RasterColourIsLitAndLatched) {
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

TEST_F(SoftGLTest, BitmapDrawsSetBitsAndAdvances) {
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

TEST_F(SoftGLTest, DrawPixelsScaleBiasAndZoom) {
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

TEST_F(SoftGLTest, ColorMapLookup) {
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

TEST_F(SoftGLTest, ReadPixelsPackedAndBgra) {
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

TEST_F(SoftGLTest, StencilDrawPixelsAndReadBitmap) {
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

// EXT_packed_depth_stencil: GL_DEPTH_STENCIL groups drawn (depth as a
// fragment's, the stencil index written), read back as GL_UNSIGNED_INT_24_8
// and GL_FLOAT_32_UNSIGNED_INT_24_8_REV, copied with glCopyPixels, and
// uploaded to a depth texture; a mismatched format and type are errors.
TEST_F(SoftGLTest, PackedDepthStencilPixelPath) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  const GLuint groups[4] = {0x80000005u, 0xFFFFFF01u, 0x00000100u | 0xFFu, 0x40000080u};
  glRasterPos2i(0, 0);
  glDrawPixels(2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLuint back[4] = {};
  glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(back[i], groups[i]) << i;
  struct {
    float depth;
    GLuint stencil;
  } f32[4] = {};
  glReadPixels(0, 0, 2, 2, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, f32);
  EXPECT_FLOAT_EQ(f32[1].depth, 1.0f);
  EXPECT_EQ(f32[1].stencil, 1u);
  EXPECT_NEAR(f32[0].depth, double(0x800000) / 16777215.0, 1e-7);
  EXPECT_EQ(f32[0].stencil, 5u);
  EXPECT_EQ(f32[2].stencil, 255u);
  // glCopyPixels of both to (4, 4)
  glRasterPos2i(4, 4);
  glCopyPixels(0, 0, 2, 2, GL_DEPTH_STENCIL);
  glReadPixels(4, 4, 2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, back);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(back[i], groups[i]) << i;
  GLubyte stencil[4] = {};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(4, 4, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
  EXPECT_EQ(stencil[3], 0x80);
  // a depth texture from depth-stencil groups keeps the depths
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLint bits = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &bits);
  EXPECT_EQ(bits, 8);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
  EXPECT_EQ(bits, 24);
  GLuint depths[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depths);
  EXPECT_EQ(depths[1] >> 8, 0xFFFFFFu);
  EXPECT_EQ(depths[3] >> 8, 0x400000u);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // a depth format takes depth-stencil groups
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(2, 2, GL_DEPTH_STENCIL, GL_UNSIGNED_BYTE, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_INT_24_8, groups);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDeleteTextures(1, &tex);
}

// accum.cpp's AVX-512 rows multiply in double where the scalar loops divide
// in float: the same float for every value they divide.
TEST(AccumDivisions, DoubleReciprocalsRoundAsTheFloatDivisions) {
  int differ = 0;
  for (int a = -32768; a <= 32767; ++a) differ += float(double(a) * (1.0 / 32767.0)) != float(a) / 32767.0f;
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
TEST_F(SoftGLTest, BitmapWithAFarOffOriginDrawsNothingAndAdvances) {
  glRasterPos2i(1, 1);
  GLfloat before[4], after[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, before);
  const GLubyte bits[1] = {0xFF};
  glBitmap(8, 1, 1.5e11f, 0.0f, 2.0f, 0.0f, bits);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, after);
  EXPECT_EQ(after[0], before[0] + 2.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(SoftGLTest, AccumMotionBlurAverages) {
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

// The pixel commands compiled into a display list draw what the
// direct calls draw (the bitmap and image are unpacked at compile time).
TEST_F(SoftGLTest, DisplayListedPixelCommandsMatchDirect) {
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
