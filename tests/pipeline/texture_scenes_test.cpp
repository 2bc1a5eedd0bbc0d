// Scene tests of texturing, fog and display lists through the OSMesa API (textures, DOT3 bump mapping,
// fog, display lists, texgen): (a) exact against our golden PNG, (b) against
// Mesa's OSMesa within image_compare.h's tolerance (±2/255 per channel, edge
// pixels may move by one pixel). Each scene's allowance of mismatching pixels
// after that rule is in the table below, with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "gl_api.h"
#include "image_compare.h"
#include "scenes.h"

namespace {

constexpr float kPi = 3.14159265358979f;

// ---- textures generated in code -----------------------------------------------

std::vector<GLubyte> checker_rgb(int size, int cell, const GLubyte a[3], const GLubyte b[3]) {
  std::vector<GLubyte> img(size_t(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const GLubyte* c = ((x / cell + y / cell) & 1) ? b : a;
      for (int k = 0; k < 3; ++k) img[(size_t(y) * size + x) * 3 + k] = c[k];
    }
  return img;
}

std::vector<GLubyte> disc_rgba(int size, const GLubyte c[3]) {
  std::vector<GLubyte> img(size_t(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      float dx = x + 0.5f - size / 2.0f, dy = y + 0.5f - size / 2.0f;
      float d = std::sqrt(dx * dx + dy * dy) / (size / 2.0f);
      GLubyte* p = &img[(size_t(y) * size + x) * 4];
      for (int k = 0; k < 3; ++k) p[k] = c[k];
      p[3] = GLubyte(d < 0.8f ? 255 : (d < 1.0f ? 255 * (1.0f - d) / 0.2f : 0));
    }
  return img;
}

std::vector<GLubyte> gradient_rgb(int size) {
  std::vector<GLubyte> img(size_t(size) * size * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      GLubyte* p = &img[(size_t(y) * size + x) * 3];
      p[0] = GLubyte(255 * x / (size - 1));
      p[1] = GLubyte(255 * y / (size - 1));
      p[2] = 128;
    }
  return img;
}

// Uploads the image and its box-filtered mipmap chain (computed here, so both
// implementations get identical levels).
void upload_mipmaps(const GLApi& gl, const std::vector<GLubyte>& base, int size, int comps, GLenum format) {
  std::vector<GLubyte> level = base;
  for (int l = 0, s = size;; ++l, s /= 2) {
    gl.glTexImage2D(GL_TEXTURE_2D, l, comps, s, s, 0, format, GL_UNSIGNED_BYTE, level.data());
    if (s == 1) break;
    int h = s / 2;
    std::vector<GLubyte> next(size_t(h) * h * comps);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < h; ++x)
        for (int k = 0; k < comps; ++k) {
          int sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) sum += level[((size_t(2 * y + dy) * s) + 2 * x + dx) * comps + k];
          next[(size_t(y) * h + x) * comps + k] = GLubyte((sum + 2) / 4);
        }
    level.swap(next);
  }
}

GLuint make_texture(const GLApi& gl, GLenum min, GLenum mag, GLenum wrap) {
  GLuint t = 0;
  gl.glGenTextures(1, &t);
  gl.glBindTexture(GL_TEXTURE_2D, t);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(min));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(mag));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
  return t;
}

void cell(const GLApi& gl, int w, int h, int cols, int rows, int c, int r) {
  int cw = w / cols, ch = h / rows;
  gl.glViewport(c * cw, (rows - 1 - r) * ch, cw, ch);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-0.25, 0.25, -0.25, 0.25, 0.5, 10.0);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glTranslatef(0, 0, -1);
}

void textured_quad(const GLApi& gl, float s0, float t0, float s1, float t1) {
  gl.glBegin(GL_QUADS);
  gl.glColor3f(1, 1, 1);
  gl.glTexCoord2f(s0, t0);
  gl.glVertex2f(-0.42f, -0.42f);
  gl.glColor3f(1, 1, 0.3f);
  gl.glTexCoord2f(s1, t0);
  gl.glVertex2f(0.42f, -0.42f);
  gl.glColor3f(0.3f, 1, 1);
  gl.glTexCoord2f(s1, t1);
  gl.glVertex2f(0.42f, 0.42f);
  gl.glColor3f(1, 0.3f, 1);
  gl.glTexCoord2f(s0, t1);
  gl.glVertex2f(-0.42f, 0.42f);
  gl.glEnd();
}

