/*
 * scene.h - the small frame loop every corpus program shares.
 *
 * Usage:
 *     static void init(void)          { ... GL state, textures, lists ... }
 *     static void draw(int frame)     { ... draw frame number `frame` ... }
 *     int main(int argc, char **argv) {
 *         static const Scene scene = { "primitives", 0, init, draw };
 *         return scene_main(argc, argv, &scene);
 *     }
 *
 * scene_main() parses `--frames N` (default 3) and `--size WxH` (default
 * 512x512), opens a double-buffered RGBA window with depth and stencil (plus
 * whatever the scene adds in `extra_mode`, e.g. GLUT_ACCUM), calls draw()
 * once per frame with the frame number 0..N-1, swaps once per frame, and
 * returns 0 after N frames. Animation must depend on the frame number only,
 * never on the clock, so that every run draws exactly the same pictures.
 */
#ifndef SCENE_H
#define SCENE_H

typedef struct Scene {
  const char* name;        /* window title is "scene-<name>" */
  unsigned int extra_mode; /* added to GLUT_DOUBLE|GLUT_RGBA|GLUT_DEPTH|GLUT_STENCIL */
  void (*init)(void);      /* once, after the window and context exist; may be NULL */
  void (*draw)(int frame); /* draws one frame; scene_main() swaps */
} Scene;

/* Runs the scene; returns the process exit status (0 on success). */
int scene_main(int argc, char** argv, const Scene* scene);

/* Window size in pixels, the frame count asked for, and width/height. */
int scene_width(void);
int scene_height(void);
int scene_frames(void);
double scene_aspect(void);

/* Parses "WxH" into *w and *h; returns 1 on success. */
int scene_parse_size(const char* text, int* w, int* h);

#endif
