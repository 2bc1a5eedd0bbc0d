// Compressed formats beyond S3TC and RGTC, through the OSMesa API, against
// Mesa: the sRGB DXT formats that EXT_texture_sRGB adds where
// EXT_texture_compression_s3tc is supported (COMPRESSED_SRGB_S3TC_DXT1,
// COMPRESSED_SRGB_ALPHA_S3TC_DXT1/DXT3/DXT5) and EXT_texture_compression_latc's
// LATC1/LATC2: blocks given to glCompressedTexImage2D read back with
// glGetTexImage and glGetCompressedTexImage, the level queries, a textured
// quad, the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdint>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

// Two blocks of each layout: DXT1 with c0 > c1 (four colours) and c0 <= c1
// (three and transparent black), DXT3's explicit alphas, DXT5's interpolated ones.
const uint8_t kDxt1[16] = {0x00, 0xF8, 0x1F, 0x00, 0xE4, 0x1B, 0x4E, 0xB1,
                           0x1F, 0x00, 0x00, 0xF8, 0xFF, 0x55, 0xAA, 0x1B};
const uint8_t kDxt3[32] = {0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC, 0xFE, 0xE0, 0x07, 0x1F,
                           0xF8, 0xE4, 0x1B, 0x4E, 0xB1, 0xFF, 0x00, 0xF0, 0x0F, 0x33, 0xCC,
                           0x55, 0xAA, 0x00, 0x84, 0x10, 0x42, 0x1B, 0xE4, 0xB1, 0x4E};
const uint8_t kDxt5[32] = {0xF0, 0x10, 0x88, 0xC6, 0xFA, 0x05, 0x39, 0xD7, 0xE0, 0x07, 0x1F,
                           0xF8, 0xE4, 0x1B, 0x4E, 0xB1, 0x20, 0xE0, 0x24, 0x92, 0x49, 0xB6,
                           0x6D, 0xDB, 0x00, 0x84, 0x10, 0x42, 0x1B, 0xE4, 0xB1, 0x4E};

struct DxtRun {
  std::vector<GLint> answers;   // errors and queries
  std::vector<GLubyte> texels;  // glGetTexImage's GL_RGBA/GL_UNSIGNED_BYTE
  Image img;
};

DxtRun run(Backend& b, GLenum format, const uint8_t* blocks, int bytes) {
  DxtRun r;
  r.img = render(b, 8, 4, [&](const GLApi& gl, int w, int h) {
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, format, 8, 4, 0, bytes, blocks);
    r.answers.push_back(GLint(gl.glGetError()));
    r.texels.assign(8 * 4 * 4, 0);
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, r.texels.data());
    std::vector<GLubyte> back(size_t(bytes), 0);
    gl.glGetCompressedTexImage(GL_TEXTURE_2D, 0, back.data());
    r.answers.push_back(std::equal(back.begin(), back.end(), blocks) ? 1 : 0);
    for (GLenum pname : {GL_TEXTURE_COMPRESSED, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, GL_TEXTURE_INTERNAL_FORMAT}) {
      GLint v = -1;
      gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
      r.answers.push_back(v);
    }
    r.answers.push_back(GLint(gl.glGetError()));
    // errors: a wrong size, a border, a 1D image
    gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, format, 8, 4, 0, bytes - 1, blocks);
    r.answers.push_back(GLint(gl.glGetError()));
    gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, format, 8, 4, 1, bytes, blocks);
    r.answers.push_back(GLint(gl.glGetError()));
    // the texture drawn over the window, texel for pixel
    gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, format, 8, 4, 0, bytes, blocks);
    gl.glViewport(0, 0, w, h);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.glEnable(GL_TEXTURE_2D);
    gl.glBegin(GL_QUADS);
    gl.glTexCoord2f(0, 0);
    gl.glVertex2f(-1, -1);
    gl.glTexCoord2f(1, 0);
    gl.glVertex2f(1, -1);
    gl.glTexCoord2f(1, 1);
    gl.glVertex2f(1, 1);
    gl.glTexCoord2f(0, 1);
    gl.glVertex2f(-1, 1);
    gl.glEnd();
    gl.glDeleteTextures(1, &tex);
  });
  return r;
}

TEST(SrgbS3tc, BlocksDecodeReadBackAndDrawAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  struct Case {
    GLenum f;
    const uint8_t* blocks;
    int bytes;
    const char* name;
  };
  const Case cases[] = {{GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, kDxt1, 16, "SRGB_DXT1"},
                        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT, kDxt1, 16, "SRGB_ALPHA_DXT1"},
                        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, kDxt3, 32, "SRGB_ALPHA_DXT3"},
                        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, kDxt5, 32, "SRGB_ALPHA_DXT5"}};
  for (const Case& c : cases) {
    const DxtRun ours = run(soft_backend(), c.f, c.blocks, c.bytes), theirs = run(*mesa, c.f, c.blocks, c.bytes);
    EXPECT_EQ(ours.answers, theirs.answers) << c.name << ":" << differences(ours.answers, theirs.answers);
    ASSERT_FALSE(ours.answers.empty());
    EXPECT_EQ(ours.answers[0], GLint(GL_NO_ERROR)) << c.name;
    // the stored codes, and the lookups decoded to linear: within one code
    // of Mesa's (Mesa's glGetTexImage of DXT blocks gives some interpolated
    // colours and alphas a code off soft's decoder, the linear formats alike)
    auto worst = [](const std::vector<GLubyte>& a, const std::vector<GLubyte>& b) {
      int w = a.size() == b.size() ? 0 : 999;
      for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) w = std::max(w, std::abs(int(a[i]) - int(b[i])));
      return w;
    };
    EXPECT_LE(worst(ours.texels, theirs.texels), 1) << c.name;
    EXPECT_LE(worst(ours.img.rgba, theirs.img.rgba), 2) << c.name;
  }
}

