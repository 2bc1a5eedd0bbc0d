// The integer texture formats of EXT_texture_integer and GL 3.0 (table 3.16,
// and RGB10_A2UI) with the integer pixel formats, through the OSMesa API,
// against Mesa: what each format stores of signed and unsigned client
// integers (clamped to its range), what glGetTexImage gives back in each
// type, the component sizes and types, and the errors (integer format with
// a non-integer internal format and the reverse, float types, copies from
// the framebuffer, glGenerateMipmap); and on soft alone what a unit with an
// integer texture draws, a framebuffer with one attached and a display list
// holding an integer image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

struct NamedFormat {
  GLenum f;
  const char* name;
};
#define F(x) \
  NamedFormat { x, #x }

const std::vector<NamedFormat>& integer_formats() {
  static const std::vector<NamedFormat> v = {F(GL_R8I),
                                             F(GL_R8UI),
                                             F(GL_R16I),
                                             F(GL_R16UI),
                                             F(GL_R32I),
                                             F(GL_R32UI),
                                             F(GL_RG8I),
                                             F(GL_RG8UI),
                                             F(GL_RG16I),
                                             F(GL_RG16UI),
                                             F(GL_RG32I),
                                             F(GL_RG32UI),
                                             F(GL_RGB8I),
                                             F(GL_RGB8UI),
                                             F(GL_RGB16I),
                                             F(GL_RGB16UI),
                                             F(GL_RGB32I),
                                             F(GL_RGB32UI),
                                             F(GL_RGBA8I),
                                             F(GL_RGBA8UI),
                                             F(GL_RGBA16I),
                                             F(GL_RGBA16UI),
                                             F(GL_RGBA32I),
                                             F(GL_RGBA32UI),
                                             F(GL_RGB10_A2UI),
                                             F(GL_ALPHA8I_EXT),
                                             F(GL_ALPHA16UI_EXT),
                                             F(GL_ALPHA32I_EXT),
                                             F(GL_LUMINANCE8UI_EXT),
                                             F(GL_LUMINANCE16I_EXT),
                                             F(GL_LUMINANCE32UI_EXT),
                                             F(GL_LUMINANCE_ALPHA8I_EXT),
                                             F(GL_LUMINANCE_ALPHA32UI_EXT),
                                             F(GL_INTENSITY8UI_EXT),
                                             F(GL_INTENSITY16I_EXT),
                                             F(GL_INTENSITY32I_EXT)};
  return v;
}

// Signed client values at the edges of every width.
const GLint kSigned[] = {INT32_MIN, -32769, -32768, -129, -128, -1,    0,     1,     2,     127,
                         128,       255,    256,    1023, 1024, 32767, 32768, 65535, 65536, INT32_MAX};
constexpr int kTexels = 5;  // kSigned as 5 RGBA texels

std::vector<GLint> run(Backend& b, const std::function<void(const GLApi&, std::vector<GLint>*)>& scene) {
  std::vector<GLint> answers;
  render(b, 4, 4, [&](const GLApi& gl, int, int) {
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    scene(gl, &answers);
  });
  return answers;
}

// One format: the signed values uploaded as GL_RGBA_INTEGER/GL_INT, read
// back as GL_INT, GL_UNSIGNED_INT, GL_BYTE and GL_UNSIGNED_SHORT; then the
// same values as GL_UNSIGNED_INT (negatives as large unsigned ones)
// through glTexSubImage2D, read back as GL_UNSIGNED_INT and GL_SHORT; the
// level's sizes and types; every error on the way.
void format_scene(const GLApi& gl, GLenum internal_format, std::vector<GLint>* a) {
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), kTexels, 1, 0, GL_RGBA_INTEGER, GL_INT, kSigned);
  a->push_back(GLint(gl.glGetError()));
  auto read_back = [&](GLenum type) {
    std::vector<GLint> out(kTexels * 4, 0x5A5A5A5A);
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, type, out.data());
    a->push_back(GLint(gl.glGetError()));
    const size_t bytes = type == GL_BYTE ? 1 : type == GL_UNSIGNED_SHORT || type == GL_SHORT ? 2 : 4;
    const uint8_t* p = reinterpret_cast<const uint8_t*>(out.data());
    for (size_t i = 0; i < kTexels * 4; ++i) {
      GLint v = 0;
      switch (type) {
        case GL_BYTE: v = int8_t(p[i]); break;
        case GL_SHORT: v = reinterpret_cast<const int16_t*>(p)[i]; break;
        case GL_UNSIGNED_SHORT: v = reinterpret_cast<const uint16_t*>(p)[i]; break;
        default: v = out[i]; break;
      }
      a->push_back(v);
    }
    (void)bytes;
  };
  read_back(GL_INT);
  read_back(GL_UNSIGNED_INT);
  read_back(GL_BYTE);
  read_back(GL_UNSIGNED_SHORT);
  gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kTexels, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, kSigned);
  a->push_back(GLint(gl.glGetError()));
  read_back(GL_UNSIGNED_INT);
  read_back(GL_SHORT);
  // the RED, RG and BGRA integer formats and a luminance one
  const GLubyte bytes[kTexels * 4] = {1, 2, 3, 4, 250, 251, 252, 253, 0, 127, 128, 255, 9, 8, 7, 6, 5, 4, 3, 2};
  for (GLenum f : {GL_RED_INTEGER, GL_RG_INTEGER, GL_BGRA_INTEGER, GL_LUMINANCE_ALPHA_INTEGER_EXT}) {
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kTexels, 1, f, GL_UNSIGNED_BYTE, bytes);
    a->push_back(GLint(gl.glGetError()));
    read_back(GL_INT);
  }
  for (GLenum pname : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                       GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE, GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_RED_TYPE,
                       GL_TEXTURE_GREEN_TYPE, GL_TEXTURE_BLUE_TYPE, GL_TEXTURE_ALPHA_TYPE, GL_TEXTURE_LUMINANCE_TYPE,
                       GL_TEXTURE_INTENSITY_TYPE, GL_TEXTURE_DEPTH_TYPE, GL_TEXTURE_INTERNAL_FORMAT}) {
    GLint v = -1;
    gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
    a->push_back(v);
  }
  a->push_back(GLint(gl.glGetError()));
  gl.glDeleteTextures(1, &tex);
}

