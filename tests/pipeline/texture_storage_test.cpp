// ARB_texture_storage through the OSMesa API, against Mesa: a glTexStorage2D
// texture whose levels get distinct colours from glTexSubImage2D, one level
// drawn into through a framebuffer object, drawn on quads whose sizes select
// each level; glGenerateMipmap on such a texture; the level state of 1D, 2D,
// 3D, cube-map and proxy storage and the immutable-format queries; the
// errors (all compared with Mesa's answers).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

constexpr int kW = 64, kH = 32;
constexpr int kTex = 16, kLevels = 5;
const GLubyte kLevelColor[kLevels][4] = {
    {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {255, 0, 255, 255}};

void setup_2d(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
}

void quad(const GLApi& gl, float x0, float y0, float x1, float y1) {
  gl.glBegin(GL_QUADS);
  gl.glTexCoord2f(0, 0);
  gl.glVertex2f(x0, y0);
  gl.glTexCoord2f(1, 0);
  gl.glVertex2f(x1, y0);
  gl.glTexCoord2f(1, 1);
  gl.glVertex2f(x1, y1);
  gl.glTexCoord2f(0, 1);
  gl.glVertex2f(x0, y1);
  gl.glEnd();
}

// Each level filled with its colour by glTexSubImage2D.
void fill_levels(const GLApi& gl, GLenum target) {
  for (int l = 0; l < kLevels; ++l) {
    const int s = kTex >> l;
    std::vector<GLubyte> texels(size_t(s) * s * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = kLevelColor[l][i % 4];
    gl.glTexSubImage2D(target, l, 0, 0, s, s, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
}

// Quads 16, 8, 4, 2 pixels wide: levels 0..3 under NEAREST_MIPMAP_NEAREST.
// Level 1 is then cleared to grey through a framebuffer object (its right
// half drawn white) and the 8-pixel quad drawn again above.
void storage_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  setup_2d(gl, w, h);
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glTexStorage2D(GL_TEXTURE_2D, kLevels, GL_RGBA8, kTex, kTex);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  fill_levels(gl, GL_TEXTURE_2D);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_2D);
  float x = 0;
  for (int l = 0; l < 4; ++l) {
    const float s = float(kTex >> l);
    quad(gl, x, 0, x + s, s);
    x += s + 2;
  }
  // render to level 1
  GLuint fbo = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 1);
  answers->push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  gl.glDisable(GL_TEXTURE_2D);
  gl.glViewport(0, 0, 8, 8);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glColor3f(1, 1, 1);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPushMatrix();
  gl.glLoadIdentity();
  gl.glRectf(0, -1, 1, 1);  // the right half of the level
  gl.glPopMatrix();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glDeleteFramebuffers(1, &fbo);
  gl.glViewport(0, 0, w, h);
  gl.glEnable(GL_TEXTURE_2D);
  quad(gl, 18, 20, 26, 28);
  answers->push_back(GLint(gl.glGetError()));
  gl.glDeleteTextures(1, &tex);
}

std::vector<int> level_rgb(int l) { return {kLevelColor[l][0], kLevelColor[l][1], kLevelColor[l][2]}; }

// The answers that differ, by index.
TEST(TextureStorage, LevelsFilledBySubImageAndRenderedToMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, storage_scene);
  EXPECT_EQ(rgb(pixel(ours.img, 8, 8)), level_rgb(0));
  EXPECT_EQ(rgb(pixel(ours.img, 22, 4)), level_rgb(1));
  EXPECT_EQ(rgb(pixel(ours.img, 28, 2)), level_rgb(2));
  EXPECT_EQ(rgb(pixel(ours.img, 34, 1)), level_rgb(3));
  ASSERT_EQ(ours.answers.size(), 2u);
  EXPECT_EQ(ours.answers[0], GLint(GL_FRAMEBUFFER_COMPLETE));
  EXPECT_EQ(ours.answers[1], GLint(GL_NO_ERROR));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, storage_scene);
  const CompareResult r = compare_color(ours.img, theirs.img);
  EXPECT_EQ(r.raw_mismatches, 0) << "after the neighbour rule " << r.mismatches;
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

