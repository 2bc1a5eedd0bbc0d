/*
 * enable-client-arrays.c - client arrays switched on with glEnable instead of
 * glEnableClientState, as some GL 1.x programs do: Mesa (and the other
 * desktop drivers) treat glEnable(GL_VERTEX_ARRAY) as glEnableClientState,
 * so the capture must record the arrays' data for the draws that follow and
 * the replay must switch them on the same way. Two quads from client arrays
 * (vertex and colour, then vertex only with the current colour) are read
 * back; the replay must give back the readback exactly.
 */
#include "fidelity.h"

static void draw(void) {
  static const GLfloat left[] = {0, 0, 32, 0, 32, 64, 0, 64}, right[] = {32, 0, 64, 0, 64, 64, 32, 64};
  static const GLubyte colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  static GLubyte pixels[64 * 64 * 4];
  fidelity_pixel_projection(64, 64, 0, 0, 0);
  glVertexPointer(2, GL_FLOAT, 0, left);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glEnable(GL_VERTEX_ARRAY);
  glEnable(GL_COLOR_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisable(GL_COLOR_ARRAY);
  glColor3f(0.25f, 0.5f, 0.75f);
  glVertexPointer(2, GL_FLOAT, 0, right);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisable(GL_VERTEX_ARRAY);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
