/*
 * gears.c - scene-gears: three meshing gears compiled into display lists,
 * in the spirit of the classic glxgears demo (this is an independent
 * implementation).
 *
 * Each gear is built once at start-up inside glNewList(GL_COMPILE) ...
 * glEndList() from quads: the two faces, the outer toothed rim and the inner
 * hole. Every frame only calls glCallList three times with different
 * transforms; the big gear turns 2 degrees per frame and the small ones
 * twice as fast the other way. Flat shading, one directional light.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

#define PI 3.14159265358979f

static GLuint gear_lists;
static float phase_b, phase_c; /* degrees that make the small gears mesh */

/*
 * Tooth profile: within each tooth period the rim is at the root radius,
 * rises to the tip, stays there and falls back, at 0, 1/4, 1/2 and 3/4 of the
 * period. A tooth's centre is at 3/8 of its period.
 */
static void profile_point(int k, int teeth, float root, float tip, float* x, float* y) {
  static const float fraction[4] = {0.0f, 0.25f, 0.5f, 0.75f};
  static const int at_tip[4] = {0, 1, 1, 0};
  float step = 2.0f * PI / (float)teeth;
  float angle = step * ((float)(k / 4) + fraction[k % 4]);
  float r = at_tip[k % 4] ? tip : root;
  *x = r * cosf(angle);
  *y = r * sinf(angle);
}

static void build_gear(float hole, float pitch, float width, int teeth, float depth) {
  float root = pitch - depth / 2.0f, tip = pitch + depth / 2.0f;
  float front = width / 2.0f, back = -width / 2.0f;
  int points = 4 * teeth;

  /* Faces: one quad per profile segment, from the hole out to the rim. */
  for (int side = 0; side < 2; side++) {
    float z = side == 0 ? front : back;
    glNormal3f(0.0f, 0.0f, side == 0 ? 1.0f : -1.0f);
    glBegin(GL_QUADS);
    for (int k = 0; k < points; k++) {
      float x0, y0, x1, y1;
      profile_point(k, teeth, root, tip, &x0, &y0);
      profile_point(k + 1, teeth, root, tip, &x1, &y1);
      float a0 = atan2f(y0, x0), a1 = atan2f(y1, x1);
      float hx0 = hole * cosf(a0), hy0 = hole * sinf(a0);
      float hx1 = hole * cosf(a1), hy1 = hole * sinf(a1);
      if (side == 0) { /* counter-clockwise seen from +z */
        glVertex3f(hx0, hy0, z);
        glVertex3f(x0, y0, z);
        glVertex3f(x1, y1, z);
        glVertex3f(hx1, hy1, z);
      } else { /* counter-clockwise seen from -z */
        glVertex3f(hx1, hy1, z);
        glVertex3f(x1, y1, z);
        glVertex3f(x0, y0, z);
        glVertex3f(hx0, hy0, z);
      }
    }
    glEnd();
  }

  /* The toothed rim: each profile segment swept from front to back. */
  glBegin(GL_QUADS);
  for (int k = 0; k < points; k++) {
    float x0, y0, x1, y1;
    profile_point(k, teeth, root, tip, &x0, &y0);
    profile_point(k + 1, teeth, root, tip, &x1, &y1);
    float dx = x1 - x0, dy = y1 - y0, len = sqrtf(dx * dx + dy * dy);
    glNormal3f(dy / len, -dx / len, 0.0f); /* the segment turned right: outwards */
    glVertex3f(x0, y0, back);
    glVertex3f(x1, y1, back);
    glVertex3f(x1, y1, front);
    glVertex3f(x0, y0, front);
  }
  glEnd();

  /* The hole: a cylinder whose normals point to the axis. */
  glBegin(GL_QUADS);
  for (int k = 0; k < points; k++) {
    float a0 = 2.0f * PI * (float)k / (float)points, a1 = 2.0f * PI * (float)(k + 1) / (float)points;
    glNormal3f(-cosf(a0), -sinf(a0), 0.0f);
    glVertex3f(hole * cosf(a0), hole * sinf(a0), front);
    glVertex3f(hole * cosf(a1), hole * sinf(a1), front);
    glVertex3f(hole * cosf(a1), hole * sinf(a1), back);
    glVertex3f(hole * cosf(a0), hole * sinf(a0), back);
  }
  glEnd();
}

static void compile_gear(GLuint list, const GLfloat colour[4], float hole, float pitch, float width, int teeth) {
  glNewList(list, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
  build_gear(hole, pitch, width, teeth, 0.7f);
  glEndList();
}

/*
 * The rotation (degrees) of a small gear (10 teeth) placed in direction phi
 * from the big one (20 teeth) so that a tooth of the big gear sits in a gap
 * of the small one at the point where they touch.
 */
static float meshing_phase(float phi) {
  float step_big = 2.0f * PI / 20.0f, step_small = 2.0f * PI / 10.0f;
  float offset = phi + PI - step_small * (0.875f + 0.375f - phi / step_big);
  return offset * 180.0f / PI;
}

static void init(void) {
  static const GLfloat light[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
  static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glEnable(GL_NORMALIZE);

  gear_lists = glGenLists(3);
  compile_gear(gear_lists + 0, red, 1.0f, 4.0f, 1.0f, 20);
  compile_gear(gear_lists + 1, green, 0.5f, 2.0f, 2.0f, 10);
  compile_gear(gear_lists + 2, blue, 1.3f, 2.0f, 0.5f, 10);
  phase_b = meshing_phase(0.0f);
  phase_c = meshing_phase(PI / 2.0f);
}

static void place_gear(GLuint list, float x, float y, float angle) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(angle, 0.0f, 0.0f, 1.0f);
  glCallList(list);
  glPopMatrix();
}

static void draw(int frame) {
  float angle = 2.0f * (float)frame;
  double h = (double)scene_height() / (double)scene_width();

  glViewport(0, 0, scene_width(), scene_height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -h, h, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);

  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glTranslatef(1.0f, -1.0f, 0.0f); /* roughly centre the group of gears */
  place_gear(gear_lists + 0, -3.0f, -2.0f, angle);
  place_gear(gear_lists + 1, 3.1f, -2.0f, phase_b - 2.0f * angle);
  place_gear(gear_lists + 2, -3.0f, 4.1f, phase_c - 2.0f * angle);
  glPopMatrix();
}

int main(int argc, char** argv) {
  static const Scene scene = {"gears", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
