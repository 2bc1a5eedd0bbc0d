/*
 * reflection.c - scene-reflection: a planar mirror with the stencil buffer.
 *
 * The floor (the plane y = 0) is a mirror. Each frame:
 *   1. the floor is drawn into the stencil buffer only: colour and depth
 *      writes off (glColorMask/glDepthMask), glStencilOp(REPLACE) writes 1;
 *   2. the mirrored scene is drawn where stencil == 1: glScalef(1,-1,1)
 *      flips it below the floor, and the light positions are set again under
 *      that flip so the reflection is lit from the mirrored light; the flip
 *      also turns the winding over, so glFrontFace(GL_CW) meanwhile;
 *   3. the real scene is drawn (the light back at its real position);
 *   4. the floor itself is blended on top (alpha 0.7), tinting the mirror.
 * A teapot and a torus float above the mirror and turn with the frame number.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>

static const GLfloat light_position[4] = {2.0f, 4.0f, 3.0f, 1.0f};

static void objects(int frame) {
  glPushMatrix();
  glTranslatef(-0.9f, 1.2f, 0.0f);
  glRotatef(8.0f * (float)frame, 0.0f, 1.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.1f);
  glutSolidTeapot(0.7);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(1.1f, 1.0f, 0.3f);
  glRotatef(12.0f * (float)frame, 1.0f, 0.0f, 0.0f);
  glColor3f(0.2f, 0.5f, 0.9f);
  glutSolidTorus(0.2, 0.6, 16, 32);
  glPopMatrix();
}

static void floor_quad(void) {
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex3f(-3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, 3.0f);
  glVertex3f(3.0f, 0.0f, -3.0f);
  glVertex3f(-3.0f, 0.0f, -3.0f);
  glEnd();
}

static void init(void) {
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClearStencil(0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void draw(int frame) {
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, scene_aspect(), 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 3.0, 7.5, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);

  /* 1. The mirror's pixels into the stencil buffer only. */
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  floor_quad();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);

  /* 2. The reflection, only where the mirror is. */
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glPushMatrix();
  glScalef(1.0f, -1.0f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position); /* the mirrored light */
  glFrontFace(GL_CW);
  objects(frame);
  glFrontFace(GL_CCW);
  glPopMatrix();
  glDisable(GL_STENCIL_TEST);

  /* 3. The real scene. */
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  objects(frame);

  /* 4. The mirror surface, blended over the reflection. */
  glEnable(GL_BLEND);
  glColor4f(0.7f, 0.7f, 0.8f, 0.7f);
  floor_quad();
  glDisable(GL_BLEND);
}

int main(int argc, char** argv) {
  static const Scene scene = {"reflection", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
