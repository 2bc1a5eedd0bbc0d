// ARB_point_sprite (GL 2.0 point sprites) through the OSMesa API: textured
// sprites with both coordinate origins, a unit without coordinate
// replacement, GL_POINT_SMOOTH ignored and the state set in a display list,
// compared with Mesa's pixels; the queries, glPushAttrib groups and errors.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

constexpr int kW = 96, kH = 32;

// A 4x4 texture of 16 colours (NEAREST), so that where each texel lands
// shows s and t and their origin.
void sprite_texture(const GLApi& gl) {
  GLubyte texels[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    texels[4 * i + 0] = GLubyte(i % 4 * 80);
    texels[4 * i + 1] = GLubyte(i / 4 * 80);
    texels[4 * i + 2] = GLubyte(i % 2 ? 255 : 40);
    texels[4 * i + 3] = 255;
  }
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glEnable(GL_TEXTURE_2D);
}

// Four 16-pixel sprites at pixel corners (no centre on the square's edge):
// upper-left origin; lower-left origin; lower-left with GL_POINT_SMOOTH on
// (ignored: a full square) and unit 5 (no replacement: its constant s
// picks a tint) modulating; the state of the second set in a display list.
void sprite_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  GLuint names[2];
  gl.glGenTextures(2, names);
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glBindTexture(GL_TEXTURE_2D, names[0]);
  sprite_texture(gl);
  gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
  gl.glEnable(GL_POINT_SPRITE);
  gl.glPointSize(16);
  gl.glColor4f(1, 1, 1, 1);
  gl.glBegin(GL_POINTS);
  gl.glVertex2f(12, 16);
  gl.glEnd();

  const GLuint list = gl.glGenLists(1);
  gl.glNewList(list, GL_COMPILE);
  gl.glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
  gl.glEndList();
  gl.glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
  gl.glCallList(list);
  gl.glBegin(GL_POINTS);
  gl.glVertex2f(36, 16);
  gl.glEnd();

  gl.glActiveTexture(GL_TEXTURE5);
  gl.glBindTexture(GL_TEXTURE_2D, names[1]);
  const GLubyte tint[8] = {255, 255, 255, 255, 200, 120, 255, 255};
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, tint);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glEnable(GL_POINT_SMOOTH);
  gl.glBegin(GL_POINTS);
  gl.glMultiTexCoord2f(GL_TEXTURE5, 0.75f, 0.5f);
  gl.glVertex2f(60, 16);
  gl.glEnd();
  gl.glDisable(GL_POINT_SMOOTH);

  // an odd size at a pixel centre: 7 pixels, as a 7-pixel aliased point
  gl.glDisable(GL_TEXTURE_2D);
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glDisable(GL_TEXTURE_2D);
  gl.glPointSize(7);
  gl.glBegin(GL_POINTS);
  gl.glVertex2f(84.5f, 16.5f);
  gl.glEnd();
  gl.glDeleteLists(list, 1);
  gl.glDeleteTextures(2, names);
}

// The texel of sprite_texture at column i, row j.
std::vector<int> texel(int i, int j) {
  const int n = 4 * j + i;
  return {n % 4 * 80, n / 4 * 80, n % 2 ? 255 : 40};
}

