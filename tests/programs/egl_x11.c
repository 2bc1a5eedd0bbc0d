/*
 * egl_x11.c - prog-egl-x11: desktop OpenGL through EGL on an X11 window.
 *
 * XOpenDisplay -> eglGetDisplay(display) -> eglInitialize ->
 * eglBindAPI(EGL_OPENGL_API) -> eglChooseConfig -> an X window with the
 * config's native visual -> eglCreateWindowSurface -> eglCreateContext ->
 * eglMakeCurrent; then --frames N frames (default 4) of a clear and a
 * quad, each ended by eglSwapBuffers. The window is 128x96.
 *
 *     prog-egl-x11 [--frames N]
 */
#include "prog_args.h"

#include <EGL/egl.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#define WIDTH 128
#define HEIGHT 96

int main(int argc, char** argv) {
  int frames = 4;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");

  Display* x_display = XOpenDisplay(NULL);
  if (!x_display) {
    fprintf(stderr, "prog-egl-x11: cannot open X display\n");
    return 1;
  }
  EGLDisplay display = eglGetDisplay((EGLNativeDisplayType)x_display);
  EGLint major, minor;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    fprintf(stderr, "prog-egl-x11: eglInitialize failed (0x%x)\n", eglGetError());
    return 1;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    fprintf(stderr, "prog-egl-x11: no desktop OpenGL in EGL\n");
    return 1;
  }
  static const EGLint config_attributes[] = {
      EGL_SURFACE_TYPE,
      EGL_WINDOW_BIT,
      EGL_RENDERABLE_TYPE,
      EGL_OPENGL_BIT,
      EGL_RED_SIZE,
      8,
      EGL_GREEN_SIZE,
      8,
      EGL_BLUE_SIZE,
      8,
      EGL_DEPTH_SIZE,
      24,
      EGL_STENCIL_SIZE,
      8,
      EGL_NONE,
  };
  EGLConfig config;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1) {
    fprintf(stderr, "prog-egl-x11: no matching EGL config\n");
    return 1;
  }

  /* The X window must use the visual that matches the EGL config. */
  EGLint visual_id = 0;
  eglGetConfigAttrib(display, config, EGL_NATIVE_VISUAL_ID, &visual_id);
  XVisualInfo template = {.visualid = (VisualID)visual_id};
  int visual_count = 0;
  XVisualInfo* visual = XGetVisualInfo(x_display, VisualIDMask, &template, &visual_count);
  if (!visual) {
    fprintf(stderr, "prog-egl-x11: no X visual 0x%x\n", visual_id);
    return 1;
  }
  Window root = RootWindow(x_display, visual->screen);
  XSetWindowAttributes window_attributes = {
      .colormap = XCreateColormap(x_display, root, visual->visual, AllocNone),
      .event_mask = ExposureMask | StructureNotifyMask,
  };
  Window window = XCreateWindow(x_display, root, 0, 0, WIDTH, HEIGHT, 0, visual->depth, InputOutput, visual->visual,
                                CWColormap | CWEventMask, &window_attributes);
  XStoreName(x_display, window, "prog-egl-x11");
  XMapWindow(x_display, window);
  XFree(visual);

  EGLSurface surface = eglCreateWindowSurface(display, config, (EGLNativeWindowType)window, NULL);
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
  if (surface == EGL_NO_SURFACE || context == EGL_NO_CONTEXT || !eglMakeCurrent(display, surface, surface, context)) {
    fprintf(stderr, "prog-egl-x11: cannot create or bind surface/context (0x%x)\n", eglGetError());
    return 1;
  }

  for (int frame = 0; frame < frames; frame++) {
    glViewport(0, 0, WIDTH, HEIGHT);
    glClearColor(0.2f, 0.1f * (float)(frame % 10), 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0);
    glVertex2f(-0.5f + 0.05f * (float)frame, -0.5f);
    glVertex2f(0.5f + 0.05f * (float)frame, -0.5f);
    glVertex2f(0.5f + 0.05f * (float)frame, 0.5f);
    glVertex2f(-0.5f + 0.05f * (float)frame, 0.5f);
    glEnd();
    eglSwapBuffers(display, surface);
  }

  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglDestroySurface(display, surface);
  eglTerminate(display);
  XDestroyWindow(x_display, window);
  XCloseDisplay(x_display);
  printf("prog-egl-x11: EGL %d.%d, %d frames\n", major, minor, frames);
  return 0;
}
