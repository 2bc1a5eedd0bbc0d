// ARB_framebuffer_object's core names, separate draw and read framebuffers,
// EXT_framebuffer_blit and EXT_packed_depth_stencil's depth-stencil
// renderbuffers through the OSMesa API: scenes compared with Mesa's (colour,
// depth and stencil exactly for nearest blits, within 1/255 for linear ones,
// and the answers of the queries), and the error cases of the specs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 64, kH = 64, kFbo = 16;

struct Result {
  std::vector<uint8_t> rgba, stencil;
  std::vector<uint32_t> depth;
  std::vector<GLint> answers;  // queries and glGetError results, in order
};

void ortho(const GLApi& gl, int w, int h) { pixel_projection(gl, w, h); }

void rect(const GLApi& gl, float x0, float y0, float x1, float y1, float z) {
  gl.glBegin(GL_QUADS);
  gl.glVertex3f(x0, y0, z);
  gl.glVertex3f(x1, y0, z);
  gl.glVertex3f(x1, y1, z);
  gl.glVertex3f(x0, y1, z);
  gl.glEnd();
}

GLint get_int(const GLApi& gl, GLenum pname) {
  GLint v = -12345;
  gl.glGetIntegerv(pname, &v);
  return v;
}

// A 16x16 framebuffer object with two colour renderbuffers and a
// DEPTH24_STENCIL8 one on GL_DEPTH_STENCIL_ATTACHMENT: four coloured
// quadrants at four depths in attachment 0, stencil 1..4 per quadrant,
// attachment 1 (drawn after glDrawBuffer(GL_COLOR_ATTACHMENT1)) blue.
GLuint make_scene_fbo(const GLApi& gl, GLuint rb[3], Result* r) {
  GLuint fb = 0;
  gl.glGenFramebuffers(1, &fb);
  gl.glGenRenderbuffers(3, rb);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fb);
  for (int i = 0; i < 2; ++i) {
    gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[i]);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kFbo, kFbo);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER, rb[i]);
  }
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, kFbo, kFbo);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[2]);
  r->answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  for (GLenum q : {GL_RENDERBUFFER_DEPTH_SIZE, GL_RENDERBUFFER_STENCIL_SIZE, GL_RENDERBUFFER_SAMPLES}) {
    GLint v = -1;
    gl.glGetRenderbufferParameteriv(GL_RENDERBUFFER, q, &v);
    r->answers.push_back(v);
  }
  for (GLenum q : {GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME}) {
    GLint v = -1;
    gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, q, &v);
    r->answers.push_back(v);
  }
  for (GLenum q : {GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE}) {
    GLint v = -1;
    gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, q, &v);
    r->answers.push_back(v);
    gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, q, &v);
    r->answers.push_back(v);
  }
  ortho(gl, kFbo, kFbo);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClearDepth(1.0);
  gl.glClearStencil(0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_STENCIL_TEST);
  gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 1}};
  for (int q = 0; q < 4; ++q) {
    const float x = (q % 2) * kFbo / 2.0f, y = (q / 2) * kFbo / 2.0f;
    gl.glStencilFunc(GL_ALWAYS, q + 1, 0xFF);
    gl.glColor3fv(colors[q]);
    rect(gl, x, y, x + kFbo / 2.0f, y + kFbo / 2.0f, -0.75f + 0.5f * q);
  }
  gl.glDisable(GL_STENCIL_TEST);
  gl.glDisable(GL_DEPTH_TEST);
  gl.glDrawBuffer(GL_COLOR_ATTACHMENT1);
  r->answers.push_back(get_int(gl, GL_DRAW_BUFFER));
  gl.glColor3f(0, 0, 1);
  rect(gl, 0, 0, kFbo, kFbo, 0);
  gl.glDrawBuffer(GL_COLOR_ATTACHMENT0);
  return fb;
}

void read_window(const GLApi& gl, Result* r) {
  r->rgba.resize(size_t(kW) * kH * 4);
  r->depth.resize(size_t(kW) * kH);
  r->stencil.resize(size_t(kW) * kH);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, r->rgba.data());
  gl.glReadPixels(0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, r->depth.data());
  gl.glReadPixels(0, 0, kW, kH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r->stencil.data());
}

