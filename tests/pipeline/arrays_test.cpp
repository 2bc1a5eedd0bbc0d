// Vertex arrays draw exactly what the same immediate-mode calls draw:
// DrawArrays, DrawElements, DrawRangeElements, MultiDraw*, ArrayElement,
// InterleavedArrays, ClientActiveTexture, and clipped fans stay crack free.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "small_canvas.h"

namespace {

const float kPos[6][3] = {{1, 1, 0}, {30, 3, 0}, {12, 29, 0}, {20, 10, 0}, {31, 31, 0}, {2, 25, 0}};
const GLubyte kCol[6][4] = {{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                            {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};

void immediate(GLenum mode, const std::vector<int>& idx) {
  glBegin(mode);
  for (int i : idx) {
    glColor4ubv(kCol[i]);
    glVertex3fv(kPos[i]);
  }
  glEnd();
}

void arrays_on() {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, kPos);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, kCol);
}

TEST(Arrays, DrawCallsMatchImmediate) {
  auto ref = draw_32x32([] { immediate(GL_TRIANGLE_STRIP, {0, 1, 2, 3, 4, 5}); });
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
            }),
            ref);
  static const GLubyte ub[] = {0, 1, 2, 3, 4, 5};
  static const GLushort us[] = {0, 1, 2, 3, 4, 5};
  static const GLuint ui[] = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_BYTE, ub);
            }),
            ref);
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              glDrawElements(GL_TRIANGLE_STRIP, 6, GL_UNSIGNED_SHORT, us);
            }),
            ref);
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              glDrawRangeElements(GL_TRIANGLE_STRIP, 0, 5, 6, GL_UNSIGNED_INT, ui);
            }),
            ref);
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              glBegin(GL_TRIANGLE_STRIP);
              for (int i = 0; i < 6; ++i) glArrayElement(i);
              glEnd();
            }),
            ref);
}

TEST(Arrays, MultiDraw) {
  auto ref = draw_32x32([] {
    immediate(GL_TRIANGLES, {0, 1, 2});
    immediate(GL_TRIANGLES, {3, 4, 5});
  });
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              const GLint first[2] = {0, 3};
              const GLsizei count[2] = {3, 3};
              glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
            }),
            ref);
  EXPECT_EQ(draw_32x32([] {
              arrays_on();
              static const GLushort a[3] = {0, 1, 2}, b[3] = {3, 4, 5};
              const GLvoid* ind[2] = {a, b};
              const GLsizei count[2] = {3, 3};
              glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_SHORT, ind, 2);
            }),
            ref);
}

TEST(Arrays, InterleavedC4UBV3F) {
  auto ref = draw_32x32([] { immediate(GL_TRIANGLE_FAN, {0, 1, 4, 5}); });
  struct V {
    GLubyte c[4];
    float p[3];
  };
  static V v[4];
  const int order[4] = {0, 1, 4, 5};
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < 4; ++j) v[k].c[j] = kCol[order[k]][j];
    for (int j = 0; j < 3; ++j) v[k].p[j] = kPos[order[k]][j];
  }
  static_assert(sizeof(V) == 16, "C4UB_V3F layout");
  EXPECT_EQ(draw_32x32([] {
              glInterleavedArrays(GL_C4UB_V3F, 0, v);
              glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
            }),
            ref);
}

TEST(Arrays, InterleavedT2FC4FN3FV3FAndClientState) {
  static float data[3][12];
  for (int k = 0; k < 3; ++k) {
    float* d = data[k];
    d[0] = 0.5f;
    d[1] = 0.25f;  // texcoord
    for (int j = 0; j < 4; ++j) d[2 + j] = kCol[k][j] / 255.0f;
    d[6] = 0;
    d[7] = 0;
    d[8] = 1;  // normal
    for (int j = 0; j < 3; ++j) d[9 + j] = kPos[k][j];
  }
  auto ref = draw_32x32([] { immediate(GL_TRIANGLES, {0, 1, 2}); });
  EXPECT_EQ(draw_32x32([] {
              glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, data);
              EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_TRUE);
              EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), GL_TRUE);
              GLint stride = 0;
              glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &stride);
              EXPECT_EQ(stride, 48);
              glDrawArrays(GL_TRIANGLES, 0, 3);
              GLfloat tc[4];
              glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
              EXPECT_EQ(tc[1], 0.0f);  // a draw keeps the current values, as Mesa's (DrawCurrentValues)
              glClientActiveTexture(GL_TEXTURE1);
              EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_FALSE);
            }),
            ref);
}

