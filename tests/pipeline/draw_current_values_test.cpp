// The current colour, normal and texture coordinates after glDrawArrays and
// glDrawElements with those arrays enabled, against Mesa's: GL 2.1 section
// 2.8 leaves them undefined and Mesa keeps the values from before the draw,
// which a program's next immediate-mode vertices then use (a flight
// simulator's first frame drew its textured quads in the last array
// element's colour on soft). glArrayElement still sets them.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

std::vector<float> render(Backend& b) {
  std::vector<uint8_t> buf(16 * 16 * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  static const GLfloat pos[] = {-1, -1, 1, -1, 1, 1};
  static const GLfloat col[] = {1, 0, 0, 1, 0, 1, 0, 1, 0.25f, 0.5f, 0.75f, 1};
  static const GLfloat nrm[] = {1, 0, 0, 0, 1, 0, 0.6f, 0.8f, 0};
  static const GLfloat tex[] = {0, 0, 1, 0, 0.5f, 0.75f};
  static const GLubyte idx[] = {0, 1, 2};
  std::vector<float> out;
  auto current = [&] {
    GLfloat v[4];
    gl.glGetFloatv(GL_CURRENT_COLOR, v);
    out.insert(out.end(), v, v + 4);
    gl.glGetFloatv(GL_CURRENT_NORMAL, v);
    out.insert(out.end(), v, v + 3);
    gl.glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
    out.insert(out.end(), v, v + 4);
  };
  gl.glColor4f(0.5f, 0.5f, 0.5f, 1);
  gl.glNormal3f(0, 0, -1);
  gl.glTexCoord2f(0.125f, 0.25f);
  gl.glVertexPointer(2, GL_FLOAT, 0, pos);
  gl.glColorPointer(4, GL_FLOAT, 0, col);
  gl.glNormalPointer(GL_FLOAT, 0, nrm);
  gl.glTexCoordPointer(2, GL_FLOAT, 0, tex);
  for (GLenum a : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY}) gl.glEnableClientState(a);
  gl.glDrawArrays(GL_TRIANGLES, 0, 3);
  current();
  gl.glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
  current();
  gl.glBegin(GL_POINTS);
  gl.glArrayElement(2);  // sets them, as glColor, glNormal, glTexCoord do
  gl.glEnd();
  current();
  out.push_back(float(gl.glGetError()));
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return out;
}

TEST(DrawCurrentValues, DrawsKeepTheCurrentValuesAsMesaDoes) {
  const std::vector<float> ours = render(soft_backend());
  const std::vector<float> before = {0.5f, 0.5f, 0.5f, 1, 0, 0, -1, 0.125f, 0.25f, 0, 1};
  ASSERT_EQ(ours.size(), 34u);
  EXPECT_EQ(std::vector<float>(ours.begin(), ours.begin() + 11), before);       // after glDrawArrays
  EXPECT_EQ(std::vector<float>(ours.begin() + 11, ours.begin() + 22), before);  // after glDrawElements
  const std::vector<float> element2 = {0.25f, 0.5f, 0.75f, 1, 0.6f, 0.8f, 0, 0.5f, 0.75f, 0, 1};
  EXPECT_EQ(std::vector<float>(ours.begin() + 22, ours.begin() + 33), element2);  // after glArrayElement(2)
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  EXPECT_EQ(ours, render(*mesa));
}

// Display lists compiled from glDrawArrays: the list's draw leaves the current
// values as they were when it runs (GL_COMPILE, then glCallList), a
// GL_COMPILE_AND_EXECUTE draw sets them when compiled, as Mesa does; a list of
// glArrayElement vertices sets them when it runs.
std::vector<float> render_lists(Backend& b) {
  std::vector<uint8_t> buf(16 * 16 * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  static const GLfloat pos[] = {-1, -1, 1, -1, 1, 1};
  static const GLfloat col[] = {1, 0, 0, 1, 0, 1, 0, 1, 0.25f, 0.5f, 0.75f, 1};
  static const GLfloat tex[] = {0, 0, 1, 0, 0.5f, 0.75f};
  gl.glVertexPointer(2, GL_FLOAT, 0, pos);
  gl.glColorPointer(4, GL_FLOAT, 0, col);
  gl.glTexCoordPointer(2, GL_FLOAT, 0, tex);
  for (GLenum a : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY}) gl.glEnableClientState(a);
  std::vector<float> out;
  auto current = [&] {
    GLfloat v[4];
    gl.glGetFloatv(GL_CURRENT_COLOR, v);
    out.insert(out.end(), v, v + 4);
    gl.glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
    out.insert(out.end(), v, v + 4);
  };
  for (int variant = 0; variant < 3; ++variant) {
    gl.glColor4f(0.5f, 0.5f, 0.5f, 1);
    gl.glTexCoord2f(0.125f, 0.25f);
    const GLuint list = gl.glGenLists(1);
    gl.glNewList(list, variant == 1 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
    if (variant == 2) {
      gl.glBegin(GL_TRIANGLES);
      for (GLint i = 0; i < 3; ++i) gl.glArrayElement(i);
      gl.glEnd();
    } else {
      gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    gl.glEndList();
    current();
    gl.glColor4f(0.5f, 0.5f, 0.5f, 1);
    gl.glTexCoord2f(0.125f, 0.25f);
    gl.glCallList(list);
    current();
    gl.glDeleteLists(list, 1);
  }
  out.push_back(float(gl.glGetError()));
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return out;
}

TEST(DrawCurrentValues, ListedDrawsKeepThemWhenTheListRunsAsMesaDoes) {
  const std::vector<float> ours = render_lists(soft_backend());
  const std::vector<float> before = {0.5f, 0.5f, 0.5f, 1, 0.125f, 0.25f, 0, 1};
  const std::vector<float> last = {0.25f, 0.5f, 0.75f, 1, 0.5f, 0.75f, 0, 1};
  ASSERT_EQ(ours.size(), 49u);
  auto part = [&](int k) { return std::vector<float>(ours.begin() + 8 * k, ours.begin() + 8 * k + 8); };
  EXPECT_EQ(part(0), before);  // GL_COMPILE: nothing runs
  EXPECT_EQ(part(1), before);  // glCallList of the compiled glDrawArrays
  EXPECT_EQ(part(2), last);    // GL_COMPILE_AND_EXECUTE: the draw ran
  EXPECT_EQ(part(3), before);  // glCallList of it
  EXPECT_EQ(part(4), before);
  EXPECT_EQ(part(5), last);  // glCallList of glArrayElement vertices
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  EXPECT_EQ(ours, render_lists(*mesa));
}

}  // namespace
