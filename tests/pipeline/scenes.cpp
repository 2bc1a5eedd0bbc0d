#include "scenes.h"

#include <cmath>

namespace {

constexpr float kPi = 3.14159265358979f;

void sphere(const GLApi& gl, float r, int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    float t0 = kPi * i / stacks - kPi / 2, t1 = kPi * (i + 1) / stacks - kPi / 2;
    gl.glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      float p = 2 * kPi * j / slices;
      float x1 = std::cos(t1) * std::cos(p), y1 = std::sin(t1), z1 = std::cos(t1) * std::sin(p);
      float x0 = std::cos(t0) * std::cos(p), y0 = std::sin(t0), z0 = std::cos(t0) * std::sin(p);
      gl.glNormal3f(x1, y1, z1);
      gl.glVertex3f(r * x1, r * y1, r * z1);
      gl.glNormal3f(x0, y0, z0);
      gl.glVertex3f(r * x0, r * y0, r * z0);
    }
    gl.glEnd();
  }
}

// Cone along +z, base radius r at z = 0, apex at z = h.
void cone(const GLApi& gl, float r, float h, int slices) {
  float len = std::sqrt(r * r + h * h);
  gl.glBegin(GL_TRIANGLES);
  for (int j = 0; j < slices; ++j) {
    float p0 = 2 * kPi * j / slices, p1 = 2 * kPi * (j + 1) / slices, pm = (p0 + p1) / 2;
    gl.glNormal3f(std::cos(pm) * h / len, std::sin(pm) * h / len, r / len);
    gl.glVertex3f(0, 0, h);
    gl.glNormal3f(std::cos(p0) * h / len, std::sin(p0) * h / len, r / len);
    gl.glVertex3f(r * std::cos(p0), r * std::sin(p0), 0);
    gl.glNormal3f(std::cos(p1) * h / len, std::sin(p1) * h / len, r / len);
    gl.glVertex3f(r * std::cos(p1), r * std::sin(p1), 0);
  }
  gl.glEnd();
  gl.glBegin(GL_TRIANGLE_FAN);
  gl.glNormal3f(0, 0, -1);
  gl.glVertex3f(0, 0, 0);
  for (int j = slices; j >= 0; --j) {
    float p = 2 * kPi * j / slices;
    gl.glVertex3f(r * std::cos(p), r * std::sin(p), 0);
  }
  gl.glEnd();
}

// Grid in the y = 0 plane, normal +y, from -s..s with n x n quads.
void mesh(const GLApi& gl, float s, int n) {
  gl.glNormal3f(0, 1, 0);
  for (int i = 0; i < n; ++i) {
    gl.glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= n; ++j) {
      float x = -s + 2 * s * j / n;
      gl.glVertex3f(x, 0, -s + 2 * s * i / n);
      gl.glVertex3f(x, 0, -s + 2 * s * (i + 1) / n);
    }
    gl.glEnd();
  }
}

void cube(const GLApi& gl, float s) {
  static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  gl.glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    // two tangents with t1 x t2 = n, so the quad is counter-clockwise seen from outside
    float a[3] = {n[f][1], n[f][2], n[f][0]};
    float b[3] = {n[f][1] * a[2] - n[f][2] * a[1], n[f][2] * a[0] - n[f][0] * a[2], n[f][0] * a[1] - n[f][1] * a[0]};
    gl.glColor3fv(c[f]);
    gl.glNormal3f(n[f][0], n[f][1], n[f][2]);
    const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k)
      gl.glVertex3f(s * (n[f][0] + su[k] * a[0] + sv[k] * b[0]), s * (n[f][1] + su[k] * a[1] + sv[k] * b[1]),
                    s * (n[f][2] + su[k] * a[2] + sv[k] * b[2]));
  }
  gl.glEnd();
}

void ortho_pixels(const GLApi& gl, int w, int h) { pixel_projection(gl, w, h); }

void perspective(const GLApi& gl, int w, int h, float fovy_half_tan = 0.5f) {
  gl.glViewport(0, 0, w, h);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  float a = float(w) / h;
  gl.glFrustum(-fovy_half_tan * a, fovy_half_tan * a, -fovy_half_tan, fovy_half_tan, 1, 30);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
}

// ---- scenes -----------------------------------------------------------------

