// A window framebuffer without alpha bits (SOFTGL_ALPHA_BITS 0 in
// OSMesaCreateContextAttribs, a visual "rgba 8/8/8/0"): every read of it
// sees alpha 1.0 (glReadPixels, glCopyPixels, glCopyTexImage*, glAccum,
// blending's destination alpha), GL_ALPHA_BITS is 0, framebuffer objects
// keep their alpha. Expected values from GL 1.5 (4.1.8 blending, 4.2.4
// glAccum, 4.3.2 reading pixels: "if there is no alpha buffer, A is 1.0",
// 3.8.1 glCopyTexImage reads as glCopyPixels does). The reference for the
// random scenes is an RGBA window whose alpha is 1.0 and never written
// (cleared to 1, alpha write mask off): what a buffer without alpha reads;
// on Mesa's OSMesa too, where it can be loaded (Mesa 22.3's own OSMESA_RGB
// buffers draw no triangles, so they cannot be the reference).
//
// The FastPath.* tests here also run with SOFTGL_SIMD=0 and =avx2 (the
// scalar and AVX2 spans, tests/pipeline/CMakeLists.txt), AlphaBits.* too.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "main/context.h"
#include "image_compare.h"

namespace {

static_assert(SOFTGL_ALPHA_BITS < 0x30 || SOFTGL_ALPHA_BITS > 0x37, "outside Mesa's OSMESA_* attribute values");

OSMesaContext create_context(int alpha_bits, int accum_bits = 0) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         SOFTGL_ALPHA_BITS,
                         alpha_bits,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_ACCUM_BITS,
                         accum_bits,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

// The window kinds a scene is drawn in.
enum Kind {
  kAlphaLess,    // SOFTGL_ALPHA_BITS 0
  kRgba,         // an ordinary RGBA window
  kAlphaMasked,  // RGBA, alpha cleared to 1.0 and the alpha write mask off (the reference)
};

// A w x h window with glOrtho(0, w, 0, h, -1, 1), current while it lives.
struct Window {
  int w, h;
  std::vector<uint8_t> buf;
  OSMesaContext ctx;
  Window(int w_, int h_, Kind kind, int accum_bits = 0) : w(w_), h(h_), buf(size_t(w_) * h_ * 4, 0) {
    ctx = create_context(kind == kAlphaLess ? 0 : 8, accum_bits);
    EXPECT_NE(ctx, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (kind == kAlphaMasked) {
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    }
  }
  ~Window() {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  std::vector<uint8_t> read() const {
    std::vector<uint8_t> v(size_t(w) * h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
    return v;
  }
};

GLint get_int(GLenum pname) {
  GLint v = -1;
  glGetIntegerv(pname, &v);
  return v;
}

// The colour the tests clear to: alpha 0, which a window without alpha
// bits does not keep.
void clear_to(float r, float g, float b, float a) {
  glClearColor(r, g, b, a);
  glClear(GL_COLOR_BUFFER_BIT);
}

// float_to_u8 (fragment.h): the conversion of a blended colour
int u8(float c) { return c > 0.0f ? int(std::min(c, 1.0f) * 255.0f + 0.5f) : 0; }

using Rgba = std::array<int, 4>;
Rgba pixel_of(const std::vector<uint8_t>& v, int w, int x, int y) {
  const uint8_t* p = &v[(size_t(y) * w + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

TEST(AlphaBits, AttributeAndGetAlphaBits) {
  {
    Window win(4, 4, kAlphaLess);
    EXPECT_EQ(get_int(GL_ALPHA_BITS), 0);
    EXPECT_EQ(get_int(GL_RED_BITS), 8);
    EXPECT_EQ(get_int(GL_GREEN_BITS), 8);
    EXPECT_EQ(get_int(GL_BLUE_BITS), 8);
    GLint format = 0;
    OSMesaGetIntegerv(OSMESA_FORMAT, &format);
    EXPECT_EQ(format, OSMESA_RGBA);  // the caller's buffer stays RGBA8
  }
  {
    Window win(4, 4, kRgba);
    EXPECT_EQ(get_int(GL_ALPHA_BITS), 8);
  }
  std::vector<uint8_t> buf(16 * 4);
  for (OSMesaContext c : {OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr), create_context(5)}) {
    ASSERT_NE(c, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
    EXPECT_EQ(get_int(GL_ALPHA_BITS), 8);  // any alpha bits but 0 give 8
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(c);
  }
  const int unknown[] = {SOFTGL_ALPHA_BITS + 1, 0, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(unknown, nullptr), nullptr);
}

TEST(AlphaBits, ReadPixelsGiveAlphaOne) {
  for (Kind kind : {kAlphaLess, kRgba}) {
    Window win(37, 5, kind);
    const int a8 = kind == kAlphaLess ? 255 : 0;
    const float af = kind == kAlphaLess ? 1.0f : 0.0f;
    clear_to(0.2f, 0.4f, 0.6f, 0.0f);
    const std::vector<uint8_t> v = win.read();  // GL_RGBA, GL_UNSIGNED_BYTE
    for (int y = 0; y < win.h; ++y)
      for (int x = 0; x < win.w; ++x) ASSERT_EQ(pixel_of(v, win.w, x, y), (Rgba{51, 102, 153, a8})) << x << "," << y;
    glFinish();
    EXPECT_EQ(win.buf[3], 0);  // the stored byte is the clear's: the read made it 255
    float f[4];
    glReadPixels(3, 2, 1, 1, GL_RGBA, GL_FLOAT, f);
    EXPECT_FLOAT_EQ(f[0], 51 / 255.0f);
    EXPECT_EQ(f[3], af);
    uint8_t b[4];
    glReadPixels(3, 2, 1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, b);
    EXPECT_EQ(b[0], a8);
    glReadPixels(3, 2, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, b);
    EXPECT_EQ((Rgba{b[0], b[1], b[2], b[3]}), (Rgba{153, 102, 51, a8}));
    glReadPixels(3, 2, 1, 1, GL_LUMINANCE_ALPHA, GL_FLOAT, f);
    EXPECT_EQ(f[1], af);
    GLuint packed = 0;
    glReadPixels(3, 2, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &packed);
    EXPECT_EQ(packed, 0x336699u << 8 | unsigned(a8));
    // the pixel transfer applies to the alpha read: 1.0 * scale + bias
    glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.125f);
    glReadPixels(3, 2, 1, 1, GL_RGBA, GL_FLOAT, f);
    EXPECT_FLOAT_EQ(f[3], af * 0.5f + 0.125f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    // the front buffer is a window buffer too
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    clear_to(0.0f, 1.0f, 0.0f, 0.0f);
    glReadPixels(36, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
    EXPECT_EQ((Rgba{b[0], b[1], b[2], b[3]}), (Rgba{0, 255, 0, a8}));
  }
}

// Draws a w x h rectangle covering the window in colour c, in one of the
// ways the pipeline has: the fast path (flat rectangle, smooth triangles),
// the general per-fragment path (polygon stipple), the textured span loops,
// glDrawPixels (fragments one by one), both colour buffers at once.
enum Draw { kFlatRect, kSmoothTriangles, kStippled, kTextured, kDrawPixels, kFrontAndBack, kDrawCount };

void cover(Draw how, int w, int h, const float* c) {
  GLuint tex = 0;
  if (how == kStippled) glEnable(GL_POLYGON_STIPPLE);  // the initial all-ones pattern
  if (how == kFrontAndBack) glDrawBuffer(GL_FRONT_AND_BACK);
  if (how == kTextured) {
    const uint8_t white[4] = {255, 255, 255, 255};  // GL_MODULATE by 1.0: the colour itself
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
  }
  glColor4fv(c);
  if (how == kFlatRect) {
    glShadeModel(GL_FLAT);
    glRectf(0, 0, float(w), float(h));
    glShadeModel(GL_SMOOTH);
  } else if (how == kDrawPixels) {
    std::vector<float> img(size_t(w) * h * 4);
    for (size_t i = 0; i < img.size(); ++i) img[i] = c[i % 4];
    glRasterPos2i(0, 0);
    glDrawPixels(w, h, GL_RGBA, GL_FLOAT, img.data());
  } else {
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0.5f, 0.5f);
    glVertex2f(0, 0);
    glVertex2f(float(w), 0);
    glVertex2f(float(w), float(h));
    glVertex2f(0, 0);
    glVertex2f(float(w), float(h));
    glVertex2f(0, float(h));
    glEnd();
  }
  glDisable(GL_POLYGON_STIPPLE);
  if (how == kFrontAndBack) glDrawBuffer(GL_BACK);  // (a framebuffer object has no GL_BACK)
  if (tex) {
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
  }
}

TEST(AlphaBits, BlendingReadsDestinationAlphaOne) {
  struct Case {
    GLenum src, dst;
    float color[4];
    Rgba alpha_less, rgba;  // over the clear colour (51, 102, 153) with stored alpha 0
  };
  Case cases[] = {
      // 0 * src + 1 * dst; with alpha 0 stored: 1 * src + 0 * dst
      {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, {1, 1, 1, 0.5f}, {51, 102, 153, 255}, {255, 255, 255, 128}},
      {GL_DST_ALPHA, GL_ZERO, {0.8f, 0.6f, 0.4f, 0.5f}, {204, 153, 102, 255}, {0, 0, 0, 0}},
      // GL_SRC_ALPHA_SATURATE: min(As, 1 - Ad) = 0
      {GL_SRC_ALPHA_SATURATE, GL_ONE, {1, 1, 1, 0.5f}, {51, 102, 153, 255}, {}},
      {GL_ZERO, GL_ONE_MINUS_DST_ALPHA, {1, 1, 1, 1}, {0, 0, 0, 255}, {51, 102, 153, 0}},
      {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, {0.4f, 0.2f, 0.0f, 0.0f}, {102, 51, 0, 255}, {51, 102, 153, 0}},
  };
  // with alpha 0 stored: 1 * 0.5 + dst, alpha 0.5 * 1 + 0
  cases[2].rgba = {u8(0.5f + 51 / 255.0f), u8(0.5f + 102 / 255.0f), u8(0.5f + 153 / 255.0f), 128};
  for (Kind kind : {kAlphaLess, kRgba})
    for (int how = 0; how < kDrawCount; ++how)
      for (const Case& c : cases) {
        Window win(37, 11, kind);
        clear_to(0.2f, 0.4f, 0.6f, 0.0f);
        glDrawBuffer(GL_FRONT);
        clear_to(0.2f, 0.4f, 0.6f, 0.0f);
        glDrawBuffer(GL_BACK);
        glEnable(GL_BLEND);
        glBlendFunc(c.src, c.dst);
        cover(Draw(how), win.w, win.h, c.color);
        const Rgba want = kind == kAlphaLess ? c.alpha_less : c.rgba;
        for (GLenum buffer : {GL_BACK, GL_FRONT}) {
          if (buffer == GL_FRONT && how != kFrontAndBack) continue;
          glReadBuffer(buffer);
          const std::vector<uint8_t> v = win.read();
          int wrong = 0;
          for (int y = 0; y < win.h; ++y)
            for (int x = 0; x < win.w; ++x) wrong += pixel_of(v, win.w, x, y) != want;
          EXPECT_EQ(wrong, 0) << "kind " << kind << " draw " << how << " blend " << c.src << "," << c.dst << " buffer "
                              << buffer << ": (0,0) is " << ::testing::PrintToString(pixel_of(v, win.w, 0, 0));
        }
      }
}

// Random overlapping triangles (the later ones blend with what the earlier
// ones stored), blend functions reading the destination alpha: in a window
// without alpha bits on the fast path and on the general path, and in the
// alpha-masked RGBA reference (a partial colour mask: the general path).
// The readbacks are the same bytes.
std::vector<uint8_t> random_blended_scene(Kind kind, bool general, int blend, bool flat, unsigned seed,
                                          std::vector<uint32_t>* depth) {
  Window win(67, 45, kind);  // odd sizes: partial SIMD steps and bands
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glClearColor(0.1f, 0.2f, 0.3f, 0.0f);
  glClearDepth(0.75);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  static const GLenum kBlends[][2] = {
      {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA},
      {GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
      {GL_SRC_ALPHA_SATURATE, GL_ONE},
      {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},  // the SIMD spans' own blend (stores an alpha)
  };
  unsigned st = seed;
  auto rnd = [&st] {
    st = st * 1664525u + 1013904223u;
    return float(st >> 8) / float(1u << 24);
  };
  if (general) glEnable(GL_POLYGON_STIPPLE);
  for (int pass = 0; pass < 2; ++pass) {
    // first unblended triangles store their alpha (don't care without alpha
    // bits), then the blended ones read it
    if (pass == 1) {
      glEnable(GL_BLEND);
      glBlendFunc(kBlends[blend][0], kBlends[blend][1]);
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3 * 60; ++i) {
      glColor4f(rnd() * 1.2f - 0.1f, rnd(), rnd(), rnd());
      glVertex3f(rnd() * 4 - 2, rnd() * 4 - 2, -1.5f - rnd() * 8);
    }
    glEnd();
  }
  glFinish();
  GLint w, h, bpv;
  void* d;
  OSMesaGetDepthBuffer(win.ctx, &w, &h, &bpv, &d);
  depth->assign(static_cast<uint32_t*>(d), static_cast<uint32_t*>(d) + size_t(w) * h);
  return win.read();
}

TEST(FastPath, AlphaLessWindowBlendsAsAlphaOneSameBitsAsTheGeneralPath) {
  for (int blend = 0; blend < 4; ++blend)
    for (bool flat : {false, true})
      for (unsigned seed : {2u, 9u}) {
        std::vector<uint32_t> dr, dg, df;
        const std::vector<uint8_t> ref = random_blended_scene(kAlphaMasked, true, blend, flat, seed, &dr);
        const std::vector<uint8_t> gen = random_blended_scene(kAlphaLess, true, blend, flat, seed, &dg);
        const std::vector<uint8_t> fast = random_blended_scene(kAlphaLess, false, blend, flat, seed, &df);
        EXPECT_TRUE(gen == ref) << "general path, blend " << blend << " flat " << flat << " seed " << seed;
        EXPECT_TRUE(fast == ref) << "fast path, blend " << blend << " flat " << flat << " seed " << seed;
        EXPECT_TRUE(dr == dg && dr == df);
        int opaque = 0, distinct = 0;
        for (size_t i = 0; i < fast.size(); i += 4) {
          opaque += fast[i + 3] == 255;
          distinct += fast[i] != fast[0] || fast[i + 1] != fast[1] || fast[i + 2] != fast[2];
        }
        EXPECT_EQ(opaque, int(fast.size() / 4));
        EXPECT_GT(distinct, 500);  // the scene draws something
      }
}

TEST(AlphaBits, CopyTexImageReadsAlphaOne) {
  for (Kind kind : {kAlphaLess, kRgba}) {
    Window win(8, 8, kind);
    const int a8 = kind == kAlphaLess ? 255 : 0;
    clear_to(0.2f, 0.4f, 0.6f, 0.0f);
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 0);
    std::vector<uint8_t> t(8 * 8 * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    EXPECT_EQ(pixel_of(t, 8, 0, 0), (Rgba{51, 102, 153, a8}));
    EXPECT_EQ(pixel_of(t, 8, 7, 7), (Rgba{51, 102, 153, a8}));
    // glCopyTexSubImage2D of another colour into the middle
    clear_to(1.0f, 0.0f, 0.0f, 0.0f);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, 4, 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    EXPECT_EQ(pixel_of(t, 8, 3, 3), (Rgba{255, 0, 0, a8}));
    EXPECT_EQ(pixel_of(t, 8, 1, 1), (Rgba{51, 102, 153, a8}));
    // an alpha texture: its alpha is the buffer's
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 0, 0, 4, 4, 0);
    uint8_t a[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_ALPHA, GL_UNSIGNED_BYTE, a);
    EXPECT_EQ(a[5], a8);
    // 1D
    GLuint t1;
    glGenTextures(1, &t1);
    glBindTexture(GL_TEXTURE_1D, t1);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 8, 0);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
    EXPECT_EQ(pixel_of(t, 8, 4, 0), (Rgba{255, 0, 0, a8}));
    glDeleteTextures(2, tex);
    glDeleteTextures(1, &t1);
  }
}

TEST(AlphaBits, CopyPixelsReadsAlphaOne) {
  // The left half, red with alpha 0, copied onto the right half through the
  // alpha test (GL_GREATER 0.5): it passes only with the alpha read as 1.0.
  for (Kind kind : {kAlphaLess, kRgba}) {
    Window win(16, 8, kind);
    clear_to(0.2f, 0.4f, 0.6f, 0.0f);
    glColor4f(1, 0, 0, 0);
    glRectf(0, 0, 8, 8);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glRasterPos2i(8, 0);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    glDisable(GL_ALPHA_TEST);
    const std::vector<uint8_t> v = win.read();
    EXPECT_EQ(pixel_of(v, 16, 12, 4), kind == kAlphaLess ? (Rgba{255, 0, 0, 255}) : (Rgba{51, 102, 153, 0}));
  }
}

TEST(AlphaBits, AccumReadsAlphaOne) {
  // 37 pixels a row: 148 components, the SIMD rows (16 or 8 a step) and the scalar tail
  const int W = 37, H = 3;
  std::vector<int16_t> accum[3];
  std::vector<uint8_t> out[3];
  int i = 0;
  for (Kind kind : {kAlphaLess, kAlphaMasked, kRgba}) {
    Window win(W, H, kind, 16);
    glClearColor(0.2f, 0.4f, 0.6f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);  // kAlphaMasked keeps its alpha 1.0
    glAccum(GL_LOAD, 0.5f);
    glAccum(GL_ACCUM, 0.25f);
    glFinish();
    accum[i] = std::vector<int16_t>(sgl::current_context()->fb.accum.begin(), sgl::current_context()->fb.accum.end());
    glAccum(GL_RETURN, 1.0f);
    out[i] = win.read();
    ++i;
  }
  // alpha: GL_LOAD 0.5 * 1.0, then + 0.25 * 1.0 (in 16-bit steps of 1/32767, rounded)
  const int16_t want = int16_t(std::lround((std::lround(0.5 * 32767) / 32767.0 + 0.25) * 32767));
  ASSERT_EQ(accum[0].size(), size_t(W) * H * 4);
  int wrong = 0;
  for (size_t k = 3; k < accum[0].size(); k += 4) wrong += accum[0][k] != want;
  EXPECT_EQ(wrong, 0) << "alpha of the accumulation buffer";
  EXPECT_TRUE(accum[0] == accum[1]);  // the alpha-masked reference: the same values in every channel
  EXPECT_EQ(accum[2][3], 0);          // an RGBA window's alpha 0
  EXPECT_EQ(accum[2][0], accum[0][0]);
  EXPECT_TRUE(out[0] == out[1]);
  const Rgba p = pixel_of(out[0], W, 0, 0), q = pixel_of(out[2], W, 0, 0);
  EXPECT_NEAR(p[0], 0.75 * 51, 1);  // 0.75 of (51, 102, 153)
  EXPECT_NEAR(p[1], 0.75 * 102, 1);
  EXPECT_NEAR(p[2], 0.75 * 153, 1);
  EXPECT_EQ(p[3], 255);
  EXPECT_EQ(q, (Rgba{p[0], p[1], p[2], 0}));  // an RGBA window: its alpha 0, returned
}

// A framebuffer object bound in a window without alpha bits has its own
// alpha: reads, blending and glCopyTexImage see it; GL_ALPHA_BITS is 8.
TEST(AlphaBits, FramebufferObjectKeepsItsAlpha) {
  Window win(8, 8, kAlphaLess);
  clear_to(0.2f, 0.4f, 0.6f, 0.0f);
  GLuint tex[2], fb;
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex[0], 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_COMPLETE_EXT));
  EXPECT_EQ(get_int(GL_ALPHA_BITS), 8);
  clear_to(0.2f, 0.4f, 0.6f, 0.25f);
  uint8_t p[4];
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ((Rgba{p[0], p[1], p[2], p[3]}), (Rgba{51, 102, 153, 64}));
  // 1 * (1 - 0.25) + dst * 0.25 (dst alpha 64/255) on the fast path
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
  cover(kSmoothTriangles, 8, 8, std::array<float, 4>{1, 1, 1, 1}.data());
  glDisable(GL_BLEND);
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  const float da = 64 / 255.0f;
  auto blended = [da](int d) { return u8(1.0f * (1.0f - da) + d / 255.0f * da); };
  const Rgba want{blended(51), blended(102), blended(153), blended(64)};
  EXPECT_EQ((Rgba{p[0], p[1], p[2], p[3]}), want);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 0);
  std::vector<uint8_t> t(8 * 8 * 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
  EXPECT_EQ(pixel_of(t, 8, 2, 2), want);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  EXPECT_EQ(get_int(GL_ALPHA_BITS), 0);
  glBindTexture(GL_TEXTURE_2D, tex[0]);  // rendered to: its alpha is what was drawn
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
  EXPECT_EQ(pixel_of(t, 8, 5, 5), want);
  EXPECT_EQ(pixel_of(win.read(), 8, 5, 5), (Rgba{51, 102, 153, 255}));  // the window, untouched
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(2, tex);
}

// OSMesaMakeCurrent while a framebuffer object is bound binds the caller's
// new buffer to the window framebuffer (as before, without alpha bits); the
// framebuffer object stays bound and drawn to.
TEST(AlphaBits, MakeCurrentWithAFramebufferObjectBoundRebindsTheWindow) {
  Window win(8, 8, kAlphaLess);
  GLuint tex, fb;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
  std::vector<uint8_t> other(16 * 16 * 4, 7);
  ASSERT_TRUE(OSMesaMakeCurrent(win.ctx, other.data(), GL_UNSIGNED_BYTE, 16, 16));
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 16);
  EXPECT_EQ(get_int(GL_FRAMEBUFFER_BINDING_EXT), GLint(fb));
  clear_to(1.0f, 0.0f, 0.0f, 0.5f);
  uint8_t p[4];
  glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ((Rgba{p[0], p[1], p[2], p[3]}), (Rgba{255, 0, 0, 128}));  // the framebuffer object's
  glFinish();
  EXPECT_EQ(other[0], 7);  // not the window's
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glViewport(0, 0, 16, 16);
  glScissor(0, 0, 16, 16);
  clear_to(0.0f, 1.0f, 0.0f, 0.0f);
  glReadPixels(15, 15, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  EXPECT_EQ((Rgba{p[0], p[1], p[2], p[3]}), (Rgba{0, 255, 0, 255}));  // still without alpha bits
  glFinish();
  EXPECT_EQ(other[(16 * 16 - 1) * 4 + 1], 255);  // the new buffer
  EXPECT_EQ(get_int(GL_ALPHA_BITS), 0);
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(1, &tex);
  ASSERT_TRUE(OSMesaMakeCurrent(win.ctx, win.buf.data(), GL_UNSIGNED_BYTE, 8, 8));
}

// The same scene on Mesa's OSMesa, RGBA with its alpha 1.0 and never
// written: smooth triangles blended with functions of the destination alpha.
void dst_alpha_scene(const GLApi& gl, int w, int h, bool mask_alpha) {
  gl.glViewport(0, 0, w, h);
  gl.glClearColor(0.1f, 0.3f, 0.5f, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (mask_alpha) gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl.glClearColor(0.1f, 0.3f, 0.5f, 0.0f);  // a program clearing alpha to 0
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(-1, 1, -1, 1, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  const GLenum blends[][2] = {{GL_ONE, GL_ZERO},  // a plain draw: the stored alpha varies
                              {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA},
                              {GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                              {GL_SRC_ALPHA_SATURATE, GL_ONE},
                              {GL_ONE_MINUS_DST_ALPHA, GL_ONE}};
  gl.glEnable(GL_BLEND);
  for (int i = 0; i < 5; ++i) {
    gl.glBlendFunc(blends[i][0], blends[i][1]);
    const float a = -0.9f + 0.3f * float(i + 1), b = a + 0.8f;
    gl.glBegin(GL_TRIANGLES);
    gl.glColor4f(0.9f, 0.2f, 0.1f * float(i), 0.2f);
    gl.glVertex2f(a, -0.9f);
    gl.glColor4f(0.1f, 0.8f, 0.3f, 0.9f);
    gl.glVertex2f(b, -0.5f);
    gl.glColor4f(0.4f, 0.4f, 0.9f, 0.5f);
    gl.glVertex2f(a + 0.2f, 0.9f);
    gl.glEnd();
  }
}

Image render_alpha_scene(Backend& b, bool alpha_less, int w, int h) {
  Image img;
  img.w = w;
  img.h = h;
  std::vector<uint8_t> buf(size_t(w) * h * 4, 0);
  OSMesaContext ctx = alpha_less ? create_context(0) : b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h)) throw std::runtime_error("context");
  dst_alpha_scene(b.gl, w, h, !alpha_less);
  b.gl.glFinish();
  img.rgba.resize(size_t(w) * h * 4);
  b.gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  b.gl.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return img;
}

TEST(AlphaBits, DestinationAlphaSceneMatchesMesaOnAnAlphaMaskedBuffer) {
  const int W = 96, H = 64;
  const Image ours = render_alpha_scene(soft_backend(), true, W, H);
  const Image masked = render_alpha_scene(soft_backend(), false, W, H);
  EXPECT_TRUE(ours.rgba == masked.rgba);
  int opaque = 0;
  for (size_t i = 3; i < ours.rgba.size(); i += 4) opaque += ours.rgba[i] == 255;
  EXPECT_EQ(opaque, W * H);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const Image theirs = render_alpha_scene(*mesa, false, W, H);
  const CompareResult r = compare_color(ours, theirs);
  std::printf("MESA_COMPARE alpha-less-dst-alpha raw=%d after-neighbour=%d\n", r.raw_mismatches, r.mismatches);
  EXPECT_LE(r.mismatches, W * H / 2000);
}

}  // namespace
