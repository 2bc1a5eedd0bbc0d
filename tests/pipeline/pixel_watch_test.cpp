// Pixel history in the pipeline (softgl_watch_pixel): the fragments one pixel
// receives and what each per-fragment operation did, and that watching
// changes no pixel of the drawing.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cstring>
#include <vector>

#include "soft_context.h"

namespace {

std::vector<softgl_fragment> take(OSMesaContext ctx) {
  std::vector<softgl_fragment> out;
  softgl_fragment batch[4];
  while (GLint n = softgl_take_fragments(ctx, batch, 4)) out.insert(out.end(), batch, batch + n);
  return out;
}

void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

class PixelWatch : public SoftGLTest {};

// The second triangle at the pixel lies behind the first: its fragment is
// recorded with the two depths the test compared, and it writes nothing.
TEST_F(PixelWatch, DepthTestKillsTheSecondTriangle) {
  softgl_watch_pixel(ctx_, 10, 10);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(1, 0, 0);
  quad(0, 0, 20, 20, 0.0f);  // window z 0.5
  glColor3f(0, 0, 1);
  quad(0, 0, 20, 20, -0.5f);  // window z (1 - z) / 2 = 0.75: behind
  std::vector<softgl_fragment> f = take(ctx_);
  // a quad is two triangles; the pixel lies in exactly one of each quad's
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].kind, GLenum(SOFTGL_FRAGMENT_TRIANGLE));
  EXPECT_EQ(f[0].depth_test, SOFTGL_STAGE_PASSED);
  EXPECT_EQ(f[0].depth_func, GLenum(GL_LESS));
  EXPECT_EQ(f[0].depth_stored, 0xFFFFFFu);
  EXPECT_EQ(f[0].depth_after, f[0].depth_fragment);
  EXPECT_EQ(f[0].color_after[0], 255);
  EXPECT_EQ(f[0].color_before[0], 0);
  EXPECT_FLOAT_EQ(f[0].color[0], 1.0f);
  EXPECT_EQ(f[1].depth_test, SOFTGL_STAGE_FAILED);
  EXPECT_EQ(f[1].depth_stored, f[0].depth_fragment);
  EXPECT_GT(f[1].depth_fragment, f[0].depth_fragment);
  EXPECT_EQ(f[1].blend, SOFTGL_STAGE_NOT_REACHED);
  EXPECT_EQ(std::memcmp(f[1].color_after, f[1].color_before, 4), 0);
  EXPECT_GT(f[1].primitive, f[0].primitive);
  EXPECT_EQ(px(10, 10)[0], 255);
  EXPECT_EQ(px(10, 10)[2], 0);
  glDisable(GL_DEPTH_TEST);
}

// A pixel where the stencil buffer holds 0 under GL_EQUAL 1: the stencil test
// fails with both values, the depth test is not reached.
TEST_F(PixelWatch, StencilMaskedPixel) {
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  quad(0, 0, 8, 64, 0);  // stencil 1 on the left
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  softgl_watch_pixel(ctx_, 20, 5);
  glStencilFunc(GL_EQUAL, 1, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glColor3f(0, 1, 0);
  quad(0, 0, 64, 64, 0);
  std::vector<softgl_fragment> f = take(ctx_);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].stencil_test, SOFTGL_STAGE_FAILED);
  EXPECT_EQ(f[0].stencil_func, GLenum(GL_EQUAL));
  EXPECT_EQ(f[0].stencil_ref, 1u);
  EXPECT_EQ(f[0].stencil_stored, 0u);
  EXPECT_EQ(f[0].depth_test, SOFTGL_STAGE_OFF);
  EXPECT_EQ(f[0].blend, SOFTGL_STAGE_NOT_REACHED);
  EXPECT_EQ(px(20, 5)[1], 0);
  EXPECT_EQ(px(4, 5)[1], 255);
  glDisable(GL_STENCIL_TEST);
}