void receding_floor(const GLApi& gl) {
  gl.glBegin(GL_QUADS);
  gl.glColor3f(1, 1, 1);
  gl.glTexCoord2f(0, 0);
  gl.glVertex3f(-0.45f, -0.45f, 0);
  gl.glTexCoord2f(4, 0);
  gl.glVertex3f(0.45f, -0.45f, 0);
  gl.glTexCoord2f(4, 16);
  gl.glVertex3f(1.5f, 1.2f, -3);
  gl.glTexCoord2f(0, 16);
  gl.glVertex3f(-1.5f, 1.2f, -3);
  gl.glEnd();
}

// scene-texturing: filters, mipmaps, env modes, wrap modes (as in traces/src/texturing.c).
void scene_texturing(const GLApi& gl, int w, int h) {
  static const GLubyte red[3] = {200, 30, 30}, cream[3] = {240, 230, 200}, blue[3] = {40, 60, 200};
  auto checker = checker_rgb(64, 8, red, cream);
  auto disc = disc_rgba(64, blue);
  auto grad = gradient_rgb(32);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint nearest = make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  GLuint linear = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  GLuint clamp = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_CLAMP);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  GLuint discs = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_CLAMP);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, disc.data());
  GLuint gradient = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, grad.data());
  GLuint mip = make_texture(gl, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
  upload_mipmaps(gl, checker, 64, 3, GL_RGB);
  GLuint mip_nn = make_texture(gl, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
  upload_mipmaps(gl, checker, 64, 3, GL_RGB);

  gl.glClearColor(0.2f, 0.2f, 0.25f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  cell(gl, w, h, 4, 3, 0, 0);
  gl.glBindTexture(GL_TEXTURE_2D, nearest);
  textured_quad(gl, 0, 0, 0.3f, 0.3f);
  cell(gl, w, h, 4, 3, 1, 0);
  gl.glBindTexture(GL_TEXTURE_2D, linear);
  textured_quad(gl, 0, 0, 0.3f, 0.3f);
  cell(gl, w, h, 4, 3, 2, 0);
  gl.glBindTexture(GL_TEXTURE_2D, mip);
  receding_floor(gl);
  cell(gl, w, h, 4, 3, 3, 0);
  gl.glBindTexture(GL_TEXTURE_2D, mip_nn);
  receding_floor(gl);

  static const GLfloat env_colour[4] = {0.1f, 0.9f, 0.2f, 1.0f};
  gl.glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  const GLint modes[4] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND};
  for (int i = 0; i < 4; ++i) {
    cell(gl, w, h, 4, 3, i, 1);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[i]);
    gl.glBindTexture(GL_TEXTURE_2D, modes[i] == GL_DECAL ? discs : linear);
    textured_quad(gl, 0, 0, 1, 1);
  }

  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(gl, w, h, 4, 3, 0, 2);
  gl.glBindTexture(GL_TEXTURE_2D, linear);
  textured_quad(gl, -1, -1, 2, 2);
  cell(gl, w, h, 4, 3, 1, 2);
  gl.glBindTexture(GL_TEXTURE_2D, clamp);
  textured_quad(gl, -1, -1, 2, 2);
  cell(gl, w, h, 4, 3, 2, 2);
  gl.glBindTexture(GL_TEXTURE_2D, gradient);
  textured_quad(gl, 0.375f, 0, 2.375f, 2);
  cell(gl, w, h, 4, 3, 3, 2);
  gl.glRotatef(30, 0, 0, 1);
  gl.glBindTexture(GL_TEXTURE_2D, mip);
  textured_quad(gl, 0, 0, 1, 1);
}

