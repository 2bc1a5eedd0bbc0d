// A current libsoftgl context for unit tests that call gl* directly
// (softgl_core is linked statically into the test): SoftContext for a test
// body, SoftGLTest as a gtest fixture (64x64, 24-bit depth, 8-bit stencil,
// 16-bit accumulation, a pixel-exact projection; no GL error left at the end).
#pragma once
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cstdint>
#include <vector>

#include "gl_api.h"

struct SoftContext {
  std::vector<uint8_t> buf;
  OSMesaContext ctx;
  int w, h;
  SoftContext(int w_ = 16, int h_ = 16) : buf(size_t(w_) * h_ * 4), w(w_), h(h_) {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h);
  }
  ~SoftContext() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  const uint8_t* pixel(int x, int y) const {
    glFinish();  // OSMesa: rendering reaches the buffer by glFinish/glFlush
    return &buf[(size_t(y) * w + x) * 4];
  }
  // 2D pixel-exact projection: unit = pixel, centres at +0.5.
  void ortho_pixels() const {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
};

class SoftGLTest : public ::testing::Test {
 protected:
  static constexpr int W = 64, H = 64;
  void SetUp() override {
    buf_.assign(W * H * 4, 0);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    ASSERT_TRUE(ctx_);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, W, H));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  void TearDown() override {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  const uint8_t* px(int x, int y) const {
    glFinish();  // OSMesa: rendering reaches the buffer by glFinish/glFlush
    return &buf_[(size_t(y) * W + x) * 4];
  }
  std::vector<uint8_t> buf_;
  OSMesaContext ctx_ = nullptr;
};