void scene_primitives(const GLApi& gl, int w, int h) {
  ortho_pixels(gl, w, h);
  gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glShadeModel(GL_SMOOTH);
  // 5 columns x 2 rows of 40x40 cells with a 4 px margin; one mode each
  auto cell = [&](int i, float* x0, float* y0) {
    *x0 = 4.0f + (i % 5) * 44.0f;
    *y0 = 4.0f + (i / 5) * 50.0f;
  };
  float x, y;
  cell(0, &x, &y);  // points
  gl.glPointSize(3);
  gl.glBegin(GL_POINTS);
  for (int k = 0; k < 16; ++k) {
    gl.glColor3f(k / 15.0f, 1 - k / 15.0f, 0.5f);
    gl.glVertex2f(x + 4 + (k % 4) * 10.3f, y + 4 + (k / 4) * 10.3f);
  }
  gl.glEnd();
  gl.glPointSize(1);
  cell(1, &x, &y);  // lines
  gl.glBegin(GL_LINES);
  for (int k = 0; k < 6; ++k) {
    gl.glColor3f(1, k / 5.0f, 0);
    gl.glVertex2f(x + 1.3f, y + 2.2f + k * 7);
    gl.glColor3f(0, k / 5.0f, 1);
    gl.glVertex2f(x + 38.6f, y + 5.1f + k * 6);
  }
  gl.glEnd();
  cell(2, &x, &y);  // line strip
  gl.glBegin(GL_LINE_STRIP);
  for (int k = 0; k < 8; ++k) {
    gl.glColor3f(k / 7.0f, 0.3f, 1 - k / 7.0f);
    gl.glVertex2f(x + 2.5f + k * 5, y + 2.5f + (k & 1) * 34.2f);
  }
  gl.glEnd();
  cell(3, &x, &y);  // line loop
  gl.glBegin(GL_LINE_LOOP);
  for (int k = 0; k < 7; ++k) {
    float a = 2 * kPi * k / 7;
    gl.glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.2f);
    gl.glVertex2f(x + 20 + 17.3f * std::cos(a), y + 20 + 17.3f * std::sin(a));
  }
  gl.glEnd();
  cell(4, &x, &y);  // triangles
  gl.glBegin(GL_TRIANGLES);
  gl.glColor3f(1, 0, 0);
  gl.glVertex2f(x + 1, y + 1);
  gl.glColor3f(0, 1, 0);
  gl.glVertex2f(x + 39, y + 3);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(x + 15, y + 38);
  gl.glColor3f(1, 1, 0);
  gl.glVertex2f(x + 38, y + 10);
  gl.glColor3f(0, 1, 1);
  gl.glVertex2f(x + 39, y + 39);
  gl.glColor3f(1, 0, 1);
  gl.glVertex2f(x + 22, y + 39);
  gl.glEnd();
  cell(5, &x, &y);  // triangle strip
  gl.glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k < 8; ++k) {
    gl.glColor3f(k / 7.0f, 1 - k / 7.0f, (k & 1) ? 1.0f : 0.0f);
    gl.glVertex2f(x + 1 + k * 5.4f, y + 1 + (k & 1) * 37.5f);
  }
  gl.glEnd();
  cell(6, &x, &y);  // triangle fan
  gl.glBegin(GL_TRIANGLE_FAN);
  gl.glColor3f(1, 1, 1);
  gl.glVertex2f(x + 20, y + 20);
  for (int k = 0; k <= 6; ++k) {
    float a = 2 * kPi * k / 6 + 0.3f;
    gl.glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.5f);
    gl.glVertex2f(x + 20 + 19 * std::cos(a), y + 20 + 19 * std::sin(a));
  }
  gl.glEnd();
  cell(7, &x, &y);  // quads
  gl.glBegin(GL_QUADS);
  gl.glColor3f(1, 0, 0);
  gl.glVertex2f(x + 1, y + 1);
  gl.glColor3f(1, 0, 0);
  gl.glVertex2f(x + 18, y + 2);
  gl.glColor3f(1, 0, 0);
  gl.glVertex2f(x + 19, y + 19);
  gl.glColor3f(1, 0, 0);
  gl.glVertex2f(x + 2, y + 18);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(x + 21, y + 21);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(x + 39, y + 21);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(x + 39, y + 39);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(x + 21, y + 39);
  gl.glEnd();
  cell(8, &x, &y);  // quad strip
  gl.glBegin(GL_QUAD_STRIP);
  for (int k = 0; k < 5; ++k) {
    gl.glColor3f(0.2f, k / 4.0f, 1 - k / 4.0f);
    gl.glVertex2f(x + 1 + k * 9.5f, y + 1);
    gl.glVertex2f(x + 1 + k * 9.5f, y + 39);
  }
  gl.glEnd();
  cell(9, &x, &y);  // polygon
  gl.glBegin(GL_POLYGON);
  for (int k = 0; k < 9; ++k) {
    float a = 2 * kPi * k / 9;
    gl.glColor3f(0.9f, 0.5f + 0.4f * std::sin(a), 0.1f);
    gl.glVertex2f(x + 20 + 19 * std::cos(a), y + 20 + 19 * std::sin(a));
  }
  gl.glEnd();
}

