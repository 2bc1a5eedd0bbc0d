/*
 * threads.c - prog-threads: several threads drawing at the same time, each
 * with its own GLX context and window, for capture tests.
 *
 * XInitThreads() first, so the one Display connection may be used from all
 * threads. The main thread creates one 128x96 window and context per thread
 * (--threads T, default 2); each thread then makes its context current,
 * draws --frames N frames (default 4) with glXSwapBuffers after each, and
 * releases the context. A barrier after every frame keeps the threads in
 * step, so their calls really interleave. Thread i clears to its own colour
 * and draws a triangle turned by 20 degrees per frame; the picture of each
 * window depends only on i and the frame number.
 *
 *     prog-threads [--frames N] [--threads T]
 */
#define _POSIX_C_SOURCE 200809L /* strtok_r, clock_gettime, pthread barriers */
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <pthread.h>

typedef struct Worker {
  int index;
  Display* display;
  GlxWindow w;
  int frames;
  int ok;
} Worker;

static pthread_barrier_t frame_barrier;

static void* draw_frames(void* arg) {
  Worker* worker = arg;
  worker->ok = glXMakeCurrent(worker->display, worker->w.window, worker->w.context) == True;
  float hue = (float)(worker->index % 8) / 8.0f;
  for (int frame = 0; frame < worker->frames; frame++) {
    if (worker->ok) {
      glViewport(0, 0, worker->w.width, worker->w.height);
      glClearColor(hue, 1.0f - hue, 0.3f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glRotatef(20.0f * (float)frame + 45.0f * (float)worker->index, 0.0f, 0.0f, 1.0f);
      glBegin(GL_TRIANGLES);
      glColor3f(1.0f, 1.0f, 1.0f);
      glVertex2f(-0.5f, -0.4f);
      glColor3f(0.0f, 0.0f, 0.0f);
      glVertex2f(0.5f, -0.4f);
      glColor3f(1.0f, 0.0f, 0.0f);
      glVertex2f(0.0f, 0.6f);
      glEnd();
      glXSwapBuffers(worker->display, worker->w.window);
    }
    pthread_barrier_wait(&frame_barrier);
  }
  if (worker->ok) glXMakeCurrent(worker->display, None, NULL);
  return NULL;
}

int main(int argc, char** argv) {
  int frames = 4, threads = 2;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1) &&
        !prog_int_option(argc, argv, &i, "--threads", &threads, 1))
      return prog_usage(argv[0], "[--frames N] [--threads T]");
  if (threads > 64) {
    fprintf(stderr, "prog-threads: at most 64 threads\n");
    return 2;
  }

  if (!XInitThreads()) {
    fprintf(stderr, "prog-threads: XInitThreads failed\n");
    return 1;
  }
  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-threads: cannot open X display\n");
    return 1;
  }
  Worker workers[64];
  for (int i = 0; i < threads; i++) {
    char title[64];
    snprintf(title, sizeof title, "prog-threads %d", i);
    workers[i] = (Worker){.index = i, .display = display, .frames = frames};
    if (!glx_window_open(display, 128, 96, title, &workers[i].w)) return 1;
  }
  XSync(display, False);

  pthread_barrier_init(&frame_barrier, NULL, (unsigned)threads);
  pthread_t ids[64];
  for (int i = 0; i < threads; i++)
    if (pthread_create(&ids[i], NULL, draw_frames, &workers[i]) != 0) {
      fprintf(stderr, "prog-threads: pthread_create failed\n");
      return 1;
    }
  int status = 0;
  for (int i = 0; i < threads; i++) {
    pthread_join(ids[i], NULL);
    if (!workers[i].ok) {
      fprintf(stderr, "prog-threads: thread %d could not make its context current\n", i);
      status = 1;
    }
  }
  pthread_barrier_destroy(&frame_barrier);
  for (int i = 0; i < threads; i++) glx_window_close(display, &workers[i].w);
  XCloseDisplay(display);
  printf("prog-threads: %d threads x %d frames\n", threads, frames);
  return status;
}
