/*
 * bump.c - scene-bump: DOT3 bump mapping with texture combiners (GL 1.3).
 *
 * A normal map is generated in code from a height field of round bumps on an
 * 8x8 grid: each texel stores its surface normal n as the colour
 * (n + 1) / 2. The quads lie in the xy plane facing +z, with s along x and t
 * along y, so tangent space and object space coincide and the light vector
 * needs no extra transform. For every vertex of a finely subdivided quad the
 * vector to the light, normalized and encoded the same way, is sent as the
 * primary colour. Texture unit 0 then computes N.L per pixel:
 *     GL_COMBINE, GL_COMBINE_RGB = GL_DOT3_RGB,
 *     GL_SOURCE0_RGB = GL_TEXTURE, GL_SOURCE1_RGB = GL_PRIMARY_COLOR
 * Left quad: the N.L intensity alone. Right quad: texture unit 1 multiplies
 * it with a checkerboard base texture (GL_MODULATE). The point light circles
 * over the quads with the frame number; a small yellow square marks it.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "common/scene.h"
#include "common/textures.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

#define MAP_SIZE 64
#define CELL 8
#define GRID 16

static GLuint normal_map, base_texture;

static float height(int x, int y) {
  /* A dome of radius 3.5 texels in each 8x8 cell. */
  float cx = (float)(x % CELL) - 3.5f, cy = (float)(y % CELL) - 3.5f;
  float d2 = cx * cx + cy * cy, r2 = 3.5f * 3.5f;
  return d2 < r2 ? sqrtf(r2 - d2) : 0.0f;
}

static void build_normal_map(GLubyte* rgb) {
  for (int y = 0; y < MAP_SIZE; y++)
    for (int x = 0; x < MAP_SIZE; x++) {
      /* Central differences, wrapping at the edges (the map tiles). */
      float dx = height((x + 1) % MAP_SIZE, y) - height((x + MAP_SIZE - 1) % MAP_SIZE, y);
      float dy = height(x, (y + 1) % MAP_SIZE) - height(x, (y + MAP_SIZE - 1) % MAP_SIZE);
      float n[3] = {-0.5f * dx, -0.5f * dy, 1.0f};
      float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      GLubyte* t = &rgb[3 * (y * MAP_SIZE + x)];
      for (int k = 0; k < 3; k++) t[k] = (GLubyte)(127.5f * (n[k] / len + 1.0f) + 0.5f);
    }
}

static GLuint make_texture(const GLubyte* rgb) {
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, MAP_SIZE, MAP_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  return texture;
}

static void init(void) {
  static GLubyte normals[MAP_SIZE * MAP_SIZE * 3], base[MAP_SIZE * MAP_SIZE * 3];
  static const GLubyte light[3] = {230, 210, 170}, dark[3] = {120, 140, 200};
  build_normal_map(normals);
  texture_checkerboard_rgb(base, MAP_SIZE, 2 * CELL, light, dark);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  normal_map = make_texture(normals);
  base_texture = make_texture(base);
  glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
}

/* Unit 0: N.L from the normal map and the primary colour. */
static void setup_dot3_unit(void) {
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, normal_map);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
}

/* A 2x2 quad centred at (cx, 0, 0) as a GRID x GRID mesh, light vector per vertex. */
static void bumped_quad(float cx, const float light[3]) {
  for (int j = 0; j < GRID; j++) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= GRID; i++) {
      for (int k = 1; k >= 0; k--) {
        float s = (float)i / GRID, t = (float)(j + k) / GRID;
        float p[3] = {cx - 1.0f + 2.0f * s, -1.0f + 2.0f * t, 0.0f};
        float l[3] = {light[0] - p[0], light[1] - p[1], light[2] - p[2]};
        float len = sqrtf(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
        glColor3f(0.5f * l[0] / len + 0.5f, 0.5f * l[1] / len + 0.5f, 0.5f * l[2] / len + 0.5f);
        glMultiTexCoord2f(GL_TEXTURE0, s, t);
        glMultiTexCoord2f(GL_TEXTURE1, s, t);
        glVertex3fv(p);
      }
    }
    glEnd();
  }
}

static void draw(int frame) {
  float a = 0.35f * (float)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.4 * scene_aspect(), 2.4 * scene_aspect(), -2.4, 2.4, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  float left_light[3] = {-1.1f + 0.9f * cosf(a), 0.9f * sinf(a), 0.8f};
  float right_light[3] = {1.1f + 0.9f * cosf(a), 0.9f * sinf(a), 0.8f};

  setup_dot3_unit();
  bumped_quad(-1.1f, left_light);

  glActiveTexture(GL_TEXTURE1); /* unit 1: times the base texture */
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, base_texture);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  bumped_quad(1.1f, right_light);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);

  /* Mark the lights. */
  glPointSize(6.0f);
  glColor3f(1.0f, 1.0f, 0.2f);
  glBegin(GL_POINTS);
  glVertex3f(left_light[0], left_light[1], 1.0f);
  glVertex3f(right_light[0], right_light[1], 1.0f);
  glEnd();
  glPointSize(1.0f);
}

int main(int argc, char** argv) {
  static const Scene scene = {"bump", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
