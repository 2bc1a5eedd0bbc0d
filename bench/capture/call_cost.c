/*
 * call_cost.c - bench-capture-call-cost: the capture shim's cost on the
 * calling thread. Draws --frames N frames (default 20) of one glBegin/glEnd
 * holding --calls K calls (default 300000: glColor3f, glNormal3f, glVertex3f)
 * in a 64x64 GLUT window, and prints the calling thread's CPU time per call
 * (CLOCK_THREAD_CPUTIME_ID), so work on other threads (the shim's
 * compression, llvmpipe's rasterizer threads) and a loaded machine's waiting
 * do not count. Run it untraced and under the shim: the difference is the
 * shim's per-call cost on the calling thread.
 *
 *     bench-capture-call-cost [--frames N] [--calls K]
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double thread_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char** argv) {
  int frames = 20, calls = 300000;
  glutInit(&argc, argv);
  for (int i = 1; i + 1 < argc; i += 2) {
    if (strcmp(argv[i], "--frames") == 0) frames = atoi(argv[i + 1]);
    else if (strcmp(argv[i], "--calls") == 0) calls = atoi(argv[i + 1]);
  }
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(64, 64);
  glutCreateWindow("bench-capture-call-cost");
  double best = 1e9;
  float v = 0.0f;
  for (int f = 0; f < frames; f++) {
    glClear(GL_COLOR_BUFFER_BIT);
    double t0 = thread_seconds();
    glBegin(GL_POINTS);
    for (int i = 0; i < calls / 3; i++) {
      v += 1e-6f;
      glColor3f(v, 0.5f, 0.25f);
      glNormal3f(0.0f, v, 1.0f);
      glVertex3f(v, -v, 0.0f);
    }
    glEnd();
    double t = (thread_seconds() - t0) / (double)(calls / 3 * 3);
    if (t < best) best = t;
    glutSwapBuffers();
  }
  printf("call-cost: %.2f ns/call on the calling thread (best frame of %d, %d calls each)\n", best * 1e9, frames,
         calls / 3 * 3);
  return 0;
}
