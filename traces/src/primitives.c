/*
 * primitives.c - scene-primitives: the ten GL primitive types, winding,
 * polygon modes and face culling.
 *
 * The window is split into a 4x4 grid of cells with glOrtho(0,4,0,4):
 *   row 1: GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP
 *   row 2: GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS
 *   row 3: GL_QUAD_STRIP, GL_POLYGON, a counter-clockwise and a clockwise
 *          triangle with glPolygonMode(GL_FRONT, GL_FILL) and
 *          glPolygonMode(GL_BACK, GL_LINE), glPolygonMode(..., GL_POINT)
 *   row 4: glCullFace(GL_BACK), glCullFace(GL_FRONT), glFrontFace(GL_CW)
 *          with culling, and GL_FRONT_AND_BACK culling (only points and
 *          lines survive it).
 * Every vertex has its own colour (smooth shading). Each cell's contents
 * turn a little every frame.
 */
#include "common/scene.h"

#include <GL/glut.h>

static void vertex(float x, float y, float r, float g, float b) {
  glColor3f(r, g, b);
  glVertex2f(x, y);
}

/* A ring of n vertices with radius rad around the cell centre (0,0), coloured around the hue wheel. */
static void ring(int n, float rad) {
  static const float colours[8][3] = {
      {1, 0, 0}, {1, 0.5f, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {0.5f, 0, 1}, {1, 0, 1},
  };
  static const float unit[8][2] = {
      /* cos/sin of k*45 degrees, so no libm rounding varies */
      {1, 0},  {0.70710678f, 0.70710678f},   {0, 1},  {-0.70710678f, 0.70710678f},
      {-1, 0}, {-0.70710678f, -0.70710678f}, {0, -1}, {0.70710678f, -0.70710678f},
  };
  for (int i = 0; i < n; i++)
    vertex(rad * unit[i * 8 / n][0], rad * unit[i * 8 / n][1], colours[i % 8][0], colours[i % 8][1], colours[i % 8][2]);
}

static void ccw_triangle(float dx) {
  glBegin(GL_TRIANGLES);
  vertex(dx - 0.2f, -0.3f, 1, 0, 0);
  vertex(dx + 0.2f, -0.3f, 0, 1, 0);
  vertex(dx, 0.3f, 0, 0, 1);
  glEnd();
}

static void cw_triangle(float dx) {
  glBegin(GL_TRIANGLES);
  vertex(dx - 0.2f, -0.3f, 1, 0, 0);
  vertex(dx, 0.3f, 0, 0, 1);
  vertex(dx + 0.2f, -0.3f, 0, 1, 0);
  glEnd();
}

static void draw_cell(int index) {
  switch (index) {
    case 0:
      glPointSize(5.0f);
      glBegin(GL_POINTS);
      ring(8, 0.35f);
      glEnd();
      glPointSize(1.0f);
      break;
    case 1:
      glBegin(GL_LINES);
      ring(8, 0.4f);
      glEnd();
      break;
    case 2:
      glBegin(GL_LINE_STRIP);
      ring(8, 0.4f);
      glEnd();
      break;
    case 3:
      glBegin(GL_LINE_LOOP);
      ring(8, 0.4f);
      glEnd();
      break;
    case 4:
      glBegin(GL_TRIANGLES);
      vertex(-0.4f, -0.35f, 1, 0, 0);
      vertex(0.0f, -0.35f, 0, 1, 0);
      vertex(-0.2f, 0.05f, 0, 0, 1);
      vertex(0.0f, -0.05f, 1, 1, 0);
      vertex(0.4f, -0.05f, 0, 1, 1);
      vertex(0.2f, 0.35f, 1, 0, 1);
      glEnd();
      break;
    case 5:
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = 0; i < 8; i++)
        vertex(-0.4f + 0.8f * (float)(i / 2) / 3.0f, (i & 1) ? 0.25f : -0.25f, (float)(i % 3 == 0), (float)(i % 3 == 1),
               (float)(i % 3 == 2));
      glEnd();
      break;
    case 6:
      glBegin(GL_TRIANGLE_FAN);
      vertex(0.0f, 0.0f, 1, 1, 1);
      ring(8, 0.4f);
      vertex(0.4f, 0.0f, 1, 0, 0); /* close the fan */
      glEnd();
      break;
    case 7:
      glBegin(GL_QUADS);
      vertex(-0.4f, -0.4f, 1, 0, 0);
      vertex(-0.05f, -0.4f, 0, 1, 0);
      vertex(-0.05f, -0.05f, 0, 0, 1);
      vertex(-0.4f, -0.05f, 1, 1, 0);
      vertex(0.05f, 0.05f, 0, 1, 1);
      vertex(0.4f, 0.05f, 1, 0, 1);
      vertex(0.4f, 0.4f, 1, 1, 1);
      vertex(0.05f, 0.4f, 0.5f, 0.5f, 0.5f);
      glEnd();
      break;
    case 8:
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i < 8; i++)
        vertex(-0.4f + 0.8f * (float)(i / 2) / 3.0f, (i & 1) ? 0.3f : -0.3f, (float)(i % 2), (float)(i / 2 % 2),
               (float)(i / 4));
      glEnd();
      break;
    case 9:
      glBegin(GL_POLYGON);
      ring(8, 0.4f);
      glEnd();
      break;
    case 10: /* front faces filled, back faces outlined */
      glPolygonMode(GL_FRONT, GL_FILL);
      glPolygonMode(GL_BACK, GL_LINE);
      ccw_triangle(-0.2f);
      cw_triangle(0.2f);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      break;
    case 11: /* polygons as their vertices only */
      glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
      glPointSize(4.0f);
      glBegin(GL_QUADS);
      ring(4, 0.35f);
      glEnd();
      glPointSize(1.0f);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glBegin(GL_TRIANGLES);
      ring(3, 0.2f);
      glEnd();
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      break;
    case 12: /* cull back faces: only the counter-clockwise triangle stays */
    case 13: /* cull front faces: only the clockwise one stays */
    case 14: /* front faces are clockwise now: culling back removes the CCW one */
    case 15: /* cull both: triangles vanish, lines and points do not */
      glEnable(GL_CULL_FACE);
      glCullFace(index == 12 || index == 14 ? GL_BACK : index == 13 ? GL_FRONT : GL_FRONT_AND_BACK);
      glFrontFace(index == 14 ? GL_CW : GL_CCW);
      ccw_triangle(-0.2f);
      cw_triangle(0.2f);
      if (index == 15) {
        glBegin(GL_LINE_LOOP);
        ring(4, 0.42f);
        glEnd();
      }
      glFrontFace(GL_CCW);
      glDisable(GL_CULL_FACE);
      break;
  }
}

static void init(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glShadeModel(GL_SMOOTH);
}

static void draw(int frame) {
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  for (int i = 0; i < 16; i++) {
    glLoadIdentity();
    glTranslatef(0.5f + (float)(i % 4), 3.5f - (float)(i / 4), 0.0f);
    glRotatef(5.0f * (float)frame, 0.0f, 0.0f, 1.0f);
    draw_cell(i);
  }
}

int main(int argc, char** argv) {
  static const Scene scene = {"primitives", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
