// Array textures (GL 3.0's GL_TEXTURE_1D_ARRAY and GL_TEXTURE_2D_ARRAY, the
// targets of EXT_texture_array) through the OSMesa API, against Mesa: images
// and layers by glTexImage/glTexSubImage/glTexStorage, read back with
// glGetTexImage; mipmaps that halve the spatial sizes and keep the layers;
// rendering into one layer through glFramebufferTextureLayer; the level
// queries and the errors (depth formats allowed on arrays but not on 3D
// textures, too many layers, GL_STENCIL_INDEX data, the targets that do not
// take arrays). Every answer and every texel compared with Mesa's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kW = 16, kH = 16;

struct ArrayRun {
  std::vector<GLint> answers;   // queries and glGetError after each step
  std::vector<GLubyte> texels;  // glGetTexImage of the levels and layers
};

void texels_of(const GLApi& gl, GLenum target, int level, size_t n, ArrayRun* r) {
  std::vector<GLubyte> out(n * 4, 0xCD);
  gl.glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  r->texels.insert(r->texels.end(), out.begin(), out.end());
}

void level_state(const GLApi& gl, GLenum target, int level, ArrayRun* r) {
  for (GLenum q : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH}) {
    GLint v = -1;
    gl.glGetTexLevelParameteriv(target, level, q, &v);
    r->answers.push_back(v);
  }
}

