/*
 * procaddress.c - capture-test-procaddress: functions outside the API model
 * that a program looks up are reported (one Untraced record each) only when
 * it calls them, and work as if called directly (capture.procaddress).
 *
 *   (default)  raw GLX, 128x96: looks up 50 GL 3.0-4.3 functions outside
 *              the model with glXGetProcAddressARB, calls 2 of them with
 *              float arguments, glDepthRangef and glClearDepthf, reads the
 *              values back with glGetFloatv, draws one frame.
 *   --self     no GL: looks up functions of this executable with GL-like
 *              names through dlsym (it is built with exported symbols) and
 *              calls 3 of them: one with 7 integer and 10 floating-point
 *              arguments (some on the stack), a varargs one (rax carries the
 *              count of vector registers), and one whose first call 8
 *              threads make at once. A missing name must give NULL, a data
 *              symbol its own address, a second lookup the same pointer.
 *
 * Prints "capture-test-procaddress: ok" and exits 0 when every result was
 * right; prints what was wrong and exits 1 otherwise.
 */
#include "glx_window.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>
#include <pthread.h>
#include <stdarg.h>
#include <string.h>

static int failures;

static void check(int ok, const char* what) {
  if (!ok) {
    fprintf(stderr, "capture-test-procaddress: wrong: %s\n", what);
    failures++;
  }
}

/* ---- --self: functions of this executable ---- */

__attribute__((visibility("default"), noinline)) double glGltapeTestMix(int a, double b, int c, float d, long e,
                                                                        double f, int g, float h, double i, int j,
                                                                        float k, double l, long m, float n, double o,
                                                                        int p, double q) {
  return a * 1.0 + b * 2.0 + c * 3.0 + d * 5.0 + (double)e * 7.0 + f * 11.0 + g * 13.0 + h * 17.0 + i * 19.0 +
         j * 23.0 + k * 29.0 + l * 31.0 + (double)m * 37.0 + n * 41.0 + o * 43.0 + p * 47.0 + q * 53.0;
}

__attribute__((visibility("default"), noinline)) double glGltapeTestVarSum(int count, ...) {
  va_list ap;
  va_start(ap, count);
  double sum = 0;
  for (int k = 0; k < count; k++) sum += va_arg(ap, double) * (k + 1);
  va_end(ap);
  return sum;
}

__attribute__((visibility("default"), noinline)) float glGltapeTestAdd(float x, float y) { return x + 2.0f * y; }

__attribute__((visibility("default"), noinline)) int glGltapeTestUnused(void) { return 7; }

__attribute__((visibility("default"))) int glGltapeTestData[4] = {42, 43, 44, 45};

typedef double (*MixFn)(int, double, int, float, long, double, int, float, double, int, float, double, long, float,
                        double, int, double);
typedef double (*VarSumFn)(int, ...);
typedef float (*AddFn)(float, float);

static AddFn add_fn;
static pthread_barrier_t barrier;

static void* add_thread(void* arg) {
  float base = (float)(long)arg;
  pthread_barrier_wait(&barrier); /* all 8 make their first call at once */
  int bad = 0;
  for (int k = 0; k < 20000; k++) {
    float x = base + (float)k, y = 0.25f * (float)k;
    if (add_fn(x, y) != x + 2.0f * y) bad++;
  }
  return (void*)(long)bad;
}

static int self_test(void) {
  void* mix = dlsym(RTLD_DEFAULT, "glGltapeTestMix");
  void* var_sum = dlsym(RTLD_DEFAULT, "glGltapeTestVarSum");
  void* add = dlsym(RTLD_DEFAULT, "glGltapeTestAdd");
  void* unused = dlsym(RTLD_DEFAULT, "glGltapeTestUnused");
  void* missing = dlsym(RTLD_DEFAULT, "glGltapeTestMissing");
  void* data = dlsym(RTLD_DEFAULT, "glGltapeTestData");
  check(mix && var_sum && add && unused, "a function of this program not found");
  check(missing == NULL, "a missing function gives NULL");
  check(data == (void*)glGltapeTestData && ((int*)data)[0] == 42, "a data symbol gives its own address");
  check(dlsym(RTLD_DEFAULT, "glGltapeTestMix") == mix, "a second lookup gives the same pointer");
  if (failures) return 1;

  MixFn m = (MixFn)mix;
  for (int round = 0; round < 3; round++) { /* the first call goes through the shim, the others not */
    double want = glGltapeTestMix(1 + round, 2.5, -3, 4.25f, 5000000000L, -6.125, 7, 8.5f, 9.75, -10, 11.5f, 12.0625,
                                  -13L, 14.25f, 15.5, 16, 17.875);
    double got = m(1 + round, 2.5, -3, 4.25f, 5000000000L, -6.125, 7, 8.5f, 9.75, -10, 11.5f, 12.0625, -13L, 14.25f,
                   15.5, 16, 17.875);
    check(got == want, "17 arguments, 7 integer and 10 floating-point");
  }
  VarSumFn v = (VarSumFn)var_sum;
  for (int round = 0; round < 3; round++) {
    double got = v(9, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5 + round);
    double want = glGltapeTestVarSum(9, 1.5, 2.5, 3.5, 4.5, 5.5, 6.5, 7.5, 8.5, 9.5 + round);
    check(got == want, "varargs doubles");
  }
  add_fn = (AddFn)add;
  pthread_t threads[8];
  pthread_barrier_init(&barrier, NULL, 8);
  for (long t = 0; t < 8; t++) pthread_create(&threads[t], NULL, add_thread, (void*)(t * 1000));
  long bad = 0;
  for (int t = 0; t < 8; t++) {
    void* r;
    pthread_join(threads[t], &r);
    bad += (long)r;
  }
  check(bad == 0, "float arguments and result from 8 threads");
  printf("capture-test-procaddress: looked up 5 functions and 1 data symbol, called 3\n");
  return failures ? 1 : 0;
}

