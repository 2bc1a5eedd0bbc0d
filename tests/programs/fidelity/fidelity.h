/*
 * fidelity.h - shared by tests/programs/fidelity/: a GLUT window of the
 * given display mode and size, one call of draw() and exit(0).
 *
 *     static void draw(void) { ...GL calls, glReadPixels, glGet*... }
 *     int main(int argc, char **argv) { return fidelity_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, 64, 64, draw); }
 *
 * draw() runs once from the first display callback (inside a current
 * context), then the buffers are swapped and the program exits 0. A
 * program that needs no window system features but a context uses it too:
 * what matters is that the capture records a real X visual's config.
 */
#ifndef FIDELITY_H
#define FIDELITY_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/freeglut.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>

static void (*fidelity_draw)(void);

/* glViewport(0, 0, w, h), a projection of window pixels (glOrtho(0, w, 0, h,
 * -1, 1)), the identity modelview (left in GL_MODELVIEW mode), and the
 * colour buffer cleared to r, g, b and alpha 1. */
static inline void fidelity_pixel_projection(int w, int h, float r, float g, float b) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

/* The bound 2D texture over the whole viewport (identity matrices), texture
 * coordinates 0..1, GL_TEXTURE_2D enabled only for the quad. */
static inline void fidelity_textured_quad(void) {
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(-1, -1);
  glTexCoord2f(1, 0);
  glVertex2f(1, -1);
  glTexCoord2f(1, 1);
  glVertex2f(1, 1);
  glTexCoord2f(0, 1);
  glVertex2f(-1, 1);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

static void fidelity_display(void) {
  static int done;
  if (done) return;
  done = 1;
  fidelity_draw();
  glutSwapBuffers();
  exit(0);
}

static int fidelity_main(int argc, char** argv, unsigned mode, int w, int h, void (*draw)(void)) {
  glutInit(&argc, argv);
  glutInitDisplayMode(mode);
  glutInitWindowSize(w, h);
  glutCreateWindow("fidelity");
  fidelity_draw = draw;
  glutDisplayFunc(fidelity_display);
  glutMainLoop();
  return 0;
}

#endif
