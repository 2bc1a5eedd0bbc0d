/*
 * lighting.c - scene-lighting: the fixed-function Phong lighting model.
 *
 * Six viewports (3 columns x 2 rows), each a small lesson:
 * *  top left:     a directional light (w = 0) on three spheres whose
 *                 materials differ only in shininess (5, 30, 120)
 *   top middle:   a point light (w = 1) with attenuation, orbiting a sphere
 *   top right:    a spot light (cutoff 25, exponent 8) sweeping a finely
 *                 tessellated floor and a sphere
 *   bottom left:  all eight lights at once, each a different colour, on the
 *                 teapot
 *   bottom middle and right: one coarse sphere with GL_FLAT, then GL_SMOOTH
 * glColor3f(1,0,1) is called before every object while GL_COLOR_MATERIAL is
 * off: with lighting on it is ignored, and no object turns magenta.
 * The lights move with the frame number.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static const GLfloat black[4] = {0, 0, 0, 1};
static const GLfloat white[4] = {1, 1, 1, 1};

static void material(float r, float g, float b, float shininess) {
  GLfloat ambient[4] = {0.2f * r, 0.2f * g, 0.2f * b, 1};
  GLfloat diffuse[4] = {r, g, b, 1};
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, shininess);
  glColor3f(1, 0, 1); /* ignored: lighting is on and GL_COLOR_MATERIAL is off */
}

/* Turns every light off and resets light 0 to a plain white light. */
static void reset_lights(void) {
  for (int i = 0; i < 8; i++) glDisable(GL_LIGHT0 + i);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
  glEnable(GL_LIGHT0);
}

static void viewport(int column, int row) {
  int w = scene_width() / 3, h = scene_height() / 2;
  glViewport(column * w, (1 - row) * h, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 1.5, 6, 0, 0, 0, 0, 1, 0);
}

static void directional_light(float angle) {
  viewport(0, 0);
  reset_lights();
  GLfloat direction[4] = {sinf(angle), 0.8f, cosf(angle), 0.0f}; /* w = 0: at infinity */
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  const float shininess[3] = {5, 30, 120};
  for (int i = 0; i < 3; i++) {
    glPushMatrix();
    glTranslatef(-0.95f + 0.95f * (float)i, 0, 0);
    material(0.8f, 0.3f, 0.1f, shininess[i]);
    glutSolidSphere(0.42, 32, 16);
    glPopMatrix();
  }
}

static void point_light(float angle) {
  viewport(1, 0);
  reset_lights();
  GLfloat position[4] = {2.0f * sinf(angle), 1.0f, 2.0f * cosf(angle), 1.0f}; /* w = 1: a point */
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
  material(0.2f, 0.5f, 0.9f, 60);
  glutSolidSphere(1.2, 32, 16);
  /* Mark the light with an unlit little cube. */
  glDisable(GL_LIGHTING);
  glColor3f(1, 1, 0.6f);
  glPushMatrix();
  glTranslatef(position[0], position[1], position[2]);
  glutSolidCube(0.15);
  glPopMatrix();
  glEnable(GL_LIGHTING);
}

static void spot_light(float angle) {
  viewport(2, 0);
  reset_lights();
  GLfloat position[4] = {0.0f, 3.0f, 0.0f, 1.0f};
  GLfloat direction[3] = {1.2f * sinf(angle), -3.0f, 1.2f * cosf(angle)};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
  /* Lighting is computed per vertex, so the floor needs many vertices for the spot to show. */
  material(0.7f, 0.7f, 0.7f, 10);
  glMaterialfv(GL_FRONT, GL_SPECULAR, black); /* a matte floor: diffuse only */
  glNormal3f(0, 1, 0);
  for (int z = 0; z < 30; z++) {
    glBegin(GL_QUAD_STRIP);
    for (int x = 0; x <= 30; x++) {
      glVertex3f(-3.0f + 0.2f * (float)x, -1.0f, -3.0f + 0.2f * (float)z);
      glVertex3f(-3.0f + 0.2f * (float)x, -1.0f, -3.0f + 0.2f * (float)(z + 1));
    }
    glEnd();
  }
  material(0.9f, 0.9f, 0.3f, 40);
  glPushMatrix();
  glTranslatef(0.8f, -0.5f, 0.5f);
  glutSolidSphere(0.5, 24, 12);
  glPopMatrix();
}

static void eight_lights(float angle) {
  viewport(0, 1);
  reset_lights();
  static const GLfloat colours[8][4] = {
      {0.6f, 0, 0, 1},    {0, 0.6f, 0, 1},    {0, 0, 0.6f, 1},       {0.6f, 0.6f, 0, 1},
      {0, 0.6f, 0.6f, 1}, {0.6f, 0, 0.6f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.6f, 0.3f, 0, 1},
  };
  for (int i = 0; i < 8; i++) {
    float a = angle + (float)i * 0.785398f;
    GLfloat position[4] = {3.0f * cosf(a), (i & 1) ? 2.0f : -1.0f, 3.0f * sinf(a), 1.0f};
    glLightfv(GL_LIGHT0 + i, GL_POSITION, position);
    glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, colours[i]);
    glLightfv(GL_LIGHT0 + i, GL_SPECULAR, colours[i]);
    glEnable(GL_LIGHT0 + i);
  }
  material(0.9f, 0.9f, 0.9f, 50);
  glutSolidTeapot(1.2);
}

static void shaded_sphere(int column, GLenum model) {
  viewport(column, 1);
  reset_lights();
  static const GLfloat direction[4] = {-1, 1, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glShadeModel(model);
  material(0.3f, 0.8f, 0.3f, 20);
  glutSolidSphere(1.5, 12, 8);
  glShadeModel(GL_SMOOTH);
}

static void init(void) {
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1};
  glClearColor(0.05f, 0.05f, 0.08f, 1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glDisable(GL_COLOR_MATERIAL);
}

static void draw(int frame) {
  float angle = 0.3f * (float)frame;
  glViewport(0, 0, scene_width(), scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  directional_light(angle);
  point_light(angle);
  spot_light(angle);
  eight_lights(angle);
  shaded_sphere(1, GL_FLAT);
  shaded_sphere(2, GL_SMOOTH);
}

int main(int argc, char** argv) {
  static const Scene scene = {"lighting", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
