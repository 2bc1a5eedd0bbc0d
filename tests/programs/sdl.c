/*
 * sdl.c - prog-sdl: an SDL2 program for capture tests.
 *
 * SDL loads libGL at run time (dlopen) and finds every GL function through
 * SDL_GL_GetProcAddress (glXGetProcAddress underneath): the program is not
 * linked against libGL at all. It opens a 128x96 window with a depth
 * buffer, draws --frames N frames (default 5) of a turning quad on a clear
 * colour that changes per frame, ends each with SDL_GL_SwapWindow and
 * resizes the window to 160x120 half way (SDL_SetWindowSize).
 *
 *     prog-sdl [--frames N]
 */
#include "prog_args.h"

#include <SDL.h>
#include <GL/gl.h>

typedef void (*PFN_Viewport)(GLint, GLint, GLsizei, GLsizei);
typedef void (*PFN_ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*PFN_Clear)(GLbitfield);
typedef void (*PFN_Enum)(GLenum);
typedef void (*PFN_Void)(void);
typedef void (*PFN_Rotatef)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*PFN_Color3f)(GLfloat, GLfloat, GLfloat);
typedef void (*PFN_Vertex2f)(GLfloat, GLfloat);

#define LOAD(type, name) type p_##name = (type)SDL_GL_GetProcAddress(#name)

int main(int argc, char** argv) {
  int frames = 5;
  for (int i = 1; i < argc; i++) {
    if (prog_int_option(argc, argv, &i, "--frames", &frames, 1)) continue;
    return prog_usage(argv[0], "[--frames N]");
  }
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    fprintf(stderr, "prog-sdl: SDL_Init: %s\n", SDL_GetError());
    return 1;
  }
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_Window* window = SDL_CreateWindow("prog-sdl", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, 128, 96,
                                        SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
  if (!window) {
    fprintf(stderr, "prog-sdl: SDL_CreateWindow: %s\n", SDL_GetError());
    SDL_Quit();
    return 1;
  }
  SDL_GLContext context = SDL_GL_CreateContext(window);
  if (!context) {
    fprintf(stderr, "prog-sdl: SDL_GL_CreateContext: %s\n", SDL_GetError());
    SDL_DestroyWindow(window);
    SDL_Quit();
    return 1;
  }
  SDL_GL_SetSwapInterval(0);
  LOAD(PFN_Viewport, glViewport);
  LOAD(PFN_ClearColor, glClearColor);
  LOAD(PFN_Clear, glClear);
  LOAD(PFN_Enum, glMatrixMode);
  LOAD(PFN_Void, glLoadIdentity);
  LOAD(PFN_Rotatef, glRotatef);
  LOAD(PFN_Enum, glBegin);
  LOAD(PFN_Void, glEnd);
  LOAD(PFN_Color3f, glColor3f);
  LOAD(PFN_Vertex2f, glVertex2f);
  if (!p_glViewport || !p_glClear || !p_glBegin || !p_glVertex2f) {
    fprintf(stderr, "prog-sdl: GL functions not found\n");
    return 1;
  }
  for (int frame = 0; frame < frames; frame++) {
    if (frame == frames / 2) {
      SDL_SetWindowSize(window, 160, 120);
      for (int tries = 0; tries < 100; tries++) {
        int w, h;
        SDL_Event e;
        while (SDL_PollEvent(&e)) {}
        SDL_GL_GetDrawableSize(window, &w, &h);
        if (w == 160 && h == 120) break;
        SDL_Delay(10);
      }
    }
    SDL_Event e;
    while (SDL_PollEvent(&e)) {}
    int width, height;
    SDL_GL_GetDrawableSize(window, &width, &height);
    p_glViewport(0, 0, width, height);
    p_glClearColor(0.1f * (float)(frame % 10), 0.3f, 0.2f, 1.0f);
    p_glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    p_glMatrixMode(GL_MODELVIEW);
    p_glLoadIdentity();
    p_glRotatef(20.0f * (float)frame, 0.0f, 0.0f, 1.0f);
    p_glBegin(GL_QUADS);
    p_glColor3f(1, 0, 0);
    p_glVertex2f(-0.5f, -0.5f);
    p_glColor3f(0, 1, 0);
    p_glVertex2f(0.5f, -0.5f);
    p_glColor3f(0, 0, 1);
    p_glVertex2f(0.5f, 0.5f);
    p_glColor3f(1, 1, 0);
    p_glVertex2f(-0.5f, 0.5f);
    p_glEnd();
    SDL_GL_SwapWindow(window);
    printf("frame %d: %dx%d\n", frame, width, height);
  }
  SDL_GL_DeleteContext(context);
  SDL_DestroyWindow(window);
  SDL_Quit();
  return 0;
}