// The framebuffer object blitted to the window: colour, depth and stencil
// 2x magnified (nearest), mirrored in x; its attachment 1 read through
// GL_READ_FRAMEBUFFER alone (glReadPixels, glCopyTexSubImage2D);
// a linear 3x magnification of attachment 0 under a scissor.
void blit_scene(const GLApi& gl, bool linear, Result* r) {
  ortho(gl, kW, kH);
  const GLint window_draw_buffer = get_int(gl, GL_DRAW_BUFFER);  // GL_FRONT on Mesa's OSMesa, GL_BACK on soft
  gl.glClearColor(0.25f, 0.25f, 0.25f, 1);
  gl.glClearDepth(0.5);
  gl.glClearStencil(7);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  GLuint rb[3];
  const GLuint fb = make_scene_fbo(gl, rb, r);
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  ortho(gl, kW, kH);
  r->answers.push_back(get_int(gl, GL_DRAW_FRAMEBUFFER_BINDING));
  r->answers.push_back(GLint(get_int(gl, GL_READ_FRAMEBUFFER_BINDING) == GLint(fb)));
  r->answers.push_back(get_int(gl, GL_DRAW_BUFFER) == window_draw_buffer);  // the window's again
  r->answers.push_back(get_int(gl, GL_READ_BUFFER));                        // the object's
  if (!linear) {
    gl.glBlitFramebuffer(0, 0, kFbo, kFbo, 2 * kFbo, 0, 0, 2 * kFbo,
                         GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    // attachment 1 through the read framebuffer alone
    gl.glReadBuffer(GL_COLOR_ATTACHMENT1);
    gl.glBlitFramebuffer(0, 0, 8, 8, 40, 40, 48, 48, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    uint8_t p[4] = {0, 0, 0, 0};
    gl.glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    for (uint8_t c : p) r->answers.push_back(c);
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 8, 8);  // the object's four quadrants' corner
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glEnable(GL_TEXTURE_2D);
    gl.glColor3f(1, 1, 1);
    gl.glBegin(GL_QUADS);
    gl.glTexCoord2f(0, 0);
    gl.glVertex2f(48, 48);
    gl.glTexCoord2f(1, 0);
    gl.glVertex2f(64, 48);
    gl.glTexCoord2f(1, 1);
    gl.glVertex2f(64, 64);
    gl.glTexCoord2f(0, 1);
    gl.glVertex2f(48, 64);
    gl.glEnd();
    gl.glDisable(GL_TEXTURE_2D);
    gl.glDeleteTextures(1, &tex);
  } else {
    gl.glEnable(GL_SCISSOR_TEST);
    gl.glScissor(4, 4, 40, 44);
    gl.glBlitFramebuffer(0, 0, kFbo, kFbo, 0, 0, 3 * kFbo, 3 * kFbo, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    gl.glDisable(GL_SCISSOR_TEST);
  }
  r->answers.push_back(GLint(gl.glGetError()));
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glDeleteFramebuffers(1, &fb);
  gl.glDeleteRenderbuffers(3, rb);
  read_window(gl, r);
}

// The error cases of ARB_framebuffer_object and EXT_framebuffer_blit.
void error_cases(const GLApi& gl, Result* r) {
  auto err = [&] { r->answers.push_back(GLint(gl.glGetError())); };
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 77);  // a name glGenFramebuffers did not return: deprecated, allowed
  err();
  r->answers.push_back(gl.glIsFramebuffer(77));
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, 78);
  err();
  gl.glDrawBuffer(GL_COLOR_ATTACHMENT0);  // the window has no colour attachments
  err();
  gl.glBindFramebuffer(GL_TEXTURE_2D, 0);
  err();
  GLuint fb = 0, rb = 0;
  gl.glGenFramebuffers(1, &fb);
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, fb);  // incomplete: no attachment
  r->answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_READ_FRAMEBUFFER)));
  r->answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER)));
  uint8_t p[4];
  gl.glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  err();
  gl.glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  err();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fb);
  gl.glDrawBuffer(GL_BACK);  // a framebuffer object has no GL_BACK
  err();
  gl.glReadBuffer(GL_FRONT);
  err();
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  r->answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  GLint v = -1;
  gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                           GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
  r->answers.push_back(v);
  gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_ACCUM_BUFFER_BIT, GL_NEAREST);  // not a blit's bit
  err();
  gl.glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_LINEAR_MIPMAP_LINEAR);
  err();
  gl.glBlitFramebuffer(0, 0, 4, 4, 0, 0, 8, 8, GL_DEPTH_BUFFER_BIT, GL_LINEAR);  // depth only nearest
  err();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glDeleteFramebuffers(1, &fb);
  gl.glDeleteRenderbuffers(1, &rb);
  err();
}

enum Scene { kNearest, kLinear, kErrors };

Result render(Backend& b, Scene scene) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  Result r;
  if (scene == kErrors) error_cases(gl, &r);
  else blit_scene(gl, scene == kLinear, &r);
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return r;
}

const uint8_t* pixel(const Result& r, int x, int y) { return &r.rgba[(size_t(y) * kW + x) * 4]; }

