/*
 * map-buffer-range.c - prog-fidelity-map-buffer-range: buffer data written
 * through glMapBufferRange (ARB_map_buffer_range), drawn and read back.
 *
 * - a pixel buffer: a 16x16 texture written into the second half of the
 *   buffer through a range mapping with GL_MAP_INVALIDATE_RANGE_BIT (the
 *   recorded bytes go at the range's offset, not at 0), then glTexImage2D
 *   from that offset;
 * - a vertex buffer mapped with GL_MAP_FLUSH_EXPLICIT_BIT,
 *   GL_MAP_INVALIDATE_BUFFER_BIT and GL_MAP_UNSYNCHRONIZED_BIT: two
 *   triangles written and flushed one by one (the capture records each
 *   flush), and a tail written but never flushed, so undefined, never drawn.
 *
 * The replay must draw the same textured triangles, and glGetBufferSubData
 * (compared by --verify) must read the same bytes back.
 */
#include "fidelity.h"

#define TEX 16

static void draw(void) {
  static GLubyte pixels[64 * 64 * 4];
  static GLubyte readback[TEX * TEX * 4];
  GLuint bufs[2], tex;
  glGenBuffers(2, bufs);

  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, bufs[0]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, 2 * TEX * TEX * 4, NULL, GL_STREAM_DRAW);
  GLubyte* t = glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, TEX * TEX * 4, TEX * TEX * 4,
                                GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
  for (int i = 0; i < TEX * TEX; i++) {
    t[4 * i + 0] = (GLubyte)(i * 7);
    t[4 * i + 1] = (GLubyte)(255 - i);
    t[4 * i + 2] = (GLubyte)((i % TEX) * 16);
    t[4 * i + 3] = 255;
  }
  glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, (const void*)(TEX * TEX * 4));
  glGetBufferSubData(GL_PIXEL_UNPACK_BUFFER, TEX * TEX * 4, TEX * TEX * 4, readback);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);

  /* x, y, s, t per vertex; 6 vertices drawn, 2 more never flushed */
  enum { FLOATS = 8 * 4, TRIANGLE = 3 * 4 * sizeof(GLfloat) };
  glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
  glBufferData(GL_ARRAY_BUFFER, FLOATS * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
  GLfloat* v = glMapBufferRange(
      GL_ARRAY_BUFFER, 0, FLOATS * sizeof(GLfloat),
      GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
  static const GLfloat quad[6][4] = {
      {-0.9f, -0.9f, 0, 0}, {0.8f, -0.7f, 1, 0}, {0.7f, 0.9f, 1, 1},
      {-0.9f, -0.9f, 0, 0}, {0.7f, 0.9f, 1, 1},  {-0.8f, 0.6f, 0, 1},
  };
  for (int i = 0; i < 3; i++)
    for (int c = 0; c < 4; c++) v[4 * i + c] = quad[i][c];
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, TRIANGLE);
  for (int i = 3; i < 6; i++)
    for (int c = 0; c < 4; c++) v[4 * i + c] = quad[i][c];
  for (int i = 24; i < FLOATS; i++) v[i] = 1234.5f; /* never flushed */
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, TRIANGLE, TRIANGLE);
  glUnmapBuffer(GL_ARRAY_BUFFER);

  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glVertexPointer(2, GL_FLOAT, 4 * sizeof(GLfloat), (const void*)0);
  glTexCoordPointer(2, GL_FLOAT, 4 * sizeof(GLfloat), (const void*)(2 * sizeof(GLfloat)));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 2 * TRIANGLE, readback);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  printf("error 0x%x\n", glGetError());
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGB | GLUT_DOUBLE, 64, 64, draw); }
