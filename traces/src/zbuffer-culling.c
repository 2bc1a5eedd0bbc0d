/*
 * zbuffer-culling.c - scene-zbuffer-culling: hidden surfaces with the depth
 * buffer, and back-face culling on a closed mesh.
 *
 * Four viewports:
 *   top left:     two interpenetrating coloured quads and a triangle drawn
 *                 without GL_DEPTH_TEST: whatever is drawn last wins
 *   top right:    the same with GL_DEPTH_TEST (glDepthFunc(GL_LESS)): the
 *                 nearest surface wins and the quads cut each other
 *   bottom left:  a closed cube (six quads, counter-clockwise from outside)
 *                 in wireframe (glPolygonMode GL_LINE) without culling: all
 *                 twelve edges
 *   bottom right: the same cube with GL_CULL_FACE/GL_BACK: the hidden edges
 *                 are gone; over it a solid torus culled the same way
 * Everything turns with the frame number.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>

static void viewport(int column, int row) {
  int w = scene_width() / 2, h = scene_height() / 2;
  glViewport(column * w, (1 - row) * h, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
}

static void crossing_quads(float angle) {
  glRotatef(angle, 0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS); /* red quad, tilted back */
  glColor3f(0.9f, 0.1f, 0.1f);
  glVertex3f(-1.5f, -1.0f, -1.0f);
  glVertex3f(1.5f, -1.0f, 1.0f);
  glVertex3f(1.5f, 1.0f, 1.0f);
  glVertex3f(-1.5f, 1.0f, -1.0f);
  glColor3f(0.1f, 0.3f, 0.9f); /* blue quad, tilted the other way */
  glVertex3f(-1.5f, -1.0f, 1.0f);
  glVertex3f(1.5f, -1.0f, -1.0f);
  glVertex3f(1.5f, 1.0f, -1.0f);
  glVertex3f(-1.5f, 1.0f, 1.0f);
  glEnd();
  glBegin(GL_TRIANGLES); /* green triangle through both */
  glColor3f(0.1f, 0.8f, 0.2f);
  glVertex3f(0.0f, -1.4f, -1.5f);
  glVertex3f(0.0f, -1.4f, 1.5f);
  glVertex3f(0.0f, 1.4f, 0.0f);
  glEnd();
}

static void cube(void) {
  static const float v[8][3] = {
      {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1},
  };
  static const int faces[6][4] = {
      /* counter-clockwise seen from outside */
      {4, 5, 6, 7}, {1, 0, 3, 2}, {0, 4, 7, 3}, {5, 1, 2, 6}, {3, 7, 6, 2}, {0, 1, 5, 4},
  };
  static const float colours[6][3] = {
      {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1},
  };
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; f++) {
    glColor3fv(colours[f]);
    for (int k = 0; k < 4; k++) glVertex3fv(v[faces[f][k]]);
  }
  glEnd();
}

static void init(void) {
  glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
}

static void draw(int frame) {
  float angle = 20.0f + 7.0f * (float)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  viewport(0, 0);
  glDisable(GL_DEPTH_TEST);
  crossing_quads(angle);

  viewport(1, 0);
  glEnable(GL_DEPTH_TEST);
  crossing_quads(angle);

  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glLineWidth(2.0f);
  for (int column = 0; column < 2; column++) {
    viewport(column, 1);
    if (column == 1) glEnable(GL_CULL_FACE);
    glRotatef(angle, 1.0f, 1.0f, 0.0f);
    cube();
  }
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLineWidth(1.0f);

  /* A solid torus, culled: its back faces are never rasterized. */
  glColor3f(0.8f, 0.8f, 0.8f);
  glScalef(0.5f, 0.5f, 0.5f);
  glutSolidTorus(0.4, 1.0, 12, 24);
  glDisable(GL_CULL_FACE);
}

int main(int argc, char** argv) {
  static const Scene scene = {"zbuffer-culling", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
