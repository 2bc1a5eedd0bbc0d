// ARB_texture_rectangle through the OSMesa API: a rectangle texture drawn
// with texel coordinates (NEAREST, LINEAR, clamped beyond its edges, and
// taking precedence over GL_TEXTURE_2D on the same unit), compared with
// Mesa's pixels; its initial state, images read back (glGetTexImage after
// glTexImage2D and glCopyTexImage2D), the proxy, and the errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

constexpr int kW = 64, kH = 32;
constexpr int kTexW = 5, kTexH = 3;

std::vector<GLubyte> rect_texels() {
  std::vector<GLubyte> t(size_t(kTexW) * kTexH * 4);
  for (int j = 0; j < kTexH; ++j)
    for (int i = 0; i < kTexW; ++i) {
      GLubyte* p = &t[(size_t(j) * kTexW + i) * 4];
      p[0] = GLubyte(i * 60);
      p[1] = GLubyte(j * 120);
      p[2] = GLubyte((i + j) % 2 ? 255 : 0);
      p[3] = 255;
    }
  return t;
}

void quad(const GLApi& gl, float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  gl.glBegin(GL_QUADS);
  gl.glTexCoord2f(s0, t0);
  gl.glVertex2f(x0, y0);
  gl.glTexCoord2f(s1, t0);
  gl.glVertex2f(x1, y0);
  gl.glTexCoord2f(s1, t1);
  gl.glVertex2f(x1, y1);
  gl.glTexCoord2f(s0, t1);
  gl.glVertex2f(x0, y1);
  gl.glEnd();
}

// Left: NEAREST, 4 pixels per texel; middle: LINEAR over coordinates past
// both edges (CLAMP_TO_EDGE); right: a 2D texture enabled too (the
// rectangle wins).
void rect_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  GLuint names[2];
  gl.glGenTextures(2, names);
  gl.glBindTexture(GL_TEXTURE_RECTANGLE_ARB, names[0]);
  const std::vector<GLubyte> texels = rect_texels();
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, kTexW, kTexH, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_RECTANGLE_ARB);
  gl.glColor4f(1, 1, 1, 1);
  quad(gl, 0, 0, 20, 12, 0, 0, kTexW, kTexH);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  quad(gl, 22, 0, 42, 24, -1, -1, kTexW + 1, kTexH + 1);
  gl.glBindTexture(GL_TEXTURE_2D, names[1]);
  const GLubyte red[4] = {255, 0, 0, 255};
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  quad(gl, 44, 0, 64, 12, 0, 0, kTexW, kTexH);
  gl.glDeleteTextures(2, names);
}

std::vector<int> texel(int i, int j) { return {i * 60, j * 120, (i + j) % 2 ? 255 : 0}; }

TEST(TextureRectangle, TexelCoordinatesClampAndPrecedenceMatchMesa) {
  Image ours = render(soft_backend(), kW, kH, rect_scene);
  for (int j = 0; j < kTexH; ++j)
    for (int i = 0; i < kTexW; ++i) {
      EXPECT_EQ(rgb(pixel(ours, 4 * i + 1, 4 * j + 2)), texel(i, j)) << i << "," << j;
      EXPECT_EQ(rgb(pixel(ours, 44 + 4 * i + 2, 4 * j + 1)), texel(i, j)) << "over 2D " << i << "," << j;
    }
  // clamped to the edge: the corner texels past the edges
  EXPECT_EQ(rgb(pixel(ours, 22, 0)), texel(0, 0));
  EXPECT_EQ(rgb(pixel(ours, 41, 23)), texel(kTexW - 1, kTexH - 1));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, rect_scene);
  const CompareResult r = compare_color(ours, theirs);
  EXPECT_EQ(r.raw_mismatches, 0) << "after the neighbour rule " << r.mismatches;
}

struct Answers {
  std::vector<GLint> ints;
  std::vector<GLubyte> image, copied;
  GLenum error = GL_NO_ERROR;
};

Answers rect_state(Backend& b) {
  std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  Answers a;
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return a;
  const GLApi& gl = b.gl;
  auto param = [&](GLenum pname) {
    GLint v = -1;
    gl.glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, pname, &v);
    a.ints.push_back(v);
  };
  auto geti = [&](GLenum q) {
    GLint v = -1;
    gl.glGetIntegerv(q, &v);
    a.ints.push_back(v);
  };
  for (GLenum p :
       {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER})
    param(p);
  geti(GL_TEXTURE_BINDING_RECTANGLE_ARB);
  a.ints.push_back(gl.glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
  GLuint name = 0;
  gl.glGenTextures(1, &name);
  gl.glBindTexture(GL_TEXTURE_RECTANGLE_ARB, name);
  geti(GL_TEXTURE_BINDING_RECTANGLE_ARB);
  a.ints.back() = a.ints.back() == GLint(name) ? 1 : a.ints.back();
  for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_MIN_FILTER}) param(p);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, GL_CLAMP);
  param(GL_TEXTURE_WRAP_S);
  param(GL_TEXTURE_WRAP_T);
  const std::vector<GLubyte> texels = rect_texels();
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, kTexW, kTexH, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  GLint v = -1;
  gl.glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
  a.ints.push_back(v);
  gl.glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_HEIGHT, &v);
  a.ints.push_back(v);
  a.image.resize(texels.size());
  gl.glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, a.image.data());
  // glCopyTexImage2D of a cleared colour
  gl.glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glCopyTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 0, 0, 3, 2, 0);
  a.copied.resize(3 * 2 * 4);
  gl.glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, a.copied.data());
  // the proxy: a size within the limit
  gl.glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 300, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
  a.ints.push_back(v);
  // precedence query state: both enabled on one unit
  gl.glEnable(GL_TEXTURE_RECTANGLE_ARB);
  a.ints.push_back(gl.glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
  gl.glPushAttrib(GL_ENABLE_BIT);
  gl.glDisable(GL_TEXTURE_RECTANGLE_ARB);
  gl.glPopAttrib();
  a.ints.push_back(gl.glIsEnabled(GL_TEXTURE_RECTANGLE_ARB));
  gl.glPushAttrib(GL_TEXTURE_BIT);
  gl.glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glBindTexture(GL_TEXTURE_RECTANGLE_ARB, 0);
  gl.glPopAttrib();
  geti(GL_TEXTURE_BINDING_RECTANGLE_ARB);
  a.ints.back() = a.ints.back() == GLint(name) ? 1 : a.ints.back();
  param(GL_TEXTURE_WRAP_S);
  a.error = gl.glGetError();
  gl.glDeleteTextures(1, &name);
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return a;
}

