/*
 * texturing.c - scene-texturing: 2D textures as a GL 1.x course teaches them.
 *
 * A 64x64 RGB checkerboard (power of two, generated in code) is uploaded with
 * glTexImage2D into several texture objects that differ only in their
 * parameters. A 4x3 grid of textured quads, each with glTexCoord2f per vertex:
 *   row 1: GL_NEAREST magnification, GL_LINEAR magnification (both show a
 *          corner of the texture blown up), GL_LINEAR_MIPMAP_LINEAR on a
 *          floor receding into the distance (mipmaps from gluBuild2DMipmaps),
 *          and the same floor with GL_NEAREST (it shimmers/aliases)
 *   row 2: the environment modes GL_MODULATE (times the per-vertex colour),
 *          GL_DECAL (an RGBA disc texture over the vertex colour),
 *          GL_REPLACE and GL_BLEND (with GL_TEXTURE_ENV_COLOR)
 *   row 3: texture coordinates from -1 to 2 with GL_REPEAT, with GL_CLAMP,
 *          a gradient texture scrolled by the frame number with GL_REPEAT,
 *          and a quad rotating around its centre
 */
#include "common/scene.h"
#include "common/textures.h"

#include <GL/glu.h>
#include <GL/glut.h>

enum { TEX_NEAREST, TEX_LINEAR, TEX_MIPMAP, TEX_REPEAT, TEX_CLAMP, TEX_DISC, TEX_GRADIENT, TEX_COUNT };
static GLuint textures[TEX_COUNT];

static void upload(GLuint texture, const GLubyte* image, int size, GLenum format, GLint min_filter, GLint mag_filter,
                   GLint wrap) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  glTexImage2D(GL_TEXTURE_2D, 0, format == GL_RGBA ? GL_RGBA : GL_RGB, size, size, 0, format, GL_UNSIGNED_BYTE, image);
}

static void init(void) {
  static GLubyte checker[64 * 64 * 3], disc[64 * 64 * 4], gradient[32 * 32 * 3];
  static const GLubyte red[3] = {200, 30, 30}, cream[3] = {240, 230, 200};
  static const GLubyte blue[3] = {40, 60, 200};
  texture_checkerboard_rgb(checker, 64, 8, red, cream);
  texture_disc_rgba(disc, 64, blue);
  texture_gradient_rgb(gradient, 32, 128);

  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glGenTextures(TEX_COUNT, textures);
  upload(textures[TEX_NEAREST], checker, 64, GL_RGB, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  upload(textures[TEX_LINEAR], checker, 64, GL_RGB, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  upload(textures[TEX_REPEAT], checker, 64, GL_RGB, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  upload(textures[TEX_CLAMP], checker, 64, GL_RGB, GL_LINEAR, GL_LINEAR, GL_CLAMP);
  upload(textures[TEX_DISC], disc, 64, GL_RGBA, GL_LINEAR, GL_LINEAR, GL_CLAMP);
  upload(textures[TEX_GRADIENT], gradient, 32, GL_RGB, GL_LINEAR, GL_LINEAR, GL_REPEAT);

  glBindTexture(GL_TEXTURE_2D, textures[TEX_MIPMAP]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, checker);

  glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
  glEnable(GL_TEXTURE_2D);
}

/* A unit quad centred on (0,0) with texture coordinates s0..s1, t0..t1. */
static void textured_quad(float s0, float t0, float s1, float t1) {
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 1.0f);
  glTexCoord2f(s0, t0);
  glVertex2f(-0.42f, -0.42f);
  glColor3f(1.0f, 1.0f, 0.3f);
  glTexCoord2f(s1, t0);
  glVertex2f(0.42f, -0.42f);
  glColor3f(0.3f, 1.0f, 1.0f);
  glTexCoord2f(s1, t1);
  glVertex2f(0.42f, 0.42f);
  glColor3f(1.0f, 0.3f, 1.0f);
  glTexCoord2f(s0, t1);
  glVertex2f(-0.42f, 0.42f);
  glEnd();
}

/* A floor seen at a grazing angle: the texture repeats 4 times across, 16 times into the distance. */
static void receding_floor(void) {
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  glTexCoord2f(0, 0);
  glVertex3f(-0.45f, -0.45f, 0.0f);
  glTexCoord2f(4, 0);
  glVertex3f(0.45f, -0.45f, 0.0f);
  glTexCoord2f(4, 16);
  glVertex3f(1.5f, 1.2f, -3.0f);
  glTexCoord2f(0, 16);
  glVertex3f(-1.5f, 1.2f, -3.0f);
  glEnd();
}

static void cell(int column, int row) {
  int w = scene_width() / 4, h = scene_height() / 3;
  glViewport(column * w, (2 - row) * h, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.25, 0.25, -0.25, 0.25, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -1.0f);
}

static void draw(int frame) {
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  /* Row 1: filtering. */
  cell(0, 0);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_NEAREST]);
  textured_quad(0.0f, 0.0f, 0.3f, 0.3f);
  cell(1, 0);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_LINEAR]);
  textured_quad(0.0f, 0.0f, 0.3f, 0.3f);
  cell(2, 0);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_MIPMAP]);
  receding_floor();
  cell(3, 0);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_NEAREST]);
  receding_floor();

  /* Row 2: texture environment modes. */
  static const GLfloat env_colour[4] = {0.1f, 0.9f, 0.2f, 1.0f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  static const GLint modes[4] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND};
  for (int i = 0; i < 4; i++) {
    cell(i, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[i]);
    glBindTexture(GL_TEXTURE_2D, textures[modes[i] == GL_DECAL ? TEX_DISC : TEX_LINEAR]);
    textured_quad(0.0f, 0.0f, 1.0f, 1.0f);
  }

  /* Row 3: coordinates outside [0,1], scrolling and rotation. */
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(0, 2);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_REPEAT]);
  textured_quad(-1.0f, -1.0f, 2.0f, 2.0f);
  cell(1, 2);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_CLAMP]);
  textured_quad(-1.0f, -1.0f, 2.0f, 2.0f);
  cell(2, 2);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_GRADIENT]);
  float scroll = 0.125f * (float)frame;
  textured_quad(scroll, 0.0f, scroll + 2.0f, 2.0f);
  cell(3, 2);
  glRotatef(10.0f * (float)frame, 0.0f, 0.0f, 1.0f);
  glBindTexture(GL_TEXTURE_2D, textures[TEX_MIPMAP]);
  textured_quad(0.0f, 0.0f, 1.0f, 1.0f);
}

int main(int argc, char** argv) {
  static const Scene scene = {"texturing", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
