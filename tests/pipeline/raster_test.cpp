// Rasterization rules: fill rule on exact pixel-centre edges, shared edges
// drawn exactly once across fans and strips (checked with additive
// blending), no gaps, points and lines.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "backend.h"
#include "raster/raster.h"
#include "raster/raster_queue.h"

namespace {

struct Canvas {
  int w, h;
  std::vector<uint8_t> buf;
  OSMesaContext ctx;
  Canvas(int w_, int h_) : w(w_), h(h_), buf(size_t(w_) * h_ * 4, 0) {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  ~Canvas() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  uint8_t r(int x, int y) const {
    glFinish();  // OSMesa: rendering reaches the buffer by glFinish/glFlush
    return buf[(size_t(y) * w + x) * 4];
  }
  std::string rows() const {  // top row first, '#' where red != 0
    std::string s;
    for (int y = h - 1; y >= 0; --y) {
      for (int x = 0; x < w; ++x) s += r(x, y) ? '#' : '.';
      s += '\n';
    }
    return s;
  }
};

TEST(Raster, FillRuleOnPixelCentres) {
  // Edges through pixel centres: left and bottom edges are inside (the rule
  // llvmpipe uses: top-left of its y-down raster), right and top are not.
  Canvas c(16, 16);
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(8.5f, 8.5f);
  glVertex2f(14.5f, 8.5f);
  glVertex2f(8.5f, 14.5f);
  glEnd();
  glBegin(GL_QUADS);
  glVertex2f(2.5f, 2.5f);
  glVertex2f(6.5f, 2.5f);
  glVertex2f(6.5f, 5.5f);
  glVertex2f(2.5f, 5.5f);
  glEnd();
  const char* expect =
      "................\n"
      "................\n"
      "........#.......\n"
      "........##......\n"
      "........###.....\n"
      "........####....\n"
      "........#####...\n"
      "........######..\n"
      "................\n"
      "................\n"
      "................\n"
      "..####..........\n"
      "..####..........\n"
      "..####..........\n"
      "................\n"
      "................\n";
  EXPECT_EQ(c.rows(), expect);
}

// Additive blending of 1/255 red per fragment: any pixel hit twice shows 2.
void expect_each_pixel_once(const Canvas& c, int expected_hits_min) {
  int hits = 0;
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      EXPECT_LE(c.r(x, y), 1) << "pixel " << x << "," << y << " drawn twice";
      hits += c.r(x, y);
    }
  EXPECT_GE(hits, expected_hits_min);
}

void additive_setup() {
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor4ub(1, 0, 0, 0);
}

TEST(Raster, FanSharedEdgesOnce) {
  Canvas c(64, 64);
  additive_setup();
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(32.3f, 31.7f);
  for (int k = 0; k <= 13; ++k) {
    float a = 6.2831853f * k / 13;
    glVertex2f(32.3f + 29.1f * std::cos(a), 31.7f + 28.7f * std::sin(a));
  }
  glEnd();
  expect_each_pixel_once(c, 2000);
  // no gaps: the centre region is fully covered
  for (int y = 20; y < 44; ++y)
    for (int x = 20; x < 44; ++x) EXPECT_EQ(c.r(x, y), 1) << x << "," << y;
}

TEST(Raster, StripSharedEdgesOnceIncludingPixelCentres) {
  Canvas c(64, 32);
  additive_setup();
  glBegin(GL_TRIANGLE_STRIP);  // vertices on pixel centres and on integers
  for (int k = 0; k < 12; ++k) glVertex2f(2.5f + k * 5.0f, (k & 1) ? 28.5f : 2.0f);
  glEnd();
  expect_each_pixel_once(c, 1000);
  glBegin(GL_QUAD_STRIP);
  glEnd();
}

TEST(Raster, MeshOfQuadsNoDoubleHits) {
  Canvas c(48, 48);
  additive_setup();
  for (int i = 0; i < 6; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= 6; ++j) {
      float x = 1.3f + j * 7.55f;
      glVertex2f(x + 0.37f * i, 1.1f + i * 7.6f);
      glVertex2f(x + 0.37f * (i + 1), 1.1f + (i + 1) * 7.6f);
    }
    glEnd();
  }
  expect_each_pixel_once(c, 1800);
}

