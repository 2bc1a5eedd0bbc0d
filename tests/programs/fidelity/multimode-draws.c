/*
 * multimode-draws.c - IBM_multimode_draw_arrays, which Mesa offers and
 * piglit's dlist-multidrawarrays uses: glMultiModeDrawArraysIBM and
 * glMultiModeDrawElementsIBM draw several ranges of client arrays, each with
 * its own mode read `modestride` bytes after the previous one; drawn
 * directly and from a display list. The capture must record the modes,
 * ranges, indices and arrays; the replay must give back every readback.
 */
#include "fidelity.h"

static PFNGLMULTIMODEDRAWARRAYSIBMPROC multimode_arrays;
static PFNGLMULTIMODEDRAWELEMENTSIBMPROC multimode_elements;

static GLubyte pixels[64 * 64 * 4];

static void read_back(void) {
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glClear(GL_COLOR_BUFFER_BIT);
}

static void draw(void) {
  static const GLfloat pos[] = {4, 4, 28, 4, 16, 28, 36, 4, 60, 4, 60, 28, 36, 28, 8, 40, 56, 40, 8, 60, 56, 60};
  static const GLubyte col[] = {255, 0,   0,   0,   255, 0,  0, 0,  255, 255, 255, 0,   255, 0,  255, 0, 255,
                                255, 255, 255, 255, 128, 64, 0, 64, 128, 255, 200, 200, 200, 90, 90,  90};
  /* modes 8 bytes apart (a GLenum and padding), as a struct array would hold them */
  static const GLenum modes[] = {GL_TRIANGLES, 0, GL_QUADS, 0, GL_LINE_STRIP, 0};
  static const GLint first[] = {0, 3, 7};
  static const GLsizei count[] = {3, 4, 4};
  static const GLubyte tri[] = {0, 1, 2}, quad[] = {3, 4, 5, 6}, strip[] = {7, 8, 9, 10};
  const GLvoid* indices[] = {tri, quad, strip};
  GLuint list;
  multimode_arrays = (PFNGLMULTIMODEDRAWARRAYSIBMPROC)(void (*)(void))glutGetProcAddress("glMultiModeDrawArraysIBM");
  multimode_elements =
      (PFNGLMULTIMODEDRAWELEMENTSIBMPROC)(void (*)(void))glutGetProcAddress("glMultiModeDrawElementsIBM");
  if (!multimode_arrays || !multimode_elements) {
    fprintf(stderr, "multimode-draws: GL_IBM_multimode_draw_arrays missing\n");
    exit(1);
  }
  fidelity_pixel_projection(64, 64, 0, 0, 0);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, col);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  multimode_arrays(modes, first, count, 3, 2 * sizeof(GLenum));
  read_back();
  multimode_elements(modes, count, GL_UNSIGNED_BYTE, indices, 3, 2 * sizeof(GLenum));
  read_back();
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  multimode_arrays(modes, first, count, 3, 2 * sizeof(GLenum));
  glEndList();
  glCallList(list);
  read_back();
  glDeleteLists(list, 1);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
