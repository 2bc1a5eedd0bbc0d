// Eight texture units through the OSMesa API (Mesa's GL_MAX_TEXTURE_UNITS):
// a scene that textures with every unit, 4..7 included, by immediate
// glMultiTexCoord, by texture coordinate arrays, through texture matrices,
// texgen and the GL_COMBINE crossbar, compared with Mesa's; the limits, the
// per-unit state and the error cases beyond the last unit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

constexpr int kW = 32, kH = 32;
constexpr int kUnits = 8;

// Unit u's texture: 2x1, NEAREST, texel 0 and texel 1 of different colours,
// so the coordinate each unit ends up with shows in the colour.
void unit_texture(const GLApi& gl, int u, GLuint name) {
  gl.glActiveTexture(GL_TEXTURE0 + u);
  gl.glBindTexture(GL_TEXTURE_2D, name);
  // texel 0: close to white (MODULATE keeps most); texel 1: a unit-specific tint
  const GLubyte texels[8] = {255, 255, 255, 255, GLubyte(255 - 20 * u), GLubyte(200 + 7 * u), GLubyte(230 - 9 * u),
                             255};
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

// Four quads, each textured by all eight units:
// - left bottom: glMultiTexCoord per unit, s = 0.75 (texel 1) on odd units;
// - right bottom: the same from texture coordinate arrays of every unit;
// - left top: s = 0.25 everywhere, unit 5's texture matrix moves it to 0.75,
//   unit 6 generates s from x (OBJECT_LINEAR), unit 7 adds a 1x1 texture
//   (GL_ADD);
// - right top, clipped by the right edge: unit 0 COMBINE REPLACE of
//   GL_TEXTURE7 (the crossbar), the other units off but 4 and 7 (MODULATE).
void units_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  GLuint names[kUnits];
  gl.glGenTextures(kUnits, names);
  for (int u = 0; u < kUnits; ++u) unit_texture(gl, u, names[u]);
  gl.glColor4f(1, 1, 1, 1);

  gl.glBegin(GL_QUADS);
  const float quad0[4][2] = {{1, 1}, {15, 1}, {15, 15}, {1, 15}};
  for (const auto& p : quad0) {
    for (int u = 0; u < kUnits; ++u) gl.glMultiTexCoord2f(GL_TEXTURE0 + u, u % 2 ? 0.75f : 0.25f, 0.5f);
    gl.glVertex2f(p[0], p[1]);
  }
  gl.glEnd();

  const float pos[8] = {17, 1, 31, 1, 31, 15, 17, 15};
  float tc[kUnits][8];
  for (int u = 0; u < kUnits; ++u)
    for (int i = 0; i < 4; ++i) {
      tc[u][2 * i] = u % 3 == 0 ? 0.75f : 0.25f;
      tc[u][2 * i + 1] = 0.5f;
    }
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glVertexPointer(2, GL_FLOAT, 0, pos);
  for (int u = 0; u < kUnits; ++u) {
    gl.glClientActiveTexture(GL_TEXTURE0 + u);
    gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glTexCoordPointer(2, GL_FLOAT, 0, tc[u]);
  }
  gl.glDrawArrays(GL_QUADS, 0, 4);
  for (int u = 0; u < kUnits; ++u) {
    gl.glClientActiveTexture(GL_TEXTURE0 + u);
    gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  gl.glClientActiveTexture(GL_TEXTURE0);
  gl.glDisableClientState(GL_VERTEX_ARRAY);

  gl.glActiveTexture(GL_TEXTURE5);
  gl.glMatrixMode(GL_TEXTURE);
  gl.glTranslatef(0.5f, 0, 0);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glActiveTexture(GL_TEXTURE6);
  const GLfloat plane[4] = {1.0f / 16, 0, 0, 0};  // s = x / 16: texel 0 left of x = 8, texel 1 right
  gl.glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  gl.glEnable(GL_TEXTURE_GEN_S);
  gl.glActiveTexture(GL_TEXTURE7);
  GLuint add_name = 0;
  gl.glGenTextures(1, &add_name);
  gl.glBindTexture(GL_TEXTURE_2D, add_name);
  const GLubyte add_texel[4] = {16, 32, 48, 255};
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, add_texel);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gl.glColor4f(0.5f, 0.25f, 0.125f, 1);
  gl.glBegin(GL_QUADS);
  const float quad2[4][2] = {{1, 17}, {15, 17}, {15, 31}, {1, 31}};
  for (const auto& p : quad2) {
    for (int u = 0; u < kUnits; ++u) gl.glMultiTexCoord2f(GL_TEXTURE0 + u, 0.25f, 0.5f);
    gl.glVertex2f(p[0], p[1]);
  }
  gl.glEnd();

  gl.glBindTexture(GL_TEXTURE_2D, names[7]);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gl.glDeleteTextures(1, &add_name);
  for (int u = 1; u < kUnits; ++u) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    if (u != 4 && u != 7) gl.glDisable(GL_TEXTURE_2D);
  }
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE7);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
  gl.glColor4f(1, 1, 1, 1);
  gl.glBegin(GL_QUADS);
  const float quad3[4][2] = {{17, 17}, {40, 17}, {40, 31}, {17, 31}};  // clipped at x = 32
  for (const auto& p : quad3) {
    for (int u = 0; u < kUnits; ++u) gl.glMultiTexCoord2f(GL_TEXTURE0 + u, 0.75f, 0.5f);
    gl.glVertex2f(p[0], p[1]);
  }
  gl.glEnd();
  gl.glDeleteTextures(kUnits, names);
}

