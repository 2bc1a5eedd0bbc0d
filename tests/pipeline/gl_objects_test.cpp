// Occlusion queries, buffer objects (vertex buffers, glMapBufferRange),
// framebuffer objects and render to texture, multisample coverage state and
// locked arrays. Calls go straight to softgl_core.
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "soft_context.h"

namespace {

TEST_F(SoftGLTest, OcclusionQueryCountsWrittenPixels) {
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLuint q[2];
  glGenQueries(2, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glRectf(0, 0, 10, 20);  // 200 pixels at z = 0.5
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glBegin(GL_QUADS);  // behind (z = 0.75) over x 5..15: only 5..10 x 0..20 hidden
  glVertex3f(5, 0, -0.5f);
  glVertex3f(15, 0, -0.5f);
  glVertex3f(15, 20, -0.5f);
  glVertex3f(5, 20, -0.5f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint r0 = 0, r1 = 0, avail = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &r0);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &r1);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT_AVAILABLE, &avail);
  EXPECT_EQ(r0, 200u);
  EXPECT_EQ(r1, 100u);
  EXPECT_EQ(avail, GLuint(GL_TRUE));
  EXPECT_TRUE(glIsQuery(q[0]));
  glDeleteQueries(2, q);
}

TEST_F(SoftGLTest, VertexBufferObjectDrawsLikeClientArrays) {
  const GLfloat verts[] = {2, 2, 30, 2, 2, 30};
  const GLushort idx[] = {0, 1, 2};
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  glFinish();
  EXPECT_EQ(px(5, 5)[1], 255);
  EXPECT_EQ(px(40, 40)[1], 0);
  GLint size = 0, binding = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  glFinish();
  EXPECT_EQ(size, GLint(sizeof verts));
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &binding);
  glFinish();
  EXPECT_EQ(binding, GLint(b[0]));
  // map, change a vertex, draw again with glDrawArrays
  GLfloat* m = static_cast<GLfloat*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  glFinish();
  ASSERT_TRUE(m);
  m[0] = 40;
  m[1] = 40;
  glFinish();
  EXPECT_TRUE(glUnmapBuffer(GL_ARRAY_BUFFER));
  GLfloat back[2];
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof back, back);
  glFinish();
  EXPECT_EQ(back[0], 40.0f);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  EXPECT_EQ(px(30, 30)[0], 255);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, b);
  glFinish();
  EXPECT_FALSE(glIsBuffer(b[0]));
}

TEST_F(SoftGLTest, RenderbufferFramebufferCompletenessAndDrawing) {
  GLuint fb = 0, rb[2];
  glGenFramebuffers(1, &fb);
  glGenRenderbuffers(2, rb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFinish();
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT));
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_RGBA8, 16, 8);
  glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 16, 4);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb[1]);
  glFinish();
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT));
  glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 16, 8);
  glFinish();
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_COMPLETE_EXT));
  glViewport(0, 0, 16, 8);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 32, 64);  // the ortho 0..64 maps onto the 16x8 viewport: x 0..8, all rows
  GLubyte p[4];
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[0], 255);
  glReadPixels(10, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(px(1, 1)[0], 0);  // the window is untouched
  GLint v = 0;
  glGetRenderbufferParameteriv(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_DEPTH_SIZE_EXT, &v);
  glFinish();
  EXPECT_EQ(v, 24);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING_EXT, &v);
  glFinish();
  EXPECT_EQ(v, GLint(fb));
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 1, 0, 1);
  glViewport(0, 0, W, H);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(px(1, 1)[1], 255);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);  // contents survived the round trip
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  glFinish();
  EXPECT_EQ(p[0], 255);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  glDeleteFramebuffers(1, &fb);
  glDeleteRenderbuffers(2, rb);
}