TEST(PointSprite, TexturedSpritesBothOriginsMatchMesa) {
  Image ours = render(soft_backend(), kW, kH, sprite_scene);
  // first sprite (upper left origin) covers x 4..19, y 8..23: its top row of
  // pixels shows texel row 0, its bottom row texel row 3
  EXPECT_EQ(rgb(pixel(ours, 4, 23)), texel(0, 0));
  EXPECT_EQ(rgb(pixel(ours, 19, 23)), texel(3, 0));
  EXPECT_EQ(rgb(pixel(ours, 4, 8)), texel(0, 3));
  EXPECT_EQ(rgb(pixel(ours, 3, 16)), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours, 20, 16)), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours, 12, 24)), (std::vector<int>{0, 0, 0}));
  // second (lower left origin, from the display list): flipped
  EXPECT_EQ(rgb(pixel(ours, 28, 8)), texel(0, 0));
  EXPECT_EQ(rgb(pixel(ours, 28, 23)), texel(0, 3));
  // third: a full square despite GL_POINT_SMOOTH (its corners too), tinted by unit 5
  const std::vector<int> t00 = texel(0, 0), corner = rgb(pixel(ours, 52, 8));
  EXPECT_EQ(corner, (std::vector<int>{int(t00[0] * 200 / 255.0 + 0.5), int(t00[1] * 120 / 255.0 + 0.5), t00[2]}));
  EXPECT_NE(rgb(pixel(ours, 67, 23)), (std::vector<int>{0, 0, 0}));
  // fourth: 7 x 7 untextured, x 81..87
  EXPECT_EQ(rgb(pixel(ours, 81, 13)), (std::vector<int>{255, 255, 255}));
  EXPECT_EQ(rgb(pixel(ours, 87, 19)), (std::vector<int>{255, 255, 255}));
  EXPECT_EQ(rgb(pixel(ours, 80, 16)), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours, 88, 16)), (std::vector<int>{0, 0, 0}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, sprite_scene);
  EXPECT_EQ(ours.rgba, theirs.rgba);
}

// A fragment shader writing gl_PointCoord (GLSL 1.20) on 16-pixel sprites,
// both origins.
void point_coord_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  const char* src = "#version 120\nvoid main() { gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0); }";  // GLSL 1.20's
  const GLuint prog = link_fragment_program(gl, src);
  gl.glUseProgram(prog);
  gl.glEnable(GL_POINT_SPRITE);
  gl.glPointSize(16);
  gl.glBegin(GL_POINTS);
  gl.glVertex2f(12, 16);
  gl.glEnd();
  gl.glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
  gl.glBegin(GL_POINTS);
  gl.glVertex2f(36, 16);
  gl.glEnd();
  gl.glUseProgram(0);
  gl.glDeleteProgram(prog);
}

TEST(PointSprite, FragmentShaderPointCoordMatchesMesa) {
  Image ours = render(soft_backend(), kW, kH, point_coord_scene);
  // upper left origin: the top left pixel of the first sprite (4, 23) has
  // s = t = 1/32; lower left: its bottom left pixel (28, 8) has
  EXPECT_EQ(rgb(pixel(ours, 4, 23)), (std::vector<int>{8, 8, 0}));
  EXPECT_EQ(rgb(pixel(ours, 19, 8)), (std::vector<int>{247, 247, 0}));
  EXPECT_EQ(rgb(pixel(ours, 28, 8)), (std::vector<int>{8, 8, 0}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, point_coord_scene);
  const CompareResult r = compare_color(ours, theirs);
  EXPECT_EQ(r.raw_mismatches, 0);
}

struct Answers {
  std::vector<GLint> ints;
  bool advertised = false;
  GLenum error = GL_NO_ERROR;
};

// Defaults, per-unit GL_COORD_REPLACE, and what each attribute group restores.
Answers sprite_state(Backend& b) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  Answers a;
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return a;
  const GLApi& gl = b.gl;
  const char* ext = reinterpret_cast<const char*>(gl.glGetString(GL_EXTENSIONS));
  a.advertised = ext && std::strstr(ext, "GL_ARB_point_sprite") != nullptr;
  auto geti = [&](GLenum q) {
    GLint v = -1;
    gl.glGetIntegerv(q, &v);
    a.ints.push_back(v);
  };
  auto replace = [&]() {
    GLint v = -1;
    gl.glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v);
    a.ints.push_back(v);
  };
  geti(GL_POINT_SPRITE);
  geti(GL_POINT_SPRITE_COORD_ORIGIN);
  replace();
  gl.glActiveTexture(GL_TEXTURE6);
  gl.glTexEnvf(GL_POINT_SPRITE, GL_COORD_REPLACE, 1.0f);
  replace();
  gl.glActiveTexture(GL_TEXTURE5);
  replace();
  gl.glActiveTexture(GL_TEXTURE6);
  gl.glPushAttrib(GL_TEXTURE_BIT);  // COORD_REPLACE is no texture state
  gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
  gl.glPopAttrib();
  replace();
  gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
  gl.glPushAttrib(GL_POINT_BIT);
  gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_FALSE);
  gl.glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
  gl.glEnable(GL_POINT_SPRITE);
  geti(GL_POINT_SPRITE_COORD_ORIGIN);
  gl.glPopAttrib();
  replace();
  geti(GL_POINT_SPRITE_COORD_ORIGIN);
  a.ints.push_back(gl.glIsEnabled(GL_POINT_SPRITE));
  gl.glEnable(GL_POINT_SPRITE);
  gl.glPushAttrib(GL_ENABLE_BIT);
  gl.glDisable(GL_POINT_SPRITE);
  gl.glPopAttrib();
  a.ints.push_back(gl.glIsEnabled(GL_POINT_SPRITE));
  gl.glPushAttrib(GL_TEXTURE_BIT);
  gl.glDisable(GL_POINT_SPRITE);
  gl.glPopAttrib();
  a.ints.push_back(gl.glIsEnabled(GL_POINT_SPRITE));
  GLfloat f = 0;
  gl.glPointParameterf(GL_POINT_SPRITE_COORD_ORIGIN, GLfloat(GL_LOWER_LEFT));
  gl.glGetFloatv(GL_POINT_SPRITE_COORD_ORIGIN, &f);
  a.ints.push_back(GLint(f));
  a.error = gl.glGetError();
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return a;
}