TEST(TextureRectangle, StateImagesAndProxyMatchMesa) {
  Answers ours = rect_state(soft_backend());
  const std::vector<GLint> expect = {GL_CLAMP_TO_EDGE,
                                     GL_CLAMP_TO_EDGE,
                                     GL_CLAMP_TO_EDGE,
                                     GL_LINEAR,
                                     GL_LINEAR,
                                     0,
                                     GL_FALSE,
                                     1,
                                     GL_CLAMP_TO_EDGE,
                                     GL_LINEAR,
                                     GL_CLAMP_TO_BORDER,
                                     GL_CLAMP,
                                     kTexW,
                                     kTexH,
                                     300,
                                     GL_TRUE,
                                     GL_TRUE,
                                     1,
                                     GL_CLAMP_TO_BORDER};
  EXPECT_EQ(ours.ints, expect);
  EXPECT_EQ(ours.image, rect_texels());
  EXPECT_EQ(ours.copied[0], 51);
  EXPECT_EQ(ours.copied[2], 153);
  EXPECT_EQ(ours.error, GLenum(GL_NO_ERROR));
  GLint max = 0;
  {
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    Backend& b = soft_backend();
    OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    b.gl.glGetIntegerv(GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB, &max);
    b.make_current(nullptr, nullptr, 0, 0, 0);
    b.destroy(ctx);
  }
  EXPECT_EQ(max, 16384);  // as Mesa's
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Answers theirs = rect_state(*mesa);
  EXPECT_EQ(ours.ints, theirs.ints);
  EXPECT_EQ(ours.image, theirs.image);
  EXPECT_EQ(ours.copied, theirs.copied);
  EXPECT_EQ(ours.error, theirs.error);
}

// Rectangle textures have level 0 only and no border (GL_INVALID_VALUE),
// clamping wraps and non-mipmap minification only (GL_INVALID_ENUM), base
// level 0 (GL_INVALID_OPERATION), max level 0 (GL_INVALID_VALUE), no
// compressed formats (GL_INVALID_ENUM); a rectangle object binds to no
// other target (GL_INVALID_OPERATION). As Mesa.
TEST(TextureRectangle, Errors) {
  std::string why;
  for (Backend* b : {&soft_backend(), mesa_backend(&why)}) {
    if (!b) continue;
    std::vector<uint8_t> buf(size_t(kW) * kH * 4, 0);
    OSMesaContext ctx = b->create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx && b->make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
    const GLApi& gl = b->gl;
    const GLenum R = GL_TEXTURE_RECTANGLE_ARB;
    gl.glBindTexture(R, 7);
    auto expect = [&](GLenum e, const char* what) { EXPECT_EQ(gl.glGetError(), e) << b->name << ": " << what; };
    gl.glTexParameteri(R, GL_TEXTURE_WRAP_S, GL_REPEAT);
    expect(GL_INVALID_ENUM, "REPEAT");
    gl.glTexParameteri(R, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    expect(GL_INVALID_ENUM, "MIRRORED_REPEAT");
    gl.glTexParameteri(R, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    expect(GL_INVALID_ENUM, "mipmap filter");
    gl.glTexParameteri(R, GL_TEXTURE_BASE_LEVEL, 1);
    expect(GL_INVALID_OPERATION, "base level");
    gl.glTexParameteri(R, GL_TEXTURE_MAX_LEVEL, 3);
    expect(GL_INVALID_VALUE, "max level");
    GLint v = 0;
    gl.glGetTexParameteriv(R, GL_TEXTURE_WRAP_S, &v);
    EXPECT_EQ(v, GL_CLAMP_TO_EDGE) << b->name;
    const GLubyte px[4 * 4 * 4] = {};
    gl.glTexImage2D(R, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect(GL_INVALID_VALUE, "level 1");
    gl.glTexImage2D(R, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect(GL_INVALID_VALUE, "border");
    gl.glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    expect(GL_INVALID_VALUE, "proxy level 1");
    gl.glTexImage2D(R, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect(GL_INVALID_ENUM, "compressed");
    gl.glTexImage2D(R, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect(GL_NO_ERROR, "level 0");
    gl.glTexSubImage2D(R, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect(GL_INVALID_VALUE, "sub image level 1");
    gl.glCopyTexImage2D(R, 1, GL_RGBA, 0, 0, 4, 4, 0);
    expect(GL_INVALID_VALUE, "copy level 1");
    GLubyte out[4 * 4 * 4];
    gl.glGetTexImage(R, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    expect(GL_INVALID_VALUE, "get level 1");
    gl.glBindTexture(GL_TEXTURE_2D, 7);
    expect(GL_INVALID_OPERATION, "bind to 2D");
    b->make_current(nullptr, nullptr, 0, 0, 0);
    b->destroy(ctx);
  }
}

}  // namespace
