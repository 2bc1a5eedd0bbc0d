// Lighting against hand-computed Phong (GL 1.5 section 2.14.1), and lit
// primitives against the same primitives unlit, coloured with light_face's
// results (flat shading lights only provoking vertices; a primitive reuses
// the last result for a repeated normal).
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cmath>
#include <vector>

#include "tnl/lighting.h"
#include "small_canvas.h"

using namespace sgl;

namespace {

TEST(Lighting, DirectionalDiffuseAndAmbient) {
  LightingState L;
  L.light[0].enabled = true;
  L.light[0].position = vec4(0, 0, 1, 0);
  Material m;  // ambient .2, diffuse .8
  float n[3] = {0, 0, 1};
  Vec4 c, s;
  light_face(L, m, vec4(0, 0, -5, 1), n, &c, &s);
  // e + a_cm*a_cs + a_cm*a_cl(0) + (n.L) d_cm d_cl = 0 + .2*.2 + 1*.8*1
  EXPECT_NEAR(c[0], 0.04f + 0.8f, 1e-6);
  EXPECT_NEAR(c[3], 1.0f, 1e-6);
  // 60 degrees: n.L = 0.5
  float n2[3] = {std::sin(3.14159265f / 3), 0, std::cos(3.14159265f / 3)};
  light_face(L, m, vec4(0, 0, -5, 1), n2, &c, &s);
  EXPECT_NEAR(c[1], 0.04f + 0.4f, 1e-5);
}

TEST(Lighting, SpecularInfiniteViewer) {
  LightingState L;
  L.light[0].enabled = true;
  L.light[0].position = vec4(0, 1, 1, 0);  // 45 degrees above
  Material m;
  m.ambient = vec4(0, 0, 0, 1);
  m.diffuse = vec4(0, 0, 0, 1);
  m.specular = vec4(1, 1, 1, 1);
  m.shininess = 10;
  L.model_ambient = vec4(0, 0, 0, 1);
  float n[3] = {0, 0, 1};
  Vec4 c, s;
  light_face(L, m, vec4(0, 0, -5, 1), n, &c, &s);
  // h = normalize(VP + (0,0,1)) ; n.h = cos(22.5 deg)
  float expect = std::pow(std::cos(22.5f * 3.14159265f / 180), 10.0f);
  EXPECT_NEAR(c[0], expect, 1e-5);
  // separate specular moves it into the secondary colour
  L.color_control = GL_SEPARATE_SPECULAR_COLOR;
  light_face(L, m, vec4(0, 0, -5, 1), n, &c, &s);
  EXPECT_NEAR(c[0], 0, 1e-6);
  EXPECT_NEAR(s[0], expect, 1e-5);
}

TEST(Lighting, PositionalAttenuation) {
  LightingState L;
  L.model_ambient = vec4(0, 0, 0, 1);
  Light& li = L.light[0];
  li.enabled = true;
  li.position = vec4(0, 0, 0, 1);
  li.attenuation[0] = 1;
  li.attenuation[1] = 0.5f;
  li.attenuation[2] = 0.25f;
  Material m;
  m.ambient = vec4(0, 0, 0, 1);
  m.diffuse = vec4(1, 1, 1, 1);
  float n[3] = {0, 0, 1};
  Vec4 c, s;
  light_face(L, m, vec4(0, 0, -2, 1), n, &c, &s);  // d = 2: 1/(1 + 1 + 1)
  EXPECT_NEAR(c[0], 1.0f / 3.0f, 1e-6);
}

TEST(Lighting, SpotCutoffAndExponent) {
  LightingState L;
  L.model_ambient = vec4(0, 0, 0, 1);
  Light& li = L.light[0];
  li.enabled = true;
  li.position = vec4(0, 0, 0, 1);
  li.spot_direction = vec4(0, 0, -1, 0);
  li.spot_cutoff = 30;
  li.spot_exponent = 2;
  Material m;
  m.ambient = vec4(0, 0, 0, 1);
  m.diffuse = vec4(1, 1, 1, 1);
  Vec4 c, s;
  // vertex straight ahead, normal facing the light: spot = 1, n.L = 1
  float n[3] = {0, 0, 1};
  light_face(L, m, vec4(0, 0, -3, 1), n, &c, &s);
  EXPECT_NEAR(c[0], 1.0f, 1e-6);
  // 20 degrees off axis (inside the cone): spot = cos(20)^2, n.L = cos(20)
  float a = 20 * 3.14159265f / 180;
  light_face(L, m, vec4(3 * std::sin(a), 0, -3 * std::cos(a), 1), n, &c, &s);
  EXPECT_NEAR(c[0], std::pow(std::cos(a), 2.0f) * std::cos(a), 1e-5);
  // 40 degrees: outside the cone
  float b = 40 * 3.14159265f / 180;
  light_face(L, m, vec4(3 * std::sin(b), 0, -3 * std::cos(b), 1), n, &c, &s);
  EXPECT_NEAR(c[0], 0.0f, 1e-6);
}

TEST(Lighting, EmissionAndClamp) {
  LightingState L;
  Material m;
  m.emission = vec4(0.9f, 0.1f, 0, 1);
  L.light[0].enabled = true;
  L.light[0].position = vec4(0, 0, 1, 0);
  L.light[0].diffuse = vec4(1, 1, 1, 1);
  float n[3] = {0, 0, 1};
  Vec4 c, s;
  light_face(L, m, vec4(0, 0, -1, 1), n, &c, &s);
  EXPECT_FLOAT_EQ(c[0], 1.0f);  // clamped
  EXPECT_NEAR(c[1], 0.1f + 0.04f + 0.8f, 1e-6);
}

TEST(Lighting, BackFacingGetsNoDiffuse) {
  LightingState L;
  L.model_ambient = vec4(0, 0, 0, 1);
  L.light[0].enabled = true;
  L.light[0].position = vec4(0, 0, 1, 0);
  Material m;
  m.specular = vec4(1, 1, 1, 1);
  float n[3] = {0, 0, -1};
  Vec4 c, s;
  light_face(L, m, vec4(0, 0, -1, 1), n, &c, &s);
  EXPECT_NEAR(c[0], 0.0f, 1e-6);
}

// ---- lit primitives: the pixels of light_face's colours --------------------

// Nine vertices: pairs share a normal (the lighting reuse), every vertex has
// its own colour (the material, through GL_COLOR_MATERIAL).
constexpr int kN = 9;
const float kXY[kN][2] = {{2, 2}, {3, 28}, {10, 4}, {11, 30}, {18, 3}, {19, 27}, {26, 5}, {29, 29}, {30, 12}};
const float kNormal[5][3] = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}, {-0.48f, 0.6f, 0.64f}, {0, 0.8f, 0.6f}};
const float kColour[kN][4] = {{1, 0, 0, 1}, {0, 1, 0, 1},       {0, 0, 1, 1},        {1, 1, 0, 0.5f},    {0, 1, 1, 1},
                              {1, 0, 1, 1}, {0.5f, 0.5f, 1, 1}, {1, 0.5f, 0.25f, 1}, {0.25f, 1, 0.5f, 1}};