TEST(IntegerTextures, StoredValuesReadBackSizesAndTypesAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (const NamedFormat& nf : integer_formats()) {
    auto scene = [&](const GLApi& gl, std::vector<GLint>* a) { format_scene(gl, nf.f, a); };
    const std::vector<GLint> ours = run(soft_backend(), scene), theirs = run(*mesa, scene);
    EXPECT_EQ(ours, theirs) << nf.name << ":" << differences(ours, theirs);
    ASSERT_FALSE(ours.empty());
    EXPECT_EQ(ours[0], GLint(GL_NO_ERROR)) << nf.name;
  }
}

// RGB10_A2UI from the packed types, and those types read back.
TEST(IntegerTextures, PackedTypesAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  auto scene = [](const GLApi& gl, std::vector<GLint>* a) {
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const GLuint words[2] = {1u | (5u << 10) | (1023u << 20) | (3u << 30), (1u << 30) | (1023u << 20) | 7u};
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB10_A2UI, 2, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT_2_10_10_10_REV, words);
    a->push_back(GLint(gl.glGetError()));
    GLint back[8] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_INT, back);
    a->insert(a->end(), back, back + 8);
    GLuint packed[2] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT_2_10_10_10_REV, packed);
    a->push_back(GLint(packed[0]));
    a->push_back(GLint(packed[1]));
    GLushort shorts[2] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT_4_4_4_4, shorts);
    a->push_back(shorts[0]);
    a->push_back(shorts[1]);
    a->push_back(GLint(gl.glGetError()));
    const GLushort rgb565[2] = {0xFFFF, 0x1234};
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB16UI, 2, 1, 0, GL_RGB_INTEGER, GL_UNSIGNED_SHORT_5_6_5, rgb565);
    a->push_back(GLint(gl.glGetError()));
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_INT, back);
    a->insert(a->end(), back, back + 8);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16UI, 2, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT_5_6_5, rgb565);
    a->push_back(GLint(gl.glGetError()));  // a 3-component type with 4 components
    gl.glDeleteTextures(1, &tex);
  };
  const std::vector<GLint> ours = run(soft_backend(), scene), theirs = run(*mesa, scene);
  EXPECT_EQ(ours, theirs) << differences(ours, theirs);
  ASSERT_GE(ours.size(), 9u);
  EXPECT_EQ(ours[0], GLint(GL_NO_ERROR));
  EXPECT_EQ(ours[1], 1);
  EXPECT_EQ(ours[2], 5);
  EXPECT_EQ(ours[3], 1023);
  EXPECT_EQ(ours[4], 3);
}

