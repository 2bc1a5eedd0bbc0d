/*
 * alpha-less.c - prog-fidelity-alpha-less: a GLUT_RGB window (an X visual
 * without alpha bits, depth or stencil) whose readbacks depend on that:
 * a clear with alpha 0 reads alpha back as 1.0 (GL_RGBA/GL_UNSIGNED_BYTE and
 * GL_FLOAT, GL_ALPHA), GL_ONE_MINUS_DST_ALPHA blending gives 0, the depth
 * and stencil tests pass as if there were no such buffers, GL_ALPHA_BITS,
 * GL_DEPTH_BITS and GL_STENCIL_BITS answer 0. A replay must provide (or
 * emulate) exactly the recorded configuration.
 */
#include "fidelity.h"

static void draw(void) {
  static GLubyte ub[64 * 64 * 4];
  GLfloat f[4 * 4];
  GLint bits[3];
  glGetIntegerv(GL_ALPHA_BITS, &bits[0]);
  glGetIntegerv(GL_DEPTH_BITS, &bits[1]);
  glGetIntegerv(GL_STENCIL_BITS, &bits[2]);
  printf("alpha %d depth %d stencil %d\n", bits[0], bits[1], bits[2]);
  glClearColor(0.2f, 0.4f, 0.6f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, ub);
  glReadPixels(4, 4, 2, 2, GL_RGBA, GL_FLOAT, f);
  glReadPixels(0, 0, 4, 4, GL_ALPHA, GL_FLOAT, f);
  /* destination alpha is 1.0: GL_ONE_MINUS_DST_ALPHA is 0 */
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
  glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
  glRectf(-1.0f, -1.0f, 0.0f, 0.0f);
  glDisable(GL_BLEND);
  /* no depth or stencil buffer: both tests pass */
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_NEVER);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xff);
  glColor4f(0.0f, 1.0f, 0.0f, 0.0f);
  glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  /* alpha written by a draw still reads 1.0; a colour mask keeps its alpha */
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, ub);
  {
    static GLubyte all[64 * 64 * 4];
    GLboolean mask[4];
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, all);
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    printf("pixel 0: %d %d %d %d, mask alpha %d\n", all[0], all[1], all[2], all[3], mask[3]);
  }
  printf("error 0x%x\n", glGetError());
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, 64, 64, draw); }
