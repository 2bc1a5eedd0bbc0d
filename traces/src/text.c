/*
 * text.c - scene-text: GLUT bitmap fonts with glRasterPos and
 * glutBitmapCharacter.
 *
 * Text is drawn in window coordinates: a glOrtho projection as big as the
 * window in pixels, then glRasterPos2i(x, y) sets where the next bitmap goes
 * and every glutBitmapCharacter call draws one character (a glBitmap) and
 * moves the raster position on by its width. The colour of a bitmap is the
 * current colour at the time of glRasterPos, not of glutBitmapCharacter.
 * Shown: each of the seven GLUT bitmap fonts, several colours, a frame
 * counter, and a label that follows a turning cube through glRasterPos3f in
 * the 3D projection (it disappears when its raster position is clipped).
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <stdio.h>

static void print_at(int x, int y, void* font, const char* text) {
  glRasterPos2i(x, y);
  for (const char* c = text; *c; c++) glutBitmapCharacter(font, *c);
}

static void init(void) {
  glClearColor(0.1f, 0.12f, 0.2f, 1.0f);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
}

static void draw(int frame) {
  int w = scene_width(), h = scene_height();
  glViewport(0, 0, w, h);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* A turning wire cube with a label attached to one corner. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, scene_aspect(), 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.2f, -1.0f, -7.0f);
  glRotatef(9.0f * (float)frame, 0.3f, 1.0f, 0.0f);
  glColor3f(0.6f, 0.8f, 1.0f);
  glutWireCube(1.5);
  glColor3f(1.0f, 1.0f, 0.3f);
  glRasterPos3f(0.75f, 0.75f, 0.75f);
  const char* label = "corner (0.75, 0.75, 0.75)";
  for (const char* c = label; *c; c++) glutBitmapCharacter(GLUT_BITMAP_HELVETICA_10, *c);

  /* Flat text in window coordinates. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  static const struct {
    void* font;
    const char* name;
    float colour[3];
  } fonts[] = {
      {GLUT_BITMAP_8_BY_13, "GLUT_BITMAP_8_BY_13", {1.0f, 1.0f, 1.0f}},
      {GLUT_BITMAP_9_BY_15, "GLUT_BITMAP_9_BY_15", {1.0f, 0.5f, 0.5f}},
      {GLUT_BITMAP_TIMES_ROMAN_10, "GLUT_BITMAP_TIMES_ROMAN_10", {0.5f, 1.0f, 0.5f}},
      {GLUT_BITMAP_TIMES_ROMAN_24, "GLUT_BITMAP_TIMES_ROMAN_24", {0.5f, 0.7f, 1.0f}},
      {GLUT_BITMAP_HELVETICA_10, "GLUT_BITMAP_HELVETICA_10", {1.0f, 1.0f, 0.5f}},
      {GLUT_BITMAP_HELVETICA_12, "GLUT_BITMAP_HELVETICA_12", {1.0f, 0.5f, 1.0f}},
      {GLUT_BITMAP_HELVETICA_18, "GLUT_BITMAP_HELVETICA_18", {0.5f, 1.0f, 1.0f}},
  };
  int y = h - 30;
  for (size_t i = 0; i < sizeof fonts / sizeof fonts[0]; i++) {
    glColor3fv(fonts[i].colour); /* before glRasterPos: it latches the colour */
    print_at(10, y, fonts[i].font, fonts[i].name);
    y -= 30;
  }

  char counter[64];
  snprintf(counter, sizeof counter, "frame %d of %d", frame + 1, scene_frames());
  glColor3f(1.0f, 0.8f, 0.2f);
  print_at(10, 10, GLUT_BITMAP_9_BY_15, counter);
  glColor3f(0.8f, 0.8f, 0.8f);
  print_at(10, 30, GLUT_BITMAP_8_BY_13, "The quick brown fox jumps over the lazy dog 0123456789 !?#%&");
}

int main(int argc, char** argv) {
  static const Scene scene = {"text", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
