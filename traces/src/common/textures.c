/*
 * textures.c - the procedural images of textures.h. Integer arithmetic only,
 * so every build produces the same bytes.
 */
#include "textures.h"

void texture_checkerboard_rgb(GLubyte* rgb, int size, int cell, const GLubyte a[3], const GLubyte b[3]) {
  for (int y = 0; y < size; y++)
    for (int x = 0; x < size; x++) {
      const GLubyte* c = (((x / cell) + (y / cell)) & 1) ? b : a;
      GLubyte* t = &rgb[3 * (y * size + x)];
      t[0] = c[0];
      t[1] = c[1];
      t[2] = c[2];
    }
}

void texture_gradient_rgb(GLubyte* rgb, int size, GLubyte blue) {
  for (int y = 0; y < size; y++)
    for (int x = 0; x < size; x++) {
      GLubyte* t = &rgb[3 * (y * size + x)];
      t[0] = (GLubyte)(x * 255 / (size - 1));
      t[1] = (GLubyte)(y * 255 / (size - 1));
      t[2] = blue;
    }
}

void texture_disc_rgba(GLubyte* rgba, int size, const GLubyte background[3]) {
  int r = size / 2 - 2;
  for (int y = 0; y < size; y++)
    for (int x = 0; x < size; x++) {
      int dx = 2 * x + 1 - size, dy = 2 * y + 1 - size; /* doubled, centred */
      int inside = dx * dx + dy * dy <= 4 * r * r;
      GLubyte* t = &rgba[4 * (y * size + x)];
      t[0] = inside ? 255 : background[0];
      t[1] = inside ? 255 : background[1];
      t[2] = inside ? 255 : background[2];
      t[3] = inside ? 255 : 0;
    }
}

void texture_bricks_rgb(GLubyte* rgb, int size, int rows) {
  int brick_h = size / rows, brick_w = 2 * brick_h;
  for (int y = 0; y < size; y++) {
    int row = y / brick_h;
    int shift = (row & 1) ? brick_w / 2 : 0;
    for (int x = 0; x < size; x++) {
      int in_mortar = (y % brick_h) < 2 || ((x + shift) % brick_w) < 2;
      GLubyte* t = &rgb[3 * (y * size + x)];
      if (in_mortar) {
        t[0] = t[1] = t[2] = 200;
      } else {
        int shade = ((x + shift) / brick_w * 37 + row * 53) % 40; /* vary bricks a little */
        t[0] = (GLubyte)(150 + shade);
        t[1] = (GLubyte)(60 + shade / 2);
        t[2] = (GLubyte)(40 + shade / 4);
      }
    }
  }
}
