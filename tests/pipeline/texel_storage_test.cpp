// Texel storage (texture_state.h): the unsigned normalized formats of at
// most 8 bits a component keep four bytes a texel (their codes), the others
// four floats, and the two give the same floats to every reader: glGetTexImage, sampling, mipmap
// generation, the textured span loops (scalar, AVX2, AVX-512), a render to
// the texture. write_texel turns an image into floats when given a value no
// code stands for.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "main/context.h"
#include "soft_context.h"
#include "texture/texture_format.h"
#include "texture/texture_object.h"
#include "texture/texture_sample.h"

using namespace sgl;

namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// SOFTGL_TEXEL_STORAGE for a scope: codes whatever the CPU's loops prefer
// (they are kept only where the eight-lane rows run, texture_image.cpp)
struct TexelStorageSetting {
  explicit TexelStorageSetting(const char* v) { setenv("SOFTGL_TEXEL_STORAGE", v, 1); }
  ~TexelStorageSetting() { unsetenv("SOFTGL_TEXEL_STORAGE"); }
};

TEST(TexelStorage, CodeTablesAreTheStoredFloats) {
  const float r = 1.0f / 255.0f;
  for (int i = 0; i < 256; ++i) {
    const float x = float(i);
    EXPECT_TRUE(same_bits(kUnorm8ToFloat[size_t(i)], x / 255.0f)) << i;
    // triangle_textured_avx512.cpp's unorm8_to_float8, one lane (its texels'
    // codes, and the blending's destination components in place of d / 255.0f)
    const float q0 = x * r;
    const float e = std::fma(-q0, 255.0f, x);
    EXPECT_TRUE(same_bits(std::fma(e, r, q0), kUnorm8ToFloat[size_t(i)])) << i;
  }
  // the narrower codes kept as 8-bit ones: c / (2^b - 1) as quantize_unorm gives it
  for (int bits : {1, 2, 4}) {
    const int max = (1 << bits) - 1;
    for (int c = 0; c <= max; ++c)
      EXPECT_TRUE(same_bits(float(double(c) / double(max)), kUnorm8ToFloat[size_t(c * (255 / max))]))
          << bits << " " << c;
  }
  // and those kept as their own
  for (int bits : {3, 5, 6}) {
    const int max = (1 << bits) - 1;
    for (int c = 0; c <= max; ++c)
      EXPECT_TRUE(same_bits(float(std::round(double(c) / max * max) / max), unorm_code_table(bits)[c])) << bits;
  }
  // the vector loops' conversion (textured_span.h texel_vector): code * (1 / (2^b - 1)) in double
  for (int bits : {3, 5, 6, 8}) {
    const int max = (1 << bits) - 1;
    const double scale = 1.0 / double(max);
    for (int c = 0; c <= max; ++c)
      EXPECT_TRUE(same_bits(float(double(c) * scale), unorm_code_table(bits)[c])) << bits << " " << c;
  }
}

TEST(TexelStorage, WhichFormatsKeepCodes) {
  uint8_t bits[4];
  for (int f : {GL_RGB5_A1,
                GL_RGB5,
                GL_R3_G3_B2,
                GL_RGB565,
                GL_RGBA8,
                GL_RGB8,
                GL_RGBA,
                GL_RGB,
                GL_LUMINANCE,
                GL_LUMINANCE8,
                GL_ALPHA,
                GL_ALPHA8,
                GL_LUMINANCE_ALPHA,
                GL_INTENSITY,
                GL_INTENSITY8,
                GL_RGBA4,
                GL_RGB4,
                GL_RGBA2,
                GL_ALPHA4,
                GL_LUMINANCE4_ALPHA4,
                GL_R8,
                GL_RG8,
                3,
                4})
    EXPECT_TRUE(texel_code_bits(*texture_format(GLenum(f)), bits)) << std::hex << f;
  for (int f : {GL_RGB10_A2, GL_RGBA16, GL_RGBA32F, GL_RGBA16F, GL_RGBA8_SNORM, GL_SRGB8_ALPHA8, GL_DEPTH_COMPONENT24,
                GL_RGBA8UI, GL_RGB9_E5})
    EXPECT_FALSE(texel_code_bits(*texture_format(GLenum(f)), bits)) << std::hex << f;
  ASSERT_TRUE(texel_code_bits(*texture_format(GL_RGB565), bits));
  EXPECT_EQ(bits[0], 5);
  EXPECT_EQ(bits[1], 6);
  EXPECT_EQ(bits[2], 5);
  EXPECT_EQ(bits[3], 8);
}

