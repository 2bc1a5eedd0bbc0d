// EXT_stencil_two_side and ATI_separate_stencil through the OSMesa API: a
// scene of front- and back-facing quads whose stencil state differs per
// face, compared with Mesa's (stencil and colour exactly, and the answers of
// the stencil queries), and the extensions' error cases.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 32, kH = 32;

struct Result {
  std::vector<uint8_t> rgba, stencil;
  std::vector<GLint> answers;  // the queries, in order
};

// A front-facing quad on the left, a back-facing one on the right (both over
// the middle rows), each drawn twice with stencil INCR: what each face's
// state makes of it shows in the stencil buffer; then green where stencil == 2.
void two_side_scene(const GLApi& gl, bool ati, Result* r) {
  pixel_projection(gl, kW, kH);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClearStencil(0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.glEnable(GL_STENCIL_TEST);
  if (ati) {
    // front: always, INCR; back: never (fail: INCR twice -> 2... with KEEP on zpass)
    gl.glStencilFuncSeparateATI(GL_ALWAYS, GL_NEVER, 0, 0xFF);
    gl.glStencilOpSeparateATI(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR);
    gl.glStencilOpSeparateATI(GL_BACK, GL_INCR, GL_KEEP, GL_KEEP);
  } else {
    gl.glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    gl.glActiveStencilFaceEXT(GL_BACK);
    gl.glStencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    gl.glStencilMask(0x01);  // back faces write bit 0 only: INCR twice gives 1, 0 -> 1 -> (2 & 1 | 0) = 0
    gl.glActiveStencilFaceEXT(GL_FRONT);
    gl.glStencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  }
  gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  for (int pass = 0; pass < 2; ++pass) {
    gl.glBegin(GL_QUADS);  // counter-clockwise: front facing
    gl.glVertex2f(2, 8);
    gl.glVertex2f(14, 8);
    gl.glVertex2f(14, 24);
    gl.glVertex2f(2, 24);
    gl.glEnd();
    gl.glBegin(GL_QUADS);  // clockwise: back facing
    gl.glVertex2f(18, 8);
    gl.glVertex2f(18, 24);
    gl.glVertex2f(30, 24);
    gl.glVertex2f(30, 8);
    gl.glEnd();
  }
  gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  for (GLenum q : {GL_STENCIL_FUNC, GL_STENCIL_WRITEMASK, GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_BACK_FUNC,
                   GL_STENCIL_BACK_FAIL, GL_STENCIL_BACK_WRITEMASK, GL_ACTIVE_STENCIL_FACE_EXT}) {
    GLint v = -1;
    gl.glGetIntegerv(q, &v);
    r->answers.push_back(v);
  }
  if (!ati) {
    gl.glActiveStencilFaceEXT(GL_BACK);
    for (GLenum q : {GL_STENCIL_FUNC, GL_STENCIL_WRITEMASK, GL_ACTIVE_STENCIL_FACE_EXT}) {
      GLint v = -1;
      gl.glGetIntegerv(q, &v);
      r->answers.push_back(v);
    }
    gl.glActiveStencilFaceEXT(GL_FRONT);
    r->answers.push_back(gl.glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT));
  }
  // green where stencil is 2, blue where 1 (both faces' quads, two-side off now)
  gl.glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  gl.glStencilFunc(GL_EQUAL, 2, 0xFF);
  gl.glColor3f(0, 1, 0);
  gl.glRectf(0, 0, kW, kH);
  gl.glStencilFunc(GL_EQUAL, 1, 0xFF);
  gl.glColor3f(0, 0, 1);
  gl.glRectf(0, 0, kW, kH);
  gl.glDisable(GL_STENCIL_TEST);
  r->answers.push_back(GLint(gl.glGetError()));
}

Result render(Backend& b, bool ati) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  Result r;
  two_side_scene(gl, ati, &r);
  gl.glFinish();
  r.rgba.resize(size_t(kW) * kH * 4);
  r.stencil.resize(size_t(kW) * kH);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, r.rgba.data());
  gl.glReadPixels(0, 0, kW, kH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r.stencil.data());
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return r;
}

uint8_t stencil_at(const Result& r, int x, int y) { return r.stencil[size_t(y) * kW + x]; }