void scene_flat_and_modes(const GLApi& gl, int w, int h) {
  ortho_pixels(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glShadeModel(GL_FLAT);
  gl.glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k < 10; ++k) {
    gl.glColor3f((k % 3) / 2.0f, (k % 4) / 3.0f, (k % 5) / 4.0f);
    gl.glVertex2f(5 + k * 8.0f, 5 + (k & 1) * 40.0f);
  }
  gl.glEnd();
  gl.glBegin(GL_POLYGON);  // provoking vertex: the first
  gl.glColor3f(1, 0.5f, 0);
  gl.glVertex2f(100, 5);
  gl.glColor3f(0, 0, 1);
  gl.glVertex2f(150, 10);
  gl.glColor3f(0, 1, 0);
  gl.glVertex2f(140, 45);
  gl.glEnd();
  gl.glShadeModel(GL_SMOOTH);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.glColor3f(1, 1, 1);
  gl.glBegin(GL_QUADS);
  gl.glVertex2f(10.5f, 60.5f);
  gl.glVertex2f(60.5f, 60.5f);
  gl.glVertex2f(60.5f, 110.5f);
  gl.glVertex2f(10.5f, 110.5f);
  gl.glEnd();
  gl.glBegin(GL_POLYGON);  // edge flags: the edge from the second vertex is hidden
  gl.glColor3f(1, 1, 0);
  gl.glVertex2f(70.5f, 60.5f);
  gl.glEdgeFlag(GL_FALSE);
  gl.glVertex2f(110.5f, 62.5f);
  gl.glEdgeFlag(GL_TRUE);
  gl.glVertex2f(100.5f, 108.5f);
  gl.glEnd();
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.glPointSize(2);
  gl.glColor3f(0, 1, 1);
  gl.glBegin(GL_TRIANGLES);
  gl.glVertex2f(120.5f, 60.5f);
  gl.glVertex2f(155.5f, 65.5f);
  gl.glVertex2f(135.5f, 110.5f);
  gl.glEnd();
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void scene_depth(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClearDepth(1.0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glTranslatef(0, 0, -5);
  // two interpenetrating triangles and a quad behind them
  gl.glBegin(GL_TRIANGLES);
  gl.glColor3f(1, 0, 0);
  gl.glVertex3f(-1.5f, -1, -1);
  gl.glVertex3f(1.5f, -0.5f, 1);
  gl.glVertex3f(0, 1.2f, 0);
  gl.glColor3f(0, 1, 0);
  gl.glVertex3f(-1.5f, -0.5f, 1);
  gl.glVertex3f(1.5f, -1, -1);
  gl.glVertex3f(0.2f, 1.3f, 0.5f);
  gl.glEnd();
  gl.glColor3f(0, 0, 1);
  gl.glRectf(-2, -2, 2, 0);
  gl.glDepthFunc(GL_GREATER);  // draws only where it is farther
  gl.glColor3f(1, 1, 0);
  gl.glBegin(GL_QUADS);
  gl.glVertex3f(-0.5f, 0.5f, -0.5f);
  gl.glVertex3f(0.5f, 0.5f, -0.5f);
  gl.glVertex3f(0.5f, 1.5f, -0.5f);
  gl.glVertex3f(-0.5f, 1.5f, -0.5f);
  gl.glEnd();
  gl.glDepthFunc(GL_LESS);
}

void setup_light0(const GLApi& gl, float x, float y, float z, float w) {
  float pos[4] = {x, y, z, w};
  float white[4] = {1, 1, 1, 1};
  gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  gl.glLightfv(GL_LIGHT0, GL_SPECULAR, white);
}

void scene_positioning(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0.2f, 0.2f, 0.3f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  setup_light0(gl, 1, 2, 3, 0);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  float spec[4] = {0.6f, 0.6f, 0.6f, 1};
  gl.glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  gl.glMaterialf(GL_FRONT, GL_SHININESS, 30);
  gl.glTranslatef(0, -0.5f, -6);
  gl.glRotatef(20, 1, 0, 0);
  gl.glColor3f(0.3f, 0.7f, 0.3f);
  mesh(gl, 3, 12);
  gl.glPushMatrix();
  gl.glTranslatef(-1.2f, 0.8f, 0);
  gl.glColor3f(0.9f, 0.3f, 0.2f);
  sphere(gl, 0.8f, 24, 12);
  gl.glPopMatrix();
  gl.glPushMatrix();
  gl.glTranslatef(1.2f, 0, 0.3f);
  gl.glRotatef(-90, 1, 0, 0);
  gl.glColor3f(0.2f, 0.4f, 0.9f);
  cone(gl, 0.7f, 1.6f, 24);
  gl.glPopMatrix();
}

void scene_lighting(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_NORMALIZE);
  // light 0: directional, light 1: positional with attenuation, light 2: spot
  float dir[4] = {-1, 1, 1, 0}, dim[4] = {0.4f, 0.4f, 0.4f, 1};
  gl.glLightfv(GL_LIGHT0, GL_POSITION, dir);
  gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, dim);
  gl.glLightfv(GL_LIGHT0, GL_SPECULAR, dim);
  gl.glEnable(GL_LIGHT0);
  float p1[4] = {2, 1, -3, 1}, red[4] = {1, 0.2f, 0.2f, 1}, amb[4] = {0.05f, 0.05f, 0.05f, 1};
  gl.glLightfv(GL_LIGHT1, GL_POSITION, p1);
  gl.glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
  gl.glLightfv(GL_LIGHT1, GL_SPECULAR, red);
  gl.glLightfv(GL_LIGHT1, GL_AMBIENT, amb);
  gl.glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
  gl.glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  gl.glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
  gl.glEnable(GL_LIGHT1);
  float p2[4] = {-1, 3, -4, 1}, sd[3] = {0.3f, -1, -0.2f}, green[4] = {0.2f, 1, 0.3f, 1};
  gl.glLightfv(GL_LIGHT2, GL_POSITION, p2);
  gl.glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, sd);
  gl.glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30);
  gl.glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
  gl.glLightfv(GL_LIGHT2, GL_DIFFUSE, green);
  gl.glEnable(GL_LIGHT2);
  float mspec[4] = {0.8f, 0.8f, 0.8f, 1}, mdiff[4] = {0.7f, 0.7f, 0.7f, 1};
  gl.glMaterialfv(GL_FRONT, GL_SPECULAR, mspec);
  gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, mdiff);
  gl.glMaterialf(GL_FRONT, GL_SHININESS, 50);
  gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  gl.glPushMatrix();
  gl.glTranslatef(0, -1, -5);
  mesh(gl, 3, 24);
  gl.glPopMatrix();
  gl.glPushMatrix();
  gl.glTranslatef(-0.9f, 0, -4.5f);
  sphere(gl, 0.6f, 32, 16);
  gl.glPopMatrix();
  // second sphere: separate specular colour and emission
  gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  float emis[4] = {0.1f, 0.0f, 0.15f, 1};
  gl.glMaterialfv(GL_FRONT, GL_EMISSION, emis);
  gl.glPushMatrix();
  gl.glTranslatef(0.9f, 0, -4.5f);
  sphere(gl, 0.6f, 32, 16);
  gl.glPopMatrix();
}