TEST(TexelStorage, WriteTexelFallsBackToFloats) {
  TextureImage im;
  im.width = 3;
  im.height = im.depth = 1;
  im.coded = true;
  im.texel_codes.assign(12, 0);
  const float a[4] = {0.0f, 1.0f, 51.0f / 255.0f, 200.0f / 255.0f};
  write_texel(im, 1, a);
  ASSERT_TRUE(im.coded);
  EXPECT_EQ(im.texel_codes[4 + 2], 51);
  EXPECT_EQ(im.texel_codes[4 + 3], 200);
  for (float odd : {-0.0f, std::nanf(""), 0.5f, 1.5f, -0.25f}) {
    TextureImage c = im;
    const float b[4] = {0.2f, odd, 0.0f, 1.0f};
    write_texel(c, 2, b);
    EXPECT_FALSE(c.coded);
    float v[4];
    c.texel_values(1, v);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(v[k], a[k]));
    c.texel_values(2, v);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(v[k], b[k]) || (k == 1 && odd != odd && v[k] != v[k]));
  }
}

// Every level of unit 0's 2D texture turned into float storage.
void bound_levels_to_floats() {
  TextureObject* obj = bound_texture(current_context(), 0, kTex2D);
  for (TextureImage& im : obj->image[0]) use_float_storage(im);
}

// A mipmapped RGBA texture of pseudo-random bytes, and the frame a textured,
// blended, perspective quad draws with it: the same with the texels as
// codes and as floats, for every filter.
TEST(TexelStorage, CodesAndFloatsDrawTheSame) {
  TexelStorageSetting codes("codes");
  for (GLenum internal : {GLenum(GL_RGBA8), GLenum(GL_LUMINANCE_ALPHA), GLenum(GL_RGB), GLenum(GL_RGBA4),
                          GLenum(GL_RGB5), GLenum(GL_RGB5_A1), GLenum(GL_RGB565), GLenum(GL_R3_G3_B2)}) {
    for (GLenum min : {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR}) {
      SoftContext sc(64, 48);
      GLuint t;
      glGenTextures(1, &t);
      glBindTexture(GL_TEXTURE_2D, t);
      glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(min));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, min == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
      std::vector<uint8_t> bytes(32 * 16 * 4);
      uint32_t seed = 12345;
      for (uint8_t& b : bytes) {
        seed = seed * 1664525u + 1013904223u;
        b = uint8_t(seed >> 24);
      }
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal), 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
      const TextureObject* obj = bound_texture(current_context(), 0, kTex2D);
      ASSERT_TRUE(obj->image[0][0].coded);
      ASSERT_TRUE(obj->image[0][3].coded);
      glEnable(GL_TEXTURE_2D);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glFrustum(-1, 1, -0.75, 0.75, 1, 20);
      auto draw = [&] {
        glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.8f, 0.6f, 0.9f);
        glTexCoord2f(-0.3f, 0.0f);
        glVertex3f(-3, -1, -1.5f);
        glTexCoord2f(4.7f, 0.0f);
        glVertex3f(3, -1, -1.5f);
        glTexCoord2f(4.7f, 6.0f);
        glVertex3f(3, -1, -19);
        glTexCoord2f(-0.3f, 6.0f);
        glVertex3f(-3, -1, -19);
        glEnd();
        glFinish();
        return sc.buf;
      };
      const std::vector<uint8_t> codes = draw();
      // lookups of every kind through sample_texture, at lambdas -1..5
      std::vector<Vec4> looked;
      for (int i = 0; i < 200; ++i)
        looked.push_back(sample_texture(*obj, kTex2D, i * 0.0173f - 0.4f, i * 0.0291f, 0.0f, i * 0.03f - 1.0f));
      std::vector<float> got(32 * 16 * 4);
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, got.data());
      bound_levels_to_floats();
      ASSERT_FALSE(obj->image[0][0].coded);
      EXPECT_EQ(draw(), codes) << std::hex << internal << " " << min;
      for (int i = 0; i < 200; ++i) {
        const Vec4 v = sample_texture(*obj, kTex2D, i * 0.0173f - 0.4f, i * 0.0291f, 0.0f, i * 0.03f - 1.0f);
        for (int k = 0; k < 4; ++k) EXPECT_TRUE(same_bits(v[k], looked[size_t(i)][k])) << i;
      }
      std::vector<float> again(32 * 16 * 4);
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, again.data());
      EXPECT_EQ(std::memcmp(got.data(), again.data(), got.size() * sizeof(float)), 0);
      glDeleteTextures(1, &t);
      EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
  }
}

