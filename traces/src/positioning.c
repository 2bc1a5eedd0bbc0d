/*
 * positioning.c - scene-positioning: placing objects with the modelview
 * matrix stack.
 *
 * glTranslatef(0,0,-15) moves the whole scene in front of the eye; each
 * object then gets its own translate/rotate between glPushMatrix and
 * glPopMatrix so that its transforms do not leak into the next one (see
 * common/stack_scene.c for the exact transforms and colours). The projection
 * is gluPerspective(30, aspect, 1, 100). The picture is the same every frame.
 */
#include "common/scene.h"
#include "common/stack_scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <stdlib.h>

static void init(void) {
  if (!stack_scene_init()) exit(1);
}

static void draw(int frame) {
  (void)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(30.0, scene_aspect(), 1.0, 100.0);
  stack_scene_draw();
}

int main(int argc, char** argv) {
  static const Scene scene = {"positioning", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
