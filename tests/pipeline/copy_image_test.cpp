// ARB_copy_image (glCopyImageSubData) against Mesa: the errors and their
// order; raw-bit copies between the formats of one size class (the bytes a
// texel has in memory read as the other format); every texture target soft
// has, levels, regions, cube faces and array layers, renderbuffers and a
// texture the bound framebuffer object draws to; compressed blocks copied to
// blocks and exchanged with 64- and 128-bit texels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

// Bytes that make unusual values in most formats (1.0f, a NaN, negative
// floats and signed codes, large halves).
const GLubyte kBytes[64] = {0x00, 0x00, 0x80, 0x3f, 0x12, 0x34, 0x56, 0x78, 0xff, 0x01, 0x80, 0x7f, 0xcd,
                            0xab, 0x90, 0xc0, 0x01, 0x02, 0x03, 0x04, 0x10, 0x20, 0x30, 0x40, 0xfe, 0xdc,
                            0xba, 0x98, 0x7f, 0x81, 0x00, 0xff, 0x55, 0xaa, 0x55, 0xaa, 0x3c, 0x00, 0xbc,
                            0x00, 0x00, 0x7c, 0x00, 0xfc, 0x11, 0x22, 0x33, 0x44, 0x66, 0x77, 0x88, 0x99,
                            0x0f, 0xf0, 0x0f, 0xf0, 0xa5, 0x5a, 0xc3, 0x3c, 0x96, 0x69, 0x42, 0x24};

GLuint make_texture(const GLApi& gl, GLenum target, GLenum internal_format, int w, int h, int d, GLenum format,
                    GLenum type, const void* data) {
  GLuint t = 0;
  gl.glGenTextures(1, &t);
  gl.glBindTexture(target, t);
  gl.glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  switch (target) {
    case GL_TEXTURE_1D: gl.glTexImage1D(target, 0, internal_format, w, 0, format, type, data); break;
    case GL_TEXTURE_3D:
    case GL_TEXTURE_2D_ARRAY: gl.glTexImage3D(target, 0, internal_format, w, h, d, 0, format, type, data); break;
    case GL_TEXTURE_CUBE_MAP:
      for (int f = 0; f < 6; ++f)
        gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, internal_format, w, h, 0, format, type, data);
      break;
    default: gl.glTexImage2D(target, 0, internal_format, w, h, 0, format, type, data);
  }
  return t;
}

bool is_signed_integer(GLenum f) {
  switch (f) {
    case GL_R8I:
    case GL_RG8I:
    case GL_RGB8I:
    case GL_RGBA8I:
    case GL_R16I:
    case GL_RG16I:
    case GL_RGB16I:
    case GL_RGBA16I:
    case GL_R32I:
    case GL_RG32I:
    case GL_RGB32I:
    case GL_RGBA32I: return true;
    default: return false;
  }
}
bool is_integer(GLenum f) {
  switch (f) {
    case GL_R8UI:
    case GL_RG8UI:
    case GL_RGB8UI:
    case GL_RGBA8UI:
    case GL_R16UI:
    case GL_RG16UI:
    case GL_RGB16UI:
    case GL_RGBA16UI:
    case GL_R32UI:
    case GL_RG32UI:
    case GL_RGB32UI:
    case GL_RGBA32UI:
    case GL_RGB10_A2UI: return true;
    default: return is_signed_integer(f);
  }
}

// --- errors ---------------------------------------------------------------