ArrayRun array_run(Backend& b) {
  ArrayRun r;
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return r;
  const GLApi& gl = b.gl;
  auto err = [&] { r.answers.push_back(GLint(gl.glGetError())); };
  GLint v = 0;
  gl.glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &v);
  r.answers.push_back(v);
  const GLint max_layers = v;
  GLuint tex[6];
  gl.glGenTextures(6, tex);

  // a 2D array of 4x4 texels in 3 layers, each layer its own ramp
  std::vector<GLubyte> img(4 * 4 * 3 * 4);
  // multiples of 4: every mipmap average is exact (the rounding of a
  // generated level is not what this test is about)
  for (size_t i = 0; i < img.size(); ++i) img[i] = GLubyte((i * 7 + 3) & 0xFC);
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[0]);
  gl.glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &v);
  r.answers.push_back(v == GLint(tex[0]));
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 4, 4, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  err();
  // layer 1's centre 2x2 replaced
  const GLubyte white[2 * 2 * 4] = {252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252, 252};
  gl.glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 1, 1, 1, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  err();
  gl.glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);  // layer 3 of 3
  err();
  level_state(gl, GL_TEXTURE_2D_ARRAY, 0, &r);
  texels_of(gl, GL_TEXTURE_2D_ARRAY, 0, 4 * 4 * 3, &r);
  // mipmaps: 2x2x3, 1x1x3
  gl.glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  err();
  level_state(gl, GL_TEXTURE_2D_ARRAY, 1, &r);
  level_state(gl, GL_TEXTURE_2D_ARRAY, 2, &r);
  texels_of(gl, GL_TEXTURE_2D_ARRAY, 1, 2 * 2 * 3, &r);
  texels_of(gl, GL_TEXTURE_2D_ARRAY, 2, 1 * 1 * 3, &r);

  // a 1D array: 8 texels in 4 layers (the rows of a glTexImage2D)
  std::vector<GLubyte> rows(8 * 4 * 4);
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = GLubyte((255 - i * 5) & 0xFE);
  gl.glBindTexture(GL_TEXTURE_1D_ARRAY, tex[1]);
  gl.glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_RGBA8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  err();
  gl.glTexParameteri(GL_TEXTURE_1D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  err();
  gl.glGenerateMipmap(GL_TEXTURE_1D_ARRAY);
  level_state(gl, GL_TEXTURE_1D_ARRAY, 0, &r);
  level_state(gl, GL_TEXTURE_1D_ARRAY, 2, &r);
  texels_of(gl, GL_TEXTURE_1D_ARRAY, 1, 4 * 4, &r);

  // immutable storage: levels keep the layers
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[2]);
  gl.glTexStorage3D(GL_TEXTURE_2D_ARRAY, 3, GL_RGBA8, 8, 8, 5);
  err();
  level_state(gl, GL_TEXTURE_2D_ARRAY, 2, &r);
  gl.glTexStorage3D(GL_TEXTURE_2D_ARRAY, 5, GL_RGBA8, 8, 8, 5);  // immutable already
  err();
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[3]);
  gl.glTexStorage3D(GL_TEXTURE_2D_ARRAY, 5, GL_RGBA8, 8, 8, 2);  // 8 allows 4 levels, whatever the layers
  err();

  // rendering into layer 2 of the storage texture and row 1 of the 1D array
  GLuint fbo = 0;
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[2]);
  gl.glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[2], 0, 2);
  err();
  r.answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  gl.glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                           GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER, &v);
  r.answers.push_back(v);
  gl.glViewport(0, 0, 8, 8);
  gl.glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glColor4f(1, 0, 0, 1);
  gl.glRectf(-1, -1, 0, 0);
  gl.glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[1], 0, 1);
  r.answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  gl.glViewport(0, 0, 8, 1);
  gl.glColor4f(0, 1, 0, 1);
  gl.glRectf(-0.5f, -1, 1, 1);
  gl.glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, tex[1], 0, 4);  // no layer 4
  r.answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  err();
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.glDeleteFramebuffers(1, &fbo);
  texels_of(gl, GL_TEXTURE_2D_ARRAY, 0, 8 * 8 * 5, &r);
  gl.glBindTexture(GL_TEXTURE_1D_ARRAY, tex[1]);
  texels_of(gl, GL_TEXTURE_1D_ARRAY, 0, 8 * 4, &r);

  // depth formats: arrays take them, 3D textures do not
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[4]);
  gl.glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, 4, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  err();
  gl.glBindTexture(GL_TEXTURE_3D, tex[5]);
  gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT24, 4, 4, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  err();
  // stencil index data into a colour or depth texture
  gl.glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, 4, 4, 2, 0, GL_STENCIL_INDEX, GL_INT, nullptr);
  err();
  gl.glTexImage2D(GL_TEXTURE_1D_ARRAY, 0, GL_RGBA8, 4, 2, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, nullptr);
  err();
  // too many layers; a proxy says so without an error
  gl.glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 4, 4, max_layers + 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  err();
  gl.glTexImage3D(GL_PROXY_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 4, 4, max_layers + 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  err();
  level_state(gl, GL_PROXY_TEXTURE_2D_ARRAY, 0, &r);
  gl.glTexImage3D(GL_PROXY_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 4, 4, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  level_state(gl, GL_PROXY_TEXTURE_2D_ARRAY, 0, &r);
  // the targets in the wrong commands, and no fixed-function enable
  gl.glTexImage2D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  err();
  gl.glTexImage3D(GL_TEXTURE_1D_ARRAY, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  err();
  gl.glEnable(GL_TEXTURE_2D_ARRAY);
  err();
  gl.glBindTexture(GL_TEXTURE_2D_ARRAY, tex[1]);  // a 1D array already
  err();
  gl.glDeleteTextures(6, tex);
  err();
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return r;
}

TEST(TextureArrays, LayersMipmapsRenderingAndErrorsMatchMesa) {
  const ArrayRun ours = array_run(soft_backend());
  ASSERT_FALSE(ours.answers.empty());
  EXPECT_EQ(ours.answers[0], 2048);  // GL_MAX_ARRAY_TEXTURE_LAYERS
  EXPECT_EQ(ours.answers[1], 1);
  // the 2D array's level 0: 4x4, 3 layers; level 1: 2x2, 3 layers
  const std::vector<GLint> level0(ours.answers.begin() + 5, ours.answers.begin() + 8);
  EXPECT_EQ(level0, (std::vector<GLint>{4, 4, 3}));
  const std::vector<GLint> level1(ours.answers.begin() + 9, ours.answers.begin() + 12);
  EXPECT_EQ(level1, (std::vector<GLint>{2, 2, 3}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const ArrayRun theirs = array_run(*mesa);
  ASSERT_EQ(ours.answers.size(), theirs.answers.size());
  for (size_t i = 0; i < ours.answers.size(); ++i) EXPECT_EQ(ours.answers[i], theirs.answers[i]) << "answer " << i;
  ASSERT_EQ(ours.texels.size(), theirs.texels.size());
  size_t differ = 0, first = 0;
  for (size_t i = 0; i < ours.texels.size(); ++i)
    if (ours.texels[i] != theirs.texels[i] && differ++ == 0) first = i;
  EXPECT_EQ(differ, 0u) << "first at byte " << first << ": soft " << int(ours.texels[first]) << ", Mesa "
                        << int(theirs.texels[first]);
}

}  // namespace