void scene_two_sided(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  setup_light0(gl, 0, 0, 1, 0);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  float front[4] = {0.9f, 0.6f, 0.1f, 1}, back[4] = {0.1f, 0.4f, 0.9f, 1};
  gl.glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  gl.glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  // an open cylinder seen from above: inside faces are back faces
  gl.glTranslatef(0, 0, -5);
  gl.glRotatef(-60, 1, 0, 0);
  gl.glBegin(GL_QUAD_STRIP);
  for (int j = 0; j <= 24; ++j) {
    float a = 2 * kPi * j / 24;
    gl.glNormal3f(std::cos(a), std::sin(a), 0);
    gl.glVertex3f(std::cos(a), std::sin(a), 1);
    gl.glVertex3f(std::cos(a), std::sin(a), -1);
  }
  gl.glEnd();
}

void scene_culling(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_CULL_FACE);  // no depth test: culling alone must hide the back faces
  gl.glCullFace(GL_BACK);
  gl.glPushMatrix();
  gl.glTranslatef(-1.1f, 0, -5);
  gl.glRotatef(30, 1, 1, 0);
  cube(gl, 0.7f);
  gl.glPopMatrix();
  gl.glFrontFace(GL_CW);  // now the outside faces are culled: we see the inside
  gl.glPushMatrix();
  gl.glTranslatef(1.1f, 0, -5);
  gl.glRotatef(30, 1, 1, 0);
  cube(gl, 0.7f);
  gl.glPopMatrix();
  gl.glFrontFace(GL_CCW);
}