void set_up_light(bool positional) {
  const float pos[4] = {1, 2, 3, positional ? 1.0f : 0.0f};
  const float spec[4] = {0.9f, 0.8f, 0.7f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_LIGHT0);
}

void lit(GLenum mode, GLenum shade, bool positional) {
  set_up_light(positional);
  glEnable(GL_LIGHTING);
  glShadeModel(shade);
  glBegin(mode);
  for (int i = 0; i < kN; ++i) {
    glNormal3fv(kNormal[i / 2]);
    glColor4fv(kColour[i]);
    glVertex2fv(kXY[i]);
  }
  glEnd();
}

void unlit(GLenum mode, GLenum shade, bool positional) {
  set_up_light(positional);
  const LightingState L = current_context()->lighting;
  glShadeModel(shade);
  glBegin(mode);
  for (int i = 0; i < kN; ++i) {
    Material m = L.material[0];
    m.ambient = m.diffuse = vec4(kColour[i][0], kColour[i][1], kColour[i][2], kColour[i][3]);
    Vec4 c, s;
    light_face(L, m, vec4(kXY[i][0], kXY[i][1], 0, 1), kNormal[i / 2], &c, &s);
    glColor4fv(c.v);
    glVertex2fv(kXY[i]);
  }
  glEnd();
}

TEST(LitPrimitives, EveryModeFlatAndSmoothMatchesLightFacePerVertex) {
  for (GLenum mode : {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                      GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON})
    for (GLenum shade : {GL_FLAT, GL_SMOOTH})
      for (bool positional : {false, true}) {
        SCOPED_TRACE(testing::Message() << "mode " << mode << (shade == GL_FLAT ? " flat" : " smooth")
                                        << (positional ? " positional" : " directional"));
        const std::vector<uint8_t> want = draw_32x32([&] { unlit(mode, shade, positional); });
        EXPECT_EQ(draw_32x32([&] { lit(mode, shade, positional); }), want);
        // a blank image would match a blank image
        size_t lit_px = 0;
        for (size_t i = 0; i < want.size(); i += 4) lit_px += want[i] | want[i + 1] | want[i + 2] ? 1 : 0;
        EXPECT_GT(lit_px, 0u);
      }
}

}  // namespace