// The errors of GL 3.0 3.8.1, 3.8.2 and 6.1.4 and EXT_texture_integer.
TEST(IntegerTextures, ErrorsAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  auto scene = [](const GLApi& gl, std::vector<GLint>* a) {
    const GLubyte px[16] = {};
    GLubyte out[64];
    auto err = [&] { a->push_back(GLint(gl.glGetError())); };
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);  // not an integer format
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, px);  // not integer storage
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 2, 2, 0, GL_RGBA_INTEGER, GL_FLOAT, px);  // a float type
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 2, 2, 0, GL_RGBA_INTEGER, GL_HALF_FLOAT, px);
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_R8I, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, px);
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 2, 2, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, px);
    err();
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    err();
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA_INTEGER, GL_FLOAT, px);
    err();
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    err();
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_FLOAT, out);
    err();
    gl.glGenerateMipmap(GL_TEXTURE_2D);
    err();
    gl.glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8UI, 0, 0, 2, 2, 0);
    err();
    gl.glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
    err();
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    err();
    gl.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, px);
    err();
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, out);
    err();
    gl.glDeleteTextures(1, &tex);
    err();
  };
  const std::vector<GLint> ours = run(soft_backend(), scene), theirs = run(*mesa, scene);
  EXPECT_EQ(ours, theirs) << differences(ours, theirs);
  const std::vector<GLint> want = {
      GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_INVALID_ENUM,      GL_INVALID_ENUM,      GL_INVALID_OPERATION,
      GL_NO_ERROR,          GL_INVALID_OPERATION, GL_INVALID_ENUM,      GL_INVALID_OPERATION, GL_INVALID_ENUM,
      GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_NO_ERROR,          GL_INVALID_OPERATION,
      GL_INVALID_OPERATION, GL_NO_ERROR};
  EXPECT_EQ(ours, want) << differences(ours, want);
}