// What MODULATE of a white fragment by units whose texel is 1 (tint) or 0
// (white) gives, in 8 bits.
int modulated(int channel, unsigned tinted_units) {
  double c = 1.0;
  for (int u = 0; u < kUnits; ++u) {
    if (!(tinted_units & (1u << u))) continue;
    const int tint[3] = {255 - 20 * u, 200 + 7 * u, 230 - 9 * u};
    c *= tint[channel] / 255.0;
  }
  return int(c * 255 + 0.5);
}

TEST(TextureUnits, EightUnitsTextureTogetherAndMatchMesa) {
  Image ours = render(soft_backend(), kW, kH, units_scene);
  // bottom left: odd units tinted; bottom right: units 0, 3, 6 tinted
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pixel(ours, 8, 8)[c], modulated(c, 0xAA), 1) << "channel " << c;
    EXPECT_NEAR(pixel(ours, 24, 8)[c], modulated(c, 0x49), 1) << "channel " << c;
  }
  // top right: unit 7's texel 1 (through unit 0's crossbar), modulated by units 4 and 7
  for (int c = 0; c < 3; ++c) {
    const double t7 = modulated(c, 0x80) / 255.0;
    EXPECT_NEAR(pixel(ours, 24, 24)[c], int(t7 * modulated(c, 0x90) + 0.5), 1) << "channel " << c;
  }
  // top left: the colour modulated by unit 5 (its matrix), by unit 6 right
  // of x = 8 (texgen), plus unit 7's texel
  const double colour[3] = {0.5, 0.25, 0.125}, add[3] = {16, 32, 48};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pixel(ours, 4, 24)[c], int(colour[c] * modulated(c, 0x20) + add[c] + 0.5), 1) << "channel " << c;
    EXPECT_NEAR(pixel(ours, 12, 24)[c], int(colour[c] * modulated(c, 0x60) + add[c] + 0.5), 1) << "channel " << c;
  }
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, units_scene);
  const CompareResult r = compare_color(ours, theirs);
  EXPECT_EQ(r.mismatches, 0) << "raw mismatches " << r.raw_mismatches;
}

// The limits and every unit's own state, as Mesa answers them.
struct UnitAnswers {
  std::vector<GLint> ints;
  std::vector<GLfloat> floats;
  GLenum error = GL_NO_ERROR;
};

