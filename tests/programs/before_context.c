/*
 * before_context.c - prog-before-context: GL calls with no current context,
 * for the capture shim's fault tests.
 *
 * 1. Before any context exists it calls glGetString(GL_VERSION) (expected:
 *    NULL), glGetError, glClearColor, glClear, glBegin/glVertex3f/glEnd and
 *    glFlush. With GLVND these land on no-op dispatch; they must neither
 *    crash the program nor be treated by a capture as a frame.
 * 2. It then opens a 128x96 GLX window and context, draws and swaps one
 *    frame (a capture should see exactly one frame), and prints the version.
 * 3. It releases and destroys the context, and makes the same calls again,
 *    plus glGetIntegerv and glFinish, now with no current context.
 * Exits 0. Run with --no-window to skip step 2 (no X server needed).
 *
 *     prog-before-context [--no-window]
 */
#include "glx_window.h"

#include <GL/gl.h>
#include <string.h>

static void calls_without_context(const char* when) {
  const GLubyte* version = glGetString(GL_VERSION);
  GLenum error = glGetError();
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex3f(0.0f, 0.0f, 0.0f);
  glVertex3f(1.0f, 0.0f, 0.0f);
  glVertex3f(0.0f, 1.0f, 0.0f);
  glEnd();
  GLint viewport[4] = {-1, -1, -1, -1};
  glGetIntegerv(GL_VIEWPORT, viewport);
  glFlush();
  glFinish();
  printf("prog-before-context: %s: glGetString -> %s, glGetError -> 0x%x, viewport %d\n", when,
         version ? (const char*)version : "NULL", error, viewport[0]);
}

int main(int argc, char** argv) {
  int window = 1;
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--no-window") == 0) {
      window = 0;
      continue;
    }
    fprintf(stderr, "usage: %s [--no-window]\n", argv[0]);
    return 2;
  }

  calls_without_context("before any context");
  if (window) {
    Display* display = XOpenDisplay(NULL);
    if (!display) {
      fprintf(stderr, "prog-before-context: cannot open X display\n");
      return 1;
    }
    calls_without_context("display open, no context");
    GlxWindow w;
    if (!glx_window_open(display, 128, 96, "prog-before-context", &w)) return 1;
    glXMakeCurrent(display, w.window, w.context);
    glViewport(0, 0, w.width, w.height);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(display, w.window);
    printf("prog-before-context: with a context: GL %s\n", (const char*)glGetString(GL_VERSION));
    glXMakeCurrent(display, None, NULL);
    glx_window_close(display, &w);
    calls_without_context("after the context was destroyed");
    XCloseDisplay(display);
  }
  calls_without_context("at the end");
  return 0;
}
