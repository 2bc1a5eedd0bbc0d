// What traces recorded on Mesa take for granted: 8 user clip planes
// (GL_MAX_CLIP_PLANES, piglit's user-clip-all-planes), GL 2.0's
// glBlendEquationSeparate (EXT_blend_equation_separate, piglit's
// blend-func), no error for draws that read past a buffer object
// (piglit's ppgtt_memory_alignment), colour-index texture images; drawn and
// queried against Mesa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "backend.h"
#include "image_compare.h"

namespace {

constexpr int kW = 64, kH = 64;

// A disc of triangles cut by 8 planes through the centre's neighbourhood:
// an octagon remains.
void clip_planes_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  GLint max = 0;
  gl.glGetIntegerv(GL_MAX_CLIP_PLANES, &max);
  answers->push_back(max);
  for (int i = 0; i < 8; ++i) {
    const double a = 3.14159265358979 * 2.0 * i / 8.0 + 0.2;
    const double nx = -std::cos(a), ny = -std::sin(a);
    // keep n . (p - c) >= -r with c the centre, r 20 pixels
    const GLdouble eq[4] = {nx, ny, 0.0, -(nx * 32.0 + ny * 32.0) + 20.0};
    gl.glClipPlane(GL_CLIP_PLANE0 + GLenum(i), eq);
    gl.glEnable(GL_CLIP_PLANE0 + GLenum(i));
  }
  answers->push_back(gl.glIsEnabled(GL_CLIP_PLANE0 + 7));
  GLdouble back[4] = {0, 0, 0, 0};
  gl.glGetClipPlane(GL_CLIP_PLANE0 + 7, back);
  answers->push_back(GLint(back[3] * 1000.0));
  gl.glClipPlane(GL_CLIP_PLANE0 + 8, back);  // past the last
  answers->push_back(GLint(gl.glGetError()));
  gl.glBegin(GL_TRIANGLE_FAN);
  gl.glColor3f(1, 1, 1);
  gl.glVertex2f(32, 32);
  for (int i = 0; i <= 16; ++i) {
    const double a = 3.14159265358979 * 2.0 * i / 16.0;
    gl.glColor3f(float(i) / 16.0f, 0.5f, 1.0f - float(i) / 16.0f);
    gl.glVertex2f(float(32.0 + 30.0 * std::cos(a)), float(32.0 + 30.0 * std::sin(a)));
  }
  gl.glEnd();
  for (int i = 0; i < 8; ++i) gl.glDisable(GL_CLIP_PLANE0 + GLenum(i));
}

// Separate RGB and alpha equations over a gradient, alpha written out.
void blend_equation_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.6f, 0.4f, 0.2f, 0.5f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_ONE, GL_ONE);
  const GLenum eqs[4][2] = {{GL_FUNC_ADD, GL_FUNC_SUBTRACT},
                            {GL_FUNC_REVERSE_SUBTRACT, GL_MAX},
                            {GL_MIN, GL_FUNC_ADD},
                            {GL_MAX, GL_FUNC_REVERSE_SUBTRACT}};
  for (int i = 0; i < 4; ++i) {
    gl.glBlendEquationSeparate(eqs[i][0], eqs[i][1]);
    GLint rgb = 0, alpha = 0;
    gl.glGetIntegerv(GL_BLEND_EQUATION_RGB, &rgb);
    gl.glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &alpha);
    answers->push_back(rgb);
    answers->push_back(alpha);
    gl.glBegin(GL_QUADS);
    gl.glColor4f(0.1f, 0.3f, 0.5f, 0.25f);
    gl.glVertex2f(float(16 * i), 0);
    gl.glVertex2f(float(16 * i + 16), 0);
    gl.glColor4f(0.9f, 0.7f, 0.1f, 0.75f);
    gl.glVertex2f(float(16 * i + 16), float(h));
    gl.glVertex2f(float(16 * i), float(h));
    gl.glEnd();
  }
  gl.glBlendEquationSeparate(GL_FUNC_ADD, GL_ONE);  // not an equation
  answers->push_back(GLint(gl.glGetError()));
  gl.glBegin(GL_POINTS);
  gl.glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);  // inside glBegin
  gl.glEnd();
  answers->push_back(GLint(gl.glGetError()));
  // in a display list
  const GLuint list = gl.glGenLists(1);
  gl.glNewList(list, GL_COMPILE);
  gl.glBlendEquationSeparate(GL_MIN, GL_MAX);
  gl.glEndList();
  gl.glBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
  gl.glCallList(list);
  GLint rgb = 0;
  gl.glGetIntegerv(GL_BLEND_EQUATION_RGB, &rgb);
  answers->push_back(rgb);
  gl.glDeleteLists(list, 1);
  gl.glDisable(GL_BLEND);
}

