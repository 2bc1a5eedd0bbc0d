/*
 * shadows.c - scene-shadows: planar projected shadows.
 *
 * The objects are flattened onto the floor plane y = 0 by a 4x4 projection
 * matrix built from the plane (a,b,c,d) and the light (x,y,z,w):
 *     M = (P . L) I - L P^T
 * For a directional light w = 0 and the shadow is a parallel projection;
 * for a point light w = 1 and it is a perspective one from the light. The
 * left half of the window uses a directional light, the right half a point
 * light; both move with the frame number.
 *
 * The shadow pass: lighting off, colour (0.01, 0.01, 0.01, 0.2) blended with
 * GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA; lifted 0.01 above the floor so that
 * it does not z-fight with it; stencil: the floor wrote 1, a shadow pixel
 * is drawn only where the stencil is still 1 and then incremented, so
 * overlapping shadow polygons darken each pixel once only (and no shadow
 * falls outside the floor).
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void shadow_matrix(const GLfloat plane[4], const GLfloat light[4], GLfloat m[16]) {
  GLfloat dot = plane[0] * light[0] + plane[1] * light[1] + plane[2] * light[2] + plane[3] * light[3];
  for (int column = 0; column < 4; column++)
    for (int row = 0; row < 4; row++) m[column * 4 + row] = (row == column ? dot : 0.0f) - light[row] * plane[column];
}

/* Sets an object's colour, or the shadow colour in the shadow pass. */
static void object_colour(int shadow, float r, float g, float b) {
  if (shadow) glColor4f(0.01f, 0.01f, 0.01f, 0.2f);
  else glColor3f(r, g, b);
}

static void objects(int frame, int shadow) {
  glPushMatrix();
  glTranslatef(-0.8f, 1.0f, 0.2f);
  glRotatef(5.0f * (float)frame, 0.0f, 1.0f, 0.0f);
  object_colour(shadow, 0.9f, 0.3f, 0.2f);
  glutSolidTeapot(0.6);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.9f, 0.8f, -0.4f);
  object_colour(shadow, 0.3f, 0.8f, 0.3f);
  glutSolidSphere(0.45, 24, 12);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.3f, 1.8f, 0.8f);
  glRotatef(30.0f + 7.0f * (float)frame, 1.0f, 1.0f, 0.0f);
  object_colour(shadow, 0.3f, 0.4f, 0.9f);
  glutSolidCube(0.5);
  glPopMatrix();
}

static void floor_quad(void) {
  glNormal3f(0.0f, 1.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.7f);
  glBegin(GL_QUADS);
  glVertex3f(-2.5f, 0.0f, 2.5f);
  glVertex3f(2.5f, 0.0f, 2.5f);
  glVertex3f(2.5f, 0.0f, -2.5f);
  glVertex3f(-2.5f, 0.0f, -2.5f);
  glEnd();
}

static void half(int index, const GLfloat light[4], int frame) {
  static const GLfloat floor_plane[4] = {0.0f, 1.0f, 0.0f, 0.0f};
  int w = scene_width() / 2;
  glViewport(index * w, 0, w, scene_height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)scene_height(), 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 4.0, 7.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);

  /* The floor, marking its pixels with stencil 1. */
  glEnable(GL_LIGHTING);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  floor_quad();

  /* The shadows: once per pixel, only on the floor. */
  GLfloat m[16];
  shadow_matrix(floor_plane, light, m);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glPushMatrix();
  glTranslatef(0.0f, 0.01f, 0.0f); /* slight offset against z-fighting */
  glMultMatrixf(m);
  objects(frame, 1);
  glPopMatrix();
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);

  /* The objects themselves. */
  glEnable(GL_LIGHTING);
  objects(frame, 0);
}

static void init(void) {
  glClearColor(0.3f, 0.35f, 0.45f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void draw(int frame) {
  float a = 0.2f * (float)frame;
  GLfloat directional[4] = {1.0f + 0.5f * sinf(a), 3.0f, 1.0f + 0.5f * cosf(a), 0.0f};
  GLfloat point[4] = {1.5f * sinf(a), 3.5f, 1.5f * cosf(a), 1.0f};
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  half(0, directional, frame);
  half(1, point, frame);
}

int main(int argc, char** argv) {
  static const Scene scene = {"shadows", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