TEST_F(SoftGLTest, RenderToTexture) {
  GLuint tex = 0, fb = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fb);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT), GLenum(GL_FRAMEBUFFER_COMPLETE_EXT));
  glClearColor(1, 0.5f, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  GLubyte t[8 * 8 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  EXPECT_EQ(t[0], 255);
  EXPECT_EQ(t[1], 128);
  EXPECT_EQ(t[2], 0);
  glDeleteFramebuffers(1, &fb);
  glDeleteTextures(1, &tex);
}

// ARB_map_buffer_range: the pointer is the range's first byte, its writes
// land at the range's offset, and the spec's errors are raised.
TEST_F(SoftGLTest, MapBufferRangeWritesAtItsOffsetAndRaisesTheSpecsErrors) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STREAM_DRAW);
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 8, 12, GL_MAP_WRITE_BIT), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, 0), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  auto* p =
      static_cast<uint8_t*>(glMapBufferRange(GL_ARRAY_BUFFER, 8, 4, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT));
  ASSERT_NE(p, nullptr);
  GLint v = 0;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_OFFSET, &v);
  EXPECT_EQ(v, 8);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH, &v);
  EXPECT_EQ(v, 4);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS, &v);
  EXPECT_EQ(v, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
  for (int i = 0; i < 4; ++i) p[i] = uint8_t(10 + i);
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 2, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GLboolean(GL_TRUE));
  glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  uint8_t back[16] = {};
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 16, back);
  EXPECT_EQ(back[7], 0);
  EXPECT_EQ(back[8], 10);
  EXPECT_EQ(back[11], 13);
  glDeleteBuffers(1, &b);
}

// Pixel buffer objects (GL 2.1, ARB_pixel_buffer_object): glDrawPixels and
// glTexImage2D read an offset of the unpack buffer, glReadPixels writes an
// offset of the pack buffer; a range past the buffer's end, or a mapped
// buffer, is GL_INVALID_OPERATION; the bindings travel with
// GL_CLIENT_PIXEL_STORE_BIT; a display list keeps what the buffer held.
TEST_F(SoftGLTest, PixelBuffersAreReadAndWrittenAtTheirOffsets) {
  GLuint b[2] = {};
  glGenBuffers(2, b);
  const GLubyte red[4] = {255, 0, 0, 255};
  std::vector<GLubyte> src(16 + 4 * 4, 0);
  for (int i = 0; i < 4; ++i) std::memcpy(&src[16 + 4 * i], red, 4);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b[0]);
  glBufferData(GL_PIXEL_UNPACK_BUFFER, GLsizeiptr(src.size()), src.data(), GL_STATIC_DRAW);
  GLint v = 0;
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[0]);
  glRasterPos2i(3, 5);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(16));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(px(4, 6)[0], 255);
  EXPECT_EQ(px(4, 6)[1], 0);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(20));  // 4 bytes past the end
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  // a texture from the buffer, compiled into a list, then the buffer changed
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(16));
  glEndList();
  std::vector<GLubyte> zeros(src.size(), 0);
  glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 0, GLsizeiptr(zeros.size()), zeros.data());
  glCallList(list);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  GLubyte texel[16] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(texel[12], 255);
  EXPECT_EQ(texel[15], 255);
  // glReadPixels into the pack buffer at an offset
  glBindBuffer(GL_PIXEL_PACK_BUFFER, b[1]);
  glBufferData(GL_PIXEL_PACK_BUFFER, 8 + 4, nullptr, GL_STREAM_READ);
  glReadPixels(4, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<void*>(8));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glReadPixels(4, 6, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<void*>(8));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPopClientAttrib();
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &v);
  EXPECT_EQ(GLuint(v), b[1]);
  ASSERT_NE(glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY), nullptr);
  glReadPixels(4, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, reinterpret_cast<void*>(8));
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  GLubyte back[12] = {};
  glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, 12, back);
  EXPECT_EQ(back[8], 255);
  EXPECT_EQ(back[9], 0);
  EXPECT_EQ(back[11], 255);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glDeleteBuffers(2, b);
  glDeleteLists(list, 1);
}

TEST_F(SoftGLTest, SampleCoverageAndLockArrays) {
  glSampleCoverage(0.5f, GL_TRUE);
  GLfloat v = 0;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &v);
  EXPECT_EQ(v, 0.5f);
  glLockArraysEXT(0, 4);
  glLockArraysEXT(0, 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUnlockArraysEXT();
}

}  // namespace