void scene_blend_alpha(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0.3f, 0.3f, 0.3f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glTranslatef(0, 0, -5);
  auto draw = [&]() {
    // overlapping quads, some opaque, some translucent
    const float quads[4][7] = {{-1.5f, -1, 0, 1, 0, 0, 1.0f},
                               {-0.8f, -0.6f, -0.5f, 0, 1, 0, 0.5f},
                               {-0.1f, -0.2f, 0.3f, 0, 0, 1, 0.35f},
                               {0.5f, -0.8f, -0.2f, 1, 1, 0, 1.0f}};
    for (const auto& q : quads) {
      gl.glColor4f(q[3], q[4], q[5], q[6]);
      gl.glBegin(GL_QUADS);
      gl.glVertex3f(q[0], q[1], q[2]);
      gl.glVertex3f(q[0] + 1.5f, q[1], q[2]);
      gl.glVertex3f(q[0] + 1.5f, q[1] + 1.5f, q[2]);
      gl.glVertex3f(q[0], q[1] + 1.5f, q[2]);
      gl.glEnd();
    }
  };
  // pass 1: opaque only (alpha == 1), depth writes on
  gl.glEnable(GL_ALPHA_TEST);
  gl.glAlphaFunc(GL_EQUAL, 1.0f);
  draw();
  // pass 2: translucent only, blended, no depth writes
  gl.glAlphaFunc(GL_LESS, 1.0f);
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glDepthMask(GL_FALSE);
  draw();
  gl.glDepthMask(GL_TRUE);
  gl.glDisable(GL_BLEND);
  gl.glDisable(GL_ALPHA_TEST);
}

void floor_quad(const GLApi& gl, float s, float y) {
  gl.glBegin(GL_QUADS);
  gl.glNormal3f(0, 1, 0);
  gl.glVertex3f(-s, y, s);
  gl.glVertex3f(s, y, s);
  gl.glVertex3f(s, y, -s);
  gl.glVertex3f(-s, y, -s);
  gl.glEnd();
}

void lit_object(const GLApi& gl) {
  gl.glPushMatrix();
  gl.glTranslatef(0, 0.9f, 0);
  gl.glColor3f(0.9f, 0.4f, 0.1f);
  sphere(gl, 0.6f, 24, 12);
  gl.glTranslatef(1.0f, -0.3f, 0.3f);
  gl.glColor3f(0.2f, 0.5f, 1.0f);
  gl.glRotatef(-90, 1, 0, 0);
  cone(gl, 0.35f, 0.8f, 16);
  gl.glPopMatrix();
}

