/*
 * mapped_buffers.c - prog-mapped-buffers: vertex and index data written
 * through mapped buffer objects (raw GLX, 128x96), for the import tests: a
 * trace of it must carry what the program left in each mapping.
 *
 * Frame f draws two triangles from a 6-vertex buffer (2 floats each, 48
 * bytes, given its first contents by glBufferData) and does one kind of
 * mapped write first, by f % 4:
 *   0: glMapBuffer(GL_WRITE_ONLY), only the first triangle rewritten (the
 *      second keeps the bytes it had);
 *   1: glMapBufferARB(GL_READ_WRITE_ARB) (through glXGetProcAddressARB), every coordinate scaled (read,
 *      modify, write), and an element buffer's 6 indices written through
 *      glMapBuffer, drawn with glDrawElements;
 *   2: glMapBufferRange of the second triangle only (offset 24, 24 bytes);
 *   3: glMapBufferRange of the whole buffer with GL_MAP_FLUSH_EXPLICIT_BIT,
 *      each triangle flushed by its own glFlushMappedBufferRange.
 * Each frame ends with glXSwapBuffers.
 *
 *     prog-mapped-buffers [--frames N]   (default 4)
 */
#define GL_GLEXT_PROTOTYPES 1
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <GL/glext.h>

static void triangle(GLfloat* v, float x, float y, float s) {
  v[0] = x - s, v[1] = y - s;
  v[2] = x + s, v[3] = y - s;
  v[4] = x, v[5] = y + s;
}

int main(int argc, char** argv) {
  int frames = 4;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");

  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-mapped-buffers: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "prog-mapped-buffers", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);
  /* GL_ARB_vertex_buffer_object's names: libOpenGL exports only the core ones */
  PFNGLMAPBUFFERARBPROC map_buffer_arb = (PFNGLMAPBUFFERARBPROC)glXGetProcAddressARB((const GLubyte*)"glMapBufferARB");
  PFNGLUNMAPBUFFERARBPROC unmap_buffer_arb =
      (PFNGLUNMAPBUFFERARBPROC)glXGetProcAddressARB((const GLubyte*)"glUnmapBufferARB");
  if (!map_buffer_arb || !unmap_buffer_arb) {
    fprintf(stderr, "prog-mapped-buffers: GL_ARB_vertex_buffer_object functions not found\n");
    return 1;
  }

  GLuint buffers[2];
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6 * sizeof(GLushort), NULL, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glVertexPointer(2, GL_FLOAT, 0, (const void*)0);
  glEnableClientState(GL_VERTEX_ARRAY);

  for (int frame = 0; frame < frames; frame++) {
    GLfloat first[12];
    triangle(first, -0.5f, 0.0f, 0.3f);
    triangle(first + 6, 0.5f, 0.0f, 0.3f);
    glBufferData(GL_ARRAY_BUFFER, sizeof first, first, GL_STREAM_DRAW);
    float shift = 0.05f * (float)frame;
    int kind = frame % 4;
    if (kind == 0) {
      GLfloat* v = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
      if (v) triangle(v, -0.5f + shift, 0.3f, 0.4f);
      glUnmapBuffer(GL_ARRAY_BUFFER);
    } else if (kind == 1) {
      GLfloat* v = map_buffer_arb(GL_ARRAY_BUFFER_ARB, GL_READ_WRITE_ARB);
      if (v)
        for (int i = 0; i < 12; i++) v[i] *= 1.0f + shift;
      unmap_buffer_arb(GL_ARRAY_BUFFER_ARB);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
      GLushort* e = glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY);
      static const GLushort order[6] = {3, 4, 5, 2, 0, 1};
      if (e)
        for (int i = 0; i < 6; i++) e[i] = order[i];
      glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
    } else if (kind == 2) {
      GLfloat* v = glMapBufferRange(GL_ARRAY_BUFFER, 6 * sizeof(GLfloat), 6 * sizeof(GLfloat), GL_MAP_WRITE_BIT);
      if (v) triangle(v, 0.4f, -0.2f + shift, 0.5f);
      glUnmapBuffer(GL_ARRAY_BUFFER);
    } else {
      GLfloat* v = glMapBufferRange(GL_ARRAY_BUFFER, 0, sizeof first,
                                    GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
      if (v) {
        triangle(v, -0.4f, -0.3f, 0.35f + shift);
        glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 6 * sizeof(GLfloat));
        triangle(v + 6, 0.4f, 0.3f, 0.25f + shift);
        glFlushMappedBufferRange(GL_ARRAY_BUFFER, 6 * sizeof(GLfloat), 6 * sizeof(GLfloat));
      }
      glUnmapBuffer(GL_ARRAY_BUFFER);
    }
    glViewport(0, 0, w.width, w.height);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0f, 0.3f + 0.2f * (float)kind, 0.2f);
    if (kind == 1) {
      glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, (const void*)0);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    } else {
      glDrawArrays(GL_TRIANGLES, 0, 6);
    }
    glXSwapBuffers(display, w.window);
  }
  GLenum error = glGetError();
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("prog-mapped-buffers: %d frames, GL error 0x%x\n", frames, error);
  return error == GL_NO_ERROR ? 0 : 1;
}