void error_scene(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  std::vector<GLubyte> data(8 * 8 * 4 * 6, 0x40);
  const GLuint rgba8 = make_texture(gl, GL_TEXTURE_2D, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint r32f = make_texture(gl, GL_TEXTURE_2D, GL_R32F, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint rgba = make_texture(gl, GL_TEXTURE_2D, GL_RGBA, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint rgb8 = make_texture(gl, GL_TEXTURE_2D, GL_RGB8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint cube = make_texture(gl, GL_TEXTURE_CUBE_MAP, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint vol = make_texture(gl, GL_TEXTURE_3D, GL_RGBA8, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  const GLuint mipmapped = make_texture(gl, GL_TEXTURE_2D, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, data.data());
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);  // levels 1.. missing
  const GLuint uint8 =
      make_texture(gl, GL_TEXTURE_2D, GL_RGBA8UI, 8, 8, 1, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, data.data());
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);  // an integer texture, filtered: copies
  const GLuint uint8b =
      make_texture(gl, GL_TEXTURE_2D, GL_RGBA8UI, 8, 8, 1, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, data.data());
  const GLuint dxt1 =
      make_texture(gl, GL_TEXTURE_2D, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, 0, 32, kBytes);
  const GLuint rgba16ui =
      make_texture(gl, GL_TEXTURE_2D, GL_RGBA16UI, 2, 2, 1, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, data.data());
  GLuint unbound = 0, rb = 0, unbound_rb = 0;
  gl.glGenTextures(1, &unbound);
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
  gl.glGenRenderbuffers(1, &unbound_rb);
  while (gl.glGetError() != GL_NO_ERROR) {}
  auto copy = [&](GLuint s, GLenum st, GLint sl, GLint sx, GLint sy, GLint sz, GLuint d, GLenum dt, GLint dl, GLint dx,
                  GLint dy, GLint dz, GLsizei w, GLsizei h, GLsizei depth) {
    gl.glCopyImageSubData(s, st, sl, sx, sy, sz, d, dt, dl, dx, dy, dz, w, h, depth);
    answers->push_back(static_cast<GLint>(gl.glGetError()));
  };
  const GLenum T2 = GL_TEXTURE_2D;
  copy(rgba8, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 8, 8, 1);                              // fine
  copy(0, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 8, 8, 1);                                  // source name 0
  copy(rgba8, T2, 0, 0, 0, 0, 0, T2, 0, 0, 0, 0, 8, 8, 1);                                 // destination name 0
  copy(rgba8, GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);  // a face target
  copy(rgba8, GL_TEXTURE_BUFFER, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(rgba8, GL_PROXY_TEXTURE_2D, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(rgba8, GL_TEXTURE_BUFFER, 0, 0, 0, 0, 0, T2, 0, 0, 0, 0, 1, 1, 1);  // source first
  copy(999, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);                // no such texture
  copy(rgba8, GL_TEXTURE_3D, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);   // not its target
  copy(rgba8, T2, 1, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);              // a level it lacks
  copy(rgba8, T2, -1, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(rgba8, T2, 20, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(mipmapped, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);  // incomplete under its filter
  copy(unbound, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);    // generated, never bound
  copy(uint8, T2, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);     // integer and filtered: copies
  copy(uint8b, T2, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);    // mipmap filter, one level
  copy(rb, GL_RENDERBUFFER, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);
  copy(rb, GL_RENDERBUFFER, 1, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);
  copy(unbound_rb, GL_RENDERBUFFER, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);
  copy(12345, GL_RENDERBUFFER, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);
  copy(rgba8, GL_RENDERBUFFER, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 8, 8, 1);  // a texture's name as a renderbuffer
  copy(rgba8, T2, 0, 4, 0, 0, r32f, T2, 0, 0, 0, 0, 5, 8, 1);               // past the source's width
  copy(rgba8, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 4, 0, 8, 5, 1);               // past the destination's height
  copy(rgba8, T2, 0, -1, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(rgba8, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, -1, 1, 1);
  copy(rgba8, T2, 0, 0, 0, 1, r32f, T2, 0, 0, 0, 0, 1, 1, 1);  // a 2D image's z
  copy(rgba8, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 2);
  copy(cube, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 5, rgba8, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(cube, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 6, rgba8, T2, 0, 0, 0, 0, 1, 1, 1);
  copy(cube, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 0, vol, GL_TEXTURE_3D, 0, 0, 0, 0, 8, 8, 2);
  copy(vol, GL_TEXTURE_3D, 0, 0, 0, 1, cube, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 4, 8, 8, 1);
  copy(vol, GL_TEXTURE_3D, 0, 0, 0, 1, vol, GL_TEXTURE_3D, 0, 0, 0, 0, 8, 8, 2);  // past the depth
  copy(rgba8, T2, 0, 0, 0, 0, rgba, T2, 0, 0, 0, 0, 1, 1, 1);                     // RGBA8 and RGBA
  copy(rgba8, T2, 0, 0, 0, 0, rgb8, T2, 0, 0, 0, 0, 1, 1, 1);                     // 32 and 24 bits
  copy(rgba8, T2, 0, 0, 0, 0, rgba, T2, 0, 9, 0, 0, 1, 1, 1);                     // the region before the formats
  copy(dxt1, T2, 0, 0, 0, 0, rgba16ui, T2, 0, 0, 0, 0, 8, 8, 1);                  // a block a texel
  copy(dxt1, T2, 0, 0, 0, 0, rgba8, T2, 0, 0, 0, 0, 8, 8, 1);                     // 64 and 32 bits
  copy(dxt1, T2, 0, 2, 0, 0, rgba16ui, T2, 0, 0, 0, 0, 4, 4, 1);                  // not on a block
  copy(dxt1, T2, 0, 0, 0, 0, rgba16ui, T2, 0, 0, 0, 0, 3, 4, 1);                  // part of a block, not at the edge
  copy(rgba16ui, T2, 0, 0, 0, 0, dxt1, T2, 0, 1, 0, 0, 1, 1, 1);                  // destination not on a block
  copy(rgba16ui, T2, 0, 0, 0, 0, dxt1, T2, 0, 4, 4, 0, 1, 1, 1);                  // one block
  copy(rgba16ui, T2, 0, 0, 0, 0, dxt1, T2, 0, 4, 4, 0, 2, 2, 1);                  // past the destination
  gl.glBegin(GL_POINTS);
  gl.glCopyImageSubData(rgba8, T2, 0, 0, 0, 0, r32f, T2, 0, 0, 0, 0, 1, 1, 1);
  gl.glEnd();
  answers->push_back(static_cast<GLint>(gl.glGetError()));
}

TEST(CopyImage, ErrorsAndTheirOrderMatchMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, error_scene);
  ASSERT_EQ(ours.answers.size(), 43u);
  EXPECT_EQ(ours.answers[0], GL_NO_ERROR);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 8, 8, error_scene);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

// --- raw bits between the formats of a class -------------------------------

struct FormatPair {
  GLenum src, dst;
};
const FormatPair kPairs[] = {
    {GL_RGBA8, GL_R32F},
    {GL_RGBA8, GL_RGB10_A2},
    {GL_RGBA8, GL_RG16},
    {GL_RGBA8, GL_SRGB8_ALPHA8},
    {GL_RGBA8, GL_RGBA8_SNORM},
    {GL_RGBA8, GL_R11F_G11F_B10F},
    {GL_RGBA8, GL_RGB9_E5},
    {GL_RGBA8, GL_RGBA8UI},
    {GL_RGBA8, GL_RG16F},
    {GL_RGBA8, GL_R32UI},
    {GL_RGBA8, GL_RGBA8I},
    {GL_RGBA8, GL_RGB10_A2UI},
    {GL_RGBA8, GL_RG16_SNORM},
    {GL_RGBA8UI, GL_RGBA8},
    {GL_R32F, GL_RGBA8},
    {GL_RG16, GL_RGBA8},
    {GL_RGB10_A2, GL_RGBA8},
    {GL_RGB8, GL_RGB8UI},
    {GL_RGB8, GL_SRGB8},
    {GL_RGB8UI, GL_RGB8_SNORM},
    {GL_RG8, GL_R16},
    {GL_RG8, GL_R16F},
    {GL_RG8UI, GL_RG8_SNORM},
    {GL_R16UI, GL_RG8},
    {GL_R8, GL_R8UI},
    {GL_R8UI, GL_R8_SNORM},
    {GL_RGBA16, GL_RG32F},
    {GL_RGBA16UI, GL_RGBA16F},
    {GL_RG32UI, GL_RGBA16_SNORM},
    {GL_RGBA32UI, GL_RGBA32F},
    {GL_RGB32UI, GL_RGB32F},
    {GL_RGB16UI, GL_RGB16},
    {GL_RGB16UI, GL_RGB16F},
    {GL_RGBA16F, GL_RGBA16UI},
    {GL_RGBA8_SNORM, GL_RGBA8UI},
    {GL_SRGB8_ALPHA8, GL_RGBA8UI},
    {GL_RGB9_E5, GL_R32UI},
    {GL_R11F_G11F_B10F, GL_R32UI},
    {GL_RGBA8, GL_RGBA8},
    {GL_R32F, GL_R32F},
    {GL_RGBA32F, GL_RGBA32I},
};
int g_pair = 0;

// The unsigned integer format of each texel size that takes kBytes as they
// are (its components' type as wide as they), to load a source with raw bits.
struct Loader {
  int bytes;
  GLenum internal_format, format, type;
};
const Loader kLoaders[] = {
    {16, GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT},  {12, GL_RGB32UI, GL_RGB_INTEGER, GL_UNSIGNED_INT},
    {8, GL_RGBA16UI, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT}, {6, GL_RGB16UI, GL_RGB_INTEGER, GL_UNSIGNED_SHORT},
    {4, GL_RGBA8UI, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE},   {3, GL_RGB8UI, GL_RGB_INTEGER, GL_UNSIGNED_BYTE},
    {2, GL_RG8UI, GL_RG_INTEGER, GL_UNSIGNED_BYTE},       {1, GL_R8UI, GL_RED_INTEGER, GL_UNSIGNED_BYTE}};
int texel_bytes(GLenum f) {
  switch (f) {
    case GL_RGBA32F:
    case GL_RGBA32UI:
    case GL_RGBA32I: return 16;
    case GL_RGB32F:
    case GL_RGB32UI:
    case GL_RGB32I: return 12;
    case GL_RGBA16F:
    case GL_RG32F:
    case GL_RGBA16UI:
    case GL_RG32UI:
    case GL_RGBA16I:
    case GL_RG32I:
    case GL_RGBA16:
    case GL_RGBA16_SNORM: return 8;
    case GL_RGB16:
    case GL_RGB16_SNORM:
    case GL_RGB16F:
    case GL_RGB16UI:
    case GL_RGB16I: return 6;
    case GL_RGB8:
    case GL_RGB8_SNORM:
    case GL_SRGB8:
    case GL_RGB8UI:
    case GL_RGB8I: return 3;
    case GL_R16F:
    case GL_RG8UI:
    case GL_R16UI:
    case GL_RG8I:
    case GL_R16I:
    case GL_RG8:
    case GL_R16:
    case GL_RG8_SNORM:
    case GL_R16_SNORM: return 2;
    case GL_R8UI:
    case GL_R8I:
    case GL_R8:
    case GL_R8_SNORM: return 1;
    default: return 4;
  }
}

// The source loaded with kBytes as its raw texels (from the loader of its
// size, itself a copy), copied into the destination; the destination read
// back, integers as integers, the others as floats (their bits).
void raw_pair_scene(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  const FormatPair p = kPairs[g_pair];
  const int bytes = texel_bytes(p.src);
  const Loader* l = kLoaders;
  while (l->bytes != bytes) ++l;
  GLuint loader = 0, src = 0;
  gl.glGenTextures(1, &loader);
  gl.glBindTexture(GL_TEXTURE_2D, loader);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, l->internal_format, 4, 1, 0, l->format, l->type, kBytes);
  gl.glGenTextures(1, &src);
  gl.glBindTexture(GL_TEXTURE_2D, src);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  if (is_integer(p.src)) gl.glTexImage2D(GL_TEXTURE_2D, 0, p.src, 4, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, nullptr);
  else gl.glTexImage2D(GL_TEXTURE_2D, 0, p.src, 4, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
  gl.glCopyImageSubData(loader, GL_TEXTURE_2D, 0, 0, 0, 0, src, GL_TEXTURE_2D, 0, 0, 0, 0, 4, 1, 1);
  GLuint dst = 0;
  gl.glGenTextures(1, &dst);
  gl.glBindTexture(GL_TEXTURE_2D, dst);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  if (is_integer(p.dst)) gl.glTexImage2D(GL_TEXTURE_2D, 0, p.dst, 4, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, nullptr);
  else gl.glTexImage2D(GL_TEXTURE_2D, 0, p.dst, 4, 1, 0, GL_RGBA, GL_FLOAT, nullptr);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  gl.glCopyImageSubData(src, GL_TEXTURE_2D, 0, 0, 0, 0, dst, GL_TEXTURE_2D, 0, 0, 0, 0, 4, 1, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  GLint out[16];
  if (is_integer(p.dst))
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, is_signed_integer(p.dst) ? GL_INT : GL_UNSIGNED_INT, out);
  else gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, out);
  for (GLint v : out) answers->push_back(v);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
}

std::string format_name(GLenum f) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", f);
  return b;
}

// A float answer (its bits) as the other side's: equal, both NaN, or (the
// one difference allowed) a signed normalized code -128 (-32768), which soft
// keeps as -1.0 as GL says and Mesa's glGetTexImage gives as -128/127.
float as_float(GLint a) {
  float f;
  std::memcpy(&f, &a, 4);
  return f;
}
bool same_float(GLint a, GLint b) {
  if (a == b) return true;
  float fa, fb;
  std::memcpy(&fa, &a, 4);
  std::memcpy(&fb, &b, 4);
  if (std::isnan(fa) && std::isnan(fb)) return true;
  if (fa == -1.0f && fb < -1.0f && fb >= -128.0f / 127.0f) return true;
  // glGetTexImage's conversion of a code to a float: c / 255 or c * (1 / 255), a bit apart
  return std::fabs(fa - fb) <= 1e-6f * std::max(1.0f, std::fabs(fa));
}

// The other face of same_float's one difference: a signed normalized
// source's code -128 (-32768) is -1.0 in soft, so it copies out as -127
// (-32767), where Mesa copies its -128 bits.
bool snorm_minimum(GLenum src, GLint ours, GLint theirs) {
  const bool snorm = src == GL_RGBA8_SNORM || src == GL_RGB8_SNORM || src == GL_RG8_SNORM || src == GL_R8_SNORM ||
                     src == GL_RGBA16_SNORM || src == GL_RGB16_SNORM || src == GL_RG16_SNORM || src == GL_R16_SNORM;
  return snorm && ((theirs == 0x80 && ours == 0x81) || (theirs == 0x8000 && ours == 0x8001));
}

TEST(CopyImage, RawBitsBetweenFormatsOfAClassMatchMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (g_pair = 0; g_pair < int(sizeof kPairs / sizeof kPairs[0]); ++g_pair) {
    const FormatPair p = kPairs[g_pair];
    const std::string what = format_name(p.src) + " -> " + format_name(p.dst);
    const SceneRun ours = render_with_answers(soft_backend(), 4, 4, raw_pair_scene);
    const SceneRun theirs = render_with_answers(*mesa, 4, 4, raw_pair_scene);
    ASSERT_EQ(ours.answers.size(), theirs.answers.size()) << what;
    EXPECT_EQ(ours.answers[0], 0) << what;
    EXPECT_EQ(ours.answers[1], 0) << what;
    for (size_t i = 0; i < ours.answers.size(); ++i) {
      const bool value = i >= 2 && i < 18 && !is_integer(p.dst);
      if (value) {
        EXPECT_TRUE(same_float(ours.answers[i], theirs.answers[i]))
            << what << " [" << i << "] soft " << as_float(ours.answers[i]) << " mesa " << as_float(theirs.answers[i]);
      } else if (!snorm_minimum(p.src, ours.answers[i], theirs.answers[i])) {
        EXPECT_EQ(ours.answers[i], theirs.answers[i]) << what << " [" << i << "]";
      }
    }
  }
}

// --- targets, levels, regions, renderbuffers -------------------------------

void readback(const GLApi& gl, GLenum target, int level, std::vector<GLint>* answers) {
  GLint w = 0, h = 0, d = 0;
  gl.glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
  gl.glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
  gl.glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
  std::vector<GLubyte> px(size_t(w) * h * d * 4 + 4, 0);
  gl.glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (GLubyte b : px) answers->push_back(b);
}

void targets_scene(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  std::vector<GLubyte> bytes(16 * 16 * 8 * 4);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = GLubyte(i * 7 + i / 13);
  std::vector<GLubyte> zero(bytes.size(), 0);
  // 1D into a 1D array's layer 2
  const GLuint t1 = make_texture(gl, GL_TEXTURE_1D, GL_RGBA8, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  const GLuint a1 = make_texture(gl, GL_TEXTURE_1D_ARRAY, GL_RGBA8, 16, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, zero.data());
  gl.glCopyImageSubData(t1, GL_TEXTURE_1D, 0, 3, 0, 0, a1, GL_TEXTURE_1D_ARRAY, 0, 1, 0, 2, 9, 1, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  readback(gl, GL_TEXTURE_1D_ARRAY, 0, answers);
  // a 2D texture's level 1 region into a 3D texture's slices 1..2 (from a 2D array's layers)
  const GLuint t2 = make_texture(gl, GL_TEXTURE_2D, GL_RGBA8, 16, 16, 1, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  gl.glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data() + 100);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
  const GLuint arr = make_texture(gl, GL_TEXTURE_2D_ARRAY, GL_RGBA8, 8, 8, 3, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  const GLuint vol = make_texture(gl, GL_TEXTURE_3D, GL_RGBA8, 8, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, zero.data());
  gl.glCopyImageSubData(t2, GL_TEXTURE_2D, 1, 2, 1, 0, vol, GL_TEXTURE_3D, 0, 1, 2, 3, 5, 6, 1);
  gl.glCopyImageSubData(arr, GL_TEXTURE_2D_ARRAY, 0, 0, 0, 1, vol, GL_TEXTURE_3D, 0, 0, 0, 1, 8, 8, 2);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  readback(gl, GL_TEXTURE_3D, 0, answers);
  // cube faces as layers: 3D slices into faces 2..3, face 3 into a rectangle
  const GLuint cube = make_texture(gl, GL_TEXTURE_CUBE_MAP, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, zero.data());
  gl.glCopyImageSubData(vol, GL_TEXTURE_3D, 0, 0, 0, 1, cube, GL_TEXTURE_CUBE_MAP, 0, 0, 0, 2, 8, 8, 2);
  const GLuint rect = make_texture(gl, GL_TEXTURE_RECTANGLE, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, zero.data());
  gl.glCopyImageSubData(cube, GL_TEXTURE_CUBE_MAP, 0, 1, 1, 3, rect, GL_TEXTURE_RECTANGLE, 0, 0, 0, 0, 6, 6, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  for (int f = 0; f < 6; ++f) readback(gl, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, answers);
  readback(gl, GL_TEXTURE_RECTANGLE, 0, answers);
  // renderbuffers: one drawn through a framebuffer object into a texture,
  // a texture into another renderbuffer, read back through glReadPixels
  GLuint rb[2] = {0, 0}, fbo = 0;
  gl.glGenRenderbuffers(2, rb);
  for (GLuint r : rb) {
    gl.glBindRenderbuffer(GL_RENDERBUFFER, r);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
  }
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  gl.glViewport(0, 0, 8, 8);
  gl.glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glCopyImageSubData(rb[0], GL_RENDERBUFFER, 0, 2, 2, 0, t2, GL_TEXTURE_2D, 0, 10, 10, 0, 4, 4, 1);
  gl.glCopyImageSubData(t2, GL_TEXTURE_2D, 0, 0, 0, 0, rb[1], GL_RENDERBUFFER, 0, 1, 1, 0, 7, 7, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  gl.glBindTexture(GL_TEXTURE_2D, t2);
  readback(gl, GL_TEXTURE_2D, 0, answers);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[1]);
  std::vector<GLubyte> px(8 * 8 * 4);
  gl.glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (GLubyte b : px) answers->push_back(b);
  // a texture the bound framebuffer object draws to: what was drawn is copied
  const GLuint canvas = make_texture(gl, GL_TEXTURE_2D, GL_RGBA8, 8, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, zero.data());
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, canvas, 0);
  gl.glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glCopyImageSubData(canvas, GL_TEXTURE_2D, 0, 0, 0, 0, a1, GL_TEXTURE_1D_ARRAY, 0, 0, 0, 0, 8, 1, 1);
  // and a copy into it is what the framebuffer then holds
  gl.glCopyImageSubData(t1, GL_TEXTURE_1D, 0, 0, 0, 0, canvas, GL_TEXTURE_2D, 0, 0, 7, 0, 8, 1, 1);
  gl.glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (GLubyte b : px) answers->push_back(b);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  gl.glBindTexture(GL_TEXTURE_1D_ARRAY, a1);
  readback(gl, GL_TEXTURE_1D_ARRAY, 0, answers);
  gl.glBindTexture(GL_TEXTURE_2D, canvas);
  readback(gl, GL_TEXTURE_2D, 0, answers);
}

TEST(CopyImage, TargetsLevelsRegionsAndRenderbuffersMatchMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, targets_scene);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 8, 8, targets_scene);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

// --- compressed blocks -----------------------------------------------------

void compressed_scene(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  auto compressed = [&](GLenum f, int w, int h, const GLubyte* data, int size) {
    GLuint t = 0;
    gl.glGenTextures(1, &t);
    gl.glBindTexture(GL_TEXTURE_2D, t);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glCompressedTexImage2D(GL_TEXTURE_2D, 0, f, w, h, 0, size, data);
    return t;
  };
  auto get_blocks = [&](GLuint t, int size) {
    gl.glBindTexture(GL_TEXTURE_2D, t);
    std::vector<GLubyte> b(size_t(size), 0);
    gl.glGetCompressedTexImage(GL_TEXTURE_2D, 0, b.data());
    for (GLubyte v : b) answers->push_back(v);
  };
  std::vector<GLubyte> zero(64, 0);
  // DXT1 8x8 (4 blocks) into DXT1 and sRGB DXT1 (one class), one block moved
  const GLuint a = compressed(GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 8, kBytes, 32);
  const GLuint b = compressed(GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 8, 8, zero.data(), 32);
  gl.glCopyImageSubData(a, GL_TEXTURE_2D, 0, 4, 0, 0, b, GL_TEXTURE_2D, 0, 0, 4, 0, 4, 4, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  get_blocks(b, 32);
  readback(gl, GL_TEXTURE_2D, 0, answers);
  // RGTC2 blocks (128 bits) to RGBA32UI texels and back into DXT5
  const GLuint c = compressed(GL_COMPRESSED_RG_RGTC2, 8, 4, kBytes, 32);
  GLuint u = 0;
  gl.glGenTextures(1, &u);
  gl.glBindTexture(GL_TEXTURE_2D, u);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, 2, 1, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, zero.data());
  gl.glCopyImageSubData(c, GL_TEXTURE_2D, 0, 0, 0, 0, u, GL_TEXTURE_2D, 0, 0, 0, 0, 8, 4, 1);
  GLuint texels[8];
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, texels);
  for (GLuint v : texels) answers->push_back(GLint(v));
  const GLuint d = compressed(GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, zero.data(), 64);
  gl.glCopyImageSubData(u, GL_TEXTURE_2D, 0, 1, 0, 0, d, GL_TEXTURE_2D, 0, 4, 4, 0, 1, 1, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  get_blocks(d, 64);
  readback(gl, GL_TEXTURE_2D, 0, answers);
  // a level of partial blocks (6 x 6 DXT1: 2 x 2 blocks) copied whole to 2 x 2 texels
  const GLuint e = compressed(GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 6, 6, kBytes + 8, 32);
  GLuint v = 0;
  gl.glGenTextures(1, &v);
  gl.glBindTexture(GL_TEXTURE_2D, v);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16UI, 2, 2, 0, GL_RGBA_INTEGER, GL_UNSIGNED_SHORT, zero.data());
  gl.glCopyImageSubData(e, GL_TEXTURE_2D, 0, 0, 0, 0, v, GL_TEXTURE_2D, 0, 0, 0, 0, 6, 6, 1);
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  GLuint words[16];
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, words);
  for (GLuint w : words) answers->push_back(GLint(w));
}

TEST(CopyImage, CompressedBlocksMatchMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, compressed_scene);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 8, 8, compressed_scene);
  ASSERT_EQ(ours.answers.size(), theirs.answers.size());
  // decoded texels: soft's decoder may be a code off Mesa's for some
  // interpolated values (compressed_formats_test.cpp); blocks exactly
  int off_by_more = 0;
  for (size_t i = 0; i < ours.answers.size(); ++i)
    if (std::abs(ours.answers[i] - theirs.answers[i]) > 1) ++off_by_more;
  EXPECT_EQ(off_by_more, 0) << differences(ours.answers, theirs.answers);
}

}  // namespace