TEST(FramebufferBlit, NearestBlitsColourDepthStencilAndReadsThroughTheReadFramebuffer) {
  Result ours = render(soft_backend(), kNearest);
  // mirrored in x: the object's red bottom-left quadrant lands bottom-right
  EXPECT_EQ(pixel(ours, 30, 2)[0], 255);
  EXPECT_EQ(pixel(ours, 30, 2)[1], 0);
  EXPECT_EQ(pixel(ours, 2, 2)[1], 255);             // green
  EXPECT_EQ(ours.stencil[size_t(2) * kW + 30], 1);  // stencil 1 under red
  EXPECT_EQ(ours.stencil[size_t(40) * kW + 2], 7);  // outside: the window's
  EXPECT_EQ(pixel(ours, 44, 44)[2], 255);           // attachment 1: blue
  EXPECT_EQ(pixel(ours, 50, 50)[0], 255);           // copied from attachment 0's red quadrant
  const std::vector<GLint> expect_head = {GL_FRAMEBUFFER_COMPLETE, 24, 8, 0, GL_RENDERBUFFER, 3, 24, 24, 8, 8};
  ASSERT_GE(ours.answers.size(), expect_head.size());
  EXPECT_EQ(std::vector<GLint>(ours.answers.begin(), ours.answers.begin() + 10), expect_head);
  EXPECT_EQ(ours.answers.back(), GL_NO_ERROR);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Result theirs = render(*mesa, kNearest);
  EXPECT_EQ(ours.answers, theirs.answers);
  EXPECT_EQ(ours.rgba, theirs.rgba);
  // depth as 24-bit values (the GL_UNSIGNED_INT conversion of Mesa's float path differs in the low byte)
  ASSERT_EQ(ours.depth.size(), theirs.depth.size());
  for (size_t i = 0; i < ours.depth.size(); ++i)
    ASSERT_LE(std::abs(int64_t(ours.depth[i] >> 8) - int64_t(theirs.depth[i] >> 8)), 1) << "pixel " << i;
  EXPECT_EQ(ours.stencil, theirs.stencil);
}

TEST(FramebufferBlit, LinearBlitUnderAScissorMatchesMesaWithinOneStep) {
  Result ours = render(soft_backend(), kLinear);
  EXPECT_EQ(pixel(ours, 2, 2)[0], 64);  // outside the scissor: the clear colour
  EXPECT_EQ(pixel(ours, 8, 8)[0], 255);
  EXPECT_EQ(ours.answers.back(), GL_NO_ERROR);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Result theirs = render(*mesa, kLinear);
  EXPECT_EQ(ours.answers, theirs.answers);
  int worst = 0;
  for (size_t i = 0; i < ours.rgba.size(); ++i) worst = std::max(worst, std::abs(ours.rgba[i] - theirs.rgba[i]));
  EXPECT_LE(worst, 1);
}

TEST(FramebufferBlit, ErrorsAsTheSpecsAndMesaGiveThem) {
  Result ours = render(soft_backend(), kErrors);
  const std::vector<GLint> expect = {
      GL_NO_ERROR,           // bind of a name not generated
      GL_TRUE,               // which now names a framebuffer object
      GL_NO_ERROR,           // likewise a renderbuffer
      GL_INVALID_OPERATION,  // glDrawBuffer(COLOR_ATTACHMENT0) on the window
      GL_INVALID_ENUM,       // bad target
      GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
      GL_FRAMEBUFFER_COMPLETE,
      GL_INVALID_FRAMEBUFFER_OPERATION,  // glReadPixels from it
      GL_INVALID_FRAMEBUFFER_OPERATION,  // blit from it
      GL_INVALID_OPERATION,              // glDrawBuffer(GL_BACK)
      GL_INVALID_OPERATION,              // glReadBuffer(GL_FRONT)
      GL_FRAMEBUFFER_COMPLETE,
      GL_NONE,               // nothing on GL_DEPTH_STENCIL_ATTACHMENT
      GL_INVALID_VALUE,      // mask
      GL_INVALID_ENUM,       // filter
      GL_INVALID_OPERATION,  // linear depth
      GL_NO_ERROR,
  };
  EXPECT_EQ(ours.answers, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  EXPECT_EQ(ours.answers, render(*mesa, kErrors).answers);
}

// More samples than GL_MAX_SAMPLES: GL_INVALID_VALUE (the reference page of
// glRenderbufferStorageMultisample; Mesa 22.3 raises none for 1000).
TEST(FramebufferBlit, SamplesBeyondTheMaximumAreAnInvalidValue) {
  Backend& b = soft_backend();
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  ASSERT_TRUE(ctx && b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  const GLApi& gl = b.gl;
  GLuint rb = 0;
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  EXPECT_EQ(get_int(gl, GL_MAX_SAMPLES), 1);
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 2, GL_RGBA8, 4, 4);
  EXPECT_EQ(gl.glGetError(), GLenum(GL_INVALID_VALUE));
  gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, 1, GL_RGBA8, 4, 4);
  EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  GLint samples = -1;
  gl.glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
  EXPECT_EQ(samples, 1);
  gl.glDeleteRenderbuffers(1, &rb);
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
}

}  // namespace