void expect_like_mesa(AnswerSceneFn scene, bool alpha) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, scene);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, scene);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
  int differ = 0;
  for (size_t i = 0; i < ours.img.rgba.size(); ++i)
    if ((alpha || i % 4 != 3) && std::abs(int(ours.img.rgba[i]) - int(theirs.img.rgba[i])) > 1) ++differ;
  EXPECT_EQ(differ, 0);
}

TEST(MesaLimits, EightUserClipPlanesMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, clip_planes_scene);
  ASSERT_GE(ours.answers.size(), 1u);
  EXPECT_EQ(ours.answers[0], 8);
  // inside the octagon drawn; inside the disc but beyond the planes (radius 27) clear
  EXPECT_NE(rgb(pixel(ours.img, 32, 32)), (std::vector<int>{26, 26, 26}));
  for (auto [x, y] : {std::pair{59, 32}, {32, 59}, {5, 32}, {32, 5}})
    EXPECT_EQ(rgb(pixel(ours.img, x, y)), (std::vector<int>{26, 26, 26})) << x << "," << y;
  expect_like_mesa(clip_planes_scene, false);
}

TEST(MesaLimits, BlendEquationSeparateMatchesMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, blend_equation_scene);
  ASSERT_GE(ours.answers.size(), 2u);
  EXPECT_EQ(ours.answers[0], GL_FUNC_ADD);
  EXPECT_EQ(ours.answers[1], GL_FUNC_SUBTRACT);
  expect_like_mesa(blend_equation_scene, true);
}

// Arrays and indices past the end of their buffer objects: no error (the
// reads are undefined; Mesa's robust access raises none).
void past_the_buffer_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  pixel_projection(gl, w, h);
  GLuint bufs[2];
  gl.glGenBuffers(2, bufs);
  gl.glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
  gl.glBufferData(GL_ARRAY_BUFFER, 0, nullptr, GL_STATIC_DRAW);
  gl.glVertexAttribPointer(0, 3, GL_UNSIGNED_BYTE, GL_FALSE, 0, nullptr);
  gl.glEnableVertexAttribArray(0);
  gl.glDrawArrays(GL_TRIANGLES, 0, 3);
  answers->push_back(GLint(gl.glGetError()));
  gl.glDisableVertexAttribArray(0);
  const float v[6] = {1, 1, 20, 1, 1, 20};
  gl.glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  gl.glVertexPointer(2, GL_FLOAT, 0, nullptr);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glDrawArrays(GL_TRIANGLES, 0, 6);  // three vertices past the end
  answers->push_back(GLint(gl.glGetError()));
  const GLushort idx[2] = {0, 1};
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
  gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  gl.glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);  // an index past the end
  answers->push_back(GLint(gl.glGetError()));
  gl.glDisableClientState(GL_VERTEX_ARRAY);
  gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
  gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  gl.glDeleteBuffers(2, bufs);
}