TEST(Raster, PointSquare) {
  Canvas c(16, 16);
  glPointSize(3);
  glColor3f(1, 0, 0);
  glBegin(GL_POINTS);
  glVertex2f(5.2f, 7.9f);  // odd size: centred on pixel (5, 7)
  glEnd();
  int n = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      if (c.r(x, y)) {
        ++n;
        EXPECT_TRUE(x >= 4 && x <= 6 && y >= 6 && y <= 8) << x << "," << y;
      }
  EXPECT_EQ(n, 9);
}

TEST(Raster, LineStripVerticesNotDoubled) {
  Canvas c(32, 32);
  additive_setup();
  glBegin(GL_LINE_STRIP);
  glVertex2f(2.5f, 2.5f);
  glVertex2f(20.5f, 9.5f);
  glVertex2f(28.5f, 28.5f);
  glVertex2f(3.5f, 20.5f);
  glEnd();
  expect_each_pixel_once(c, 50);
}

TEST(Raster, XMajorLineOneFragmentPerColumn) {
  Canvas c(32, 16);
  glColor3f(1, 0, 0);
  glBegin(GL_LINES);
  glVertex2f(1.5f, 3.2f);
  glVertex2f(29.5f, 11.7f);
  glEnd();
  for (int x = 0; x < 32; ++x) {
    int n = 0;
    for (int y = 0; y < 16; ++y) n += c.r(x, y) ? 1 : 0;
    EXPECT_EQ(n, (x >= 1 && x < 29) ? 1 : 0) << "column " << x;
  }
}

// A line exactly on a pixel boundary belongs to the lower pixel (GL 1.5
// 3.4.1 perturbs the endpoints by (-eps, -eps^2)), as Mesa draws it; the
// depth of the end fragments is the formula's at their centres, beyond the
// endpoints (found comparing the clipplanes trace with llvmpipe).
TEST(Raster, LineOnAPixelBoundaryGoesToTheLowerPixelAndEndDepthIsNotClamped) {
  Canvas c(8, 8);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(1, 0, 0);
  glBegin(GL_LINES);
  glVertex3f(4.0f, 0.25f, 0.0f);  // window z 0.5
  glVertex3f(4.0f, 7.75f, 0.5f);  // window z 0.25 (glOrtho's z is negated)
  glEnd();
  for (int y = 0; y < 8; ++y) {
    EXPECT_NE(c.r(3, y), 0) << "row " << y;
    EXPECT_EQ(c.r(4, y), 0) << "row " << y;
  }
  // row 0: its centre y = 0.5 is 0.25 past the start: z = 0.5 - 0.25 / 7.5 * 0.25;
  // row 7: its centre y = 7.5 is 0.25 before the end (clamped, both would be 0.5 and 0.25)
  GLuint z = 0;
  glReadPixels(3, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
  EXPECT_NEAR(double(z) / 4294967295.0, 0.5 - 0.25 / 7.5 * 0.25, 1e-6);
}

TEST(Raster, LineStipplePattern) {
  Canvas c(40, 4);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0F0F);
  glColor3f(1, 0, 0);
  glBegin(GL_LINES);
  glVertex2f(0.5f, 1.5f);
  glVertex2f(32.5f, 1.5f);
  glEnd();
  for (int x = 0; x < 32; ++x) EXPECT_EQ(c.r(x, 1) != 0, (x % 8) < 4) << x;
}

