/*
 * arrays-clipped.c - prog-fidelity-arrays-clipped: client arrays that a
 * replay must hand the backend exactly as the program did: a colour array
 * (GL_UNSIGNED_BYTE and GL_FLOAT, 3 and 4 components, tightly packed and
 * strided) under glColorMaterial, with lighting, drawn with glDrawArrays
 * from a non-zero first vertex and with glDrawElements; then flat-shaded
 * lines, line strips and line loops clipped by a user clip plane (the
 * provoking vertex's colour must survive clipping). Each step is read back.
 * (Lines clipped by the window's edges are left out: Mesa's llvmpipe draws
 * a few of their pixels differently in a GLX window and in an OSMesa
 * buffer, see replay/README.md.) Last, a glPopMatrix underflow the program
 * never checks: a program's own error, not a replay fault.
 */
#include "fidelity.h"

static GLubyte pixels[64 * 64 * 4];

static void read_back(void) { glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels); }

static void draw(void) {
  static const GLfloat quad[] = {-0.9f, -0.9f, 0, 0.9f, -0.9f, 0, 0.9f, 0.9f, 0, -0.9f, 0.9f, 0,
                                 -0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
  static const GLubyte colors_ub[] = {255, 0, 0,   255, 0, 255, 0,   128, 0,   0,   255, 255, 255, 255, 0,  64,
                                      255, 0, 255, 255, 0, 255, 255, 255, 128, 128, 128, 255, 64,  32,  16, 255};
  static const GLfloat colors_f[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 1, 0, 1, 0, 1, 1, 0.5f, 0.5f, 0.5f, 1, 1, 1};
  static const GLfloat strided[] = {/* x y z r g b a, padding */
                                    -1.2f, -0.2f, 0, 1, 0, 0, 1, 9, 1.2f,  -0.2f, 0, 0, 1, 0, 1, 9,
                                    1.2f,  0.2f,  0, 0, 0, 1, 1, 9, -1.2f, 0.2f,  0, 1, 1, 1, 1, 9};
  static const GLushort indices[] = {4, 5, 6, 4, 6, 7};
  static const GLfloat lines[] = {-0.85f, -0.8f, 0.85f, 0.8f, -0.3f, -0.85f, 0.3f, 0.85f,
                                  -0.85f, 0.5f,  0.85f, 0.4f, -0.8f, -0.82f, 0.9f, 0.83f};
  static const GLubyte line_colors[] = {255, 0,   0,   255, 0,   255, 0,   255, 0,   0,   255, 255, 255, 255, 0,   255,
                                        0,   255, 255, 255, 255, 0,   255, 255, 128, 128, 128, 255, 255, 255, 255, 255};
  const GLdouble plane[] = {1.0, 0.3, 0.0, 0.2};

  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glNormal3f(0, 0, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, quad);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors_ub);
  glDrawArrays(GL_QUADS, 0, 4);
  read_back();
  glColorPointer(3, GL_FLOAT, 0, colors_f);
  glDrawArrays(GL_QUADS, 4, 4);
  read_back();
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors_ub);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, indices);
  read_back();
  glVertexPointer(3, GL_FLOAT, 8 * sizeof(GLfloat), strided);
  glColorPointer(4, GL_FLOAT, 8 * sizeof(GLfloat), strided + 3);
  glDrawArrays(GL_QUADS, 0, 4);
  read_back();
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);

  glShadeModel(GL_FLAT);
  glVertexPointer(2, GL_FLOAT, 0, lines);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, line_colors);
  glLineWidth(3.0f);
  glDrawArrays(GL_LINES, 0, 8);
  read_back();
  glDrawArrays(GL_LINE_STRIP, 1, 7);
  read_back();
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glDrawArrays(GL_LINE_LOOP, 0, 8);
  glDisableClientState(GL_COLOR_ARRAY);
  glBegin(GL_LINES);
  glColor3f(1, 0.5f, 0);
  glVertex2f(-0.9f, -0.7f);
  glColor3f(0, 0.5f, 1);
  glVertex2f(0.8f, 0.9f);
  glEnd();
  glDisable(GL_CLIP_PLANE0);
  read_back();
  glDisableClientState(GL_VERTEX_ARRAY);
  glShadeModel(GL_SMOOTH);
  printf("error 0x%x\n", glGetError());
  /* the program's own bug, never checked with glGetError (a flight
       simulator pops its projection matrix once too often every frame):
       every GL raises GL_STACK_UNDERFLOW, so it is no replay fault */
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glPopMatrix();
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, 64, 64, draw); }
