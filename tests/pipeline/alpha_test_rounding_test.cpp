// The alpha test compares in the colour buffer's fixed-point units: GL 2.1
// section 4.1.4 converts the reference value as an A component (2.14.9) and
// rounds the fragment's alpha to the nearest integer of that scale, so with
// 8 alpha bits 2.9/255 fails GL_GREATER 0.01 (both are 3). Mesa does so;
// soft compared the floats, and xscreensaver's molecule drew its labels'
// faint shadow texels (alpha 2.99/255 after filtering, alpha test GL_GREATER
// 0.01) that Mesa discards: 3/255 of alpha per pass over the label. Each
// path that runs the test is drawn: flat rectangles (the fast span loops),
// textured ones (the textured span loops), smooth-shaded stippled ones (the
// general per-fragment path) and glDrawPixels (the pixel path).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

// Alphas around the rounding boundaries of 0.01 (2.55/255) and 3/255.
const float kAlphas[] = {2.0f / 255,   2.4f / 255, 2.5f / 255,   2.55f / 255, 2.6f / 255, 2.9f / 255,
                         2.999f / 255, 3.0f / 255, 3.001f / 255, 3.4f / 255,  3.5f / 255, 3.6f / 255};
constexpr int kCount = 12;

enum class AlphaPath { Flat, Textured, Stippled, DrawPixels };

const char* name(AlphaPath p) {
  switch (p) {
    case AlphaPath::Flat: return "flat";
    case AlphaPath::Textured: return "textured";
    case AlphaPath::Stippled: return "stippled";
    case AlphaPath::DrawPixels: return "glDrawPixels";
  }
  return "?";
}

// One 2x2 cell per alpha in row 0, white where the fragment passed.
void alpha_scene(const GLApi& gl, int w, int h, AlphaPath path, GLenum func, float ref) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_ALPHA_TEST);
  gl.glAlphaFunc(func, ref);
  GLuint tex = 0;
  if (path == AlphaPath::Textured) {
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const GLubyte white[4] = {255, 255, 255, 255};
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    gl.glEnable(GL_TEXTURE_2D);
  }
  if (path == AlphaPath::Stippled) {
    GLubyte all[128];
    for (GLubyte& b : all) b = 0xff;
    gl.glPolygonStipple(all);
    gl.glEnable(GL_POLYGON_STIPPLE);
  }
  for (int i = 0; i < kCount; ++i) {
    if (path == AlphaPath::DrawPixels) {
      std::vector<GLfloat> px(4 * 4, 1.0f);
      for (int k = 0; k < 4; ++k) px[4 * k + 3] = kAlphas[i];
      gl.glRasterPos2i(2 * i, 0);
      gl.glDrawPixels(2, 2, GL_RGBA, GL_FLOAT, px.data());
      continue;
    }
    gl.glColor4f(1, 1, 1, kAlphas[i]);
    gl.glBegin(GL_QUADS);
    gl.glTexCoord2f(0.5f, 0.5f);
    gl.glVertex2i(2 * i, 0);
    gl.glVertex2i(2 * i + 2, 0);
    gl.glVertex2i(2 * i + 2, 2);
    gl.glVertex2i(2 * i, 2);
    gl.glEnd();
  }
  if (tex) gl.glDeleteTextures(1, &tex);
}

// "1" for each alpha that passed, "0" for each that failed.
std::string passes(Backend& b, AlphaPath path, GLenum func, float ref) {
  const Image img =
      render(b, 2 * kCount, 2, [=](const GLApi& gl, int w, int h) { alpha_scene(gl, w, h, path, func, ref); });
  std::string s;
  for (int i = 0; i < kCount; ++i) s += pixel(img, 2 * i, 0)[0] ? '1' : '0';
  return s;
}

TEST(AlphaTestRounding, ComparesInEightBitUnits) {
  for (AlphaPath p : {AlphaPath::Flat, AlphaPath::Textured, AlphaPath::Stippled, AlphaPath::DrawPixels}) {
    // 0.01 is 3 units; the alphas round to 2 2 2 3 3 3 3 3 3 3 4 4
    EXPECT_EQ(passes(soft_backend(), p, GL_GREATER, 0.01f), "000000000011") << name(p);
    EXPECT_EQ(passes(soft_backend(), p, GL_EQUAL, 0.01f), "000111111100") << name(p);
    EXPECT_EQ(passes(soft_backend(), p, GL_LESS, 3.0f / 255), "111000000000") << name(p);
    EXPECT_EQ(passes(soft_backend(), p, GL_GEQUAL, 0.5f), "000000000000") << name(p);
  }
}

TEST(AlphaTestRounding, MatchesMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (AlphaPath p : {AlphaPath::Flat, AlphaPath::Textured, AlphaPath::Stippled, AlphaPath::DrawPixels})
    for (GLenum func : {GL_GREATER, GL_GEQUAL, GL_EQUAL, GL_NOTEQUAL, GL_LESS, GL_LEQUAL})
      for (float ref : {0.01f, 3.0f / 255, 0.5f})
        EXPECT_EQ(passes(soft_backend(), p, func, ref), passes(*mesa, p, func, ref))
            << name(p) << " func 0x" << std::hex << func << " ref " << ref * 255 << "/255";
}

}  // namespace