// Wrap modes of GL 1.3/1.4, border colour, other base formats and env ADD.
void scene_texture_formats(const GLApi& gl, int w, int h) {
  static const GLubyte red[3] = {220, 40, 40}, white[3] = {250, 250, 250};
  auto checker = checker_rgb(16, 4, red, white);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glClearColor(0.1f, 0.1f, 0.3f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_TEXTURE_2D);
  static const GLfloat border[4] = {0.2f, 0.8f, 0.3f, 1.0f};
  const GLenum wraps[3] = {GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (int i = 0; i < 3; ++i) {
    make_texture(gl, GL_LINEAR, GL_LINEAR, wraps[i]);
    gl.glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
    cell(gl, w, h, 4, 2, i, 0);
    textured_quad(gl, -1, -1, 2, 2);
  }
  // luminance-alpha (packed as bytes) with ADD
  std::vector<GLubyte> la(16 * 16 * 2);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      la[(y * 16 + x) * 2] = GLubyte(x * 16);
      la[(y * 16 + x) * 2 + 1] = GLubyte(255 - y * 16);
    }
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 16, 16, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la.data());
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  cell(gl, w, h, 4, 2, 3, 0);
  textured_quad(gl, 0, 0, 1, 1);
  gl.glDisable(GL_BLEND);
  // intensity with BLEND, alpha with MODULATE, 5_6_5 and 4_4_4_4 packed uploads
  std::vector<GLubyte> lum(16 * 16);
  for (int i = 0; i < 256; ++i) lum[i] = GLubyte((i * 37) & 0xFF);
  static const GLfloat env_colour[4] = {1.0f, 0.5f, 0.0f, 0.5f};
  gl.glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  cell(gl, w, h, 4, 2, 0, 1);
  textured_quad(gl, 0, 0, 1, 1);
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 16, 16, 0, GL_ALPHA, GL_UNSIGNED_BYTE, lum.data());
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(gl, w, h, 4, 2, 1, 1);
  gl.glEnable(GL_ALPHA_TEST);
  gl.glAlphaFunc(GL_GEQUAL, 0.5f);  // GREATER 0.5 ties with texel 128 where Mesa rounds the reference
  textured_quad(gl, 0, 0, 1, 1);
  gl.glDisable(GL_ALPHA_TEST);
  std::vector<GLushort> p565(16 * 16), p4444(16 * 16);
  for (int i = 0; i < 256; ++i) {
    p565[i] = GLushort(((i & 31) << 11) | (((i * 3) & 63) << 5) | ((i >> 3) & 31));
    p4444[i] = GLushort(((i & 15) << 12) | (((i >> 4) & 15) << 8) | (((i * 5) & 15) << 4) | 15);
  }
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565.data());
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  cell(gl, w, h, 4, 2, 2, 1);
  textured_quad(gl, 0, 0, 1, 1);
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, p4444.data());
  cell(gl, w, h, 4, 2, 3, 1);
  textured_quad(gl, 0, 0, 1, 1);
}

// scene-bump: DOT3 normal mapping on unit 0, times a base texture on unit 1.
float bump_height(int x, int y) {
  float cx = float(x % 8) - 3.5f, cy = float(y % 8) - 3.5f;
  float d2 = cx * cx + cy * cy, r2 = 3.5f * 3.5f;
  return d2 < r2 ? std::sqrt(r2 - d2) : 0.0f;
}

void scene_bump(const GLApi& gl, int w, int h) {
  const int N = 64;
  std::vector<GLubyte> normals(N * N * 3);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      float dx = bump_height((x + 1) % N, y) - bump_height((x + N - 1) % N, y);
      float dy = bump_height(x, (y + 1) % N) - bump_height(x, (y + N - 1) % N);
      float n[3] = {-0.5f * dx, -0.5f * dy, 1.0f};
      float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int k = 0; k < 3; ++k) normals[(y * N + x) * 3 + k] = GLubyte(127.5f * (n[k] / len + 1.0f) + 0.5f);
    }
  static const GLubyte light_c[3] = {230, 210, 170}, dark_c[3] = {120, 140, 200};
  auto base = checker_rgb(N, 16, light_c, dark_c);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint nmap = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGB, GL_UNSIGNED_BYTE, normals.data());
  GLuint btex = make_texture(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, N, N, 0, GL_RGB, GL_UNSIGNED_BYTE, base.data());
  gl.glClearColor(0.05f, 0.05f, 0.05f, 1);
  gl.glViewport(0, 0, w, h);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  double aspect = double(w) / h;
  gl.glOrtho(-2.4 * aspect, 2.4 * aspect, -2.4, 2.4, -10, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glBindTexture(GL_TEXTURE_2D, nmap);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
  auto quad = [&](float cx, const float light[3]) {
    const int G = 16;
    for (int j = 0; j < G; ++j) {
      gl.glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= G; ++i)
        for (int k = 1; k >= 0; --k) {
          float s = float(i) / G, t = float(j + k) / G;
          float p[3] = {cx - 1.0f + 2.0f * s, -1.0f + 2.0f * t, 0.0f};
          float l[3] = {light[0] - p[0], light[1] - p[1], light[2] - p[2]};
          float len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
          gl.glColor3f(0.5f * l[0] / len + 0.5f, 0.5f * l[1] / len + 0.5f, 0.5f * l[2] / len + 0.5f);
          gl.glMultiTexCoord2f(GL_TEXTURE0, s, t);
          gl.glMultiTexCoord2f(GL_TEXTURE1, s, t);
          gl.glVertex3fv(p);
        }
      gl.glEnd();
    }
  };
  const float a = 0.35f * 7;
  float left[3] = {-1.1f + 0.9f * std::cos(a), 0.9f * std::sin(a), 0.8f};
  float right[3] = {1.1f + 0.9f * std::cos(a), 0.9f * std::sin(a), 0.8f};
  quad(-1.1f, left);
  gl.glActiveTexture(GL_TEXTURE1);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glBindTexture(GL_TEXTURE_2D, btex);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  quad(1.1f, right);
  gl.glDisable(GL_TEXTURE_2D);
  gl.glActiveTexture(GL_TEXTURE0);
  gl.glDisable(GL_TEXTURE_2D);
}

