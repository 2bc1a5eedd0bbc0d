/*
 * storm.c - prog-storm: a call-heavy immediate-mode benchmark for capture.
 *
 * Each frame is one glBegin/glEnd holding --calls-per-frame K calls
 * (default 200000): vertices of three calls each, glColor3f + glNormal3f +
 * glVertex3f, so K/3 vertices; the remaining calls (K not a multiple of 3,
 * or of 9 for triangles) are extra glColor3f/glNormal3f calls before glEnd,
 * so a frame holds exactly K calls between glBegin and glEnd. The
 * values come from a fixed linear congruential generator, so they vary but
 * every run is identical. GL_POINTS by default, GL_TRIANGLES with
 * --triangles. 64x64 GLUT window, --frames 30 by default.
 *
 * On exit it prints one line: frames, calls per frame and wall time, which
 * bench/ uses to compute the per-call cost of capture.
 *
 *     prog-storm [--frames N] [--calls-per-frame K] [--triangles]
 */
#define _POSIX_C_SOURCE 200809L /* strtok_r, clock_gettime, pthread barriers */
#include "prog_args.h"

#include <GL/freeglut.h>
#include <stdint.h>
#include <time.h>

static int frames = 30;
static int calls_per_frame = 200000;
static GLenum primitive = GL_POINTS;
static int frame;
static uint32_t lcg_state = 12345u;
static struct timespec start;
static long long total_calls;

/* Numerical Recipes LCG; returns a float in [0,1). */
static float next_random(void) {
  lcg_state = lcg_state * 1664525u + 1013904223u;
  return (float)(lcg_state >> 8) * (1.0f / 16777216.0f);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  int vertices = calls_per_frame / 3;
  if (primitive == GL_TRIANGLES) vertices -= vertices % 3;
  glBegin(primitive);
  for (int i = 0; i < vertices; i++) {
    glColor3f(next_random(), next_random(), next_random());
    glNormal3f(next_random() * 2.0f - 1.0f, next_random() * 2.0f - 1.0f, 1.0f);
    glVertex3f(next_random() * 2.0f - 1.0f, next_random() * 2.0f - 1.0f, next_random() * 2.0f - 1.0f);
  }
  /* Make the count exact: colour and normal calls after the last vertex are legal. */
  for (int i = 3 * vertices; i < calls_per_frame; i++) {
    if (i % 2 == 0) glColor3f(next_random(), next_random(), next_random());
    else glNormal3f(next_random(), next_random(), 1.0f);
  }
  glEnd();
  total_calls += calls_per_frame;
  glutSwapBuffers();
  if (++frame >= frames) glutLeaveMainLoop();
}

static void idle(void) {
  if (frame < frames) glutPostRedisplay();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1) ||
        prog_int_option(argc, argv, &i, "--calls-per-frame", &calls_per_frame, 3))
      continue;
    if (strcmp(argv[i], "--triangles") == 0) {
      primitive = GL_TRIANGLES;
      continue;
    }
    return prog_usage(argv[0], "[--frames N] [--calls-per-frame K] [--triangles]");
  }
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(64, 64);
  glutCreateWindow("prog-storm");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  clock_gettime(CLOCK_MONOTONIC, &start);
  glutMainLoop();
  struct timespec end;
  clock_gettime(CLOCK_MONOTONIC, &end);
  double seconds = (double)(end.tv_sec - start.tv_sec) + 1e-9 * (double)(end.tv_nsec - start.tv_nsec);
  printf("prog-storm: frames=%d calls_per_frame=%lld calls=%lld seconds=%.6f\n", frame, frame ? total_calls / frame : 0,
         total_calls, seconds);
  return frame == frames ? 0 : 1;
}