// LATC1/LATC2, unsigned and signed, and ATI_texture_compression_3dc's
// LUMINANCE_ALPHA_3DC: RGTC's blocks as luminance (and alpha), read back as
// floats (the signed codes keep their sign).
TEST(Latc, BlocksDecodeAndReadBackAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  // a0 > a1 (eight values) and a0 <= a1 (six and the extremes), twice for LATC2
  const uint8_t blocks[32] = {200,  100,  0x88, 0xC6, 0xFA, 0x05, 0x39, 0xD7, 0x20, 0xE0, 0x24,
                              0x92, 0x49, 0xB6, 0x6D, 0xDB, 0x90, 0x70, 0x24, 0x92, 0x49, 0xB6,
                              0x6D, 0xDB, 0x85, 0x7F, 0x88, 0xC6, 0xFA, 0x05, 0x39, 0xD7};
  struct Case {
    GLenum f;
    int bytes;
    const char* name;
  };
  const Case cases[] = {{GL_COMPRESSED_LUMINANCE_LATC1_EXT, 16, "LATC1"},
                        {GL_COMPRESSED_SIGNED_LUMINANCE_LATC1_EXT, 16, "SIGNED_LATC1"},
                        {GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT, 32, "LATC2"},
                        {GL_COMPRESSED_SIGNED_LUMINANCE_ALPHA_LATC2_EXT, 32, "SIGNED_LATC2"},
                        {0x8837 /* GL_COMPRESSED_LUMINANCE_ALPHA_3DC_ATI */, 32, "LUMINANCE_ALPHA_3DC"}};
  for (const Case& c : cases) {
    auto scene = [&](Backend& b) {
      std::vector<GLint> a;
      std::vector<float> texels(8 * 4 * 4, -99.0f);
      render(b, 4, 4, [&](const GLApi& gl, int, int) {
        GLuint tex = 0;
        gl.glGenTextures(1, &tex);
        gl.glBindTexture(GL_TEXTURE_2D, tex);
        gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, c.f, 8, 4, 0, c.bytes, blocks);
        a.push_back(GLint(gl.glGetError()));
        gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
        std::vector<GLubyte> back(size_t(c.bytes), 0);
        gl.glGetCompressedTexImage(GL_TEXTURE_2D, 0, back.data());
        a.push_back(std::equal(back.begin(), back.end(), blocks) ? 1 : 0);
        for (GLenum pname : {GL_TEXTURE_COMPRESSED, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, GL_TEXTURE_INTERNAL_FORMAT,
                             GL_TEXTURE_LUMINANCE_TYPE, GL_TEXTURE_ALPHA_TYPE}) {
          GLint v = -1;
          gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
          a.push_back(v);
        }
        gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, c.f, 8, 4, 0, c.bytes - 1, blocks);
        a.push_back(GLint(gl.glGetError()));
        gl.glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 4, 4, c.f, c.bytes / 2, blocks);
        a.push_back(GLint(gl.glGetError()));
        gl.glDeleteTextures(1, &tex);
      });
      return std::make_pair(a, texels);
    };
    auto ours = scene(soft_backend()), theirs = scene(*mesa);
    if (c.f == 0x8837) {
      // GL_TEXTURE_INTERNAL_FORMAT: the format given (Mesa answers LATC2's, which it stores 3DC as)
      ASSERT_GE(ours.first.size(), 5u);
      ASSERT_GE(theirs.first.size(), 5u);
      EXPECT_EQ(ours.first[4], 0x8837);
      EXPECT_EQ(theirs.first[4], GLint(GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_EXT));
      ours.first[4] = theirs.first[4] = 0;
    }
    EXPECT_EQ(ours.first, theirs.first) << c.name << ":" << differences(ours.first, theirs.first);
    // each stored code within a code of Mesa's readback (its glGetTexImage of
    // compressed blocks gives some interpolated values a code off soft's
    // decoder, RGTC and DXT alike)
    float worst = 0.0f;
    for (size_t i = 0; i < ours.second.size(); ++i)
      worst = std::max(worst, std::fabs(ours.second[i] - theirs.second[i]));
    EXPECT_LE(worst, 1.01f / 127.0f) << c.name;
    EXPECT_EQ(ours.first[0], GLint(GL_NO_ERROR)) << c.name;
  }
}

}  // namespace