TEST(Raster, PolygonStipple) {
  Canvas c(32, 32);
  GLubyte pat[128];
  for (int i = 0; i < 128; ++i) pat[i] = 0xAA;  // 1010...: even columns on
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(pat);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 32, 32);
  for (int x = 0; x < 32; ++x) EXPECT_EQ(c.r(x, 5) != 0, x % 2 == 0) << x;
}

TEST(Raster, PolygonOffsetMovesDepth) {
  Canvas c(8, 8);
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 8, 8);  // z = 0 -> window 0.5
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0, 4);
  glDepthFunc(GL_LEQUAL);
  glColor3f(0, 1, 0);
  glRectf(0, 0, 8, 8);  // offset away: fails LEQUAL
  glFinish();
  EXPECT_EQ(c.buf[1], 0);
  glPolygonOffset(0, -4);
  glRectf(0, 0, 8, 8);  // offset toward: passes
  glFinish();
  EXPECT_EQ(c.buf[1], 255);
  GLfloat z = 0;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  glFinish();
  EXPECT_NEAR(z, 0.5 - 4.0 / 16777215.0, 1.0 / 16777215.0);
}

// Window z on a triangle sloped in depth is the plane through the (float)
// window-space vertices at the pixel centre, to well under 2^-16: the plane
// is not tilted by the 1/256 subpixel snapping of the edge equations (that
// was 3.4e-5 off on this triangle, the conformance suite's sloped scene).
TEST(Raster, SlopedDepthIsTheExactPlane) {
  Canvas c(64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  const float v[3][3] = {{0.55f, 0.6f, 0.2f}, {0.95f, 0.57f, -0.3f}, {0.8f, 0.93f, 0.1f}};
  glBegin(GL_TRIANGLES);
  for (const auto& p : v) glVertex3f(p[0], p[1], p[2]);
  glEnd();
  double X[3], Y[3], Z[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = (v[i][0] + 1.0f) * 32.0f;
    Y[i] = (v[i][1] + 1.0f) * 32.0f;
    Z[i] = double(v[i][2]) * 0.5 + 0.5;
  }
  const double x1 = X[1] - X[0], y1 = Y[1] - Y[0], z1 = Z[1] - Z[0];
  const double x2 = X[2] - X[0], y2 = Y[2] - Y[0], z2 = Z[2] - Z[0];
  const double det = x1 * y2 - x2 * y1;
  const double dzdx = (z1 * y2 - z2 * y1) / det, dzdy = (z2 * x1 - z1 * x2) / det;
  GLint w, h, bpv;
  void* buf;
  ASSERT_TRUE(OSMesaGetDepthBuffer(c.ctx, &w, &h, &bpv, &buf));
  const uint32_t* d = static_cast<const uint32_t*>(buf);
  int n = 0;
  double worst = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      uint32_t u = d[size_t(y) * 64 + x];
      if (u == 0xffffffu) continue;  // not covered
      ++n;
      double exact = Z[0] + dzdx * (x + 0.5 - X[0]) + dzdy * (y + 0.5 - Y[0]);
      worst = std::max(worst, std::fabs(u / 16777215.0 - exact));
    }
  EXPECT_GT(n, 20);
  EXPECT_LT(worst, 1e-6) << "max |z - plane| over " << n << " pixels";
}