// GL_COMBINE functions other than DOT3, with scales and operands, in a row.
void scene_combine(const GLApi& gl, int w, int h) {
  static const GLubyte a[3] = {200, 100, 40}, b[3] = {30, 160, 220};
  auto checker = checker_rgb(16, 4, a, b);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  make_texture(gl, GL_NEAREST, GL_NEAREST, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glEnable(GL_TEXTURE_2D);
  static const GLfloat constant[4] = {0.25f, 0.5f, 0.75f, 0.5f};
  gl.glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  struct Setup {
    GLenum fn, src1, op0, scale;
  } setups[8] = {
      {GL_REPLACE, GL_PRIMARY_COLOR, GL_ONE_MINUS_SRC_COLOR, 1},
      {GL_MODULATE, GL_PRIMARY_COLOR, GL_SRC_COLOR, 2},
      {GL_ADD, GL_CONSTANT, GL_SRC_COLOR, 1},
      {GL_ADD_SIGNED, GL_PRIMARY_COLOR, GL_SRC_COLOR, 2},
      {GL_INTERPOLATE, GL_CONSTANT, GL_SRC_COLOR, 1},
      {GL_SUBTRACT, GL_PRIMARY_COLOR, GL_SRC_COLOR, 4},
      {GL_SUBTRACT, GL_CONSTANT, GL_ONE_MINUS_SRC_COLOR, 1},
      {GL_DOT3_RGBA, GL_CONSTANT, GL_SRC_COLOR, 1},
  };
  for (int i = 0; i < 8; ++i) {
    const Setup& s = setups[i];
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GLint(s.fn));
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, s.fn == GL_DOT3_RGBA ? GL_REPLACE : GLint(s.fn));
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GLint(s.op0));
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GLint(s.src1));
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_CONSTANT);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_TEXTURE);
    gl.glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, float(s.scale));
    gl.glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, s.scale == 4 ? 2.0f : 1.0f);
    cell(gl, w, h, 4, 2, i % 4, i / 4);
    textured_quad(gl, 0, 0, 1, 1);
  }
}

void solid_sphere(const GLApi& gl, float r, int slices, int stacks) {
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

void solid_cube(const GLApi& gl, float s) {
  static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const float v[6][4][3] = {
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}}, {{-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, -1}},
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}}, {{-1, -1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1}},
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}, {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}}};
  float h = s / 2;
  gl.glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    gl.glNormal3f(n[f][0], n[f][1], n[f][2]);
    for (int k = 0; k < 4; ++k) gl.glVertex3f(h * v[f][k][0], h * v[f][k][1], h * v[f][k][2]);
  }
  gl.glEnd();
}