// A render to an RGBA8 texture keeps its codes (the write-back is c / 255).
TEST(TexelStorage, RenderToTextureKeepsCodes) {
  TexelStorageSetting codes("codes");
  SoftContext sc(16, 16);
  GLuint t, fbo;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER_EXT, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, t, 0);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER_EXT, 0);
  const TextureImage& im = bound_texture(current_context(), 0, kTex2D)->image[0][0];
  EXPECT_TRUE(im.coded);
  uint8_t back[8 * 8 * 4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  EXPECT_EQ(back[0], 51);
  EXPECT_EQ(back[1], 102);
  EXPECT_EQ(back[2], 153);
  EXPECT_EQ(back[3], 204);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &t);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

namespace {

TEST(TexelStorage, FloatsWhenAsked) {
  TexelStorageSetting floats("floats");
  SoftContext sc(8, 8);
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  const uint8_t bytes[4 * 4] = {0, 51, 102, 255, 7, 8, 9, 10, 200, 100, 50, 25, 1, 2, 3, 4};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
  const TextureImage& im = bound_texture(current_context(), 0, kTex2D)->image[0][0];
  EXPECT_FALSE(im.coded);
  ASSERT_EQ(im.texels.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_TRUE(same_bits(im.texels[size_t(i)], kUnorm8ToFloat[bytes[i]])) << i;
  glDeleteTextures(1, &t);
}

}  // namespace

namespace {

// GL_RGBA unsigned bytes into an RGBA8 image of codes are copied row by row
// (copy_rgba8_rows); the same texels come from the general unpacking, here
// reached through GL_BGRA of the same bytes swizzled, for glTexImage2D and
// glTexSubImage2D with row length, skips and alignment 8.
TEST(TexelStorage, RgbaBytesCopiedAsTheGeneralPathStoresThem) {
  TexelStorageSetting codes("codes");
  SoftContext sc(8, 8);
  constexpr int kW = 19, kH = 7, kRow = 23;  // odd widths: rows padded to 8 bytes
  std::vector<uint8_t> rgba(size_t(kRow) * (kH + 3) * 4 + 64), bgra(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 37 + 11);
  for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
    bgra[i] = rgba[i + 2];
    bgra[i + 1] = rgba[i + 1];
    bgra[i + 2] = rgba[i];
    bgra[i + 3] = rgba[i + 3];
  }
  auto upload = [&](GLenum format, const std::vector<uint8_t>& data, std::vector<uint8_t>* out) {
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kW, kH, 0, format, GL_UNSIGNED_BYTE, data.data());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, kRow);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 5, 1, 11, 4, format, GL_UNSIGNED_BYTE, data.data());
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    EXPECT_TRUE(bound_texture(current_context(), 0, kTex2D)->image[0][0].coded);
    out->assign(size_t(kW) * kH * 4, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out->data());
    glDeleteTextures(1, &t);
  };
  std::vector<uint8_t> copied, general;
  upload(GL_RGBA, rgba, &copied);
  upload(GL_BGRA, bgra, &general);
  EXPECT_EQ(copied, general);
  // the first row's first texel is the client's first bytes (alignment 8: row 1 starts at byte 80)
  EXPECT_EQ(copied[0], rgba[0]);
  EXPECT_EQ(copied[size_t(kW) * 4], rgba[80]);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
