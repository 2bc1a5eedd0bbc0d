/*
 * glx.c - prog-glx: a raw GLX program (no toolkit) for capture tests.
 *
 * XOpenDisplay, glXChooseVisual, XCreateWindow, glXCreateContext,
 * glXMakeCurrent, then --frames N (default 4) frames each ended by
 * glXSwapBuffers, in a 128x96 window. Two functions of the
 * GL_ARB_multitexture extension (glActiveTextureARB, glMultiTexCoord2fARB)
 * are fetched with glXGetProcAddressARB and used to draw a quad textured on
 * unit 1 with a 4x4 checkerboard, so a capture sees a GetProcAddress'ed
 * entry point being called.
 *
 *     prog-glx [--frames N]
 */
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <GL/glext.h>

int main(int argc, char** argv) {
  int frames = 4;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");

  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-glx: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "prog-glx", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);

  PFNGLACTIVETEXTUREARBPROC active_texture =
      (PFNGLACTIVETEXTUREARBPROC)glXGetProcAddressARB((const GLubyte*)"glActiveTextureARB");
  PFNGLMULTITEXCOORD2FARBPROC multi_tex_coord =
      (PFNGLMULTITEXCOORD2FARBPROC)glXGetProcAddressARB((const GLubyte*)"glMultiTexCoord2fARB");
  if (!active_texture || !multi_tex_coord) {
    fprintf(stderr, "prog-glx: GL_ARB_multitexture functions not found\n");
    return 1;
  }

  static const GLubyte checker[4 * 4 * 3] = {
      255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255, 0, 0, 0, 255, 255, 255,
      255, 255, 255, 0, 0, 0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 255, 255, 0, 0, 0, 255, 255, 255,
  };
  GLuint texture;
  active_texture(GL_TEXTURE1_ARB);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  active_texture(GL_TEXTURE0_ARB);

  for (int frame = 0; frame < frames; frame++) {
    glViewport(0, 0, w.width, w.height);
    glClearColor(0.1f, 0.1f, 0.1f * (float)(frame % 10), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(10.0f * (float)frame, 0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.5f, 0.2f);
    multi_tex_coord(GL_TEXTURE1_ARB, 0.0f, 0.0f);
    glVertex2f(-0.6f, -0.6f);
    multi_tex_coord(GL_TEXTURE1_ARB, 1.0f, 0.0f);
    glVertex2f(0.6f, -0.6f);
    multi_tex_coord(GL_TEXTURE1_ARB, 1.0f, 1.0f);
    glVertex2f(0.6f, 0.6f);
    multi_tex_coord(GL_TEXTURE1_ARB, 0.0f, 1.0f);
    glVertex2f(-0.6f, 0.6f);
    glEnd();
    glXSwapBuffers(display, w.window);
  }

  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("prog-glx: %d frames\n", frames);
  return 0;
}