// Rasterizing a set-up triangle tile by tile gives the same pixels as one
// pass (what issue 10's threaded tiles rely on).
TEST(Raster, TilesEqualWholeTriangle) {
  auto run = [](bool tiled) {
    Canvas c(64, 64);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    sgl::Context* ctx = sgl::current_context();
    sgl::RasterVertex v[3] = {};
    const float xy[3][2] = {{3.3f, 2.1f}, {61.7f, 20.4f}, {17.2f, 60.9f}};
    for (int i = 0; i < 3; ++i) {
      v[i].x = xy[i][0];
      v[i].y = xy[i][1];
      v[i].z = 0.5;
      v[i].q = 1.0f / (1 + i);
      v[i].color = sgl::vec4(i == 0, i == 1, i == 2, 1);
    }
    sgl::FragmentState fs = sgl::make_fragment_state(ctx, false);
    sgl::TriangleSetup s{};
    EXPECT_TRUE(sgl::setup_triangle(ctx, &v[0], &v[1], &v[2], &s));
    s.flat = false;
    s.z_offset = 0;
    auto job = std::make_unique<sgl::RasterJob>();
    sgl::fill_general_job(ctx, fs, s, job.get());
    if (!tiled) {
      sgl::rasterize_general_rows(job->gen, 0, 0, 64, 64);
    } else {
      for (int ty = 0; ty < 64; ty += 16)
        for (int tx = 0; tx < 64; tx += 16) sgl::rasterize_general_rows(job->gen, tx, ty, tx + 16, ty + 16);
    }
    return c.buf;
  };
  EXPECT_EQ(run(true), run(false));
}

// Antialiasing: coverage (4x4 samples per pixel) multiplies alpha; the sum
// of alpha over the image approximates the primitive's area.
double alpha_area(const Canvas& c) {
  double sum = 0;
  for (size_t i = 3; i < c.buf.size(); i += 4) sum += c.buf[i] / 255.0;
  return sum;
}

TEST(Raster, SmoothPointCoverage) {
  Canvas c(16, 16);
  glEnable(GL_POINT_SMOOTH);
  glPointSize(4);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_POINTS);
  glVertex2f(8.0f, 8.0f);
  glEnd();
  EXPECT_NEAR(alpha_area(c), 3.14159 * 4, 0.6);
  EXPECT_EQ(c.buf[(8 * 16 + 8) * 4 + 3], 255);  // fully covered centre
}

TEST(Raster, SmoothLineCoverage) {
  Canvas c(32, 16);
  glEnable(GL_LINE_SMOOTH);
  glLineWidth(2);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(4.0f, 8.0f);
  glVertex2f(24.0f, 8.0f);
  glEnd();
  EXPECT_NEAR(alpha_area(c), 40.0, 1.0);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_LINES);  // diagonal: same area
  glVertex2f(4.0f, 1.0f);
  glVertex2f(16.0f, 13.0f);
  glEnd();
  EXPECT_NEAR(alpha_area(c), 2.0 * 12.0 * 1.41421356, 1.5);
}

TEST(Raster, SmoothPolygonCoverage) {
  Canvas c(16, 16);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);  // the usual polygon-smooth blending: coverage adds up
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  glColor4f(1, 1, 1, 1);
  glRectf(2.5f, 2.5f, 6.5f, 5.5f);  // edges through pixel centres: half covered
  glFinish();
  EXPECT_NEAR(alpha_area(c), 12.0, 0.3);
  EXPECT_EQ(c.buf[(4 * 16 + 4) * 4 + 3], 255);
  EXPECT_EQ(c.buf[(4 * 16 + 2) * 4 + 3], 128);  // left edge pixel
}

