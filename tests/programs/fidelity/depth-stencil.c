/*
 * depth-stencil.c - prog-fidelity-depth-stencil: packed depth-stencil
 * pixel transfers (EXT_packed_depth_stencil): glReadPixels of
 * GL_DEPTH_STENCIL as GL_UNSIGNED_INT_24_8 and GL_FLOAT_32_UNSIGNED_INT_24_8_REV
 * after drawing with the depth and stencil tests, glDrawPixels of
 * GL_DEPTH_STENCIL data, glCopyPixels of GL_DEPTH_STENCIL; and float colour
 * readbacks (GL_RGB and GL_RGBA as GL_FLOAT) after a clear and after a
 * clear under a colour mask.
 */
#include "fidelity.h"

static GLuint packed[32 * 32 * 2];

static void read_depth_stencil(void) {
  glReadPixels(0, 0, 32, 32, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, packed);
  glReadPixels(8, 8, 16, 16, GL_DEPTH_STENCIL, GL_FLOAT_32_UNSIGNED_INT_24_8_REV, packed);
}

static void draw(void) {
  GLfloat f[4];
  glClearColor(0.2f, 0.8f, 0.4f, 1.0f);
  glClearDepth(0.75);
  glClearStencil(3);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glReadPixels(1, 1, 1, 1, GL_RGB, GL_FLOAT, f);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClearColor(0.6f, 0.1f, 0.9f, 0.3f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glReadPixels(2, 2, 1, 1, GL_RGBA, GL_FLOAT, f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 7, 0xff);
  glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex3f(-0.8f, -0.8f, -0.5f);
  glVertex3f(0.8f, -0.6f, 0.2f);
  glVertex3f(0.0f, 0.9f, 0.9f);
  glEnd();
  read_depth_stencil();
  /* write a depth-stencil rectangle back with glDrawPixels */
  glWindowPos2i(4, 20);
  glDepthFunc(GL_ALWAYS);
  glDrawPixels(8, 8, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, packed);
  read_depth_stencil();
  /* and copy one */
  glWindowPos2i(16, 2);
  glCopyPixels(0, 0, 10, 10, GL_DEPTH_STENCIL);
  read_depth_stencil();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  printf("error 0x%x\n", glGetError());
}

int main(int argc, char** argv) {
  return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL, 32, 32, draw);
}