TEST(PointSprite, StateQueriesAndAttributeGroupsMatchMesa) {
  Answers ours = sprite_state(soft_backend());
  EXPECT_TRUE(ours.advertised);
  const std::vector<GLint> expect = {GL_FALSE, GL_UPPER_LEFT, GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE,     GL_LOWER_LEFT,
                                     GL_TRUE,  GL_UPPER_LEFT, GL_FALSE, GL_TRUE, GL_FALSE, GL_LOWER_LEFT};
  EXPECT_EQ(ours.ints, expect);
  EXPECT_EQ(ours.error, GLenum(GL_NO_ERROR));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Answers theirs = sprite_state(*mesa);
  EXPECT_TRUE(theirs.advertised);
  EXPECT_EQ(ours.ints, theirs.ints);
  EXPECT_EQ(ours.error, theirs.error);
}

// GL_COORD_REPLACE takes GL_TRUE/GL_FALSE only (GL_INVALID_VALUE), on the
// GL_POINT_SPRITE target only, which has no other pname (GL_INVALID_ENUM);
// the origin is GL_LOWER_LEFT or GL_UPPER_LEFT (GL_INVALID_VALUE).
TEST(PointSprite, Errors) {
  std::string why;
  for (Backend* b : {&soft_backend(), mesa_backend(&why)}) {
    if (!b) continue;
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    OSMesaContext ctx = b->create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b->make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    const GLApi& gl = b->gl;
    gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, 2);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_VALUE)) << b->name;
    gl.glTexEnvi(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, GL_ADD);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_COORD_REPLACE, GL_TRUE);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    GLint v = -1;
    gl.glGetTexEnviv(GL_POINT_SPRITE, GL_TEXTURE_ENV_MODE, &v);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_COORD_REPLACE, &v);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_TEXTURE0);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_VALUE)) << b->name;
    gl.glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &v);
    EXPECT_EQ(v, GL_UPPER_LEFT) << b->name;
    gl.glGetTexEnviv(GL_POINT_SPRITE, GL_COORD_REPLACE, &v);
    EXPECT_EQ(v, GL_FALSE) << b->name;
    gl.glBegin(GL_POINTS);
    gl.glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE);
    gl.glEnd();
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_OPERATION)) << b->name;
    b->make_current(nullptr, nullptr, 0, 0, 0);
    b->destroy(ctx);
  }
}

}  // namespace