// Textured triangles are queued to the rasterization threads and sample the
// texture object in place: a change of the texture after the draw (here
// glTexSubImage2D, glTexParameteri and glDeleteTextures) must not reach the
// triangles drawn before it. Big quads, so that the workers are still busy
// with the first one when the texture changes.
TEST(Raster, TextureChangesAfterADrawDoNotReachIt) {
  Canvas c(256, 256);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  const uint8_t red[4] = {255, 0, 0, 255}, blue[4] = {0, 0, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  auto quad = [](float x0, float x1) {
    glBegin(GL_QUADS);
    glTexCoord2f(0.5f, 0.5f);
    glVertex2f(x0, 0);
    glVertex2f(x1, 0);
    glVertex2f(x1, 256);
    glVertex2f(x0, 256);
    glEnd();
  };
  quad(0, 128);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  quad(128, 256);
  glFinish();
  for (int y : {0, 100, 255}) {
    EXPECT_EQ(c.buf[(size_t(y) * 256 + 10) * 4 + 0], 255) << "row " << y;
    EXPECT_EQ(c.buf[(size_t(y) * 256 + 10) * 4 + 2], 0) << "row " << y;
    EXPECT_EQ(c.buf[(size_t(y) * 256 + 200) * 4 + 2], 255) << "row " << y;
  }
  // a parameter change: GL_CLAMP_TO_BORDER with a green border after the draw
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  const float green[4] = {0, 1, 0, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, green);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  glTexCoord2f(0.5f, 0.5f);
  glVertex2f(0, 0);
  glVertex2f(256, 0);
  glVertex2f(256, 256);
  glVertex2f(0, 256);
  glEnd();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glDeleteTextures(1, &tex);
  glFinish();
  EXPECT_EQ(c.buf[(size_t(128) * 256 + 128) * 4 + 2], 255);  // blue, sampled inside
  EXPECT_EQ(c.buf[(size_t(128) * 256 + 128) * 4 + 0], 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The fast path (specialised, SIMD, queued to worker threads) must give the
// same bits as the general per-fragment path. GL_POLYGON_STIPPLE with its
// initial all-ones pattern changes no pixel but sends every fragment down
// the general path.
struct RandomScene {
  std::vector<uint8_t> color;
  std::vector<uint32_t> depth;
  std::vector<uint8_t> stencil;
};

// blend: 0 off, 1 GL_SRC_ALPHA/GL_ONE_MINUS_SRC_ALPHA (the SIMD spans' own
// case), 2 another function (the SIMD spans blend lane by lane)
RandomScene draw_random_scene(bool general, unsigned seed, GLenum depth_func, int blend, bool flat, GLenum fog = 0,
                              bool stencil = false, GLenum alpha = 0) {
  const int W = 67, H = 45;  // odd sizes: partial SIMD steps and bands
  RandomScene r;
  r.color.assign(size_t(W) * H * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  OSMesaMakeCurrent(ctx, r.color.data(), GL_UNSIGNED_BYTE, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearDepth(0.75);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth_func);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  if (blend) {
    glEnable(GL_BLEND);
    if (blend == 1) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    else glBlendFunc(GL_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (general) glEnable(GL_POLYGON_STIPPLE);
  if (alpha) {
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(alpha, 0.45f);
  }
  if (fog) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GLint(fog));
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 9.0f);
    glFogf(GL_FOG_DENSITY, 0.3f);
    const float fc[4] = {0.7f, 0.6f, 0.5f, 1.0f};
    glFogfv(GL_FOG_COLOR, fc);
  }
  unsigned st = seed;
  auto rnd = [&st] {
    st = st * 1664525u + 1013904223u;
    return float(st >> 8) / float(1u << 24);
  };
  auto triangles = [&](int n) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3 * n; ++i) {
      glColor4f(rnd() * 1.2f - 0.1f, rnd(), rnd(), rnd());
      glVertex3f(rnd() * 4 - 2, rnd() * 4 - 2, -1.5f - rnd() * 8);
    }
    glEnd();
  };
  if (stencil) {
    // a stencil-only pass (colour mask off), then a stencil-tested one
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
    triangles(40);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0x03);
    glStencilMask(0x0F);
    glStencilOp(GL_DECR, GL_KEEP, GL_INCR_WRAP);
    triangles(60);
  } else {
    triangles(100);
  }
  glFinish();
  if (stencil) {
    r.stencil.assign(size_t(W) * H, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);  // rows of 67 bytes
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r.stencil.data());
  }
  GLint w, h, bpv;
  void* d;
  OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &d);
  r.depth.assign(static_cast<uint32_t*>(d), static_cast<uint32_t*>(d) + size_t(W) * H);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return r;
}

