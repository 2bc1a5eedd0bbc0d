/*
 * projection.c - scene-projection: one scene, two projections side by side.
 *
 * The positioning scene (common/stack_scene.c) is drawn twice per frame:
 * in the left half of the window under glOrtho, where distance does not
 * change size (the far teapot is as big as the near cone), and in the right
 * half under gluPerspective, where it does. Each half has its own
 * glViewport and its own projection matrix with the half's aspect ratio.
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
  int half = scene_width() / 2, height = scene_height();
  double aspect = (double)half / (double)height;

  glViewport(0, 0, scene_width(), height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glViewport(0, 0, half, height); /* left: orthographic */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-6.0 * aspect, 6.0 * aspect, -6.0, 6.0, 1.0, 100.0);
  stack_scene_draw();

  glViewport(half, 0, scene_width() - half, height); /* right: perspective */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, aspect, 1.0, 100.0);
  stack_scene_draw();
}

int main(int argc, char** argv) {
  static const Scene scene = {"projection", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
