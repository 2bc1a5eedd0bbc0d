/*
 * arrays.c - capture-test-arrays: the data the shim must size and record
 * itself, one frame: client arrays drawn with glDrawArrays (first 2),
 * glDrawElements (indices 5..9), glArrayElement and glInterleavedArrays;
 * a texture named by glGenTextures and uploaded with UNPACK_ROW_LENGTH and
 * SKIP_PIXELS set; a select-mode pass whose hits glRenderMode returns.
 */
#include <GL/freeglut.h>
#include <stdio.h>

static GLfloat verts[12 * 3];
static GLubyte colors[12 * 4];
static GLfloat inter[4 * 5]; /* GL_T2F_V3F */
static GLubyte texels[16 * 8 * 4];

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
  glutInitWindowSize(64, 48);
  glutCreateWindow("capture-test-arrays");
  for (int i = 0; i < 12; i++) {
    verts[3 * i] = (float)(i % 4) * 0.2f - 0.5f;
    verts[3 * i + 1] = (float)(i / 4) * 0.2f - 0.5f;
    colors[4 * i] = (GLubyte)(i * 20);
    colors[4 * i + 3] = 255;
  }
  for (int i = 0; i < 20; i++) inter[i] = (float)i * 0.05f;
  for (int i = 0; i < 16 * 8 * 4; i++) texels[i] = (GLubyte)i;

  glClear(GL_COLOR_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, verts);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glDrawArrays(GL_TRIANGLES, 2, 3); /* elements 2..4 */
  static const GLushort idx[] = {9, 5, 7};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx); /* elements 5..9 */
  glBegin(GL_POINTS);
  glArrayElement(11);
  glEnd();
  glDisableClientState(GL_COLOR_ARRAY);
  glInterleavedArrays(GL_T2F_V3F, 0, inter);
  glDrawArrays(GL_POINTS, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);

  GLuint tex[2];
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

  GLuint select[64];
  glSelectBuffer(64, select);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(7);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  GLint hits = glRenderMode(GL_RENDER);
  glutSwapBuffers();
  printf("capture-test-arrays: textures %u %u, %d hit(s)\n", tex[0], tex[1], hits);
  return 0;
}