void scene_reflection(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0.1f, 0.1f, 0.15f, 1);
  gl.glClearStencil(0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.glTranslatef(0, -0.6f, -5);
  gl.glRotatef(25, 1, 0, 0);
  gl.glEnable(GL_LIGHT0);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  float lpos[4] = {1, 3, 2, 0};
  // 1. floor into the stencil only
  gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  gl.glDepthMask(GL_FALSE);
  gl.glEnable(GL_STENCIL_TEST);
  gl.glStencilFunc(GL_ALWAYS, 1, 0xFF);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  floor_quad(gl, 1.8f, 0);
  gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.glDepthMask(GL_TRUE);
  // 2. mirrored object where stencil == 1
  gl.glStencilFunc(GL_EQUAL, 1, 0xFF);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glPushMatrix();
  gl.glScalef(1, -1, 1);
  gl.glLightfv(GL_LIGHT0, GL_POSITION, lpos);
  gl.glFrontFace(GL_CW);  // the mirror flips winding
  gl.glEnable(GL_CULL_FACE);
  lit_object(gl);
  gl.glFrontFace(GL_CCW);
  gl.glPopMatrix();
  gl.glDisable(GL_STENCIL_TEST);
  // 3. translucent floor over the reflection
  gl.glLightfv(GL_LIGHT0, GL_POSITION, lpos);
  gl.glDisable(GL_LIGHTING);
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glColor4f(0.6f, 0.6f, 0.7f, 0.6f);
  floor_quad(gl, 1.8f, 0);
  gl.glDisable(GL_BLEND);
  // 4. the real object
  gl.glEnable(GL_LIGHTING);
  lit_object(gl);
  gl.glDisable(GL_CULL_FACE);
}

void scene_shadow(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0.5f, 0.6f, 0.8f, 1);
  gl.glClearStencil(0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glTranslatef(0, -0.8f, -5);
  gl.glRotatef(30, 1, 0, 0);
  float lpos[4] = {1.5f, 4, 1, 1};
  gl.glEnable(GL_LIGHT0);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glLightfv(GL_LIGHT0, GL_POSITION, lpos);
  // ground (stencil 1 where drawn)
  gl.glEnable(GL_STENCIL_TEST);
  gl.glStencilFunc(GL_ALWAYS, 1, 0xFF);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  gl.glColor3f(0.4f, 0.7f, 0.4f);
  gl.glEnable(GL_LIGHTING);
  floor_quad(gl, 2.2f, 0);
  gl.glDisable(GL_LIGHTING);
  // shadow: project onto y = 0 from the light; blend once per pixel
  // (stencil 1 -> draw and increment to 2, so overlaps blend only once)
  float l[4] = {lpos[0], lpos[1], lpos[2], lpos[3]};
  float plane[4] = {0, 1, 0, 0};
  float dot = plane[0] * l[0] + plane[1] * l[1] + plane[2] * l[2] + plane[3] * l[3];
  float m[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c * 4 + r] = (r == c ? dot : 0.0f) - l[r] * plane[c];
  gl.glStencilFunc(GL_EQUAL, 1, 0xFF);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glEnable(GL_POLYGON_OFFSET_FILL);
  gl.glPolygonOffset(-1, -2);
  gl.glColor4f(0, 0, 0, 0.5f);
  gl.glPushMatrix();
  gl.glMultMatrixf(m);
  lit_object(gl);
  gl.glPopMatrix();
  gl.glDisable(GL_POLYGON_OFFSET_FILL);
  gl.glDisable(GL_BLEND);
  gl.glDisable(GL_STENCIL_TEST);
  gl.glEnable(GL_LIGHTING);
  lit_object(gl);
}