UnitAnswers unit_state(Backend& b) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  UnitAnswers a;
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return a;
  const GLApi& gl = b.gl;
  for (GLenum q : {GL_MAX_TEXTURE_UNITS, GL_MAX_TEXTURE_COORDS}) {
    GLint v = -1;
    gl.glGetIntegerv(q, &v);
    a.ints.push_back(v);
  }
  for (int u = 0; u < kUnits; ++u) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    gl.glClientActiveTexture(GL_TEXTURE0 + u);
    gl.glMultiTexCoord4f(GL_TEXTURE0 + u, float(u), 0.5f, 0.25f, 2.0f);
    if (u % 2) gl.glEnable(GL_TEXTURE_2D);
    if (u % 3 == 0) gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u >= 4 ? GL_ADD : GL_DECAL);
    gl.glMatrixMode(GL_TEXTURE);
    gl.glTranslatef(float(u), 0, 0);
    gl.glPushMatrix();
    gl.glMatrixMode(GL_MODELVIEW);
  }
  for (int u = 0; u < kUnits; ++u) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    gl.glClientActiveTexture(GL_TEXTURE0 + u);
    GLint v = -1;
    gl.glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    a.ints.push_back(v);
    gl.glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v);
    a.ints.push_back(v);
    a.ints.push_back(gl.glIsEnabled(GL_TEXTURE_2D));
    a.ints.push_back(gl.glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    a.ints.push_back(v);
    gl.glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &v);
    a.ints.push_back(v);
    GLfloat f[16];
    gl.glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    a.floats.insert(a.floats.end(), f, f + 4);
    gl.glGetFloatv(GL_TEXTURE_MATRIX, f);
    a.floats.push_back(f[12]);
  }
  a.error = gl.glGetError();
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return a;
}

TEST(TextureUnits, LimitsAndPerUnitStateMatchMesa) {
  UnitAnswers ours = unit_state(soft_backend());
  ASSERT_EQ(ours.ints.size(), size_t(2 + 6 * kUnits));
  EXPECT_EQ(ours.ints[0], 8);
  EXPECT_EQ(ours.ints[1], 8);
  for (int u = 0; u < kUnits; ++u) {
    EXPECT_EQ(ours.ints[2 + 6 * u], GL_TEXTURE0 + u);
    EXPECT_EQ(ours.ints[2 + 6 * u + 4], u >= 4 ? GL_ADD : GL_DECAL);
    EXPECT_EQ(ours.floats[5 * u], float(u));
    EXPECT_EQ(ours.floats[5 * u + 4], float(u));
  }
  EXPECT_EQ(ours.error, GLenum(GL_NO_ERROR));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  UnitAnswers theirs = unit_state(*mesa);
  EXPECT_EQ(ours.ints, theirs.ints);
  EXPECT_EQ(ours.floats, theirs.floats);
  EXPECT_EQ(ours.error, theirs.error);
}

// What piglit's texunits reads per unit: glRasterPos's coordinates of
// every unit (through each unit's texture matrix), glPushAttrib/PopAttrib
// of GL_TEXTURE_BIT (environment, binding, texgen) and GL_ENABLE_BIT on the
// last units, and the texture matrix stack of each unit.
std::vector<GLfloat> raster_and_push_state(Backend& b) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<GLfloat> out;
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return out;
  const GLApi& gl = b.gl;
  for (int u = 0; u < kUnits; ++u) {
    gl.glMultiTexCoord4f(GL_TEXTURE0 + u, 0.1f * float(u), 1.0f, 0.5f, 1.0f);
    gl.glActiveTexture(GL_TEXTURE0 + u);
    gl.glMatrixMode(GL_TEXTURE);
    gl.glLoadIdentity();
    gl.glScalef(2.0f, 1.0f, 1.0f);
    gl.glMatrixMode(GL_MODELVIEW);
  }
  gl.glRasterPos2f(0, 0);
  GLuint names[2];
  gl.glGenTextures(2, names);
  for (int u = 0; u < kUnits; ++u) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    GLfloat c[4];
    gl.glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, c);
    out.insert(out.end(), c, c + 4);
  }
  gl.glActiveTexture(GL_TEXTURE6);
  gl.glBindTexture(GL_TEXTURE_2D, names[0]);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  gl.glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  gl.glEnable(GL_TEXTURE_GEN_T);
  gl.glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  gl.glActiveTexture(GL_TEXTURE7);
  gl.glBindTexture(GL_TEXTURE_2D, names[1]);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glActiveTexture(GL_TEXTURE6);
  gl.glBindTexture(GL_TEXTURE_2D, names[1]);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  gl.glDisable(GL_TEXTURE_GEN_T);
  gl.glPopAttrib();
  for (int u : {6, 7}) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    GLint v = -1;
    gl.glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    out.push_back(GLfloat(v == GLint(names[0]) ? 1 : v == GLint(names[1]) ? 2 : v));
    gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
    out.push_back(GLfloat(v));
    gl.glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &v);
    out.push_back(GLfloat(v));
    out.push_back(gl.glIsEnabled(GL_TEXTURE_GEN_T));
    out.push_back(gl.glIsEnabled(GL_TEXTURE_2D));
    gl.glMatrixMode(GL_TEXTURE);
    gl.glPushMatrix();
    gl.glPushMatrix();
    gl.glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &v);
    out.push_back(GLfloat(v));
    gl.glPopMatrix();
    gl.glPopMatrix();
    gl.glMatrixMode(GL_MODELVIEW);
  }
  out.push_back(GLfloat(gl.glGetError()));
  gl.glDeleteTextures(2, names);
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return out;
}

