/*
 * glfw.c - prog-glfw: a GLFW 3 program for capture tests.
 *
 * Opens a 128x96 window (GLFW loads libGL itself and finds GL through
 * glXGetProcAddress), draws --frames N frames (default 6) of a turning
 * triangle on a clear colour that changes per frame, and ends each frame
 * with glfwSwapBuffers. Half way through it resizes the window to 160x120
 * with glfwSetWindowSize, so a capture sees the drawable size change. It
 * prints the framebuffer size of every frame on stdout.
 *
 *     prog-glfw [--frames N] [--no-resize]
 */
#include "prog_args.h"

#define GLFW_INCLUDE_GLU 0
#include <GLFW/glfw3.h>

static void on_error(int code, const char* message) {
  fprintf(stderr, "prog-glfw: GLFW error %d: %s\n", code, message);
}

int main(int argc, char** argv) {
  int frames = 6, resize = 1;
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1)) continue;
    if (strcmp(argv[i], "--no-resize") == 0) {
      resize = 0;
      continue;
    }
    return prog_usage(argv[0], "[--frames N] [--no-resize]");
  }

  glfwSetErrorCallback(on_error);
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  GLFWwindow* window = glfwCreateWindow(128, 96, "prog-glfw", NULL, NULL);
  if (!window) {
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);

  for (int frame = 0; frame < frames; frame++) {
    if (resize && frame == frames / 2) {
      glfwSetWindowSize(window, 160, 120);
      /* Wait (briefly) until the X server has applied the new size. */
      for (int tries = 0; tries < 100; tries++) {
        int w, h;
        glfwWaitEventsTimeout(0.01);
        glfwGetFramebufferSize(window, &w, &h);
        if (w == 160 && h == 120) break;
      }
    }
    glfwPollEvents();
    int width, height;
    glfwGetFramebufferSize(window, &width, &height);
    glViewport(0, 0, width, height);
    glClearColor(0.1f * (float)(frame % 10), 0.2f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(15.0f * (float)frame, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.6f, -0.5f);
    glColor3f(0, 1, 0);
    glVertex2f(0.6f, -0.5f);
    glColor3f(0, 0, 1);
    glVertex2f(0.0f, 0.6f);
    glEnd();
    glfwSwapBuffers(window);
    printf("frame %d: %dx%d\n", frame, width, height);
  }

  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
