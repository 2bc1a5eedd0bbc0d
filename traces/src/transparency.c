/*
 * transparency.c - scene-transparency: alpha blending and the two-pass
 * technique for mixing opaque and transparent objects.
 *
 * Blending uses glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), which is
 * order dependent, so the scene is drawn in two passes:
 *   1. everything, with glAlphaFunc(GL_EQUAL, 1): only fully opaque
 *      fragments pass, and they write depth as usual;
 *   2. the transparent objects again, sorted back to front by their eye
 *      space depth, with glAlphaFunc(GL_LESS, 1), blending on and
 *      glDepthMask(GL_FALSE) so they do not hide one another but are still
 *      hidden behind opaque objects.
 * A ring of objects turns with the frame number: two opaque ones (a teapot,
 * a cube) and four transparent spheres/cubes of alpha 0.4..0.7. Lighting with
 * GL_COLOR_MATERIAL; the lit alpha is the diffuse material alpha.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

typedef struct Object {
  float angle; /* position on the ring, degrees */
  float colour[4];
  int shape;   /* 0 sphere, 1 cube, 2 teapot */
  float eye_z; /* filled in per frame for sorting */
} Object;

static Object objects[6] = {
    {0, {0.9f, 0.8f, 0.2f, 1.0f}, 2, 0},   {60, {0.2f, 0.4f, 1.0f, 0.5f}, 0, 0},  {120, {1.0f, 0.2f, 0.2f, 0.6f}, 1, 0},
    {180, {0.8f, 0.8f, 0.8f, 1.0f}, 1, 0}, {240, {0.2f, 1.0f, 0.3f, 0.4f}, 0, 0}, {300, {1.0f, 0.4f, 1.0f, 0.7f}, 0, 0},
};

static float ring_rotation;

static void place(const Object* o) {
  glLoadIdentity();
  glTranslatef(0.0f, -0.5f, -8.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(ring_rotation + o->angle, 0.0f, 1.0f, 0.0f);
  glTranslatef(2.2f, 0.0f, 0.0f);
}

static void draw_object(const Object* o) {
  place(o);
  glColor4fv(o->colour);
  if (o->shape == 0) glutSolidSphere(0.9, 32, 16);
  else if (o->shape == 1) glutSolidCube(1.3);
  else glutSolidTeapot(0.8);
}

/* Eye-space z of an object's centre: the modelview matrix's translation. */
static float eye_depth(const Object* o) {
  GLfloat m[16];
  place(o);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  return m[14];
}

static int farther_first(const void* a, const void* b) {
  float za = (*(const Object*const*)a)->eye_z, zb = (*(const Object*const*)b)->eye_z;
  return za < zb ? -1 : za > zb ? 1 : 0; /* more negative z is farther away */
}

static void init(void) {
  static const GLfloat light[4] = {1.0f, 2.0f, 2.0f, 0.0f};
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void draw(int frame) {
  ring_rotation = 6.0f * (float)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, scene_aspect(), 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);

  /* Floor, opaque. */
  glLoadIdentity();
  glTranslatef(0.0f, -0.5f, -8.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glColor4f(0.5f, 0.45f, 0.4f, 1.0f);
  glBegin(GL_QUADS);
  glVertex3f(-4.0f, -1.0f, 4.0f);
  glVertex3f(4.0f, -1.0f, 4.0f);
  glVertex3f(4.0f, -1.0f, -4.0f);
  glVertex3f(-4.0f, -1.0f, -4.0f);
  glEnd();

  /* Pass 1: opaque fragments only. */
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_EQUAL, 1.0f);
  for (int i = 0; i < 6; i++) draw_object(&objects[i]);

  /* Pass 2: transparent objects, back to front, blended, no depth writes. */
  Object* order[6];
  int count = 0;
  for (int i = 0; i < 6; i++)
    if (objects[i].colour[3] < 1.0f) {
      objects[i].eye_z = eye_depth(&objects[i]);
      order[count++] = &objects[i];
    }
  qsort(order, (size_t)count, sizeof order[0], farther_first);
  glAlphaFunc(GL_LESS, 1.0f);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  for (int i = 0; i < count; i++) draw_object(order[i]);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_ALPHA_TEST);
}

int main(int argc, char** argv) {
  static const Scene scene = {"transparency", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
