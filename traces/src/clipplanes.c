/*
 * clipplanes.c - scene-clipplanes: user clip planes (glClipPlane).
 *
 * A plane (a,b,c,d) keeps the points where a x + b y + c z + d >= 0 in eye
 * space; glClipPlane transforms the equation by the inverse of the
 * modelview matrix current at the call, so a plane given inside an object's
 * transforms moves with the object.
 *   left:  a teapot cut by GL_CLIP_PLANE0, a plane that turns about the
 *          view axis with the frame number; the faint wireframe teapot
 *          drawn without the plane shows what was cut away. Two-sided
 *          lighting lights the inside seen through the cut.
 *   right: a sphere clipped by six planes at once (GL_CLIP_PLANE0..5,
 *          x, y, z = +-0.7): a cube carved out of it, turning.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void half(int index) {
  int w = scene_width() / 2;
  glViewport(index * w, 0, w, scene_height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)scene_height(), 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
}

static void init(void) {
  static const GLfloat light[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

static void draw(int frame) {
  float angle = 12.0f * (float)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* Left: one turning plane through the teapot. */
  half(0);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  static const GLdouble cut[4] = {1.0, 0.3, 0.0, 0.0};
  glClipPlane(GL_CLIP_PLANE0, cut); /* fixed to the turning frame */
  glPopMatrix();
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_LIGHTING);
  glColor3f(0.9f, 0.6f, 0.2f);
  glutSolidTeapot(1.0);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_LIGHTING);
  glColor3f(0.35f, 0.35f, 0.45f);
  glutWireTeapot(1.0);

  /* Right: six planes carve a cube out of a sphere. */
  half(1);
  glRotatef(angle, 1.0f, 1.0f, 0.0f);
  for (int i = 0; i < 6; i++) {
    GLdouble plane[4] = {0.0, 0.0, 0.0, 0.7};
    plane[i / 2] = (i % 2) ? -1.0 : 1.0; /* keeps -0.7 <= x, y, z <= 0.7 */
    glClipPlane(GL_CLIP_PLANE0 + i, plane);
    glEnable(GL_CLIP_PLANE0 + i);
  }
  glEnable(GL_LIGHTING);
  glColor3f(0.3f, 0.7f, 0.9f);
  glutSolidSphere(1.0, 40, 20);
  glDisable(GL_LIGHTING);
  for (int i = 0; i < 6; i++) glDisable(GL_CLIP_PLANE0 + i);
}

int main(int argc, char** argv) {
  static const Scene scene = {"clipplanes", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
