/*
 * mixed-array-sources.c - a draw whose arrays come from both client memory
 * and a buffer object, as piglit's draw-vertices and many programs do: the
 * vertex array is set while no buffer is bound (a client pointer), then a
 * buffer is bound to GL_ARRAY_BUFFER for the colour array and stays bound at
 * the draw. The replay must set the client array's pointer with no buffer
 * bound (else the pointer is read as an offset into the colour buffer). Then
 * glMultiDrawElements with its indices in an element buffer: the capture
 * records each draw's offset, the replay must pass them as offsets. Each draw
 * is read back; the replay must give back every readback exactly.
 */
#include "fidelity.h"

static GLubyte pixels[64 * 64 * 4];

static void read_back(void) {
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glClear(GL_COLOR_BUFFER_BIT);
}

static void draw(void) {
  static const GLfloat quad[] = {4, 4, 60, 4, 60, 60, 4, 60};
  static const GLubyte colors[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
  static const GLfloat two_quads[] = {0, 0, 30, 0, 30, 64, 0, 64, 34, 0, 64, 0, 64, 64, 34, 64};
  static const GLubyte indices[] = {0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7};
  GLuint buffers[2];
  fidelity_pixel_projection(64, 64, 0.2f, 0.2f, 0.2f);
  glGenBuffers(2, buffers);

  /* vertices from client memory, colours from a buffer bound at the draw */
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof colors, colors, GL_STATIC_DRAW);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_UNSIGNED_BYTE, 3, (const void*)0);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  read_back();

  /* the same with glDrawElements from client indices */
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, indices);
  glDisableClientState(GL_COLOR_ARRAY);
  read_back();

  /* glMultiDrawElements with its indices in an element buffer (offsets 0 and 6) */
  {
    static const GLsizei counts[] = {6, 6};
    const void* offsets[] = {(const void*)0, (const void*)6};
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, two_quads);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glColor3f(0.25f, 0.5f, 1.0f);
    glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_BYTE, offsets, 2);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    read_back();
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDeleteBuffers(2, buffers);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