// glTexStorage2D levels of an integer format filled by glTexSubImage2D and
// read back; GL_GENERATE_MIPMAP on an integer texture (no error; what the
// levels hold is compared through their sizes).
TEST(IntegerTextures, StorageLevelsAndAutomaticMipmapsAsMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  auto scene = [](const GLApi& gl, std::vector<GLint>* a) {
    GLuint tex[2] = {};
    gl.glGenTextures(2, tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex[0]);
    gl.glTexStorage2D(GL_TEXTURE_2D, 3, GL_RG16I, 4, 4);
    a->push_back(GLint(gl.glGetError()));
    const GLshort v[4 * 2] = {-32768, 32767, -1, 1, 100, -100, 7, 8};
    gl.glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 2, 2, GL_RG_INTEGER, GL_SHORT, v);
    a->push_back(GLint(gl.glGetError()));
    GLint back[2 * 2 * 4] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA_INTEGER, GL_INT, back);
    a->insert(a->end(), back, back + 16);
    a->push_back(GLint(gl.glGetError()));
    gl.glBindTexture(GL_TEXTURE_2D, tex[1]);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    GLbyte px[4 * 4 * 4];
    for (int i = 0; i < 64; ++i) px[i] = GLbyte((i * 37 + 11) % 256 - 128);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8I, 4, 4, 0, GL_RGBA_INTEGER, GL_BYTE, px);
    a->push_back(GLint(gl.glGetError()));
    for (int level = 1; level < 3; ++level) {
      GLint lv[2 * 2 * 4] = {};
      gl.glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA_INTEGER, GL_INT, lv);
      a->insert(a->end(), lv, lv + (level == 1 ? 16 : 4));
    }
    GLuint upx[4 * 4 * 4];
    for (int i = 0; i < 64; ++i) upx[i] = GLuint(i) * 0x0F0F0F0Fu + 0x70000000u;
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, 4, 4, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, upx);
    for (int level = 1; level < 3; ++level) {
      GLint lv[2 * 2 * 4] = {};
      gl.glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA_INTEGER, GL_UNSIGNED_INT, lv);
      a->insert(a->end(), lv, lv + (level == 1 ? 16 : 4));
    }
    a->push_back(GLint(gl.glGetError()));
    for (int level = 0; level < 3; ++level) {
      GLint w = -1;
      gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
      a->push_back(w);
    }
    a->push_back(GLint(gl.glGetError()));
    gl.glDeleteTextures(2, tex);
  };
  const std::vector<GLint> ours = run(soft_backend(), scene), theirs = run(*mesa, scene);
  EXPECT_EQ(ours, theirs) << differences(ours, theirs);
}

// Soft's choices where GL leaves the result undefined: a unit whose texture
// has an integer format is as if disabled (the quad keeps its colour);
// a framebuffer with an integer texture attached is unsupported.
TEST(IntegerTextures, UnitWithAnIntegerTextureIsAsIfDisabledAndNoIntegerFramebuffers) {
  std::vector<GLint> answers;
  const Image img = render(soft_backend(), 4, 4, [&](const GLApi& gl, int, int) {
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const GLuint v[4] = {7, 8, 9, 10};
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, 1, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, v);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.glEnable(GL_TEXTURE_2D);
    gl.glColor4ub(10, 200, 30, 255);
    gl.glRectf(-1, -1, 1, 1);
    GLuint fbo = 0;
    gl.glGenFramebuffers(1, &fbo);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    answers.push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.glDeleteFramebuffers(1, &fbo);
    answers.push_back(GLint(gl.glGetError()));
  });
  EXPECT_EQ(int(img.rgba[0]), 10);
  EXPECT_EQ(int(img.rgba[1]), 200);
  EXPECT_EQ(int(img.rgba[2]), 30);
  EXPECT_EQ(answers, (std::vector<GLint>{GL_FRAMEBUFFER_UNSUPPORTED, GL_NO_ERROR}));
}

// A glTexImage2D of integers compiled into a display list keeps every
// 32-bit value, signed and unsigned.
TEST(IntegerTextures, DisplayListKeepsTheIntegers) {
  std::vector<GLint> answers;
  render(soft_backend(), 4, 4, [&](const GLApi& gl, int, int) {
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const GLint s[4] = {INT32_MIN, -1, 16777217, INT32_MAX};
    const GLuint u[4] = {0xFFFFFFFFu, 0x80000000u, 16777217u, 3u};
    const GLuint list = gl.glGenLists(1);
    gl.glNewList(list, GL_COMPILE);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32I, 1, 1, 0, GL_RGBA_INTEGER, GL_INT, s);
    gl.glEndList();
    gl.glCallList(list);
    GLint back[4] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_INT, back);
    answers.insert(answers.end(), back, back + 4);
    gl.glNewList(list, GL_COMPILE);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, 1, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, u);
    gl.glEndList();
    gl.glCallList(list);
    GLuint uback[4] = {};
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, uback);
    for (GLuint x : uback) answers.push_back(GLint(x));
    answers.push_back(GLint(gl.glGetError()));
  });
  EXPECT_EQ(answers, (std::vector<GLint>{INT32_MIN, -1, 16777217, INT32_MAX, -1, INT32_MIN, 16777217, 3, 0}));
}

}  // namespace