void scene_lines_points(const GLApi& gl, int w, int h) {
  ortho_pixels(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  for (int k = 1; k <= 4; ++k) {
    gl.glLineWidth(float(k));
    gl.glBegin(GL_LINES);
    gl.glColor3f(1, 1, 1);
    gl.glVertex2f(5.5f, 5.5f + k * 10);
    gl.glVertex2f(70.5f, 12.5f + k * 10);
    gl.glEnd();
  }
  gl.glLineWidth(1);
  gl.glEnable(GL_LINE_STIPPLE);
  gl.glLineStipple(2, 0x33FF);
  gl.glBegin(GL_LINE_STRIP);
  gl.glColor3f(1, 0.5f, 0);
  gl.glVertex2f(80.5f, 10.5f);
  gl.glVertex2f(150.5f, 20.5f);
  gl.glVertex2f(90.5f, 50.5f);
  gl.glEnd();
  gl.glDisable(GL_LINE_STIPPLE);
  for (int k = 1; k <= 5; ++k) {
    gl.glPointSize(float(k));
    gl.glBegin(GL_POINTS);
    gl.glColor3f(0, 1, k / 5.0f);
    gl.glVertex2f(10.0f + k * 12, 70.3f);
    gl.glEnd();
  }
  gl.glPointSize(1);
  GLubyte stipple[128];
  for (int i = 0; i < 128; ++i) stipple[i] = (i / 4) % 2 ? 0xAA : 0x55;
  gl.glEnable(GL_POLYGON_STIPPLE);
  gl.glPolygonStipple(stipple);
  gl.glColor3f(0.8f, 0.2f, 0.8f);
  gl.glRectf(90, 60, 150, 110);
  gl.glDisable(GL_POLYGON_STIPPLE);
}

void scene_clip_planes(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  setup_light0(gl, 1, 1, 2, 0);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  gl.glTranslatef(0, 0, -4);
  GLdouble p0[4] = {1, 0.3, 0, 0.2}, p1[4] = {0, -1, 0.2, 0.5};
  gl.glClipPlane(GL_CLIP_PLANE0, p0);
  gl.glClipPlane(GL_CLIP_PLANE1, p1);
  gl.glEnable(GL_CLIP_PLANE0);
  gl.glEnable(GL_CLIP_PLANE1);
  gl.glRotatef(20, 0, 1, 0);
  sphere(gl, 1.2f, 32, 16);
  gl.glDisable(GL_CLIP_PLANE0);
  gl.glDisable(GL_CLIP_PLANE1);
  // a big triangle crossing the near plane and the view volume sides
  gl.glDisable(GL_LIGHTING);
  gl.glBegin(GL_TRIANGLES);
  gl.glColor3f(1, 0, 0);
  gl.glVertex3f(-6, -1, 3);
  gl.glColor3f(0, 1, 0);
  gl.glVertex3f(6, -1.2f, -3);
  gl.glColor3f(0, 0, 1);
  gl.glVertex3f(0, -0.8f, -8);
  gl.glEnd();
}

void scene_arrays(const GLApi& gl, int w, int h) {
  ortho_pixels(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  static float verts[10 * 2];
  static GLubyte colors[10 * 4];
  for (int k = 0; k < 10; ++k) {
    verts[2 * k] = 10 + k * 14.3f;
    verts[2 * k + 1] = 10 + (k & 1) * 50.7f;
    colors[4 * k] = GLubyte(25 * k);
    colors[4 * k + 1] = GLubyte(255 - 25 * k);
    colors[4 * k + 2] = GLubyte((k & 1) * 255);
    colors[4 * k + 3] = 255;
  }
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);
  gl.glVertexPointer(2, GL_FLOAT, 0, verts);
  gl.glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  gl.glDrawArrays(GL_TRIANGLE_STRIP, 0, 10);
  static const GLushort idx[] = {0, 2, 4, 6, 8, 9, 7, 5, 3, 1};
  gl.glTranslatef(0, 60, 0);
  gl.glDrawElements(GL_LINE_LOOP, 10, GL_UNSIGNED_SHORT, idx);
  gl.glDisableClientState(GL_COLOR_ARRAY);
  gl.glDisableClientState(GL_VERTEX_ARRAY);
}

// Strips, fans, quads and a polygon crossing the view volume's sides, the
// near plane and a user plane, in each polygon mode, flat and smooth, lit:
// primitive assembly's shared vertices, edge flags (ignored by strips and
// fans) and provoking vertices through clipping.
void scene_strips_clipped(const GLApi& gl, int w, int h) {
  perspective(gl, w, h);
  gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  setup_light0(gl, 1, 2, 3, 0);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glTranslatef(0, 0, -4);
  GLdouble plane[4] = {-1, 0.4, 0, 1.6};
  gl.glClipPlane(GL_CLIP_PLANE0, plane);
  gl.glEnable(GL_CLIP_PLANE0);
  auto colour = [&](int k) { gl.glColor3f((k % 3) / 2.0f, (k % 4) / 3.0f, 0.3f + (k % 5) / 6.0f); };
  auto normal = [&](int k) { gl.glNormal3f(0.3f * (k % 3) - 0.3f, 0.2f * (k % 4) - 0.3f, 1); };
  gl.glEnable(GL_NORMALIZE);
  // a wavy quad strip from beyond the left side, flat
  gl.glShadeModel(GL_FLAT);
  gl.glPolygonMode(GL_FRONT, GL_LINE);
  gl.glPolygonMode(GL_BACK, GL_FILL);
  for (int pass = 0; pass < 2; ++pass) {  // back faces, then mirrored: front faces
    gl.glPushMatrix();
    if (pass == 1) gl.glScalef(1, -1, 1);
    gl.glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 14; ++k) {
      colour(k + pass);
      normal(k / 2);
      gl.glEdgeFlag(k % 3 != 0);
      const float x = -3.9f + 0.35f * (k / 2), y = 0.6f + 0.5f * (k & 1) + 0.2f * float(k % 4 == 1);
      gl.glVertex3f(x, y, -1.5f + 0.35f * (k / 2));
    }
    gl.glEnd();
    gl.glPopMatrix();
  }
  gl.glEdgeFlag(GL_TRUE);
  // a triangle strip across the right side and the user plane, smooth
  gl.glShadeModel(GL_SMOOTH);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k < 11; ++k) {
    colour(k + 1);
    normal(k);
    gl.glVertex3f(0.4f + 0.3f * k, -0.3f + 0.9f * (k & 1), -0.2f * k);
  }
  gl.glEnd();
  // a fan through the bottom side, flat, as points then as lines
  gl.glShadeModel(GL_FLAT);
  gl.glPointSize(3);
  for (int pass = 0; pass < 2; ++pass) {
    gl.glPolygonMode(GL_FRONT_AND_BACK, pass == 0 ? GL_POINT : GL_LINE);
    gl.glPushMatrix();
    gl.glTranslatef(pass == 0 ? -1.2f : -0.4f, -1.2f, 0);
    gl.glBegin(GL_TRIANGLE_FAN);
    for (int k = 0; k < 9; ++k) {
      colour(k + 2);
      normal(k + pass);
      const float a = 0.55f * k;
      gl.glVertex3f(k == 0 ? 0.0f : 1.1f * std::cos(a), k == 0 ? 0.0f : 1.1f * std::sin(a) - 0.3f, 0.3f);
    }
    gl.glEnd();
    gl.glPopMatrix();
  }
  // quads with hidden edges across the top side, and a polygon across the
  // near plane, as lines
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.glBegin(GL_QUADS);
  for (int k = 0; k < 12; ++k) {
    colour(k + 3);
    normal(k);
    gl.glEdgeFlag(k % 5 != 2);
    const int q = k / 4, c = k % 4;
    gl.glVertex3f(-1.5f + 0.9f * q + 0.7f * float(c == 1 || c == 2), 1.0f + 0.9f * float(c >= 2), 0.5f * q);
  }
  gl.glEnd();
  gl.glEdgeFlag(GL_TRUE);
  gl.glShadeModel(GL_SMOOTH);
  gl.glBegin(GL_POLYGON);
  for (int k = 0; k < 7; ++k) {
    colour(k + 4);
    normal(k);
    gl.glEdgeFlag(k != 3);
    const float a = 0.9f * k;
    gl.glVertex3f(0.9f * std::cos(a) - 0.5f, 0.7f * std::sin(a), 1.5f + 2.0f * std::cos(a + 1.0f));
  }
  gl.glEnd();
  gl.glEdgeFlag(GL_TRUE);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.glDisable(GL_CLIP_PLANE0);
}

}  // namespace

