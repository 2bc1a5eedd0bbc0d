/*
 * egl_surfaceless.c - prog-egl-surfaceless: desktop OpenGL through EGL
 * without any window system.
 *
 * The display comes from eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)
 * (falling back to eglGetDisplay(EGL_DEFAULT_DISPLAY) if that extension is
 * missing). Rendering goes to a 128x96 pbuffer surface. Every GL function
 * this program calls is fetched with eglGetProcAddress, so the program
 * never links libGL or libOpenGL.
 *
 * Frames: each frame ends with eglSwapBuffers on the pbuffer. For a pbuffer
 * that swap has no visible effect (EGL specifies it as a no-op), but it is
 * the frame marker a capture counts. With --no-pbuffer the context is made
 * current with EGL_NO_SURFACE (EGL_KHR_surfaceless_context); there is no
 * default framebuffer then, so the program draws nothing and only calls
 * glFinish once per frame (a capture sees no swaps in that mode).
 * After the last frame it reads back the centre pixel and prints it.
 *
 *     prog-egl-surfaceless [--frames N] [--no-pbuffer]
 */
#include "prog_args.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#define WIDTH 128
#define HEIGHT 96

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

/* The GL entry points, all through eglGetProcAddress. */
static void (*gl_viewport)(GLint, GLint, GLsizei, GLsizei);
static void (*gl_clear_color)(GLfloat, GLfloat, GLfloat, GLfloat);
static void (*gl_clear)(GLbitfield);
static void (*gl_begin)(GLenum);
static void (*gl_end)(void);
static void (*gl_color3f)(GLfloat, GLfloat, GLfloat);
static void (*gl_vertex2f)(GLfloat, GLfloat);
static void (*gl_finish)(void);
static void (*gl_read_pixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid*);
static const GLubyte* (*gl_get_string)(GLenum);

static int load_gl(void) {
  int ok = 1;
#define LOAD(var, name)                                       \
  do {                                                        \
    *(void**)(&var) = (void*)eglGetProcAddress(name);         \
    if (!var) {                                               \
      fprintf(stderr, "prog-egl-surfaceless: no %s\n", name); \
      ok = 0;                                                 \
    }                                                         \
  } while (0)
  LOAD(gl_viewport, "glViewport");
  LOAD(gl_clear_color, "glClearColor");
  LOAD(gl_clear, "glClear");
  LOAD(gl_begin, "glBegin");
  LOAD(gl_end, "glEnd");
  LOAD(gl_color3f, "glColor3f");
  LOAD(gl_vertex2f, "glVertex2f");
  LOAD(gl_finish, "glFinish");
  LOAD(gl_read_pixels, "glReadPixels");
  LOAD(gl_get_string, "glGetString");
#undef LOAD
  return ok;
}

int main(int argc, char** argv) {
  int frames = 4, use_pbuffer = 1;
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1)) continue;
    if (strcmp(argv[i], "--no-pbuffer") == 0) {
      use_pbuffer = 0;
      continue;
    }
    return prog_usage(argv[0], "[--frames N] [--no-pbuffer]");
  }

  EGLDisplay display = EGL_NO_DISPLAY;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (get_platform_display) display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  EGLint major, minor;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    fprintf(stderr, "prog-egl-surfaceless: eglInitialize failed (0x%x)\n", eglGetError());
    return 1;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    fprintf(stderr, "prog-egl-surfaceless: no desktop OpenGL in EGL\n");
    return 1;
  }
  const EGLint config_attributes[] = {
      EGL_SURFACE_TYPE,
      use_pbuffer ? EGL_PBUFFER_BIT : 0,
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
      EGL_NONE,
  };
  EGLConfig config;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1) {
    fprintf(stderr, "prog-egl-surfaceless: no matching EGL config\n");
    return 1;
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (use_pbuffer) {
    static const EGLint pbuffer_attributes[] = {EGL_WIDTH, WIDTH, EGL_HEIGHT, HEIGHT, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attributes);
    if (surface == EGL_NO_SURFACE) {
      fprintf(stderr, "prog-egl-surfaceless: eglCreatePbufferSurface failed (0x%x)\n", eglGetError());
      return 1;
    }
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
  if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, surface, surface, context)) {
    fprintf(stderr, "prog-egl-surfaceless: cannot create or bind the context (0x%x)\n", eglGetError());
    return 1;
  }
  if (!load_gl()) return 1;

  for (int frame = 0; frame < frames; frame++) {
    if (use_pbuffer) {
      gl_viewport(0, 0, WIDTH, HEIGHT);
      gl_clear_color(0.0f, 0.25f, 0.1f * (float)(frame % 10), 1.0f);
      gl_clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl_begin(GL_TRIANGLES);
      gl_color3f(1, 0, 0);
      gl_vertex2f(-0.8f, -0.8f);
      gl_color3f(0, 1, 0);
      gl_vertex2f(0.8f, -0.8f);
      gl_color3f(0, 0, 1);
      gl_vertex2f(0.0f, 0.8f);
      gl_end();
      eglSwapBuffers(display, surface); /* a no-op for a pbuffer: the frame marker */
    } else {
      gl_finish();
    }
  }

  GLubyte centre[4] = {0, 0, 0, 0};
  if (use_pbuffer) gl_read_pixels(WIDTH / 2, HEIGHT / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
  printf("prog-egl-surfaceless: EGL %d.%d, GL %s, %d frames, centre pixel %u,%u,%u,%u\n", major, minor,
         (const char*)gl_get_string(GL_VERSION), frames, centre[0], centre[1], centre[2], centre[3]);

  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
  eglTerminate(display);
  return 0;
}
