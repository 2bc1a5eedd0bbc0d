/*
 * array-element.c - glArrayElement between glBegin and glEnd, as GL 1.1-era
 * engines draw from client arrays: each call reads one element of every
 * enabled array (vertex, colour, texture coordinates). The capture records
 * the element each call reads; the replay must draw the same, although a
 * gl*Pointer call between glBegin and glEnd is an error in Mesa. Then a
 * textured, coloured quad from glInterleavedArrays (GL_T2F_C4UB_V3F) and one
 * with texture coordinates of unit 1 and a normal under lighting. Each
 * picture is read back; the replay must give them back exactly.
 */
#include "fidelity.h"

static void draw(void) {
  static const GLfloat pos[] = {4, 4, 60, 4, 60, 60, 4, 60, 20, 20, 44, 20, 32, 44};
  static const GLubyte col[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0, 255, 0, 255, 0, 255, 255, 128, 128, 128};
  static const GLuint quad[] = {0, 1, 2, 3};
  static GLubyte pixels[64 * 64 * 4];
  int i;
  fidelity_pixel_projection(64, 64, 0, 0, 0);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, col);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) glArrayElement((GLint)quad[i]);
  glEnd();
  glBegin(GL_TRIANGLES);
  for (i = 4; i < 7; ++i) glArrayElement(i);
  glEnd();
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

  {
    /* a 2x2 texture, GL_MODULATE with the interleaved colours */
    static const GLubyte texels[] = {255, 255, 255, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    struct {
      GLfloat s, t;
      GLubyte rgba[4];
      GLfloat x, y, z;
    } inter[4] = {{0, 0, {255, 255, 255, 255}, 8, 8, 0},
                  {1, 0, {255, 255, 0, 255}, 56, 8, 0},
                  {1, 1, {0, 255, 255, 255}, 56, 56, 0},
                  {0, 1, {255, 0, 255, 255}, 8, 56, 0}};
    static const GLshort st1[] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const GLfloat normals[] = {0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f, -0.6f, 0, 0.8f};
    static const GLint ipos[] = {8, 8, 56, 8, 56, 56, 8, 56};
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
    glInterleavedArrays(GL_T2F_C4UB_V3F, sizeof inter[0], inter);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; ++i) glArrayElement(i);
    glEnd();
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    /* unit 1's coordinates (shorts), a normal per vertex, integer vertices */
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClear(GL_COLOR_BUFFER_BIT);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_SHORT, 0, st1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glNormalPointer(GL_FLOAT, 0, normals);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(2, GL_INT, 0, ipos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; ++i) glArrayElement(i);
    glEnd();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glDeleteTextures(1, &tex);
  }
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
