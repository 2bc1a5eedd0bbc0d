/*
 * map-buffer.c - prog-fidelity-map-buffer: vertex data written through
 * glMapBuffer (outside any GL call, as games do), drawn and read back. The
 * capture records what the program wrote at glUnmapBuffer; the replay must
 * draw the same triangles. The buffer is mapped three times with different
 * contents, each drawn and read back.
 */
#include "fidelity.h"

static void draw(void) {
  static GLubyte pixels[64 * 64 * 4];
  GLuint vbo;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, 6 * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, (const void*)0);
  glEnableClientState(GL_VERTEX_ARRAY);
  for (int k = 0; k < 3; k++) {
    GLfloat* v = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    float s = 0.3f + 0.3f * (float)k;
    v[0] = -s;
    v[1] = -s;
    v[2] = s;
    v[3] = -s * 0.5f;
    v[4] = 0;
    v[5] = s;
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.5f * (float)k, 0.0f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  printf("error 0x%x\n", glGetError());
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, 64, 64, draw); }