TEST(Arrays, ClippedFanHasNoCracksOrOverlaps) {
  // a fan whose centre is inside and rim far outside the view volume:
  // every pixel is covered exactly once (additive blending shows overlaps)
  auto img = draw_32x32([] {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(1, 0, 0, 0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(16.3f, 15.7f);
    for (int k = 0; k <= 17; ++k) {
      float a = 6.2831853f * k / 17;
      glVertex2f(16.3f + 90.0f * std::cos(a), 15.7f + 77.0f * std::sin(a));
    }
    glEnd();
  });
  for (size_t i = 0; i < img.size(); i += 4) ASSERT_EQ(img[i], 1) << "pixel " << i / 4;
}

}  // namespace

namespace {

// A lit grid with per-vertex colours (GL_COLOR_MATERIAL) and normals, drawn
// as indexed triangles that share vertices; indices 0 and 128 fall on the
// same slot of glDrawElements' vertex cache. Returns the pixels and the
// current colour, normal and material afterwards.
struct LitResult {
  std::vector<uint8_t> pixels;
  float color[4] = {}, normal[4] = {}, diffuse[4] = {};  // the normal has 3
};

LitResult draw_lit_grid(bool elements) {
  constexpr int kN = 12;  // 12 x 12 vertices
  static float pos[kN * kN + 130][3], nrm[kN * kN + 130][3];
  static GLubyte col[kN * kN + 130][4];
  for (int i = 0; i < kN * kN; ++i) {
    const int x = i % kN, y = i / kN;
    pos[i][0] = 1.0f + x * 2.7f;
    pos[i][1] = 1.0f + y * 2.7f;
    pos[i][2] = 0.0f;
    nrm[i][0] = 0.3f * std::sin(float(i));
    nrm[i][1] = 0.3f * std::cos(float(i) * 1.7f);
    nrm[i][2] = 1.0f;
    col[i][0] = GLubyte(40 + 13 * i);
    col[i][1] = GLubyte(200 - 7 * i);
    col[i][2] = GLubyte(90 + 29 * i);
    col[i][3] = 255;
  }
  std::vector<GLushort> idx;
  for (int y = 0; y + 1 < kN; ++y)
    for (int x = 0; x + 1 < kN; ++x) {
      const GLushort a = GLushort(y * kN + x), b = GLushort(a + 1), c = GLushort(a + kN), d = GLushort(c + 1);
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  // index 128 (cache slot 0, as index 0) repeated, then 0 again
  idx.insert(idx.end(), {0, 128, 1, 128, 0, 13, 13, 14, 13});  // ends on a cache hit
  LitResult r;
  r.pixels = draw_32x32([&] {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const float lp[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    if (elements) {
      glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_SHORT, idx.data());
    } else {
      glBegin(GL_TRIANGLES);
      for (GLushort i : idx) glArrayElement(i);
      glEnd();
    }
    glGetFloatv(GL_CURRENT_COLOR, r.color);
    glGetFloatv(GL_CURRENT_NORMAL, r.normal);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, r.diffuse);
  });
  return r;
}

}  // namespace

// glDrawElements reuses the processed vertex of an index met again in the
// same call: the same pixels as glArrayElement per index and the colour
// material the last element leaves; glArrayElement leaves the last element's
// current values, glDrawElements the ones from before it (DrawCurrentValues).
TEST(Arrays, DrawElementsVertexCacheDrawsWhatArrayElementDraws) {
  const LitResult a = draw_lit_grid(true), b = draw_lit_grid(false);
  EXPECT_EQ(a.pixels, b.pixels);
  const float initial_color[4] = {1, 1, 1, 1}, initial_normal[3] = {0, 0, 1};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.color[k], initial_color[k]) << k;
    if (k < 3) {
      EXPECT_EQ(a.normal[k], initial_normal[k]) << k;
    }
    EXPECT_EQ(a.diffuse[k], b.diffuse[k]) << k;
  }
  EXPECT_NE(b.color[0], 1.0f);  // the last element's colour
  EXPECT_NE(std::count(a.pixels.begin(), a.pixels.end(), 0), ptrdiff_t(a.pixels.size())) << "it draws";
}
