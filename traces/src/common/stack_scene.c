/*
 * stack_scene.c - the positioning scene: three objects, each placed with its
 * own glTranslatef/glRotatef inside glPushMatrix/glPopMatrix, after one
 * glTranslatef(0,0,-15) that moves the whole scene away from the eye.
 *
 *   - the OBJ mesh (traces/assets/house.obj) at (2,-2,-5), rotated -100 about y, red
 *   - glutSolidTeapot at (-1,1,-5), rotated -30 about y and -10 about z, dark green
 *   - glutSolidCone(0.5,1,30,30) at (-0.5,-0.5,4), rotated -70 about x, blue
 *
 * Lighting is on with GL_COLOR_MATERIAL, so the glColor3f of each object
 * becomes its ambient and diffuse material.
 */
#include "stack_scene.h"

#include "obj.h"

#include <GL/freeglut.h>
#include <stdio.h>

static ObjMesh mesh;

int stack_scene_init(void) {
  if (!obj_load(asset_path("house.obj"), &mesh)) return 0;

  static const GLfloat light_position[4] = {1.0f, 2.0f, 3.0f, 0.0f}; /* directional */
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};

  glClearColor(0.85f, 0.85f, 0.9f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position); /* fixed in eye space */
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  return 1;
}

void stack_scene_draw(void) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -15.0f);

  glPushMatrix(); /* the mesh */
  glTranslatef(2.0f, -2.0f, -5.0f);
  glRotatef(-100.0f, 0.0f, 1.0f, 0.0f);
  glColor3f(1.0f, 0.0f, 0.0f);
  obj_draw(&mesh);
  glPopMatrix();

  glPushMatrix(); /* the teapot */
  glTranslatef(-1.0f, 1.0f, -5.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(-10.0f, 0.0f, 0.0f, 1.0f);
  glColor3f(0.0f, 0.5f, 0.0f);
  glutSolidTeapot(1.0);
  glPopMatrix();

  glPushMatrix(); /* the cone */
  glTranslatef(-0.5f, -0.5f, 4.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glutSolidCone(0.5, 1.0, 30, 30);
  glPopMatrix();
}
