// Selection hit records, feedback tokens and evaluators (maps, grids,
// GL_AUTO_NORMAL, GL_EVAL_BIT) against the spec's formulas. Calls go
// straight to softgl_core.
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "soft_context.h"

namespace {

TEST_F(SoftGLTest, SelectionHitRecordsAsTheSpecScales) {
  GLuint sel[32];
  glSelectBuffer(32, sel);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  glInitNames();
  glPushName(5);
  glBegin(GL_TRIANGLES);     // ortho: window z = (1 - z) / 2
  glVertex3f(1, 1, 0.5f);    // 0.25
  glVertex3f(10, 1, 0.0f);   // 0.5
  glVertex3f(1, 10, -0.5f);  // 0.75
  glEnd();
  glLoadName(6);  // writes record 1
  glBegin(GL_POINTS);
  glVertex3f(100, 100, 0);  // clipped: no hit
  glEnd();
  glPushName(9);
  glBegin(GL_LINES);
  glVertex3f(2, 2, 1.0f);   // 0
  glVertex3f(3, 3, -1.0f);  // 1
  glEnd();
  GLint hits = glRenderMode(GL_RENDER);
  ASSERT_EQ(hits, 2);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_EQ(sel[1], GLuint(std::llround(0.25 * 4294967295.0)));
  EXPECT_EQ(sel[2], GLuint(std::llround(0.75 * 4294967295.0)));
  EXPECT_EQ(sel[3], 5u);
  EXPECT_EQ(sel[4], 2u);
  EXPECT_EQ(sel[5], 0u);
  EXPECT_EQ(sel[6], 0xFFFFFFFFu);
  EXPECT_EQ(sel[7], 6u);
  EXPECT_EQ(sel[8], 9u);
  // overflow: a 2-word buffer cannot take a record
  GLuint small[2];
  glSelectBuffer(2, small);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRectf(1, 1, 5, 5);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  // name stack errors
  glRenderMode(GL_SELECT);
  glInitNames();
  glLoadName(1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glPopName();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  glRenderMode(GL_RENDER);
}

TEST_F(SoftGLTest, FeedbackTokens) {
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(7.0f);
  glColor4f(1, 0.5f, 0.25f, 1);
  glBegin(GL_TRIANGLES);
  glVertex3f(1, 2, 0);
  glVertex3f(5, 2, 0);
  glVertex3f(1, 6, 0);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(3, 4);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, 2 + 2 + 3 * 7 + 1 + 7);
  EXPECT_EQ(fb[0], float(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[1], 7.0f);
  EXPECT_EQ(fb[2], float(GL_POLYGON_TOKEN));
  EXPECT_EQ(fb[3], 3.0f);
  EXPECT_FLOAT_EQ(fb[4], 1.0f);
  EXPECT_FLOAT_EQ(fb[5], 2.0f);
  EXPECT_FLOAT_EQ(fb[6], 0.5f);
  EXPECT_FLOAT_EQ(fb[7], 1.0f);
  EXPECT_FLOAT_EQ(fb[8], 0.5f);
  EXPECT_FLOAT_EQ(fb[9], 0.25f);
  EXPECT_EQ(fb[25], float(GL_POINT_TOKEN));
  EXPECT_FLOAT_EQ(fb[26], 3.0f);
  EXPECT_FLOAT_EQ(fb[27], 4.0f);
  // GL_2D overflow
  GLfloat tiny[3];
  glFeedbackBuffer(3, GL_2D, tiny);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(1, 1);
  glVertex2f(2, 2);
  glEnd();
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
}

TEST_F(SoftGLTest, EvaluatorMatchesBezier) {
  const GLfloat ctrl[4][3] = {{0, 0, 0}, {10, 30, 0}, {40, 30, 0}, {50, 0, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &ctrl[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  GLfloat fb[256];
  glFeedbackBuffer(256, GL_2D, fb);
  glRenderMode(GL_FEEDBACK);
  glMapGrid1f(10, 0, 1);
  glEvalMesh1(GL_POINT, 0, 10);
  GLint n = glRenderMode(GL_RENDER);
  ASSERT_EQ(n, 11 * 3);
  for (int i = 0; i <= 10; ++i) {
    double t = i / 10.0, s = 1 - t;
    double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
    double x = 0, y = 0;
    for (int k = 0; k < 4; ++k) {
      x += b[k] * ctrl[k][0];
      y += b[k] * ctrl[k][1];
    }
    EXPECT_NEAR(fb[i * 3 + 1], x, 1e-3) << i;
    EXPECT_NEAR(fb[i * 3 + 2], y, 1e-3) << i;
  }
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 4);
  // evaluated colours do not change the current colour
  const GLfloat col[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &col[0][0]);
  glEnable(GL_MAP1_COLOR_4);
  glColor4f(0, 1, 0, 1);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  GLfloat cur[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_EQ(cur[1], 1.0f);
}

TEST_F(SoftGLTest, Map2AutoNormalOfAPlane) {
  // the plane z = 0 parametrised by u along x and v along y: normal +z
  const GLfloat pts[2][2][3] = {{{0, 0, 0}, {0, 10, 0}}, {{10, 0, 0}, {10, 10, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &pts[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);  // du x dv has length 100
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);  // light along +z: lit only if the normal is +z
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 8);
  EXPECT_FLOAT_EQ(fb[1], 5.0f);
  EXPECT_FLOAT_EQ(fb[2], 5.0f);
  // ambient 0.2*0.2 + diffuse 0.8*1 = 0.84
  EXPECT_NEAR(fb[4], 0.84f, 1e-5);
}

TEST_F(SoftGLTest, PushPopEvalBit) {
  glMapGrid1f(5, 0, 2);
  glEnable(GL_MAP1_VERTEX_3);
  glPushAttrib(GL_EVAL_BIT);
  glMapGrid1f(9, 1, 3);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glPopAttrib();
  GLint n = 0;
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &n);
  EXPECT_EQ(n, 5);
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
}

}  // namespace
