// Lighting against hand-computed Phong (GL 1.5 section 2.14.1).
#include <gtest/gtest.h>

#include <cmath>

#include "lighting.h"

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

}  // namespace
