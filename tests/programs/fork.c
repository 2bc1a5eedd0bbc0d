/*
 * fork.c - prog-fork: a GLX program that fork()s after its first frame, for
 * capture tests.
 *
 * The parent opens a 128x96 window and context, draws and swaps frame 0,
 * calls glFinish, then fork()s:
 *   - the child never touches the parent's X connection or context (they are
 *     not safe to share across fork). It opens its own Display, window
 *     (160x120, so a capture can tell the two apart) and context, draws
 *     --frames N frames of its own, cleans up and exits 0 through exit(),
 *     so atexit handlers (a capture shim's) run. With --child-exits the child
 *     draws nothing and leaves at once with _exit(0).
 *   - the parent draws its remaining N-1 frames meanwhile, then waits for
 *     the child and exits 0 if the child did.
 * So a capture of the parent sees N frames at 128x96, and a trace of the
 * child (if the shim writes one) N frames at 160x120.
 *
 *     prog-fork [--frames N] [--child-exits]
 */
#define _POSIX_C_SOURCE 200809L /* strtok_r, clock_gettime, pthread barriers */
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

static void draw_frame(Display* display, const GlxWindow* w, int frame, float blue) {
  glViewport(0, 0, w->width, w->height);
  glClearColor(0.1f * (float)(frame % 10), 0.3f, blue, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(25.0f * (float)frame, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.0f, 0.5f);
  glEnd();
  glXSwapBuffers(display, w->window);
}

static int child_main(int frames) {
  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-fork child: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 160, 120, "prog-fork child", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);
  for (int frame = 0; frame < frames; frame++) draw_frame(display, &w, frame, 0.9f);
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("prog-fork child %d: %d frames\n", (int)getpid(), frames);
  return 0;
}

int main(int argc, char** argv) {
  int frames = 3, child_exits = 0;
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1)) continue;
    if (strcmp(argv[i], "--child-exits") == 0) {
      child_exits = 1;
      continue;
    }
    return prog_usage(argv[0], "[--frames N] [--child-exits]");
  }

  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-fork: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "prog-fork", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);
  draw_frame(display, &w, 0, 0.2f);
  glFinish();

  fflush(stdout);
  pid_t child = fork();
  if (child < 0) {
    perror("prog-fork: fork");
    return 1;
  }
  if (child == 0) {
    if (child_exits) _exit(0);
    exit(child_main(frames));
  }

  for (int frame = 1; frame < frames; frame++) draw_frame(display, &w, frame, 0.2f);
  int status = 0;
  if (waitpid(child, &status, 0) != child) {
    perror("prog-fork: waitpid");
    return 1;
  }
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  int child_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  printf("prog-fork parent: %d frames, child %s\n", frames, child_ok ? "exited 0" : "failed");
  return child_ok ? 0 : 1;
}