TEST(TextureUnits, RasterPositionAndAttributeStackOfEveryUnitMatchMesa) {
  const std::vector<GLfloat> ours = raster_and_push_state(soft_backend());
  ASSERT_EQ(ours.size(), size_t(4 * kUnits + 13));
  for (int u = 0; u < kUnits; ++u) EXPECT_FLOAT_EQ(ours[4 * u], 0.2f * float(u)) << "unit " << u;
  const std::vector<GLfloat> units67(ours.begin() + 4 * kUnits, ours.end());
  const std::vector<GLfloat> expect = {1, GL_BLEND, GL_SPHERE_MAP, 1, 0, 3, 0, GL_MODULATE, GL_EYE_LINEAR, 0,
                                       0, 3,        GL_NO_ERROR};
  EXPECT_EQ(units67, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  EXPECT_EQ(ours, raster_and_push_state(*mesa));
}

// Past the last unit: glActiveTexture beyond max(GL_MAX_TEXTURE_COORDS,
// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS) (192 on both), glClientActiveTexture beyond GL_MAX_TEXTURE_COORDS
// and a GL_COMBINE source beyond GL_MAX_TEXTURE_UNITS are GL_INVALID_ENUM,
// and leave the state as it was.
TEST(TextureUnits, UnitsPastTheLastAreInvalidEnums) {
  std::string why;
  for (Backend* b : {&soft_backend(), mesa_backend(&why)}) {
    if (!b) continue;
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    OSMesaContext ctx = b->create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b->make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    const GLApi& gl = b->gl;
    GLint coords = 0, combined = 0, units = 0;
    gl.glGetIntegerv(GL_MAX_TEXTURE_COORDS, &coords);
    gl.glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &combined);
    gl.glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
    gl.glActiveTexture(GL_TEXTURE7);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << b->name;
    gl.glActiveTexture(GL_TEXTURE0 + std::max(coords, combined));
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glActiveTexture(GL_TEXTURE0 - 1);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    GLint v = 0;
    gl.glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
    EXPECT_EQ(v, GL_TEXTURE7) << b->name;
    gl.glClientActiveTexture(GL_TEXTURE7);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << b->name;
    gl.glClientActiveTexture(GL_TEXTURE0 + coords);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v);
    EXPECT_EQ(v, GL_TEXTURE7) << b->name;
    gl.glActiveTexture(GL_TEXTURE0);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0 + units - 1);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR)) << b->name;
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE0 + units);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM)) << b->name;
    gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE0_RGB, &v);
    EXPECT_EQ(v, GL_TEXTURE0 + units - 1) << b->name;
    gl.glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, &v);
    EXPECT_EQ(v, GL_PREVIOUS) << b->name;
    b->make_current(nullptr, nullptr, 0, 0, 0);
    b->destroy(ctx);
  }
}