// scene-fog: the avenue of spheres and cubes under LINEAR, EXP and EXP2 fog.
void scene_fog(const GLApi& gl, int w, int h) {
  static const GLfloat fog_colour[4] = {0.6f, 0.65f, 0.7f, 1.0f};
  static const GLfloat light[4] = {0.3f, 1.0f, 0.5f, 0.0f};
  gl.glClearColor(fog_colour[0], fog_colour[1], fog_colour[2], fog_colour[3]);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  gl.glEnable(GL_NORMALIZE);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glLightfv(GL_LIGHT0, GL_POSITION, light);
  gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glEnable(GL_FOG);
  gl.glFogfv(GL_FOG_COLOR, fog_colour);
  gl.glViewport(0, 0, w, h);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  int vh = h / 3;
  for (int mode = 0; mode < 3; ++mode) {
    gl.glViewport(0, (2 - mode) * vh, w, vh);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    double top = 0.5 * std::tan(15.0 * kPi / 180.0), right = top * double(w) / vh;
    gl.glFrustum(-right, right, -top, top, 0.5, 40.0);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glRotatef(8.5f, 1, 0, 0);  // look slightly down the avenue
    gl.glTranslatef(0, -2, -5);
    if (mode == 0) {
      gl.glFogi(GL_FOG_MODE, GL_LINEAR);
      gl.glFogf(GL_FOG_START, 4);
      gl.glFogf(GL_FOG_END, 22);
    } else if (mode == 1) {
      gl.glFogi(GL_FOG_MODE, GL_EXP);
      gl.glFogf(GL_FOG_DENSITY, 0.12f);
    } else {
      gl.glFogi(GL_FOG_MODE, GL_EXP2);
      gl.glFogf(GL_FOG_DENSITY, 0.09f);
    }
    for (int i = 0; i < 10; ++i)
      for (int side = -1; side <= 1; side += 2) {
        gl.glPushMatrix();
        gl.glTranslatef(1.5f * side, 0, -3.0f * i);
        if ((i + (side > 0)) % 2 == 0) {
          gl.glColor3f(0.8f, 0.2f, 0.2f);
          solid_sphere(gl, 0.6f, 16, 8);
        } else {
          gl.glColor3f(0.2f, 0.4f, 0.9f);
          solid_cube(gl, 1.0f);
        }
        gl.glPopMatrix();
      }
    gl.glNormal3f(0, 1, 0);
    gl.glColor3f(0.35f, 0.35f, 0.3f);
    gl.glBegin(GL_QUADS);
    gl.glVertex3f(-3, -0.7f, 3);
    gl.glVertex3f(3, -0.7f, 3);
    gl.glVertex3f(3, -0.7f, -30);
    gl.glVertex3f(-3, -0.7f, -30);
    gl.glEnd();
  }
}

// A gear (quads: faces, toothed rim, hole), as in traces/src/gears.c.
void build_gear(const GLApi& gl, float hole, float pitch, float width, int teeth, float depth) {
  float root = pitch - depth / 2, tip = pitch + depth / 2;
  float front = width / 2, back = -width / 2;
  int points = 4 * teeth;
  auto profile = [&](int k, float* x, float* y) {
    static const float fraction[4] = {0, 0.25f, 0.5f, 0.75f};
    static const int at_tip[4] = {0, 1, 1, 0};
    float step = 2 * kPi / teeth;
    float angle = step * (float(k / 4) + fraction[k % 4]);
    float r = at_tip[k % 4] ? tip : root;
    *x = r * std::cos(angle);
    *y = r * std::sin(angle);
  };
  for (int side = 0; side < 2; ++side) {
    float z = side == 0 ? front : back;
    gl.glNormal3f(0, 0, side == 0 ? 1.0f : -1.0f);
    gl.glBegin(GL_QUADS);
    for (int k = 0; k < points; ++k) {
      float x0, y0, x1, y1;
      profile(k, &x0, &y0);
      profile(k + 1, &x1, &y1);
      float a0 = std::atan2(y0, x0), a1 = std::atan2(y1, x1);
      float hx0 = hole * std::cos(a0), hy0 = hole * std::sin(a0), hx1 = hole * std::cos(a1), hy1 = hole * std::sin(a1);
      if (side == 0) {
        gl.glVertex3f(hx0, hy0, z);
        gl.glVertex3f(x0, y0, z);
        gl.glVertex3f(x1, y1, z);
        gl.glVertex3f(hx1, hy1, z);
      } else {
        gl.glVertex3f(hx1, hy1, z);
        gl.glVertex3f(x1, y1, z);
        gl.glVertex3f(x0, y0, z);
        gl.glVertex3f(hx0, hy0, z);
      }
    }
    gl.glEnd();
  }
  gl.glBegin(GL_QUADS);
  for (int k = 0; k < points; ++k) {
    float x0, y0, x1, y1;
    profile(k, &x0, &y0);
    profile(k + 1, &x1, &y1);
    float dx = x1 - x0, dy = y1 - y0, len = std::sqrt(dx * dx + dy * dy);
    gl.glNormal3f(dy / len, -dx / len, 0);
    gl.glVertex3f(x0, y0, back);
    gl.glVertex3f(x1, y1, back);
    gl.glVertex3f(x1, y1, front);
    gl.glVertex3f(x0, y0, front);
  }
  gl.glEnd();
  gl.glBegin(GL_QUADS);
  for (int k = 0; k < points; ++k) {
    float a0 = 2 * kPi * k / points, a1 = 2 * kPi * (k + 1) / points;
    gl.glNormal3f(-std::cos(a0), -std::sin(a0), 0);
    gl.glVertex3f(hole * std::cos(a0), hole * std::sin(a0), front);
    gl.glVertex3f(hole * std::cos(a1), hole * std::sin(a1), front);
    gl.glVertex3f(hole * std::cos(a1), hole * std::sin(a1), back);
    gl.glVertex3f(hole * std::cos(a0), hole * std::sin(a0), back);
  }
  gl.glEnd();
}

