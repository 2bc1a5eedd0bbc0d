// The OSMesa layer: contexts, current context per thread, resizing,
// row length and Y_UP, depth buffer access, front/back buffers.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <thread>
#include <vector>

namespace {

void fill(float r, float g, float b) {
  glClearColor(r, g, b, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}

TEST(OSMesa, ContextsAndCurrent) {
  std::vector<uint8_t> a(4 * 4 * 4), b(2 * 2 * 4);
  OSMesaContext c1 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  OSMesaContext c2 = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  glFinish();
  ASSERT_NE(c1, nullptr);
  ASSERT_NE(c2, nullptr);
  EXPECT_EQ(OSMesaCreateContext(OSMESA_BGRA, nullptr), nullptr);  // only RGBA
  EXPECT_EQ(OSMesaMakeCurrent(c1, a.data(), GL_FLOAT, 4, 4), GL_FALSE);
  ASSERT_TRUE(OSMesaMakeCurrent(c1, a.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_EQ(OSMesaGetCurrentContext(), c1);
  fill(1, 0, 0);
  glFinish();
  ASSERT_TRUE(OSMesaMakeCurrent(c2, b.data(), GL_UNSIGNED_BYTE, 2, 2));
  EXPECT_EQ(OSMesaGetCurrentContext(), c2);
  fill(0, 1, 0);
  glFinish();
  EXPECT_EQ(a[0], 255);
  EXPECT_EQ(b[1], 255);
  // state is per context
  ASSERT_TRUE(OSMesaMakeCurrent(c1, a.data(), GL_UNSIGNED_BYTE, 4, 4));
  GLfloat cc[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
  glFinish();
  EXPECT_EQ(cc[0], 1.0f);
  // the current context is per thread
  std::thread t([] { EXPECT_EQ(OSMesaGetCurrentContext(), nullptr); });
  t.join();
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  glFinish();
  EXPECT_EQ(v, 4);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  glFinish();
  EXPECT_EQ(v, OSMESA_RGBA);
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  glFinish();
  EXPECT_EQ(v, 1);
  OSMesaDestroyContext(c1);
  glFinish();
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  OSMesaDestroyContext(c2);
}

TEST(OSMesa, ResizeKeepsViewportFromFirstBind) {
  std::vector<uint8_t> a(4 * 4 * 4), b(8 * 6 * 4);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  glFinish();
  ASSERT_TRUE(OSMesaMakeCurrent(c, a.data(), GL_UNSIGNED_BYTE, 4, 4));
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 8, 6));
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  glFinish();
  EXPECT_EQ(vp[2], 4);  // as Mesa: the viewport is set on the first bind only
  glViewport(0, 0, 8, 6);
  fill(0, 0, 1);
  glFinish();
  EXPECT_EQ(b[(8 * 6 - 1) * 4 + 2], 255);
  GLint w, h, bpv;
  void* depth;
  glFinish();
  ASSERT_TRUE(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &depth));
  EXPECT_EQ(w, 8);
  EXPECT_EQ(h, 6);
  EXPECT_EQ(bpv, 4);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(static_cast<uint32_t*>(depth)[0], 0xFFFFFFu);
  GLint fmt;
  void* color;
  glFinish();
  ASSERT_TRUE(OSMesaGetColorBuffer(c, &w, &h, &fmt, &color));
  EXPECT_EQ(color, b.data());
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, RowLengthAndYDown) {
  std::vector<uint8_t> buf(6 * 3 * 4, 0);  // 4x3 image in rows of 6 pixels
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  glFinish();
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 3));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, 6);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 4, 1);  // bottom GL row -> last memory row when Y_UP = 0
  fill(1, 1, 1);
  glFinish();
  EXPECT_EQ(buf[(2 * 6 + 0) * 4], 255);
  EXPECT_EQ(buf[(2 * 6 + 4) * 4], 0);  // beyond the width, inside the row length
  EXPECT_EQ(buf[0], 0);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, FrontAndBackBuffers) {
  std::vector<uint8_t> buf(2 * 2 * 4, 0);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
  fill(1, 0, 0);  // back = the caller's buffer
  glFinish();
  EXPECT_EQ(buf[0], 255);
  glDrawBuffer(GL_FRONT);
  fill(0, 1, 0);
  glFinish();
  EXPECT_EQ(buf[0], 255);  // the front buffer is internal
  EXPECT_EQ(buf[1], 0);
  glReadBuffer(GL_FRONT);
  GLubyte px[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glFinish();
  EXPECT_EQ(px[1], 255);
  softgl_swap_buffers(c);  // back -> front
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glFinish();
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  glDrawBuffer(GL_FRONT_AND_BACK);
  fill(0, 0, 1);
  glFinish();
  EXPECT_EQ(buf[2], 255);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glFinish();
  EXPECT_EQ(px[2], 255);
  GLint w, h;
  void* front;
  glFinish();
  ASSERT_TRUE(softgl_get_front_buffer(c, &w, &h, &front));
  EXPECT_EQ(static_cast<uint8_t*>(front)[2], 255);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, ProcAddressAndAttribs) {
  EXPECT_NE(OSMesaGetProcAddress("glClear"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("OSMesaMakeCurrent"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("glNotAThing"), nullptr);
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int v21[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(v21, nullptr), nullptr);
  const int ok[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 8, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(ok, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<uint8_t> buf(16);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
  GLint bits;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  EXPECT_EQ(bits, 0);
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  EXPECT_EQ(bits, 8);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

}  // namespace