/* ---- default: GL functions outside the model ---- */

static const char* const kNames[] = {
    "glDepthRangef",
    "glClearDepthf", /* the two it calls (GL 4.1, GL_ARB_ES2_compatibility) */
    "glGenVertexArrays",
    "glBindVertexArray",
    "glDeleteVertexArrays",
    "glIsVertexArray",
    "glClampColor",
    "glDebugMessageCallback",
    "glObjectLabel",
    "glBindFragDataLocation",
    "glUniform1ui",
    "glGetUniformuiv",
    "glVertexAttribI4i",
    "glClearBufferfv",
    "glClearBufferiv",
    "glBeginTransformFeedback",
    "glEndTransformFeedback",
    "glTransformFeedbackVaryings",
    "glBeginConditionalRender",
    "glEndConditionalRender",
    "glColorMaski",
    "glEnablei",
    "glDisablei",
    "glIsEnabledi",
    "glTexBuffer",
    "glPrimitiveRestartIndex",
    "glCopyBufferSubData",
    "glGetUniformIndices",
    "glGetActiveUniformsiv",
    "glUniformBlockBinding",
    "glDrawArraysInstanced",
    "glDrawElementsInstanced",
    "glFenceSync",
    "glIsSync",
    "glDeleteSync",
    "glClientWaitSync",
    "glWaitSync",
    "glGetInteger64v",
    "glGetSynciv",
    "glGenSamplers",
    "glDeleteSamplers",
    "glBindSampler",
    "glSamplerParameteri",
    "glQueryCounter",
    "glGetQueryObjecti64v",
    "glVertexAttribDivisor",
    "glPatchParameteri",
    "glMinSampleShading",
    "glBlendFunci",
    "glGenTransformFeedbacks",
};
enum { kNameCount = sizeof kNames / sizeof kNames[0] };

static int glx_test(void) {
  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "capture-test-procaddress: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "capture-test-procaddress", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);

  void* found[kNameCount];
  for (int k = 0; k < kNameCount; k++) {
    found[k] = (void*)glXGetProcAddressARB((const GLubyte*)kNames[k]);
    check(found[k] != NULL, kNames[k]);
  }
  for (int k = 0; k < kNameCount; k += 5)
    check((void*)glXGetProcAddressARB((const GLubyte*)kNames[k]) == found[k], "a second lookup gives the same pointer");
  if (failures) return 1;

  PFNGLDEPTHRANGEFPROC depth_range = (PFNGLDEPTHRANGEFPROC)found[0];
  PFNGLCLEARDEPTHFPROC clear_depth = (PFNGLCLEARDEPTHFPROC)found[1];
  for (int round = 0; round < 3; round++) {
    const GLfloat near_far[2] = {0.125f + 0.0625f * (float)round, 0.875f};
    const GLfloat clear = 0.375f + 0.125f * (float)round;
    depth_range(near_far[0], near_far[1]);
    clear_depth(clear);
    GLfloat got_range[2] = {0, 0}, got_clear = 0;
    glGetFloatv(GL_DEPTH_RANGE, got_range);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, &got_clear);
    check(got_range[0] == near_far[0] && got_range[1] == near_far[1], "glDepthRangef's floats read back");
    check(got_clear == clear, "glClearDepthf's float read back");
  }
  check(glGetError() == GL_NO_ERROR, "no GL error");

  glViewport(0, 0, w.width, w.height);
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(display, w.window);
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("capture-test-procaddress: looked up %d functions outside the model, called 2\n", kNameCount);
  return failures ? 1 : 0;
}

int main(int argc, char** argv) {
  int rc = argc > 1 && strcmp(argv[1], "--self") == 0 ? self_test() : glx_test();
  if (rc == 0) printf("capture-test-procaddress: ok\n");
  return rc;
}
