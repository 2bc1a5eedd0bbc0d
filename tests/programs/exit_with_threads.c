/*
 * exit_with_threads.c - prog-exit-with-threads: a raw GLX program whose
 * teardown must never run while its other thread runs, as in games whose
 * audio or loader threads outlive the frame loop.
 *
 * A worker thread allocates and frees without pause into a table of blocks
 * (the structure it shares with the teardown) until main stops and joins it
 * after the last frame. An atexit handler and a destructor free that table:
 * run while the worker still runs (exit() called from another thread, or
 * from inside a swap, as `gltape capture --frames N` once did), they report
 * it on stderr and end the program with status 3 (atexit) or 4 (destructor)
 * instead of corrupting the heap at random. Each frame prints
 * "prog-exit-with-threads: drawing frame F" on stdout before its swap,
 * without flushing (a capture that ends the program must flush stdio).
 *
 *     prog-exit-with-threads [--frames N]    (default 4; 128x96 window)
 */
#include "glx_window.h"
#include "prog_args.h"

#include <GL/gl.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdint.h>
#include <unistd.h>

enum { kBlocks = 64 };

static void** blocks; /* the worker's table, freed by the teardown */
static atomic_int worker_running;
static atomic_int stop_worker;
static atomic_long churn; /* allocations made, to show the worker ran */

static void* worker(void* arg) {
  (void)arg;
  uint32_t x = 12345;
  while (!atomic_load(&stop_worker)) {
    x = x * 1103515245u + 12345u;
    unsigned i = (x >> 16) % kBlocks;
    size_t size = 1 + (x >> 8) % 4096;
    free(blocks[i]);
    blocks[i] = malloc(size);
    if (blocks[i]) memset(blocks[i], (int)(x & 0xff), size);
    atomic_fetch_add(&churn, 1);
  }
  atomic_store(&worker_running, 0);
  return NULL;
}

static void free_blocks(void) {
  if (!blocks) return;
  for (int i = 0; i < kBlocks; i++) free(blocks[i]);
  free(blocks);
  blocks = NULL;
}

static void teardown_at_exit(void) {
  if (atomic_load(&worker_running)) {
    static const char msg[] = "prog-exit-with-threads: atexit handler ran while the worker thread runs\n";
    ssize_t r = write(2, msg, sizeof msg - 1);
    (void)r;
    _exit(3);
  }
  free_blocks();
}

__attribute__((destructor)) static void teardown_destructor(void) {
  if (atomic_load(&worker_running)) {
    static const char msg[] = "prog-exit-with-threads: destructor ran while the worker thread runs\n";
    ssize_t r = write(2, msg, sizeof msg - 1);
    (void)r;
    _exit(4);
  }
  free_blocks();
}

int main(int argc, char** argv) {
  int frames = 4;
  for (int i = 1; i < argc; i++)
    if (!prog_int_option(argc, argv, &i, "--frames", &frames, 1)) return prog_usage(argv[0], "[--frames N]");

  Display* display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "prog-exit-with-threads: cannot open X display\n");
    return 1;
  }
  GlxWindow w;
  if (!glx_window_open(display, 128, 96, "prog-exit-with-threads", &w)) return 1;
  glXMakeCurrent(display, w.window, w.context);

  blocks = calloc(kBlocks, sizeof *blocks);
  if (!blocks) return 1;
  atexit(teardown_at_exit);
  atomic_store(&worker_running, 1);
  pthread_t thread;
  if (pthread_create(&thread, NULL, worker, NULL) != 0) {
    atomic_store(&worker_running, 0);
    fprintf(stderr, "prog-exit-with-threads: pthread_create failed\n");
    return 1;
  }
  while (atomic_load(&churn) == 0) /* the worker runs before the first frame */
    sched_yield();

  for (int frame = 0; frame < frames; frame++) {
    printf("prog-exit-with-threads: drawing frame %d\n", frame);
    glViewport(0, 0, w.width, w.height);
    glClearColor(0.2f, 0.1f * (float)(frame % 10), 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.1f);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    glXSwapBuffers(display, w.window);
  }

  atomic_store(&stop_worker, 1);
  pthread_join(thread, NULL);
  glXMakeCurrent(display, None, NULL);
  glx_window_close(display, &w);
  XCloseDisplay(display);
  printf("prog-exit-with-threads: %d frames\n", frames);
  return 0;
}