// scene-gears: three gears compiled into display lists (one with
// COMPILE_AND_EXECUTE), drawn with glCallList and glCallLists.
void scene_gears(const GLApi& gl, int w, int h) {
  static const GLfloat light[4] = {5, 5, 10, 0};
  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1}, green[4] = {0.0f, 0.8f, 0.2f, 1}, blue[4] = {0.2f, 0.2f, 1, 1};
  gl.glClearColor(0, 0, 0, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glLightfv(GL_LIGHT0, GL_POSITION, light);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_CULL_FACE);
  gl.glShadeModel(GL_FLAT);
  gl.glEnable(GL_NORMALIZE);
  GLuint lists = gl.glGenLists(4);
  const GLfloat* colours[3] = {red, green, blue};
  const float gear[3][4] = {{1.0f, 4.0f, 1.0f, 20}, {0.5f, 2.0f, 2.0f, 10}, {1.3f, 2.0f, 0.5f, 10}};
  for (int i = 0; i < 3; ++i) {
    gl.glNewList(lists + i, GL_COMPILE);
    gl.glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[i]);
    build_gear(gl, gear[i][0], gear[i][1], gear[i][2], int(gear[i][3]), 0.7f);
    gl.glEndList();
  }
  gl.glViewport(0, 0, w, h);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  double aspect = double(h) / w;
  gl.glFrustum(-1, 1, -aspect, aspect, 5, 60);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glTranslatef(0, 0, -40);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glPushMatrix();
  gl.glRotatef(20, 1, 0, 0);
  gl.glRotatef(30, 0, 1, 0);
  // placement of each gear compiled too: a nested list calling the gear list
  gl.glNewList(lists + 3, GL_COMPILE_AND_EXECUTE);
  gl.glPushMatrix();
  gl.glTranslatef(-3, -2, 0);
  gl.glRotatef(14, 0, 0, 1);
  gl.glCallList(lists + 0);
  gl.glPopMatrix();
  gl.glEndList();
  gl.glPushMatrix();
  gl.glTranslatef(3.1f, -2, 0);
  gl.glRotatef(-37, 0, 0, 1);
  gl.glCallList(lists + 1);
  gl.glPopMatrix();
  gl.glPushMatrix();
  gl.glTranslatef(-3.1f, 4.2f, 0);
  gl.glRotatef(-28, 0, 0, 1);
  gl.glListBase(lists);
  const GLubyte which[1] = {2};
  gl.glCallLists(1, GL_UNSIGNED_BYTE, which);
  gl.glPopMatrix();
  gl.glPopMatrix();
}

// Texture coordinate generation: sphere map, object and eye linear, texture matrix.
void scene_texgen(const GLApi& gl, int w, int h) {
  static const GLubyte a[3] = {250, 220, 60}, b[3] = {40, 40, 160};
  auto checker = checker_rgb(32, 4, a, b);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  make_texture(gl, GL_LINEAR, GL_LINEAR, GL_REPEAT);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, checker.data());
  gl.glClearColor(0, 0, 0, 1);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_GEN_S);
  gl.glEnable(GL_TEXTURE_GEN_T);
  const GLint modes[3] = {GL_SPHERE_MAP, GL_OBJECT_LINEAR, GL_EYE_LINEAR};
  static const GLfloat splane[4] = {1.5f, 0.0f, 0.5f, 0.0f}, tplane[4] = {0.0f, 1.5f, 0.3f, 0.25f};
  for (int i = 0; i < 3; ++i) {
    gl.glViewport(i * w / 3, 0, w / 3, h);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    gl.glFrustum(-0.3, 0.3, -0.3 * h * 3 / w, 0.3 * h * 3 / w, 1, 10);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glTranslatef(0, 0, -4);
    gl.glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, modes[i]);
    gl.glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, modes[i]);
    if (i > 0) {
      GLenum plane = i == 1 ? GL_OBJECT_PLANE : GL_EYE_PLANE;
      gl.glTexGenfv(GL_S, plane, splane);
      gl.glTexGenfv(GL_T, plane, tplane);
    }
    if (i == 2) {
      gl.glMatrixMode(GL_TEXTURE);
      gl.glLoadIdentity();
      gl.glScalef(0.5f, 0.5f, 1);
      gl.glMatrixMode(GL_MODELVIEW);
    }
    gl.glRotatef(25, 1, 1, 0);
    solid_sphere(gl, 0.9f, 24, 12);
  }
  gl.glMatrixMode(GL_TEXTURE);
  gl.glLoadIdentity();
  gl.glMatrixMode(GL_MODELVIEW);
}