TEST(StencilTwoSide, BackFacesUseTheTwoSideBackStateAndMatchMesa) {
  Result ours = render(soft_backend(), false);
  // front quad: INCR twice -> 2; back quad: INCR under write mask 1 -> 1, then 0
  EXPECT_EQ(stencil_at(ours, 8, 16), 2);
  EXPECT_EQ(stencil_at(ours, 24, 16), 0);
  EXPECT_EQ(stencil_at(ours, 16, 30), 0);
  EXPECT_EQ(ours.rgba[(size_t(16) * kW + 8) * 4 + 1], 255);  // green
  const std::vector<GLint> expect = {GL_ALWAYS, 0xFF,      GL_INCR, GL_ALWAYS, GL_KEEP, 0xFF,
                                     GL_FRONT,  GL_ALWAYS, 0x01,    GL_BACK,   GL_TRUE, GL_NO_ERROR};
  EXPECT_EQ(ours.answers, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Result theirs = render(*mesa, false);
  EXPECT_EQ(ours.stencil, theirs.stencil);
  EXPECT_EQ(ours.rgba, theirs.rgba);
  EXPECT_EQ(ours.answers, theirs.answers);
}

TEST(StencilTwoSide, AtiSeparateStencilMatchesMesa) {
  Result ours = render(soft_backend(), true);
  EXPECT_EQ(stencil_at(ours, 8, 16), 2);   // front: ALWAYS, zpass INCR twice
  EXPECT_EQ(stencil_at(ours, 24, 16), 2);  // back: NEVER, fail INCR twice
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Result theirs = render(*mesa, true);
  EXPECT_EQ(ours.stencil, theirs.stencil);
  EXPECT_EQ(ours.rgba, theirs.rgba);
  EXPECT_EQ(ours.answers, theirs.answers);
}

// Without GL_STENCIL_TEST_TWO_SIDE_EXT, back faces use the GL 2.0 back state
// (glStencilFunc from the front face sets both), not the two-side back face.
TEST(StencilTwoSide, DisabledTwoSideUsesTheSeparateBackState) {
  std::string why;
  for (Backend* b : {&soft_backend(), mesa_backend(&why)}) {
    if (!b) continue;
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    OSMesaContext ctx = b->create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b->make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    const GLApi& gl = b->gl;
    gl.glActiveStencilFaceEXT(GL_BACK);
    gl.glStencilFunc(GL_NEVER, 5, 0x0F);  // the two-side back face only
    gl.glActiveStencilFaceEXT(GL_FRONT);
    GLint v = 0;
    gl.glGetIntegerv(GL_STENCIL_BACK_FUNC, &v);
    EXPECT_EQ(v, GL_ALWAYS);
    gl.glGetIntegerv(GL_STENCIL_FUNC, &v);
    EXPECT_EQ(v, GL_ALWAYS);
    gl.glStencilFunc(GL_EQUAL, 3, 0xFF);  // front and GL 2.0 back
    gl.glGetIntegerv(GL_STENCIL_BACK_FUNC, &v);
    EXPECT_EQ(v, GL_EQUAL);
    gl.glActiveStencilFaceEXT(GL_BACK);
    gl.glGetIntegerv(GL_STENCIL_FUNC, &v);
    EXPECT_EQ(v, GL_NEVER);
    gl.glGetIntegerv(GL_STENCIL_REF, &v);
    EXPECT_EQ(v, 5);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
    b->make_current(nullptr, nullptr, 0, 0, 0);
    b->destroy(ctx);
  }
}

// The errors of the two specs: a face other than GL_FRONT/GL_BACK, a bad
// function, and glActiveStencilFaceEXT between glBegin and glEnd.
TEST(StencilTwoSide, Errors) {
  std::string why;
  for (Backend* b : {&soft_backend(), mesa_backend(&why)}) {
    if (!b) continue;
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    OSMesaContext ctx = b->create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b->make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    const GLApi& gl = b->gl;
    gl.glActiveStencilFaceEXT(GL_FRONT_AND_BACK);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM));
    GLint v = 0;
    gl.glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT, &v);
    EXPECT_EQ(v, GL_FRONT);
    gl.glStencilFuncSeparateATI(GL_ALWAYS, GL_KEEP, 0, 0xFF);
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_ENUM));
    gl.glBegin(GL_POINTS);
    gl.glActiveStencilFaceEXT(GL_BACK);
    gl.glEnd();
    EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_OPERATION));
    gl.glGetIntegerv(GL_ACTIVE_STENCIL_FACE_EXT, &v);
    EXPECT_EQ(v, GL_FRONT);
    b->make_current(nullptr, nullptr, 0, 0, 0);
    b->destroy(ctx);
  }
}

}  // namespace