// A blended fragment: its source colour, the destination it met and the result.
TEST_F(PixelWatch, BlendedPixelWithItsInputs) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  softgl_watch_pixel(ctx_, 30, 30);
  glColor4f(1, 0, 0, 0.5f);
  quad(0, 0, 64, 64, 0);
  std::vector<softgl_fragment> f = take(ctx_);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].blend, SOFTGL_STAGE_PASSED);
  EXPECT_FLOAT_EQ(f[0].shaded[0], 1.0f);
  EXPECT_FLOAT_EQ(f[0].shaded[3], 0.5f);
  EXPECT_EQ(f[0].color_before[2], 255);
  EXPECT_EQ(f[0].color_after[0], 128);
  EXPECT_EQ(f[0].color_after[2], 128);
  EXPECT_EQ(std::memcmp(f[0].color_after, px(30, 30), 4), 0);
  glDisable(GL_BLEND);
}

// A triangle fragment outside the scissor rectangle is recorded as killed by
// the scissor test; lines, points, bitmaps and pixel rectangles are recorded
// with their kind; a pixel outside every primitive records nothing.
TEST_F(PixelWatch, KindsAndTheScissorTest) {
  glClear(GL_COLOR_BUFFER_BIT);
  softgl_watch_pixel(ctx_, 40, 40);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 16, 16);
  quad(0, 0, 64, 64, 0);
  glDisable(GL_SCISSOR_TEST);
  std::vector<softgl_fragment> f = take(ctx_);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].scissor, SOFTGL_STAGE_FAILED);
  EXPECT_EQ(px(40, 40)[0], 0);
  glBegin(GL_LINES);
  glVertex2f(0, 40.5f);
  glVertex2f(64, 40.5f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(40.5f, 40.5f);
  glEnd();
  glRasterPos2i(40, 40);
  const GLubyte bits[4] = {0x80, 0, 0, 0};
  glBitmap(1, 1, 0, 0, 0, 0, bits);
  const GLubyte rgba[4] = {1, 2, 3, 4};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  quad(50, 50, 60, 60, 0);  // elsewhere
  f = take(ctx_);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].kind, GLenum(SOFTGL_FRAGMENT_LINE));
  EXPECT_EQ(f[1].kind, GLenum(SOFTGL_FRAGMENT_POINT));
  EXPECT_EQ(f[2].kind, GLenum(SOFTGL_FRAGMENT_BITMAP));
  EXPECT_EQ(f[3].kind, GLenum(SOFTGL_FRAGMENT_PIXELS));
  EXPECT_EQ(f[3].color_after[0], 1);
  EXPECT_EQ(f[3].color_after[3], 4);
  softgl_watch_pixel(ctx_, -1, -1);
  quad(0, 0, 64, 64, 0);
  EXPECT_TRUE(take(ctx_).empty());
}

// Watching changes no pixel: the same scene (depth, blending, texturing,
// many small triangles) drawn watched and unwatched gives the same buffers.
TEST(PixelWatchDrawing, WatchingChangesNoPixel) {
  auto draw = [](bool watch) {
    SoftContext c(48, 48);
    if (watch) softgl_watch_pixel(c.ctx, 17, 23);
    c.ortho_pixels();
    glClearColor(0.2f, 0.3f, 0.4f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    GLubyte texels[4 * 4 * 4];
    for (int i = 0; i < 64; ++i) texels[i] = GLubyte(i * 37);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 40; ++i) {
      const float x = float((i * 7) % 40), y = float((i * 11) % 40), z = float(i % 5) * 0.1f;
      glColor4f(float(i % 3) / 2, float(i % 5) / 4, 1, 0.7f);
      glTexCoord2f(0, 0);
      glVertex3f(x, y, z);
      glTexCoord2f(1, 0);
      glVertex3f(x + 12.3f, y + 1.7f, z);
      glTexCoord2f(0, 1);
      glVertex3f(x + 2.1f, y + 13.9f, z);
    }
    glEnd();
    glFinish();
    std::vector<uint8_t> out(c.buf);
    GLint w = 0, h = 0, bpv = 0;
    void* depth = nullptr;
    OSMesaGetDepthBuffer(c.ctx, &w, &h, &bpv, &depth);
    const uint8_t* d = static_cast<const uint8_t*>(depth);
    out.insert(out.end(), d, d + size_t(w) * h * bpv);
    if (watch) {
      EXPECT_FALSE(take(c.ctx).empty());
    }
    glDeleteTextures(1, &tex);
    return out;
  };
  EXPECT_EQ(draw(false), draw(true));
}

}  // namespace
