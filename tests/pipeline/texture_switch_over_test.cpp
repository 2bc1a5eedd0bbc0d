// The minification vs magnification switch-over point c of GL 2.1 section
// 3.8.9: with GL_LINEAR magnification and a GL_NEAREST_MIPMAP_* minification
// filter c = 0.5, so a texture drawn at lambda in (0, 0.5] is magnified
// (bilinear on the base level) and never looks sharper than a magnified one.
// Drawn here through the textured span loops of each SIMD level: at 1.1,
// 1.25 and 1.4 texels per pixel (lambda 0.14, 0.32, 0.49) the image is the
// one GL_LINEAR minification gives; at 1.6 (lambda 0.68) it is minified.
// Mesa 22's llvmpipe switches at 0 instead (nearest texels of levels 0 and 1
// for those three scales): the cause of gl-117's textured differences
// (conformance/README.md, "Remaining differences"), llvmpipe's and not ours.
#include <gtest/gtest.h>

#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

// A 64x64 base level of one-texel black and white checks, grey levels below.
void checker_scene(const GLApi& gl, int w, int h, GLenum min_filter, float texels_per_pixel) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  for (int level = 0, size = 64; size >= 1; ++level, size /= 2) {
    std::vector<GLubyte> px(size_t(size) * size * 4, 255);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        GLubyte* p = &px[(size_t(y) * size + x) * 4];
        p[0] = p[1] = p[2] = level == 0 ? (((x + y) & 1) ? 255 : 0) : 128;
      }
    gl.glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_2D);
  const float t = float(w) * texels_per_pixel / 64.0f;
  gl.glBegin(GL_QUADS);
  gl.glTexCoord2f(0, 0);
  gl.glVertex2i(0, 0);
  gl.glTexCoord2f(t, 0);
  gl.glVertex2i(w, 0);
  gl.glTexCoord2f(t, t);
  gl.glVertex2i(w, h);
  gl.glTexCoord2f(0, t);
  gl.glVertex2i(0, h);
  gl.glEnd();
  gl.glDeleteTextures(1, &tex);
}

std::vector<uint8_t> checker(GLenum min_filter, float texels_per_pixel) {
  return render(soft_backend(), 32, 32,
                [=](const GLApi& gl, int w, int h) { checker_scene(gl, w, h, min_filter, texels_per_pixel); })
      .rgba;
}

TEST(TextureSwitchOver, LinearMagnificationWithNearestMipmapsMagnifiesUpToHalf) {
  for (GLenum f : {GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR}) {
    for (float scale : {1.1f, 1.25f, 1.4f})
      EXPECT_EQ(checker(f, scale), checker(GL_LINEAR, scale)) << f << " " << scale;
    EXPECT_NE(checker(f, 1.6f), checker(GL_LINEAR, 1.6f)) << f;
  }
  // with GL_LINEAR_MIPMAP_LINEAR c = 0: lambda 0.32 already minifies
  EXPECT_NE(checker(GL_LINEAR_MIPMAP_LINEAR, 1.25f), checker(GL_LINEAR, 1.25f));
}

}  // namespace