// 1D, 3D, cube-map (reflection-map texgen) and depth-compare textures.
void scene_texture_targets(const GLApi& gl, int w, int h) {
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glClearColor(0.15f, 0.15f, 0.15f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  // 1D: a rainbow ramp, LINEAR, repeated twice
  GLubyte ramp[16 * 3];
  for (int i = 0; i < 16; ++i) {
    ramp[i * 3] = GLubyte(i * 17);
    ramp[i * 3 + 1] = GLubyte(255 - i * 17);
    ramp[i * 3 + 2] = GLubyte((i * 64) & 255);
  }
  GLuint t1;
  gl.glGenTextures(1, &t1);
  gl.glBindTexture(GL_TEXTURE_1D, t1);
  gl.glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp);
  gl.glEnable(GL_TEXTURE_1D);
  cell(gl, w, h, 4, 1, 0, 0);
  gl.glBegin(GL_QUADS);
  gl.glTexCoord1f(0);
  gl.glVertex2f(-0.42f, -0.42f);
  gl.glTexCoord1f(2);
  gl.glVertex2f(0.42f, -0.42f);
  gl.glTexCoord1f(2);
  gl.glVertex2f(0.42f, 0.42f);
  gl.glTexCoord1f(0);
  gl.glVertex2f(-0.42f, 0.42f);
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_1D);
  // 3D: 8x8x8 with a colour per slice and a checker inside each
  std::vector<GLubyte> vol(8 * 8 * 8 * 3);
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        GLubyte* p = &vol[((z * 8 + y) * 8 + x) * 3];
        bool on = ((x / 2 + y / 2) & 1) != 0;
        p[0] = GLubyte(on ? 255 : z * 32);
        p[1] = GLubyte(z * 36);
        p[2] = GLubyte(on ? 40 : 255 - z * 32);
      }
  GLuint t3;
  gl.glGenTextures(1, &t3);
  gl.glBindTexture(GL_TEXTURE_3D, t3);
  gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, vol.data());
  gl.glEnable(GL_TEXTURE_3D);
  cell(gl, w, h, 4, 1, 1, 0);
  gl.glBegin(GL_QUADS);
  gl.glTexCoord3f(0, 0, 0.05f);
  gl.glVertex2f(-0.42f, -0.42f);
  gl.glTexCoord3f(1, 0, 0.3f);
  gl.glVertex2f(0.42f, -0.42f);
  gl.glTexCoord3f(1, 1, 0.95f);
  gl.glVertex2f(0.42f, 0.42f);
  gl.glTexCoord3f(0, 1, 0.6f);
  gl.glVertex2f(-0.42f, 0.42f);
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_3D);
  // cube map: each face its own colour with a cross; reflection-map texgen on a sphere
  GLuint tc;
  gl.glGenTextures(1, &tc);
  gl.glBindTexture(GL_TEXTURE_CUBE_MAP, tc);
  static const GLubyte face_colour[6][3] = {{230, 60, 60},  {60, 230, 60},  {60, 60, 230},
                                            {230, 230, 60}, {60, 230, 230}, {230, 60, 230}};
  for (int f = 0; f < 6; ++f) {
    GLubyte img[8 * 8 * 3];
    for (int i = 0; i < 64; ++i)
      for (int k = 0; k < 3; ++k) img[i * 3 + k] = (i % 8 == 3 || i / 8 == 3) ? 255 : face_colour[f][k];
    gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  }
  gl.glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.glEnable(GL_TEXTURE_CUBE_MAP);
  for (GLenum c : {GL_S, GL_T, GL_R}) gl.glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  gl.glEnable(GL_TEXTURE_GEN_S);
  gl.glEnable(GL_TEXTURE_GEN_T);
  gl.glEnable(GL_TEXTURE_GEN_R);
  cell(gl, w, h, 4, 1, 2, 0);
  gl.glRotatef(35, 1, 1, 0);
  solid_sphere(gl, 0.4f, 24, 12);
  gl.glDisable(GL_TEXTURE_GEN_S);
  gl.glDisable(GL_TEXTURE_GEN_T);
  gl.glDisable(GL_TEXTURE_GEN_R);
  gl.glDisable(GL_TEXTURE_CUBE_MAP);
  // depth texture, R compared to it (shadow-map test), NEAREST
  std::vector<GLfloat> depth(16 * 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) depth[y * 16 + x] = ((x - 8) * (x - 8) + (y - 8) * (y - 8)) / 128.0f;
  GLuint td;
  gl.glGenTextures(1, &td);
  gl.glBindTexture(GL_TEXTURE_2D, td);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 16, 16, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(gl, w, h, 4, 1, 3, 0);
  gl.glBegin(GL_QUADS);
  gl.glColor3f(1, 0.8f, 0.3f);
  gl.glTexCoord3f(0, 0, 0.1f);
  gl.glVertex2f(-0.42f, -0.42f);
  gl.glTexCoord3f(1, 0, 0.3f);
  gl.glVertex2f(0.42f, -0.42f);
  gl.glTexCoord3f(1, 1, 0.55f);
  gl.glVertex2f(0.42f, 0.42f);
  gl.glTexCoord3f(0, 1, 0.3f);
  gl.glVertex2f(-0.42f, 0.42f);
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_2D);
}

