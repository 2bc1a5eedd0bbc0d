/*
 * color-material-tracking.c - prog-fidelity-color-material-tracking: while
 * GL_COLOR_MATERIAL is enabled, the material properties it names track the
 * current colour (GL 2.1 2.14.3), so a glMaterial of a tracked property,
 * called directly or from a display list, is overridden; one of an
 * untracked property takes effect. A lit triangle is drawn after each and
 * read back, and the material queried.
 */
#include "fidelity.h"

static void lit_triangle(void) {
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
}

static void draw(void) {
  static const float black[4] = {0, 0, 0, 0}, white[4] = {1, 1, 1, 1}, red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1},
                     blue[4] = {0, 0, 1, 1};
  float rgb[3], m[4];
  GLuint list;
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
  glLightfv(GL_LIGHT0, GL_SPECULAR, black);
  glLightfv(GL_LIGHT0, GL_AMBIENT, white);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT);
  glEnable(GL_COLOR_MATERIAL);
  glColor4fv(green);
  /* tracked: overridden, the triangle stays green */
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, red);
  glClear(GL_COLOR_BUFFER_BIT);
  lit_triangle();
  glReadPixels(16, 16, 1, 1, GL_RGB, GL_FLOAT, rgb);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
  printf("direct: %g %g %g, ambient %g %g %g\n", rgb[0], rgb[1], rgb[2], m[0], m[1], m[2]);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, blue);
  glEndList();
  glCallList(list);
  glClear(GL_COLOR_BUFFER_BIT);
  lit_triangle();
  glReadPixels(16, 16, 1, 1, GL_RGB, GL_FLOAT, rgb);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
  printf("list: %g %g %g, ambient %g %g %g\n", rgb[0], rgb[1], rgb[2], m[0], m[1], m[2]);
  /* AMBIENT_AND_DIFFUSE while only ambient is tracked: the diffuse part takes effect */
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
  glClear(GL_COLOR_BUFFER_BIT);
  lit_triangle();
  glReadPixels(16, 16, 1, 1, GL_RGB, GL_FLOAT, rgb);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
  printf("both: %g %g %g, diffuse %g %g %g\n", rgb[0], rgb[1], rgb[2], m[0], m[1], m[2]);
  /* disabled: glMaterial takes effect again */
  glDisable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, blue);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, m);
  printf("disabled: ambient %g %g %g, error 0x%x\n", m[0], m[1], m[2], glGetError());
  glDeleteLists(list, 1);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
