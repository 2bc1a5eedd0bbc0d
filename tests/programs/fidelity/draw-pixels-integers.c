/*
 * draw-pixels-integers.c - glDrawPixels of depth from signed integer types
 * (GL_BYTE, GL_SHORT, GL_INT: converted by GL 2.1's table 2.9,
 * (2c + 1) / (2^b - 1), as Mesa does) and of stencil indices from GL_INT and
 * GL_UNSIGNED_INT values beyond a float's 24-bit mantissa (the stored index
 * is the value's low bits), each read back: the replay must give back every
 * readback exactly. (GL_INDEX_SHIFT/OFFSET are left alone: Mesa 22.3 does
 * not apply them to glDrawPixels' stencil indices, which GL 2.1 3.6.5 asks
 * for and soft does.)
 */
#include "fidelity.h"

#define N 32

static void draw(void) {
  static GLbyte b[N * N];
  static GLshort s[N * N];
  static GLint i[N * N];
  static GLuint u[N * N];
  static GLfloat depth[N * N];
  static GLuint stencil[N * N];
  unsigned seed = 12345u;
  int k;
  for (k = 0; k < N * N; ++k) {
    seed = seed * 1103515245u + 12345u;
    b[k] = (GLbyte)(seed >> 24);
    s[k] = (GLshort)(seed >> 16);
    i[k] = (GLint)seed;
    u[k] = seed * 2654435761u;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glViewport(0, 0, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glRasterPos2i(0, 0);
  glDrawPixels(N, N, GL_DEPTH_COMPONENT, GL_BYTE, b);
  glRasterPos2i(N, 0);
  glDrawPixels(N, N, GL_DEPTH_COMPONENT, GL_SHORT, s);
  glRasterPos2i(0, N);
  glDrawPixels(N, N, GL_DEPTH_COMPONENT, GL_INT, i);
  glDisable(GL_DEPTH_TEST);
  glReadPixels(0, 0, N, N, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glReadPixels(N, 0, N, N, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glReadPixels(0, N, N, N, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glRasterPos2i(0, 0);
  glDrawPixels(N, N, GL_STENCIL_INDEX, GL_INT, i);
  glRasterPos2i(N, 0);
  glDrawPixels(N, N, GL_STENCIL_INDEX, GL_UNSIGNED_INT, u);
  glRasterPos2i(0, N);
  glDrawPixels(N, N, GL_STENCIL_INDEX, GL_SHORT, s);
  glReadPixels(0, 0, N, N, GL_STENCIL_INDEX, GL_UNSIGNED_INT, stencil);
  glReadPixels(N, 0, N, N, GL_STENCIL_INDEX, GL_UNSIGNED_INT, stencil);
  glReadPixels(0, N, N, N, GL_STENCIL_INDEX, GL_UNSIGNED_INT, stencil);
}

int main(int argc, char** argv) {
  return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL, 64, 64, draw);
}
