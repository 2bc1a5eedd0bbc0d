/*
 * fog.c - scene-fog: the three fixed-function fog modes.
 *
 * Three viewports, one above the other, look down the same avenue of lit spheres and
 * cubes receding into the distance, with the fog colour equal to the clear
 * colour so far objects fade into the background:
 *   top:    GL_LINEAR, f = (end - z) / (end - start), start 4, end 22
 *   middle: GL_EXP,    f = exp(-density z),   density 0.12
 *   bottom: GL_EXP2,   f = exp(-(density z)^2), density 0.09
 * The camera moves slowly forward with the frame number.
 */
#include "common/scene.h"

#include <GL/glu.h>
#include <GL/glut.h>

static const GLfloat fog_colour[4] = {0.6f, 0.65f, 0.7f, 1.0f};

static void avenue(void) {
  for (int i = 0; i < 10; i++) {
    for (int side = -1; side <= 1; side += 2) {
      glPushMatrix();
      glTranslatef(1.5f * (float)side, 0.0f, -3.0f * (float)i);
      if ((i + (side > 0)) % 2 == 0) {
        glColor3f(0.8f, 0.2f, 0.2f);
        glutSolidSphere(0.6, 20, 10);
      } else {
        glColor3f(0.2f, 0.4f, 0.9f);
        glutSolidCube(1.0);
      }
      glPopMatrix();
    }
  }
  /* The road. */
  glNormal3f(0.0f, 1.0f, 0.0f);
  glColor3f(0.35f, 0.35f, 0.3f);
  glBegin(GL_QUADS);
  glVertex3f(-3.0f, -0.7f, 3.0f);
  glVertex3f(3.0f, -0.7f, 3.0f);
  glVertex3f(3.0f, -0.7f, -30.0f);
  glVertex3f(-3.0f, -0.7f, -30.0f);
  glEnd();
}

static void init(void) {
  static const GLfloat light[4] = {0.3f, 1.0f, 0.5f, 0.0f};
  glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], fog_colour[3]);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fog_colour);
  glHint(GL_FOG_HINT, GL_DONT_CARE);
}

static void draw(int frame) {
  int w = scene_width(), h = scene_height() / 3;
  glViewport(0, 0, w, scene_height());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int mode = 0; mode < 3; mode++) {
    glViewport(0, (2 - mode) * h, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (double)w / (double)h, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0 - 0.2 * frame, 0.0, 0.0, -8.0 - 0.2 * frame, 0.0, 1.0, 0.0);
    if (mode == 0) {
      glFogi(GL_FOG_MODE, GL_LINEAR);
      glFogf(GL_FOG_START, 4.0f);
      glFogf(GL_FOG_END, 22.0f);
    } else if (mode == 1) {
      glFogi(GL_FOG_MODE, GL_EXP);
      glFogf(GL_FOG_DENSITY, 0.12f);
    } else {
      glFogi(GL_FOG_MODE, GL_EXP2);
      glFogf(GL_FOG_DENSITY, 0.09f);
    }
    avenue();
  }
}

int main(int argc, char** argv) {
  static const Scene scene = {"fog", 0, init, draw};
  return scene_main(argc, argv, &scene);
}