struct TextureScene {
  Scene scene;
  const char* why;  // reason for the Mesa allowance
};

const std::vector<TextureScene>& texture_scenes() {
  static const std::vector<TextureScene> s = {
      // llvmpipe's lambda is 0.02-0.04 below log2(rho) (measured: rho 1.2 -> 0.220, 1.5 -> 0.561,
      // 1.9 -> 0.902; we give 0.263, 0.585, 0.926), which moves LINEAR_MIPMAP_LINEAR blends by up
      // to ~10/255 on the red/cream checker and shifts NEAREST_MIPMAP_NEAREST level boundaries.
      {{"tex_texturing", 256, 192, scene_texturing, 3000}, "llvmpipe's approximate log2 in the LOD"},
      {{"tex_formats", 256, 128, scene_texture_formats, 0}, ""},
      // DOT3 multiplies by 4 the 1-LSB differences of the filtered normal map: a few pixels at +3.
      {{"tex_bump", 256, 128, scene_bump, 16}, "DOT3 gain of 4 on 1-LSB filtering differences"},
      {{"tex_combine", 256, 128, scene_combine, 0}, ""},
      // sphere-map coordinates at the silhouette change fast: a few texels apart.
      {{"tex_texgen", 240, 120, scene_texgen, 8}, "sphere-map silhouette pixels"},
      {{"tex_targets", 256, 64, scene_texture_targets, 0}, ""},
      {{"fog", 240, 180, scene_fog, 0}, ""},
      {{"list_gears", 240, 180, scene_gears, 0}, ""},
  };
  return s;
}

class TextureSceneTest : public ::testing::TestWithParam<TextureScene> {};

TEST_P(TextureSceneTest, MatchesGolden) {
  const Scene& s = GetParam().scene;
  Image img = render(soft_backend(), s.w, s.h, s.fn);
  EXPECT_EQ(check_golden(s.name, img), "");
}

TEST_P(TextureSceneTest, MatchesMesaWithinTolerance) {
  const Scene& s = GetParam().scene;
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image ours = render(soft_backend(), s.w, s.h, s.fn);
  Image theirs = render(*mesa, s.w, s.h, s.fn);
  CompareResult c = compare_color(ours, theirs);
  CompareResult d = compare_depth(ours, theirs);
  std::printf("MESA_COMPARE %-16s pixels=%d color_raw=%d color=%d depth_raw=%d depth=%d\n", s.name.c_str(), s.w * s.h,
              c.raw_mismatches, c.mismatches, d.raw_mismatches, d.mismatches);
  RecordProperty("color_mismatches", c.mismatches);
  RecordProperty("depth_mismatches", d.mismatches);
  if (const char* dir = std::getenv("SOFTGL_DUMP_DIR")) {
    write_png(std::string(dir) + "/" + s.name + ".soft.png", ours);
    write_png(std::string(dir) + "/" + s.name + ".mesa.png", theirs);
  }
  for (auto [x, y] : c.failures) {
    const uint8_t* p = &ours.rgba[(size_t(y) * s.w + x) * 4];
    const uint8_t* q = &theirs.rgba[(size_t(y) * s.w + x) * 4];
    std::printf("  colour (%d,%d) soft=%d,%d,%d,%d mesa=%d,%d,%d,%d\n", x, y, p[0], p[1], p[2], p[3], q[0], q[1], q[2],
                q[3]);
  }
  EXPECT_LE(c.mismatches, s.max_color_mismatch) << GetParam().why;
  EXPECT_LE(d.mismatches, s.max_color_mismatch);
}

INSTANTIATE_TEST_SUITE_P(Pipeline, TextureSceneTest, ::testing::ValuesIn(texture_scenes()),
                         [](const ::testing::TestParamInfo<TextureScene>& i) { return i.param.scene.name; });

}  // namespace
