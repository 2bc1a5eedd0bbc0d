/*
 * picking.c - scene-picking: selecting objects with glRenderMode(GL_SELECT).
 *
 * A grid of 4x3 objects, each drawn with its own name (glLoadName). Every
 * frame a virtual cursor moves to a new place chosen from the frame number
 * (over an object, or every fourth frame over empty background).
 * To find what is under it, the scene is drawn a second time in selection
 * mode: glSelectBuffer, glRenderMode(GL_SELECT), glInitNames/glPushName,
 * and gluPickMatrix(x, y, 5, 5, viewport) in front of the usual projection so
 * only a 5x5 pixel region around the cursor counts. glRenderMode(GL_RENDER)
 * returns the number of hit records; each is (name count, min z, max z,
 * names...). The hits are printed on stdout, one line per frame:
 *     frame 0 cursor 128,256: 1 hit(s): name 5 z 0.4123..0.4521
 * and the nearest hit is drawn highlighted (yellow) in the normal render.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <stdio.h>

#define COLUMNS 4
#define ROWS 3
#define BUFFER_SIZE 256

/* Centre of object `name` (1..12) in the scene's own coordinates. */
static void object_centre(GLuint name, GLdouble centre[3]) {
  int row = (int)(name - 1) / COLUMNS, column = (int)(name - 1) % COLUMNS;
  centre[0] = -3.0 + 2.0 * column;
  centre[1] = -2.0 + 2.0 * row;
  centre[2] = -0.5 * column;
}

static void objects(GLuint highlighted, GLenum mode) {
  for (int row = 0; row < ROWS; row++)
    for (int column = 0; column < COLUMNS; column++) {
      GLuint name = (GLuint)(row * COLUMNS + column + 1);
      if (mode == GL_SELECT) glLoadName(name);
      glPushMatrix();
      GLdouble centre[3];
      object_centre(name, centre);
      glTranslated(centre[0], centre[1], centre[2]);
      if (name == highlighted) glColor3f(1.0f, 1.0f, 0.2f);
      else glColor3f(0.2f + 0.2f * (float)column, 0.3f, 0.4f + 0.2f * (float)row);
      if ((row + column) % 2) glutSolidSphere(0.7, 20, 10);
      else glutSolidCube(1.1);
      glPopMatrix();
    }
}

static void camera(void) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -10.0f);
  glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
}

static void projection(void) { gluPerspective(45.0, scene_aspect(), 1.0, 30.0); }

/*
 * The cursor in window coordinates (origin bottom left, as gluPickMatrix
 * wants): over the centre of object (5 f mod 12) + 1, except every fourth
 * frame, when it rests on the empty bottom-left corner (no hit).
 */
static void cursor(int frame, int* x, int* y) {
  if (frame % 4 == 3) {
    *x = 10;
    *y = 10;
    return;
  }
  GLdouble model[16], proj[16], centre[3], wx, wy, wz;
  GLint viewport[4];
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  camera();
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  glGetIntegerv(GL_VIEWPORT, viewport);
  object_centre((GLuint)((frame * 5) % 12 + 1), centre);
  gluProject(centre[0], centre[1], centre[2], model, proj, viewport, &wx, &wy, &wz);
  *x = (int)(wx + 0.5);
  *y = (int)(wy + 0.5);
}

/* Draws in selection mode around (x, y); prints the hits, returns the nearest name (0: none). */
static GLuint pick(int frame, int x, int y) {
  GLuint buffer[BUFFER_SIZE];
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(BUFFER_SIZE, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix((GLdouble)x, (GLdouble)y, 5.0, 5.0, viewport);
  projection();
  camera();
  objects(0, GL_SELECT);
  GLint hits = glRenderMode(GL_RENDER);

  printf("frame %d cursor %d,%d: %d hit(s)", frame, x, y, (int)hits);
  GLuint nearest = 0, nearest_z = 0xFFFFFFFFu;
  const GLuint* record = buffer;
  for (GLint i = 0; i < hits; i++) {
    GLuint names = record[0], zmin = record[1], zmax = record[2];
    printf("%s name", i ? "," : ":");
    for (GLuint n = 0; n < names; n++) printf(" %u", record[3 + n]);
    printf(" z %.4f..%.4f", (double)zmin / 4294967295.0, (double)zmax / 4294967295.0);
    if (names > 0 && zmin < nearest_z) {
      nearest_z = zmin;
      nearest = record[3 + names - 1];
    }
    record += 3 + names;
  }
  printf("\n");
  fflush(stdout);
  return nearest;
}

static void init(void) {
  static const GLfloat light[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  glClearColor(0.12f, 0.12f, 0.15f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
}

static void draw(int frame) {
  int x, y;
  glViewport(0, 0, scene_width(), scene_height());
  cursor(frame, &x, &y);
  GLuint picked = pick(frame, x, y);

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  camera();
  objects(picked, GL_RENDER);

  /* The cursor: a small cross in window coordinates. */
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, (double)scene_width(), 0.0, (double)scene_height(), -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex2f((float)x - 8.0f, (float)y + 0.5f);
  glVertex2f((float)x + 9.0f, (float)y + 0.5f);
  glVertex2f((float)x + 0.5f, (float)y - 8.0f);
  glVertex2f((float)x + 0.5f, (float)y + 9.0f);
  glEnd();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
}

int main(int argc, char** argv) {
  static const Scene scene = {"picking", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
