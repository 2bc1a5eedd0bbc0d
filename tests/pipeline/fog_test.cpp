// Fog factors (GL 1.5 eq. 3.24-3.26), the fog stage in the fragment path,
// colour sum, and the fog state queries.
#include <gtest/gtest.h>

#include <cmath>

#include "raster/fog.h"
#include "soft_context.h"

using namespace sgl;

namespace {

TEST(Fog, Factors) {
  EXPECT_FLOAT_EQ(fog_factor(GL_LINEAR, 10, 1, 4, 22), 12.0f / 18.0f);
  EXPECT_FLOAT_EQ(fog_factor(GL_LINEAR, 2, 1, 4, 22), 1.0f);  // clamped
  EXPECT_FLOAT_EQ(fog_factor(GL_LINEAR, 30, 1, 4, 22), 0.0f);
  EXPECT_NEAR(fog_factor(GL_EXP, 5, 0.12f, 0, 1), std::exp(-0.6f), 1e-6f);
  EXPECT_NEAR(fog_factor(GL_EXP2, 5, 0.09f, 0, 1), std::exp(-0.45f * 0.45f), 1e-6f);
  EXPECT_FLOAT_EQ(fog_factor(GL_EXP, 0, 3, 0, 1), 1.0f);
}

// A full-screen quad at eye depth z under each mode: C = f C_frag + (1 - f) C_fog.
GLubyte fogged_red(GLenum mode, float z, float density, float start, float end, GLenum src = GL_FRAGMENT_DEPTH,
                   float coord = 0.0f) {
  SoftContext sc(4, 4);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 100);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_FOG);
  const GLfloat colour[4] = {0, 0, 0, 1};
  glFogfv(GL_FOG_COLOR, colour);
  glFogi(GL_FOG_MODE, GLint(mode));
  glFogf(GL_FOG_DENSITY, density);
  glFogf(GL_FOG_START, start);
  glFogf(GL_FOG_END, end);
  glFogi(GL_FOG_COORD_SRC, GLint(src));
  glColor3f(1, 0, 0);
  glFogCoordf(coord);
  glBegin(GL_QUADS);
  glVertex3f(-z, -z, -z);
  glVertex3f(z, -z, -z);
  glVertex3f(z, z, -z);
  glVertex3f(-z, z, -z);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  return sc.pixel(1, 2)[0];
}

TEST(Fog, AppliedPerFragment) {
  EXPECT_NEAR(fogged_red(GL_LINEAR, 10, 1, 4, 22), std::lround(255 * 12.0 / 18.0), 1);
  EXPECT_NEAR(fogged_red(GL_EXP, 5, 0.12f, 0, 1), std::lround(255 * std::exp(-0.6)), 1);
  EXPECT_NEAR(fogged_red(GL_EXP2, 5, 0.09f, 0, 1), std::lround(255 * std::exp(-0.2025)), 1);
  // fog coordinate source: the current fog coordinate instead of the depth
  EXPECT_NEAR(fogged_red(GL_LINEAR, 10, 1, 0, 20, GL_FOG_COORD, 15.0f), std::lround(255 * 0.25), 1);
}

TEST(Fog, StateAndErrors) {
  SoftContext sc;
  GLint v = 0;
  glGetIntegerv(GL_FOG_MODE, &v);
  EXPECT_EQ(v, GL_EXP);
  GLfloat f[4];
  glGetFloatv(GL_FOG_DENSITY, f);
  EXPECT_EQ(f[0], 1.0f);
  glGetFloatv(GL_FOG_END, f);
  EXPECT_EQ(f[0], 1.0f);
  glGetIntegerv(GL_FOG_COORD_SRC, &v);
  EXPECT_EQ(v, GL_FRAGMENT_DEPTH);
  glFogf(GL_FOG_DENSITY, -1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFogi(GL_FOG_MODE, GL_LINE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glFogf(GL_FOG_COLOR, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  const GLfloat c[4] = {0.25f, 0.5f, 2.0f, -1.0f};
  glFogfv(GL_FOG_COLOR, c);
  glGetFloatv(GL_FOG_COLOR, f);
  EXPECT_EQ(f[2], 1.0f);  // clamped
  EXPECT_EQ(f[3], 0.0f);
  glPushAttrib(GL_FOG_BIT);
  glFogf(GL_FOG_START, 7);
  glEnable(GL_FOG);
  glPopAttrib();
  glGetFloatv(GL_FOG_START, f);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_FALSE(glIsEnabled(GL_FOG));
}

TEST(ColourSum, SecondaryColourAdded) {
  SoftContext sc(4, 4);
  sc.ortho_pixels();
  glEnable(GL_COLOR_SUM);
  glColor3f(0.25f, 0.0f, 0.5f);
  glSecondaryColor3f(0.5f, 0.25f, 0.75f);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(sc.pixel(1, 1)[0], 191);
  EXPECT_EQ(sc.pixel(1, 1)[1], 64);
  EXPECT_EQ(sc.pixel(1, 1)[2], 255);  // clamped
  glDisable(GL_COLOR_SUM);
  glRectf(0, 0, 4, 4);
  glFinish();
  EXPECT_EQ(sc.pixel(1, 1)[1], 0);
}

}  // namespace
