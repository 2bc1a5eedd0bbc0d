// A 32x32 RGBA8 OSMesa canvas (24-bit depth) with glOrtho(0, 32, 0, 32, -1,
// 1): runs f on it and returns its pixels, expecting no GL error. For unit
// tests that compare two ways of drawing the same thing.
#pragma once
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cstdint>
#include <functional>
#include <vector>

inline std::vector<uint8_t> draw_32x32(const std::function<void()>& f) {
  std::vector<uint8_t> buf(32 * 32 * 4, 0);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 32, 32);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  f();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
  return buf;
}