// The image units beyond the eight fixed-function ones (what piglit's
// texunits walks): glActiveTexture selects them, textures bind and keep their
// parameters there, and a GLSL sampler reads them; the state of a texture
// coordinate set or a fixed-function unit (matrix, texgen, environment,
// enables, current and raster coordinates) is GL_INVALID_OPERATION there
// (GL 2.1 2.11.2, 3.8.13, 6.1.2). Every answer and error as Mesa's.
std::vector<GLfloat> image_unit_answers(Backend& b, Image* img) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<GLfloat> out;
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return out;
  const GLApi& gl = b.gl;
  GLint combined = 0;
  gl.glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &combined);
  out.push_back(GLfloat(combined));
  std::vector<GLuint> names(size_t(std::max(combined, 0)));
  gl.glGenTextures(combined, names.data());
  // a texture on every unit, each with its own border colour
  for (int u = 0; u < combined; ++u) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    gl.glBindTexture(GL_TEXTURE_2D, names[size_t(u)]);
    const GLfloat border[4] = {float(u) / 256, 0.5f, 0.25f, 1};
    gl.glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  }
  out.push_back(GLfloat(gl.glGetError()));
  for (int u : {0, 7, 8, 100, combined - 1}) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    GLint v = -1;
    gl.glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    out.push_back(v == GLint(names[size_t(u)]) ? 1.0f : 0.0f);
    GLfloat border[4] = {};
    gl.glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    out.push_back(border[0] * 256);
  }
  out.push_back(GLfloat(gl.glGetError()));
  // the coordinate set's and the fixed-function unit's state on unit 8
  gl.glActiveTexture(GL_TEXTURE8);
  GLfloat f[16];
  GLint iv[4];
  auto error_of = [&](auto&& call) {
    call();
    out.push_back(GLfloat(gl.glGetError()));
  };
  error_of([&] { gl.glGetFloatv(GL_TEXTURE_MATRIX, f); });
  error_of([&] { gl.glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, f); });
  error_of([&] { gl.glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f); });
  error_of([&] { gl.glGetIntegerv(GL_TEXTURE_STACK_DEPTH, iv); });
  error_of([&] { gl.glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); });
  error_of([&] { gl.glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv); });
  gl.glMatrixMode(GL_TEXTURE);
  error_of([&] { gl.glLoadIdentity(); });
  error_of([&] { gl.glPushMatrix(); });
  gl.glMatrixMode(GL_MODELVIEW);
  // a GLSL sampler on unit 100 reads unit 100's texture (red), not unit 0's (green)
  const GLubyte red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255};
  for (int u : {0, 100}) {
    gl.glActiveTexture(GL_TEXTURE0 + u);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, u ? red : green);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  }
  gl.glActiveTexture(GL_TEXTURE0);
  const char* fs_src =
      "uniform sampler2D tex;\n"
      "void main() { gl_FragColor = texture2D(tex, vec2(0.5)); }\n";
  GLuint prog = link_fragment_program(gl, fs_src);
  gl.glUseProgram(prog);
  gl.glUniform1i(gl.glGetUniformLocation(prog, "tex"), 100);
  out.push_back(GLfloat(gl.glGetError()));
  gl.glViewport(0, 0, kW, kH);
  gl.glRectf(-1, -1, 1, 1);
  gl.glUseProgram(0);
  gl.glDeleteProgram(prog);
  gl.glDeleteTextures(combined, names.data());
  out.push_back(GLfloat(gl.glGetError()));
  gl.glFinish();
  img->w = kW;
  img->h = kH;
  img->rgba = buf;
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return out;
}

TEST(TextureUnits, ImageUnitsBeyondTheFixedOnesMatchMesa) {
  Image ours_img;
  const std::vector<GLfloat> ours = image_unit_answers(soft_backend(), &ours_img);
  ASSERT_EQ(ours.size(), size_t(23));
  EXPECT_EQ(ours[0], 192);
  EXPECT_EQ(ours[1], GL_NO_ERROR);
  const std::vector<GLfloat> units = {ours.begin() + 2, ours.begin() + 12};
  EXPECT_EQ(units, (std::vector<GLfloat>{1, 0, 1, 7, 1, 8, 1, 100, 1, 191}));
  EXPECT_EQ(ours[12], GL_NO_ERROR);
  for (size_t k = 13; k < 21; ++k) EXPECT_EQ(ours[k], GL_INVALID_OPERATION) << "answer " << k;
  EXPECT_EQ(ours[21], GL_NO_ERROR);
  EXPECT_EQ(ours[22], GL_NO_ERROR);
  const uint8_t* p = &ours_img.rgba[(size_t(kH / 2) * kW + kW / 2) * 4];
  EXPECT_EQ(int(p[0]), 255);
  EXPECT_EQ(int(p[1]), 0);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs_img;
  std::vector<GLfloat> theirs = image_unit_answers(*mesa, &theirs_img);
  // Mesa 22.3 lets matrix commands work on a texture matrix of unit 8 (its
  // arrays have 32); the spec's GL_INVALID_OPERATION is kept (2.11.2)
  ASSERT_EQ(theirs.size(), ours.size());
  theirs[19] = theirs[20] = GL_INVALID_OPERATION;
  EXPECT_EQ(ours, theirs);
  EXPECT_EQ(compare_color(ours_img, theirs_img).mismatches, 0);
}

}  // namespace
