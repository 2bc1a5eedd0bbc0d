/*
 * readpixels.c - prog-readpixels: a GLUT program that reads its own
 * framebuffer back every frame, for `replay --verify` tests.
 *
 * 128x96 window. Each frame draws a lit, turning cube over a smooth-shaded
 * background quad, then, before glutSwapBuffers, reads the back buffer:
 *     glReadPixels(0, 0, 128, 96, GL_RGBA, GL_UNSIGNED_BYTE, ...)
 *     glReadPixels(0, 0, 128, 96, GL_DEPTH_COMPONENT, GL_FLOAT, ...)
 * and a 16x8 RGB sub-rectangle at (10, 20) with GL_PACK_ALIGNMENT 1
 * (rows that are not a multiple of 4 bytes). It prints one line per frame
 * with an FNV-1a hash of each read, so two runs (or a run and a replay)
 * can be compared:
 *     frame 0 rgba 1234abcd depth 5678ef01 sub 9abc0123
 *
 *     prog-readpixels [--frames N]
 */
#include "prog_args.h"

#include <GL/freeglut.h>
#include <GL/glu.h>
#include <stdint.h>

#define WIDTH 128
#define HEIGHT 96

static int frames = 3;
static int frame;

static uint32_t fnv1a(const void* data, size_t size) {
  const unsigned char* p = data;
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < size; i++) h = (h ^ p[i]) * 16777619u;
  return h;
}

static void display(void) {
  static GLubyte rgba[WIDTH * HEIGHT * 4];
  static GLfloat depth[WIDTH * HEIGHT];
  static GLubyte sub[16 * 8 * 3];

  glViewport(0, 0, WIDTH, HEIGHT);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* Background: a smooth-shaded quad at the far plane, unlit. */
  glDisable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(0.1f, 0.1f, 0.3f);
  glVertex3f(-1.0f, -1.0f, 0.99f);
  glVertex3f(1.0f, -1.0f, 0.99f);
  glColor3f(0.4f, 0.2f, 0.1f);
  glVertex3f(1.0f, 1.0f, 0.99f);
  glVertex3f(-1.0f, 1.0f, 0.99f);
  glEnd();

  /* The cube. */
  glEnable(GL_LIGHTING);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, (double)WIDTH / HEIGHT, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -4.0f);
  glRotatef(15.0f * (float)frame, 1.0f, 1.0f, 0.0f);
  glColor3f(0.9f, 0.6f, 0.2f);
  glutSolidCube(1.2);

  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glReadPixels(0, 0, WIDTH, HEIGHT, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(10, 20, 16, 8, GL_RGB, GL_UNSIGNED_BYTE, sub);
  printf("frame %d rgba %08x depth %08x sub %08x\n", frame, (unsigned)fnv1a(rgba, sizeof rgba),
         (unsigned)fnv1a(depth, sizeof depth), (unsigned)fnv1a(sub, sizeof sub));

  glutSwapBuffers();
  if (++frame >= frames) glutLeaveMainLoop();
}

static void idle(void) {
  if (frame < frames) glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(WIDTH, HEIGHT);
  glutCreateWindow("prog-readpixels");

  static const GLfloat light[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return frame == frames ? 0 : 1;
}