// glGenerateMipmap of a storage texture: levels 1..4 from level 0's
// checkerboard, the 2x2 quad reads level 3 (grey where Mesa agrees).
void generate_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  setup_2d(gl, w, h);
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glTexStorage2D(GL_TEXTURE_2D, kLevels, GL_RGBA8, kTex, kTex);
  std::vector<GLubyte> texels(size_t(kTex) * kTex * 4);
  for (int j = 0; j < kTex; ++j)
    for (int i = 0; i < kTex; ++i) {
      GLubyte* p = &texels[(size_t(j) * kTex + i) * 4];
      const bool on = (i + j) % 2 == 0;
      p[0] = on ? 255 : 0;
      p[1] = GLubyte(i * 16);
      p[2] = GLubyte(j * 16);
      p[3] = 255;
    }
  gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kTex, kTex, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  gl.glGenerateMipmap(GL_TEXTURE_2D);
  answers->push_back(GLint(gl.glGetError()));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_2D);
  float x = 0;
  for (int l = 0; l < kLevels; ++l) {
    const float s = float(kTex >> l);
    quad(gl, x, 0, x + s, s);
    x += s + 2;
  }
  std::vector<GLubyte> top(4);
  gl.glGetTexImage(GL_TEXTURE_2D, 4, GL_RGBA, GL_UNSIGNED_BYTE, top.data());
  for (GLubyte c : top) answers->push_back(c);
  gl.glDeleteTextures(1, &tex);
}

TEST(TextureStorage, GenerateMipmapFillsTheStorageLevelsAsMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, generate_scene);
  EXPECT_EQ(ours.answers[0], GLint(GL_NO_ERROR));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, generate_scene);
  const CompareResult r = compare_color(ours.img, theirs.img);
  EXPECT_EQ(r.raw_mismatches, 0) << "after the neighbour rule " << r.mismatches;
  ASSERT_EQ(ours.answers.size(), theirs.answers.size());
  for (size_t i = 0; i < ours.answers.size(); ++i) EXPECT_NEAR(ours.answers[i], theirs.answers[i], 2) << i;
}

// The level state glTexStorage leaves and the immutable-format queries.
void storage_queries(const GLApi& gl, int, int, std::vector<GLint>* a) {
  auto level = [&](GLenum target, int l, GLenum pname) {
    GLint v = -1;
    gl.glGetTexLevelParameteriv(target, l, pname, &v);
    a->push_back(v);
  };
  auto param = [&](GLenum target, GLenum pname) {
    GLint v = -1;
    gl.glGetTexParameteriv(target, pname, &v);
    a->push_back(v);
  };
  GLuint tex[4];
  gl.glGenTextures(4, tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex[0]);
  param(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT);
  gl.glTexStorage2D(GL_TEXTURE_2D, 3, GL_RGB5, 20, 6);
  param(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT);
  param(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL);
  param(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL);
  for (int l = 0; l < 3; ++l)
    for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT}) level(GL_TEXTURE_2D, l, p);
  level(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH);  // beyond the storage: no image
  // base and max level kept within the storage
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 7);
  param(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 9);
  param(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  a->push_back(GLint(gl.glGetError()));
  // image commands on it
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  a->push_back(GLint(gl.glGetError()));
  gl.glTexImage2D(GL_TEXTURE_2D, 5, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  a->push_back(GLint(gl.glGetError()));
  gl.glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5, 0, 0, 4, 4, 0);
  a->push_back(GLint(gl.glGetError()));
  const GLubyte px[16] = {};
  gl.glTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  a->push_back(GLint(gl.glGetError()));
  gl.glCopyTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 0, 0, 2, 2);
  a->push_back(GLint(gl.glGetError()));
  level(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH);
  // 1D, 3D, cube
  gl.glBindTexture(GL_TEXTURE_1D, tex[1]);
  gl.glTexStorage1D(GL_TEXTURE_1D, 4, GL_LUMINANCE8, 8);
  for (int l = 0; l < 5; ++l) level(GL_TEXTURE_1D, l, GL_TEXTURE_WIDTH);
  level(GL_TEXTURE_1D, 3, GL_TEXTURE_INTERNAL_FORMAT);
  param(GL_TEXTURE_1D, GL_TEXTURE_IMMUTABLE_FORMAT);
  gl.glBindTexture(GL_TEXTURE_3D, tex[2]);
  gl.glTexStorage3D(GL_TEXTURE_3D, 2, GL_RGBA16, 4, 2, 8);
  for (int l = 0; l < 3; ++l)
    for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH}) level(GL_TEXTURE_3D, l, p);
  gl.glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
  gl.glTexStorage2D(GL_TEXTURE_CUBE_MAP, 3, GL_RGBA8, 8, 8);
  for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; ++face)
    for (int l = 0; l < 4; ++l) level(face, l, GL_TEXTURE_WIDTH);
  param(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_IMMUTABLE_FORMAT);
  gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  a->push_back(GLint(gl.glGetError()));
  // proxies: the level state, no error, no immutable object
  gl.glTexStorage2D(GL_PROXY_TEXTURE_2D, 2, GL_RGBA8, 32, 16);
  a->push_back(GLint(gl.glGetError()));
  for (int l = 0; l < 3; ++l) level(GL_PROXY_TEXTURE_2D, l, GL_TEXTURE_WIDTH);
  param(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_IMMUTABLE_LEVELS);
  param(GL_TEXTURE_3D, GL_TEXTURE_IMMUTABLE_LEVELS);
  gl.glDeleteTextures(4, tex);
  a->push_back(GLint(gl.glGetError()));
}