TEST(FastPath, SameBitsAsTheGeneralPath) {
  int differing = 0;
  for (GLenum func : {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL})
    for (int blend : {0, 1, 2})
      for (bool flat : {false, true})
        for (unsigned seed : {1u, 7u}) {
          RandomScene a = draw_random_scene(true, seed, func, blend, flat);
          RandomScene b = draw_random_scene(false, seed, func, blend, flat);
          if (a.color != b.color || a.depth != b.depth) {
            ++differing;
            ADD_FAILURE() << "func " << func << " blend " << blend << " flat " << flat << " seed " << seed;
          }
          // and the scene draws something: not only the clear colour
          EXPECT_NE(std::count(b.depth.begin(), b.depth.end(), b.depth[0]), ptrdiff_t(b.depth.size()));
        }
  EXPECT_EQ(differing, 0);
}

// Stencil tests and writes, and stencil-only passes (colour mask off), take
// the fast path's spans (SIMD with the stencil lane by lane): the same
// colour, depth and stencil as the general path.
TEST(FastPath, StencilSameBitsAsTheGeneralPath) {
  int differing = 0;
  for (GLenum func : {GL_LESS, GL_ALWAYS})
    for (bool blend : {false, true})
      for (bool flat : {false, true}) {
        RandomScene a = draw_random_scene(true, 5, func, blend, flat, 0, true);
        RandomScene b = draw_random_scene(false, 5, func, blend, flat, 0, true);
        if (a.color != b.color || a.depth != b.depth || a.stencil != b.stencil) {
          ++differing;
          ADD_FAILURE() << "func " << func << " blend " << blend << " flat " << flat;
        }
        // the stencil buffer holds more than one value
        EXPECT_NE(std::count(b.stencil.begin(), b.stencil.end(), b.stencil[0]), ptrdiff_t(b.stencil.size()));
      }
  EXPECT_EQ(differing, 0);
}

// The alpha test takes the fast path's scalar spans (the colour first, then
// the tests), with fog and stencil too.
TEST(FastPath, AlphaTestSameBitsAsTheGeneralPath) {
  int differing = 0;
  for (GLenum alpha : {GL_GREATER, GL_LEQUAL, GL_GEQUAL})
    for (int blend : {0, 1, 2})
      for (bool flat : {false, true})
        for (int extra = 0; extra < 3; ++extra) {  // alone, with fog, with stencil
          const GLenum fog = extra == 1 ? GL_EXP : 0;
          RandomScene a = draw_random_scene(true, 9, GL_LESS, blend, flat, fog, extra == 2, alpha);
          RandomScene b = draw_random_scene(false, 9, GL_LESS, blend, flat, fog, extra == 2, alpha);
          RandomScene none = draw_random_scene(false, 9, GL_LESS, blend, flat, fog, extra == 2);
          if (a.color != b.color || a.depth != b.depth || a.stencil != b.stencil) {
            ++differing;
            ADD_FAILURE() << "alpha " << alpha << " blend " << blend << " flat " << flat << " extra " << extra;
          }
          EXPECT_NE(b.depth, none.depth) << "the alpha test discards fragments";
        }
  EXPECT_EQ(differing, 0);
}

// GL_FOG takes the fast path's spans: the same bits as the general
// path, for each fog mode, with and without blending and smooth shading.
TEST(FastPath, FogSameBitsAsTheGeneralPath) {
  int differing = 0;
  for (GLenum mode : {GL_LINEAR, GL_EXP, GL_EXP2})
    for (int blend : {0, 1, 2})
      for (bool flat : {false, true}) {
        RandomScene a = draw_random_scene(true, 3, GL_LESS, blend, flat, mode);
        RandomScene b = draw_random_scene(false, 3, GL_LESS, blend, flat, mode);
        RandomScene none = draw_random_scene(false, 3, GL_LESS, blend, flat);
        if (a.color != b.color || a.depth != b.depth) {
          ++differing;
          ADD_FAILURE() << "fog " << mode << " blend " << blend << " flat " << flat;
        }
        EXPECT_NE(b.color, none.color) << "fog changes the picture";
      }
  EXPECT_EQ(differing, 0);
}

}  // namespace
