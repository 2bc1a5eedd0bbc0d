/*
 * lines.c - scene-lines: line stipple and wide lines.
 *
 * glLineStipple(factor, pattern) repeats a 16-bit pattern along a line, each
 * bit stretched over `factor` pixels, starting from the low bit. The
 * pattern restarts at each glBegin and for each segment of GL_LINES, but runs
 * on across the segments of a GL_LINE_STRIP or GL_LINE_LOOP.
 *   top:    horizontal lines with patterns 0x00FF, 0x0F0F, 0xAAAA, 0x1C47
 *           at factors 1, 2 and 3
 *   middle: glLineWidth 1, 2, 4, 6 and 8, solid and stippled
 *   bottom: a stippled line strip zig-zagging (the pattern runs on across
 *           segments) and a turning star of wide coloured GL_LINES
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>

static void hline(float x0, float x1, float y) {
  glBegin(GL_LINES);
  glVertex2f(x0, y);
  glVertex2f(x1, y);
  glEnd();
}

static void init(void) { glClearColor(0.05f, 0.05f, 0.1f, 1.0f); }

static void draw(int frame) {
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Stipple patterns and factors. */
  static const GLushort patterns[4] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47};
  glEnable(GL_LINE_STIPPLE);
  float y = 95.0f;
  for (int p = 0; p < 4; p++)
    for (int factor = 1; factor <= 3; factor++) {
      glLineStipple(factor, patterns[p]);
      glColor3f(1.0f, 0.3f * (float)factor, 0.25f * (float)p);
      hline(5.0f, 95.0f, y);
      y -= 3.0f;
    }
  glDisable(GL_LINE_STIPPLE);

  /* Widths, solid then stippled. */
  static const float widths[5] = {1.0f, 2.0f, 4.0f, 6.0f, 8.0f};
  y = 55.0f;
  for (int i = 0; i < 5; i++) {
    glLineWidth(widths[i]);
    glColor3f(0.3f, 1.0f, 0.4f);
    hline(5.0f, 45.0f, y);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x3F3F);
    glColor3f(0.4f, 0.6f, 1.0f);
    hline(55.0f, 95.0f, y);
    glDisable(GL_LINE_STIPPLE);
    y -= 4.0f;
  }
  glLineWidth(1.0f);

  /* A stippled zig-zag strip: the pattern continues over the corners. */
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x1C47);
  glColor3f(1.0f, 1.0f, 0.3f);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= 8; i++) glVertex2f(5.0f + 5.0f * (float)i, (i & 1) ? 28.0f : 8.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);

  /* A turning star of wide lines with a colour per end. */
  glTranslatef(72.0f, 18.0f, 0.0f);
  glRotatef(4.0f * (float)frame, 0.0f, 0.0f, 1.0f);
  glLineWidth(3.0f);
  glBegin(GL_LINES);
  for (int i = 0; i < 6; i++) {
    static const float dirs[6][2] = {
        {1.0f, 0.0f}, {0.5f, 0.866f}, {-0.5f, 0.866f}, {-1.0f, 0.0f}, {-0.5f, -0.866f}, {0.5f, -0.866f},
    };
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    glColor3f((float)(i % 2), (float)(i / 2 % 2), (float)(i / 4 % 2) + 0.3f);
    glVertex2f(15.0f * dirs[i][0], 15.0f * dirs[i][1]);
  }
  glEnd();
  glLineWidth(1.0f);
}

int main(int argc, char** argv) {
  static const Scene scene = {"lines", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