TEST(TextureStorage, LevelStateAndImmutableQueriesMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, storage_queries);
  ASSERT_GE(ours.answers.size(), 18u);
  EXPECT_EQ(ours.answers[0], GL_FALSE);
  EXPECT_EQ(ours.answers[1], GL_TRUE);
  // level 0: 20x6 RGB5; level 1 10x3; level 2 5x1; level 3 none
  const std::vector<GLint> levels = {20, 6, GL_RGB5, 10, 3, GL_RGB5, 5, 1, GL_RGB5};
  EXPECT_EQ(std::vector<GLint>(ours.answers.begin() + 4, ours.answers.begin() + 13), levels);
  EXPECT_EQ(ours.answers[13], 0);  // no level 3
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, storage_queries);
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

// The error of each bad call, in order.
void storage_errors(const GLApi& gl, int, int, std::vector<GLint>* a) {
  auto err = [&]() { a->push_back(GLint(gl.glGetError())); };
  GLuint tex[4];
  gl.glGenTextures(4, tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex[0]);
  gl.glTexStorage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8);  // levels < 1
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 5, GL_RGBA8, 8, 8);  // levels > log2 + 1
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA, 8, 8);  // unsized
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_LUMINANCE, 8, 8);
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 0, 8);  // size
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, -1);
  err();
  gl.glTexStorage2D(GL_TEXTURE_1D, 1, GL_RGBA8, 8, 8);  // target
  err();
  gl.glTexStorage1D(GL_TEXTURE_2D, 1, GL_RGBA8, 8);
  err();
  gl.glTexStorage3D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8, 8);
  err();
  gl.glTexStorage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 1, GL_RGBA8, 8, 8);
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 4, GL_RGBA8, 8, 8);  // fine
  err();
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8);  // already immutable
  err();
  gl.glBindTexture(GL_TEXTURE_2D, 0);
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8);  // the default object
  err();
  gl.glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
  gl.glTexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA8, 8, 4);  // not square
  err();
  gl.glBindTexture(GL_TEXTURE_3D, tex[2]);
  gl.glTexStorage3D(GL_TEXTURE_3D, 1, GL_DEPTH_COMPONENT24, 4, 4, 4);  // depth 3D
  err();
  gl.glTexStorage3D(GL_TEXTURE_3D, 4, GL_RGBA8, 8, 1, 1);  // levels by the largest size: fine
  err();
  gl.glBindTexture(GL_TEXTURE_RECTANGLE_ARB, tex[3]);
  gl.glTexStorage2D(GL_TEXTURE_RECTANGLE_ARB, 2, GL_RGBA8, 8, 8);  // one level only
  err();
  gl.glBindTexture(GL_TEXTURE_2D, tex[0]);
  gl.glBegin(GL_POINTS);
  gl.glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8);
  gl.glEnd();
  err();
  gl.glDeleteTextures(4, tex);
}

// 1..4 are unsized formats: GL_INVALID_ENUM as the spec says (Mesa 22
// takes them and makes the texture immutable).
TEST(TextureStorage, TheOldComponentCountsAreUnsizedFormats) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, [](const GLApi& gl, int, int, std::vector<GLint>* a) {
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glTexStorage2D(GL_TEXTURE_2D, 1, 4, 8, 8);
    a->push_back(GLint(gl.glGetError()));
    GLint v = -1;
    gl.glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_IMMUTABLE_FORMAT, &v);
    a->push_back(v);
    gl.glDeleteTextures(1, &tex);
  });
  EXPECT_EQ(ours.answers, std::vector<GLint>({GL_INVALID_ENUM, GL_FALSE}));
}

TEST(TextureStorage, ErrorsMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, storage_errors);
  const std::vector<GLint> expect = {
      GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_INVALID_ENUM,      GL_INVALID_ENUM,  GL_INVALID_VALUE,
      GL_INVALID_VALUE, GL_INVALID_ENUM,      GL_INVALID_ENUM,      GL_INVALID_ENUM,  GL_INVALID_ENUM,
      GL_NO_ERROR,      GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_INVALID_OPERATION,
      GL_NO_ERROR,      GL_INVALID_OPERATION, GL_INVALID_OPERATION,
  };
  EXPECT_EQ(ours.answers, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, storage_errors);
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

}  // namespace
