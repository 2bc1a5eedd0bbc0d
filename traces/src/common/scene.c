/*
 * scene.c - argument parsing and the GLUT frame loop shared by the corpus
 * programs (see scene.h).
 *
 * One frame is one call of the display callback: draw(frame), then
 * glutSwapBuffers(). The idle callback asks for the next frame with
 * glutPostRedisplay(); after the last frame glutLeaveMainLoop() makes
 * glutMainLoop() return so main() can return 0 and atexit handlers run
 * normally (a capture shim relies on that to finish its trace).
 */
#include "scene.h"

#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const Scene* current_scene;
static int frame_count = 3;
static int window_width = 512;
static int window_height = 512;
static int next_frame;
static int finished;

int scene_width(void) { return window_width; }
int scene_height(void) { return window_height; }
int scene_frames(void) { return frame_count; }
double scene_aspect(void) { return (double)window_width / (double)window_height; }

int scene_parse_size(const char* text, int* w, int* h) {
  char* end = NULL;
  long width = strtol(text, &end, 10);
  if (end == text || (*end != 'x' && *end != 'X')) return 0;
  const char* rest = end + 1;
  long height = strtol(rest, &end, 10);
  if (end == rest || *end != '\0' || width < 1 || height < 1 || width > 16384 || height > 16384) return 0;
  *w = (int)width;
  *h = (int)height;
  return 1;
}

static void usage(const char* name, FILE* out) {
  fprintf(out,
          "usage: scene-%s [--frames N] [--size WxH]\n"
          "  --frames N   draw N frames, then exit 0 (default 3)\n"
          "  --size WxH   window size in pixels (default 512x512)\n",
          name);
}

/* freeglut's own X options, left for glutInit(); 1 = takes a value. */
static int glut_option(const char* arg) {
  static const char* const with_value[] = {"-display", "-geometry"};
  static const char* const flags[] = {"-direct", "-indirect", "-iconic", "-gldebug", "-sync"};
  for (size_t i = 0; i < sizeof with_value / sizeof with_value[0]; i++)
    if (strcmp(arg, with_value[i]) == 0) return 1;
  for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
    if (strcmp(arg, flags[i]) == 0) return 0;
  return -1;
}

/* Parsed before glutInit() so that --help and mistakes need no X server.
 * Returns -1 to go on, or an exit status. */
static int parse_arguments(int argc, char** argv, const char* name) {
  for (int i = 1; i < argc; i++) {
    const char* arg = argv[i];
    const char* value = NULL;
    int glut = glut_option(arg);
    if (glut >= 0) {
      i += glut;
      continue;
    }
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
      usage(name, stdout);
      return 0;
    }
    if (strncmp(arg, "--frames=", 9) == 0 || strncmp(arg, "--size=", 7) == 0) {
      value = strchr(arg, '=') + 1;
    } else if (strcmp(arg, "--frames") == 0 || strcmp(arg, "--size") == 0) {
      if (i + 1 >= argc) {
        fprintf(stderr, "scene-%s: %s needs a value\n", name, arg);
        return 2;
      }
      value = argv[++i];
    } else {
      fprintf(stderr, "scene-%s: unknown argument '%s'\n", name, arg);
      usage(name, stderr);
      return 2;
    }
    if (strncmp(arg, "--frames", 8) == 0) {
      char* end = NULL;
      long n = strtol(value, &end, 10);
      if (end == value || *end != '\0' || n < 1 || n > 100000000) {
        fprintf(stderr, "scene-%s: bad frame count '%s'\n", name, value);
        return 2;
      }
      frame_count = (int)n;
    } else if (!scene_parse_size(value, &window_width, &window_height)) {
      fprintf(stderr, "scene-%s: bad size '%s' (want WxH)\n", name, value);
      return 2;
    }
  }
  return -1;
}

static void display(void) {
  if (finished) return;
  current_scene->draw(next_frame);
  glutSwapBuffers();
  next_frame++;
  if (next_frame >= frame_count) {
    finished = 1;
    glutLeaveMainLoop();
  }
}

static void idle(void) {
  if (!finished) glutPostRedisplay();
}

static void reshape(int w, int h) {
  /* The scenes set their own viewports each frame from scene_width() and
     * scene_height(); a window manager may resize us, so keep track. */
  window_width = w > 0 ? w : 1;
  window_height = h > 0 ? h : 1;
  glViewport(0, 0, window_width, window_height);
}

int scene_main(int argc, char** argv, const Scene* scene) {
  current_scene = scene;
  int status = parse_arguments(argc, argv, scene->name);
  if (status >= 0) return status;
  /* glutInit() takes its X options (-display, -geometry...) out of argv. */
  glutInit(&argc, argv);

  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL | scene->extra_mode);
  glutInitWindowPosition(0, 0);
  glutInitWindowSize(window_width, window_height);
  char title[128];
  snprintf(title, sizeof title, "scene-%s", scene->name);
  glutCreateWindow(title);

  glViewport(0, 0, window_width, window_height);
  if (scene->init) scene->init();

  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return finished ? 0 : 1;
}
