// The sized internal formats that store fewer or other bits than RGBA8
// (the narrow GL 1.1 formats, RGB565, the signed normalized and sRGB
// luminance formats ...) through the OSMesa API, against Mesa: what each
// level stores after an upload and after mipmap generation (GL_GENERATE_MIPMAP
// and glGenerateMipmap), read back with glGetTexImage as GL_RGBA/GL_FLOAT,
// and the component sizes each reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

constexpr int kSize = 32, kLevels = 6;  // 32x32 down to 1x1

// An image of every byte value spread over the components (a deterministic
// LCG), with runs of equal texels and full-range edges, so that averages of
// four texels fall on and between the codes of every width.
std::vector<GLubyte> test_image() {
  std::vector<GLubyte> px(size_t(kSize) * kSize * 4);
  uint32_t x = 12345;
  for (size_t i = 0; i < px.size(); ++i) {
    x = x * 1103515245u + 12345u;
    px[i] = GLubyte(x >> 16);
  }
  for (int i = 0; i < kSize * 4; ++i) px[size_t(i)] = (i / 4) % 2 ? 255 : 0;  // bottom row: 0/255 alternating
  return px;
}

struct LevelsRun {
  std::vector<std::vector<float>> levels;  // RGBA floats of each level
  std::vector<GLint> answers;              // errors, component sizes
};

// Uploads the test image to a 2D texture of `internal_format` (GL_RGBA /
// GL_UNSIGNED_BYTE), generates its mipmaps (by GL_GENERATE_MIPMAP or
// glGenerateMipmap) and reads every level back.
LevelsRun run_levels(Backend& b, GLenum internal_format, bool generate_mipmap_param) {
  LevelsRun r;
  render(b, 4, 4, [&](const GLApi& gl, int, int) {
    const std::vector<GLubyte> px = test_image();
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (generate_mipmap_param) gl.glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    if (!generate_mipmap_param) gl.glGenerateMipmap(GL_TEXTURE_2D);
    r.answers.push_back(GLint(gl.glGetError()));
    for (GLenum pname : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                         GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE}) {
      GLint v = -1;
      gl.glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, &v);
      r.answers.push_back(v);
    }
    for (int l = 0; l < kLevels; ++l) {
      const int s = kSize >> l;
      std::vector<float> out(size_t(s) * s * 4, -99.0f);
      gl.glGetTexImage(GL_TEXTURE_2D, l, GL_RGBA, GL_FLOAT, out.data());
      r.levels.push_back(std::move(out));
    }
    r.answers.push_back(GLint(gl.glGetError()));
    gl.glDeleteTextures(1, &tex);
  });
  return r;
}

// "level L: N texels differ, first (i, j) ours (...) Mesa's (...)" for each differing level.
std::string level_differences(const LevelsRun& a, const LevelsRun& b) {
  std::string out;
  for (size_t l = 0; l < a.levels.size() && l < b.levels.size(); ++l) {
    const std::vector<float>& x = a.levels[l];
    const std::vector<float>& y = b.levels[l];
    int n = 0;
    std::string first;
    for (size_t i = 0; i + 3 < x.size() && i + 3 < y.size(); i += 4) {
      bool same = true;
      // the same code (Mesa's float of a code may be an ulp off soft's)
      for (int c = 0; c < 4; ++c) same = same && std::fabs(x[i + c] - y[i + c]) <= 1e-6f;
      if (same) continue;
      if (n++ == 0) {
        const int s = kSize >> l;
        first = " first (" + std::to_string(i / 4 % size_t(s)) + ", " + std::to_string(i / 4 / size_t(s)) + ") ours";
        for (int c = 0; c < 4; ++c) first += " " + std::to_string(x[i + c]);
        first += " Mesa's";
        for (int c = 0; c < 4; ++c) first += " " + std::to_string(y[i + c]);
      }
    }
    if (n) out += "\n  level " + std::to_string(l) + ": " + std::to_string(n) + " texels differ" + first;
  }
  return out;
}

struct NamedFormat {
  GLenum f;
  const char* name;
};

void expect_levels_as_mesa(const std::vector<NamedFormat>& formats) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (bool param : {true, false})
    for (const NamedFormat& nf : formats) {
      const LevelsRun ours = run_levels(soft_backend(), nf.f, param);
      const LevelsRun theirs = run_levels(*mesa, nf.f, param);
      const char* how = param ? "GL_GENERATE_MIPMAP" : "glGenerateMipmap";
      EXPECT_EQ(ours.answers, theirs.answers) << nf.name << " " << how;
      EXPECT_EQ(level_differences(ours, theirs), "") << nf.name << " " << how;
    }
}

#define F(x) \
  NamedFormat { x, #x }

TEST(SizedFormatMipmaps, NarrowFormatsAsMesa) {
  expect_levels_as_mesa(
      {F(GL_LUMINANCE4_ALPHA4), F(GL_RGB4), F(GL_RGB5), F(GL_RGBA2), F(GL_RGBA4), F(GL_RGB5_A1), F(GL_RGB565)});
}

TEST(SizedFormatMipmaps, SignedNormalizedFormatsAsMesa) {
  expect_levels_as_mesa({F(GL_RED_SNORM), F(GL_R8_SNORM), F(GL_RG_SNORM), F(GL_RG8_SNORM), F(GL_RGB_SNORM),
                         F(GL_RGB8_SNORM), F(GL_RGBA_SNORM), F(GL_RGBA8_SNORM), F(GL_ALPHA_SNORM), F(GL_ALPHA8_SNORM),
                         F(GL_LUMINANCE_SNORM), F(GL_LUMINANCE8_SNORM), F(GL_LUMINANCE_ALPHA_SNORM),
                         F(GL_LUMINANCE8_ALPHA8_SNORM), F(GL_INTENSITY_SNORM), F(GL_INTENSITY8_SNORM), F(GL_R16_SNORM),
                         F(GL_RGBA16_SNORM)});
}

TEST(SizedFormatMipmaps, WideAndEightBitFormatsAsMesa) {
  expect_levels_as_mesa({F(GL_RGBA8), F(GL_RGB8), F(GL_LUMINANCE8), F(GL_ALPHA8), F(GL_INTENSITY8),
                         F(GL_LUMINANCE8_ALPHA8), F(GL_R8), F(GL_RG8), F(GL_ALPHA4), F(GL_LUMINANCE4), F(GL_INTENSITY4),
                         F(GL_LUMINANCE6_ALPHA2), F(GL_RGBA16), F(GL_LUMINANCE16), F(GL_RGBA12), F(GL_R16),
                         F(GL_LUMINANCE12_ALPHA4), F(GL_RGB)});
}

TEST(SizedFormatMipmaps, SrgbFormatsAsMesa) {
  expect_levels_as_mesa({F(GL_SLUMINANCE_ALPHA), F(GL_SLUMINANCE8_ALPHA8), F(GL_SLUMINANCE), F(GL_SLUMINANCE8)});
}

}  // namespace
