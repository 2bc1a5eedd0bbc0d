/*
 * glx_window.h - the raw GLX set-up shared by prog-glx, prog-threads,
 * prog-fork and prog-before-context (header-only, static functions).
 *
 *     GlxWindow w;
 *     if (!glx_window_open(display, 128, 96, "title", &w)) ...;
 *     glXMakeCurrent(display, w.window, w.context);
 *     ... draw, glXSwapBuffers(display, w.window) ...
 *     glx_window_close(display, &w);
 */
#ifndef GLX_WINDOW_H
#define GLX_WINDOW_H

#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

typedef struct GlxWindow {
  Window window;
  GLXContext context;
  Colormap colormap;
  int width, height;
} GlxWindow;

/* Opens a double-buffered RGBA window with depth and stencil and a direct
 * context for it (not yet current). Returns 1 on success. */
static int glx_window_open(Display* display, int width, int height, const char* title, GlxWindow* out) {
  int attributes[] = {
      GLX_RGBA,
      GLX_DOUBLEBUFFER,
      GLX_RED_SIZE,
      8,
      GLX_GREEN_SIZE,
      8,
      GLX_BLUE_SIZE,
      8,
      GLX_DEPTH_SIZE,
      24,
      GLX_STENCIL_SIZE,
      8,
      None,
  };
  int screen = DefaultScreen(display);
  XVisualInfo* visual = glXChooseVisual(display, screen, attributes);
  if (!visual) {
    fprintf(stderr, "%s: glXChooseVisual found no visual\n", title);
    return 0;
  }
  Window root = RootWindow(display, screen);
  XSetWindowAttributes window_attributes = {0};
  out->colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  window_attributes.colormap = out->colormap;
  window_attributes.event_mask = ExposureMask | StructureNotifyMask;
  out->window = XCreateWindow(display, root, 0, 0, (unsigned)width, (unsigned)height, 0, visual->depth, InputOutput,
                              visual->visual, CWColormap | CWEventMask, &window_attributes);
  XStoreName(display, out->window, title);
  XMapWindow(display, out->window);
  out->context = glXCreateContext(display, visual, NULL, True);
  XFree(visual);
  out->width = width;
  out->height = height;
  if (!out->context) {
    fprintf(stderr, "%s: glXCreateContext failed\n", title);
    XDestroyWindow(display, out->window);
    return 0;
  }
  return 1;
}

static void glx_window_close(Display* display, GlxWindow* w) {
  glXDestroyContext(display, w->context);
  XDestroyWindow(display, w->window);
  XFreeColormap(display, w->colormap);
}

#endif