// Pixels allowed to fail the tolerant comparison with Mesa after the
// neighbour rule: 0.05% of the image (documented in image_compare.h).
constexpr int kBudget = -1;

const std::vector<Scene>& all_scenes() {
  static const std::vector<Scene> s = {
      {"primitives", 224, 104, scene_primitives, kBudget},
      {"flat_and_modes", 160, 120, scene_flat_and_modes, kBudget},
      {"depth", 160, 120, scene_depth, kBudget},
      {"positioning", 200, 150, scene_positioning, kBudget},
      {"lighting", 200, 150, scene_lighting, kBudget},
      {"two_sided", 160, 120, scene_two_sided, kBudget},
      {"culling", 160, 120, scene_culling, kBudget},
      {"blend_alpha", 160, 120, scene_blend_alpha, kBudget},
      {"reflection", 200, 150, scene_reflection, kBudget},
      {"shadow", 200, 150, scene_shadow, kBudget},
      {"lines_points", 160, 120, scene_lines_points, kBudget},
      {"clip_planes", 160, 120, scene_clip_planes, kBudget},
      {"arrays", 160, 120, scene_arrays, kBudget},
      // Line-mode quad strips draw a shared edge once per quad, with each
      // quad's flat colour; which one stays (GL_LESS: the first) follows the
      // order of the edges, where ours and Mesa's draw module differ: 32
      // colour and 15 depth pixels on those edges.
      {"strips_clipped", 200, 150, scene_strips_clipped, 60},
  };
  return s;
}