TEST(MesaLimits, DrawsPastTheEndOfABufferRaiseNoErrorAsMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, past_the_buffer_scene);
  EXPECT_EQ(ours.answers, (std::vector<GLint>{GL_NO_ERROR, GL_NO_ERROR, GL_NO_ERROR}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, past_the_buffer_scene);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

// GL_COLOR_INDEX texture images (GL 2.1 3.8.1 takes the format; 3.6.5 turns
// the indices into RGBA through the I_TO_* maps in an RGBA context), of
// unsigned bytes and of GL_BITMAP bits, read back with glGetTexImage, as
// Mesa (piglit's read-pixels-after-display-list).
void color_index_texels(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  const GLfloat r[2] = {0.0f, 1.0f}, g[4] = {0.0f, 0.0f, 0.5f, 1.0f}, b[2] = {1.0f, 0.0f}, a[2] = {1.0f, 1.0f};
  gl.glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r);
  gl.glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, g);
  gl.glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b);
  gl.glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, a);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  GLubyte out[8 * 4];
  // bits, most significant first: 0b01110001
  const GLubyte bits[1] = {0x71};
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 1, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
  answers->push_back(GLint(gl.glGetError()));
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (GLubyte v : out) answers->push_back(v);
  // least significant first, and indices 0..3 of bytes with an index shift
  gl.glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 1, GL_COLOR_INDEX, GL_BITMAP, bits);
  gl.glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (GLubyte v : out) answers->push_back(v);
  const GLubyte idx[4] = {0, 1, 2, 3};
  gl.glPixelTransferi(GL_INDEX_OFFSET, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 1, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
  gl.glPixelTransferi(GL_INDEX_OFFSET, 0);
  answers->push_back(GLint(gl.glGetError()));
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (int i = 0; i < 16; ++i) answers->push_back(out[i]);
  // compiled into a list: the bits are kept, the maps of the list's run apply
  const GLuint list = gl.glGenLists(1);
  gl.glNewList(list, GL_COMPILE);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 1, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
  gl.glEndList();
  const GLfloat b2[2] = {0.5f, 0.25f};
  gl.glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b2);
  gl.glCallList(list);
  gl.glDeleteLists(list, 1);
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (GLubyte v : out) answers->push_back(v);
  // GL_BITMAP with another format is still GL_INVALID_ENUM
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 1, 0, GL_RGBA, GL_BITMAP, bits);
  answers->push_back(GLint(gl.glGetError()));
  gl.glDeleteTextures(1, &tex);
}

TEST(MesaLimits, ColorIndexTextureImagesBecomeRgbaThroughTheIndexMapsAsMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, color_index_texels);
  ASSERT_GE(ours.answers.size(), 5u);
  EXPECT_EQ(ours.answers[0], GL_NO_ERROR);
  // texel 0 from bit 0: R 0, G 0, B 255; texel 1 from bit 1: R 255, B 0
  EXPECT_EQ((std::vector<GLint>(ours.answers.begin() + 1, ours.answers.begin() + 9)),
            (std::vector<GLint>{0, 0, 255, 255, 255, 0, 0, 255}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 8, 8, color_index_texels);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

// The size limits (llvmpipe's) and the largest image of each level,
// 2^(k - level) (GL 2.1 3.8.1; piglit's max-texture-size-level).
void texture_limits(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  const GLenum limits[4] = {GL_MAX_TEXTURE_SIZE, GL_MAX_3D_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE,
                            GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB};
  for (GLenum q : limits) {
    GLint v = 0;
    gl.glGetIntegerv(q, &v);
    answers->push_back(v);
  }
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  const int sizes[][3] = {{0, 16384, 1}, {0, 1, 16384}, {1, 16384, 1}, {1, 8192, 1},
                          {2, 1, 8192},  {2, 4096, 1},  {0, 16385, 1}};
  for (const auto& s : sizes) {
    gl.glTexImage2D(GL_TEXTURE_2D, s[0], GL_RGBA, s[1], s[2], 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    answers->push_back(GLint(gl.glGetError()));
  }
  // proxies of a level beyond its largest image: no error, the state cleared
  gl.glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA, 4096, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  answers->push_back(GLint(gl.glGetError()));
  GLint w = -1;
  gl.glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &w);
  answers->push_back(w);
  gl.glTexImage2D(GL_PROXY_TEXTURE_2D, 3, GL_RGBA, 2048, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &w);
  answers->push_back(w);
  gl.glDeleteTextures(1, &tex);
}

TEST(MesaLimits, TextureSizesOfEachLevelAsMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, texture_limits);
  ASSERT_GE(ours.answers.size(), 4u);
  EXPECT_EQ(ours.answers[0], 16384);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 8, 8, texture_limits);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

}  // namespace
