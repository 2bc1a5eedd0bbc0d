/*
 * egl_config.c - prog-egl-config: desktop OpenGL through EGL with no window
 * system (surfaceless platform, a 128x96 pbuffer, GL through
 * eglGetProcAddress, like prog-egl-surfaceless), in an EGL config chosen by
 * the sizes given, for the import tests: a trace of it must give its context
 * the config the request gets.
 *
 * eglChooseConfig asks for RGB 8 and the --alpha, --depth, --stencil sizes
 * (default 0, 0, 8); the program draws what depends on them: each frame
 * clears colour (alpha 0.5), depth and stencil, draws a red triangle at
 * depth 0.2 that sets stencil 1, then a larger green one at depth 0.6 with
 * the depth test (GL_LESS) and the stencil test (GL_NOTEQUAL 1) on, then a
 * blue one blended by the destination alpha. Without a depth buffer the
 * depth test passes, without a stencil buffer the stencil test does, and
 * without alpha destination alpha is 1. Each frame ends with eglSwapBuffers.
 *
 *     prog-egl-config [--frames N] [--alpha A] [--depth D] [--stencil S]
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

static void (*gl_viewport)(GLint, GLint, GLsizei, GLsizei);
static void (*gl_clear_color)(GLfloat, GLfloat, GLfloat, GLfloat);
static void (*gl_clear_stencil)(GLint);
static void (*gl_clear)(GLbitfield);
static void (*gl_enable)(GLenum);
static void (*gl_disable)(GLenum);
static void (*gl_depth_func)(GLenum);
static void (*gl_stencil_func)(GLenum, GLint, GLuint);
static void (*gl_stencil_op)(GLenum, GLenum, GLenum);
static void (*gl_blend_func)(GLenum, GLenum);
static void (*gl_begin)(GLenum);
static void (*gl_end)(void);
static void (*gl_color4f)(GLfloat, GLfloat, GLfloat, GLfloat);
static void (*gl_vertex3f)(GLfloat, GLfloat, GLfloat);
static void (*gl_get_integerv)(GLenum, GLint*);

static int load_gl(void) {
  int ok = 1;
#define LOAD(var, name)                                  \
  do {                                                   \
    *(void**)(&var) = (void*)eglGetProcAddress(name);    \
    if (!var) {                                          \
      fprintf(stderr, "prog-egl-config: no %s\n", name); \
      ok = 0;                                            \
    }                                                    \
  } while (0)
  LOAD(gl_viewport, "glViewport");
  LOAD(gl_clear_color, "glClearColor");
  LOAD(gl_clear_stencil, "glClearStencil");
  LOAD(gl_clear, "glClear");
  LOAD(gl_enable, "glEnable");
  LOAD(gl_disable, "glDisable");
  LOAD(gl_depth_func, "glDepthFunc");
  LOAD(gl_stencil_func, "glStencilFunc");
  LOAD(gl_stencil_op, "glStencilOp");
  LOAD(gl_blend_func, "glBlendFunc");
  LOAD(gl_begin, "glBegin");
  LOAD(gl_end, "glEnd");
  LOAD(gl_color4f, "glColor4f");
  LOAD(gl_vertex3f, "glVertex3f");
  LOAD(gl_get_integerv, "glGetIntegerv");
#undef LOAD
  return ok;
}

static void triangle(float r, float g, float b, float x, float y, float s, float z) {
  gl_color4f(r, g, b, 1.0f);
  gl_begin(GL_TRIANGLES);
  gl_vertex3f(x - s, y - s, z);
  gl_vertex3f(x + s, y - s, z);
  gl_vertex3f(x, y + s, z);
  gl_end();
}

int main(int argc, char** argv) {
  int frames = 3, alpha = 0, depth = 0, stencil = 8;
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1)) continue;
    if (prog_int_option(argc, argv, &i, "--alpha", &alpha, 0)) continue;
    if (prog_int_option(argc, argv, &i, "--depth", &depth, 0)) continue;
    if (prog_int_option(argc, argv, &i, "--stencil", &stencil, 0)) continue;
    return prog_usage(argv[0], "[--frames N] [--alpha A] [--depth D] [--stencil S]");
  }

  EGLDisplay display = EGL_NO_DISPLAY;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (get_platform_display) display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY) display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, NULL, NULL)) {
    fprintf(stderr, "prog-egl-config: eglInitialize failed (0x%x)\n", eglGetError());
    return 1;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    fprintf(stderr, "prog-egl-config: no desktop OpenGL in EGL\n");
    return 1;
  }
  const EGLint config_attributes[] = {
      EGL_SURFACE_TYPE,
      EGL_PBUFFER_BIT,
      EGL_RENDERABLE_TYPE,
      EGL_OPENGL_BIT,
      EGL_RED_SIZE,
      8,
      EGL_GREEN_SIZE,
      8,
      EGL_BLUE_SIZE,
      8,
      EGL_ALPHA_SIZE,
      alpha,
      EGL_DEPTH_SIZE,
      depth,
      EGL_STENCIL_SIZE,
      stencil,
      EGL_NONE,
  };
  EGLConfig config;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1) {
    fprintf(stderr, "prog-egl-config: no matching EGL config\n");
    return 1;
  }
  static const EGLint pbuffer_attributes[] = {EGL_WIDTH, WIDTH, EGL_HEIGHT, HEIGHT, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(display, config, pbuffer_attributes);
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
  if (surface == EGL_NO_SURFACE || context == EGL_NO_CONTEXT || !eglMakeCurrent(display, surface, surface, context)) {
    fprintf(stderr, "prog-egl-config: cannot create or bind the surface and context (0x%x)\n", eglGetError());
    return 1;
  }
  if (!load_gl()) return 1;

  for (int frame = 0; frame < frames; frame++) {
    float d = 0.05f * (float)frame;
    gl_viewport(0, 0, WIDTH, HEIGHT);
    gl_clear_color(0.1f, 0.1f, 0.3f, 0.5f);
    gl_clear_stencil(0);
    gl_clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl_enable(GL_DEPTH_TEST);
    gl_depth_func(GL_LESS);
    gl_enable(GL_STENCIL_TEST);
    gl_stencil_func(GL_ALWAYS, 1, 0xff);
    gl_stencil_op(GL_KEEP, GL_KEEP, GL_REPLACE);
    triangle(1, 0, 0, -0.2f + d, -0.1f, 0.45f, 0.2f);
    gl_stencil_func(GL_NOTEQUAL, 1, 0xff);
    gl_stencil_op(GL_KEEP, GL_KEEP, GL_KEEP);
    triangle(0, 1, 0, 0.1f, 0.0f, 0.8f, 0.6f);
    gl_disable(GL_STENCIL_TEST);
    gl_disable(GL_DEPTH_TEST);
    gl_enable(GL_BLEND);
    gl_blend_func(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    triangle(0, 0, 1, 0.6f - d, 0.5f, 0.35f, 0.0f);
    gl_disable(GL_BLEND);
    eglSwapBuffers(display, surface); /* a no-op for a pbuffer: the frame marker */
  }
  GLint bits[3] = {0, 0, 0};
  gl_get_integerv(GL_ALPHA_BITS, &bits[0]);
  gl_get_integerv(GL_DEPTH_BITS, &bits[1]);
  gl_get_integerv(GL_STENCIL_BITS, &bits[2]);
  printf("prog-egl-config: %d frames, alpha %d depth %d stencil %d bits\n", frames, bits[0], bits[1], bits[2]);

  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglDestroySurface(display, surface);
  eglTerminate(display);
  return 0;
}
