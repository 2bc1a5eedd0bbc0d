// glEnable/glDisable of the client arrays (GL_VERTEX_ARRAY, GL_COLOR_ARRAY...)
// through the OSMesa API, as GL 1.x programs call them: Mesa's compatibility
// profile switches the arrays as glEnableClientState does, without an
// error; soft does the same, so that a trace recorded there replays with its
// arrays on. Pixels, glIsEnabled answers and errors compared with Mesa's.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 16, kH = 16;

struct Result {
  std::vector<uint8_t> rgba;
  std::vector<GLint> answers;
};

Result render(Backend& b) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  Result r;
  gl.glViewport(0, 0, kW, kH);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, kW, 0, kH, -1, 1);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat left[] = {0, 0, 8, 0, 8, 16, 0, 16}, right[] = {8, 0, 16, 0, 16, 16, 8, 16};
  static const GLubyte red[] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  gl.glColor3f(0, 0, 1);
  gl.glVertexPointer(2, GL_FLOAT, 0, left);
  gl.glColorPointer(4, GL_UNSIGNED_BYTE, 0, red);
  gl.glEnable(GL_VERTEX_ARRAY);
  gl.glEnable(GL_COLOR_ARRAY);
  r.answers.push_back(GLint(gl.glGetError()));
  r.answers.push_back(gl.glIsEnabled(GL_VERTEX_ARRAY));
  r.answers.push_back(gl.glIsEnabled(GL_COLOR_ARRAY));
  gl.glDrawArrays(GL_QUADS, 0, 4);  // red on the left
  gl.glDisable(GL_COLOR_ARRAY);
  r.answers.push_back(gl.glIsEnabled(GL_COLOR_ARRAY));
  gl.glVertexPointer(2, GL_FLOAT, 0, right);
  gl.glColor3f(0, 1, 0);
  gl.glDrawArrays(GL_QUADS, 0, 4);  // the current colour on the right
  gl.glDisable(GL_VERTEX_ARRAY);
  r.answers.push_back(gl.glIsEnabled(GL_VERTEX_ARRAY));
  r.answers.push_back(GLint(gl.glGetError()));
  gl.glEnable(GL_VERTEX_ARRAY_POINTER);  // not a capability
  r.answers.push_back(GLint(gl.glGetError()));
  gl.glFinish();
  r.rgba = buf;
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return r;
}

TEST(EnableClientArrays, SwitchTheArraysAsMesaDoes) {
  Result ours = render(soft_backend());
  const std::vector<GLint> expect = {GL_NO_ERROR, GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE, GL_NO_ERROR, GL_INVALID_ENUM};
  EXPECT_EQ(ours.answers, expect);
  EXPECT_EQ(ours.rgba[(size_t(8) * kW + 4) * 4 + 0], 255);   // red from the array
  EXPECT_EQ(ours.rgba[(size_t(8) * kW + 12) * 4 + 1], 255);  // green, the current colour
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Result theirs = render(*mesa);
  EXPECT_EQ(ours.answers, theirs.answers);
  EXPECT_EQ(ours.rgba, theirs.rgba);
}

}  // namespace
