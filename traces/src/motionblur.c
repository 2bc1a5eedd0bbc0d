/*
 * motionblur.c - scene-motionblur: motion blur with the accumulation buffer.
 *
 * The window is opened with GLUT_ACCUM. Each frame is the average of
 * SUBFRAMES renderings of the scene at evenly spaced moments within the
 * frame's time step: the first is copied into the accumulation buffer with
 * glAccum(GL_LOAD, 1/n), the others added with glAccum(GL_ACCUM, 1/n), and
 * glAccum(GL_RETURN, 1) writes the average back to the colour buffer.
 * Moving things smear along their path, still ones stay sharp.
 * The scene: a fast spinning propeller, a ball bouncing left to right, and a
 * still cube for comparison. Time is frame + k/SUBFRAMES, never the clock.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

#define SUBFRAMES 8

static void scene_at(float t) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -8.0f);

  /* The propeller: two blades turning 40 degrees per frame. */
  glPushMatrix();
  glTranslatef(-1.5f, 1.0f, 0.0f);
  glRotatef(40.0f * t, 0.0f, 0.0f, 1.0f);
  glColor3f(0.9f, 0.3f, 0.2f);
  glPushMatrix();
  glScalef(2.4f, 0.3f, 0.1f);
  glutSolidCube(1.0);
  glPopMatrix();
  glPopMatrix();

  /* The ball: sweeps left and right, bouncing. */
  float x = 2.5f * sinf(0.5f * t);
  float y = -1.2f + fabsf(1.2f * sinf(1.3f * t));
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glColor3f(0.2f, 0.6f, 1.0f);
  glutSolidSphere(0.5, 24, 12);
  glPopMatrix();

  /* The still cube. */
  glPushMatrix();
  glTranslatef(1.8f, 1.2f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glColor3f(0.3f, 0.9f, 0.3f);
  glutSolidCube(0.9);
  glPopMatrix();
}

static void init(void) {
  static const GLfloat light[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

static void draw(int frame) {
  glViewport(0, 0, scene_width(), scene_height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, scene_aspect(), 1.0, 20.0);
  for (int k = 0; k < SUBFRAMES; k++) {
    scene_at((float)frame + (float)k / SUBFRAMES);
    glAccum(k == 0 ? GL_LOAD : GL_ACCUM, 1.0f / SUBFRAMES);
  }
  glAccum(GL_RETURN, 1.0f);
}

int main(int argc, char** argv) {
  static const Scene scene = {"motionblur", GLUT_ACCUM, init, draw};
  return scene_main(argc, argv, &scene);
}
