// ARB_sampler_objects through the OSMesa API, against Mesa: a mipmapped
// texture whose levels have distinct colours, drawn with samplers whose
// filters, LOD range, LOD bias and wraps select what the texture's own
// parameters would not; the same texture on two units with and without a
// sampler; a sampler that makes a mipmap-incomplete texture complete; a
// GLSL sampler; deleting a bound sampler; projective coordinates. Then the
// queries (parameters, GL_SAMPLER_BINDING per unit, glPushAttrib) and the
// errors, all compared with Mesa's answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

constexpr int kW = 96, kH = 48;
constexpr int kTex = 16, kLevels = 5;
const GLubyte kLevelColor[kLevels][4] = {
    {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {255, 0, 255, 255}};

void setup_2d(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
}

// A quad with coordinates s0..s1 on both axes, on unit GL_TEXTURE0 + unit;
// q multiplies all four (projective coordinates, the same lookups).
void quad(const GLApi& gl, float x0, float y0, float x1, float y1, float s0 = 0, float s1 = 1, int unit = 0,
          float q = 1) {
  const float tc[4][2] = {{s0, s0}, {s1, s0}, {s1, s1}, {s0, s1}};
  const float v[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  gl.glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    const GLfloat t[4] = {tc[i][0] * q, tc[i][1] * q, 0, q};
    if (unit == 0) gl.glTexCoord4fv(t);
    else gl.glMultiTexCoord4fv(GLenum(GL_TEXTURE0 + unit), t);
    gl.glVertex2f(v[i][0], v[i][1]);
  }
  gl.glEnd();
}

// A 16x16 texture with 5 levels, each its colour; level 0 has a white
// texel column at s = 0 (what the wraps show).
GLuint level_texture(const GLApi& gl) {
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int l = 0; l < kLevels; ++l) {
    const int s = kTex >> l;
    std::vector<GLubyte> texels(size_t(s) * s * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = kLevelColor[l][i % 4];
    if (l == 0)
      for (int j = 0; j < s; ++j)
        for (int c = 0; c < 3; ++c) texels[size_t(j) * s * 4 + size_t(c)] = 255;
    gl.glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  return tex;
}

// Row 0 (y 0..16): the texture's own NEAREST_MIPMAP_NEAREST at 16 px
// (level 0), then samplers: min LOD 2 (level 2), LOD bias 1 (level 1),
// max LOD 1 on a 2-px-per-4-texel quad (level 1, not 3), GL_NEAREST (level 0
// at 4 px), and a mag filter LINEAR sampler over the magnified quad.
// Row 1 (y 20..36): wraps: texture REPEAT, sampler CLAMP_TO_EDGE and
// CLAMP_TO_BORDER (green border) over s in -0.5..1.5, projective; the same
// texture on units 0 and 1, a sampler on unit 1 only; a GLSL sampler.
// Row 2 (y 40..48): a deleted bound sampler (texture state again) and a
// mipmap-incomplete texture made complete by a LINEAR sampler.
void sampler_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  setup_2d(gl, w, h);
  GLuint tex = level_texture(gl);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  gl.glEnable(GL_TEXTURE_2D);
  GLuint smp[8];
  gl.glGenSamplers(8, smp);
  for (GLuint s : smp) {
    gl.glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    gl.glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  quad(gl, 0, 0, 16, 16);
  gl.glSamplerParameterf(smp[0], GL_TEXTURE_MIN_LOD, 2.0f);
  gl.glBindSampler(0, smp[0]);
  quad(gl, 18, 0, 34, 16);
  gl.glSamplerParameterf(smp[1], GL_TEXTURE_LOD_BIAS, 1.0f);
  gl.glBindSampler(0, smp[1]);
  quad(gl, 36, 0, 52, 16);
  gl.glSamplerParameterf(smp[2], GL_TEXTURE_MAX_LOD, 1.0f);
  gl.glBindSampler(0, smp[2]);
  quad(gl, 54, 0, 56, 2);  // lambda 3, clamped to 1
  gl.glSamplerParameteri(smp[3], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glBindSampler(0, smp[3]);
  quad(gl, 58, 0, 62, 4);  // minified, level 0 only
  gl.glSamplerParameteri(smp[4], GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.glBindSampler(0, smp[4]);
  quad(gl, 64, 0, 96, 16, 0, 0.25f);  // magnified 8x: linear across the white column
  // wraps
  gl.glBindSampler(0, 0);
  quad(gl, 0, 20, 16, 36, -0.5f, 1.5f, 0, 2.0f);
  gl.glSamplerParameteri(smp[5], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.glSamplerParameteri(smp[5], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.glSamplerParameteri(smp[5], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glBindSampler(0, smp[5]);
  quad(gl, 18, 20, 34, 36, -0.5f, 1.5f, 0, 0.5f);
  const GLfloat green[4] = {0, 1, 0, 1};
  gl.glSamplerParameteri(smp[6], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  gl.glSamplerParameteri(smp[6], GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  gl.glSamplerParameterfv(smp[6], GL_TEXTURE_BORDER_COLOR, green);
  gl.glSamplerParameteri(smp[6], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glBindSampler(0, smp[6]);
  quad(gl, 36, 20, 52, 36, -0.5f, 1.5f);
  // two units, one texture: unit 0 without a sampler (level 0 at 16 px),
  // unit 1 with the min LOD 2 sampler added on top (GL_ADD)
  gl.glBindSampler(0, 0);
  gl.glActiveTexture(GL_TEXTURE1);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gl.glBindSampler(1, smp[0]);
  gl.glBegin(GL_QUADS);
  const float tcs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float vs[4][2] = {{54, 20}, {70, 20}, {70, 36}, {54, 36}};
  for (int i = 0; i < 4; ++i) {
    gl.glMultiTexCoord2f(GL_TEXTURE0, tcs[i][0], tcs[i][1]);
    gl.glMultiTexCoord2f(GL_TEXTURE1, tcs[i][0], tcs[i][1]);
    gl.glVertex2f(vs[i][0], vs[i][1]);
  }
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_2D);
  gl.glActiveTexture(GL_TEXTURE0);
  // GLSL: the sampler on unit 0 (min LOD 2: level 2)
  const char* fs_src =
      "uniform sampler2D tex;\n"
      "void main() { gl_FragColor = texture2D(tex, gl_TexCoord[0].xy); }\n";
  GLuint prog = link_fragment_program(gl, fs_src);
  GLint linked = 0;
  gl.glGetProgramiv(prog, GL_LINK_STATUS, &linked);
  answers->push_back(linked);
  gl.glUseProgram(prog);
  gl.glUniform1i(gl.glGetUniformLocation(prog, "tex"), 0);
  gl.glBindSampler(0, smp[0]);
  quad(gl, 72, 20, 88, 36);
  gl.glUseProgram(0);
  gl.glDeleteProgram(prog);
  // a deleted bound sampler: the texture's own state again (level 0)
  gl.glDeleteSamplers(1, &smp[0]);
  GLint binding = -1;
  gl.glGetIntegerv(GL_SAMPLER_BINDING, &binding);
  answers->push_back(binding);
  quad(gl, 0, 40, 8, 48, 0, 0.5f);
  // mipmap-incomplete (level 0 only, NEAREST_MIPMAP_LINEAR): no texturing,
  // but complete with a LINEAR sampler
  GLuint lone = 0;
  gl.glGenTextures(1, &lone);
  gl.glBindTexture(GL_TEXTURE_2D, lone);
  const GLubyte cyan[16] = {0, 255, 255, 255, 0, 255, 255, 255, 0, 255, 255, 255, 0, 255, 255, 255};
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, cyan);
  gl.glColor3f(0.5f, 0.25f, 0.75f);
  quad(gl, 10, 40, 18, 48);
  gl.glSamplerParameteri(smp[7], GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.glBindSampler(0, smp[7]);
  quad(gl, 20, 40, 28, 48);
  gl.glBindSampler(0, 0);
  gl.glDeleteSamplers(7, &smp[1]);
  GLuint texs[2] = {tex, lone};
  gl.glDeleteTextures(2, texs);
  answers->push_back(GLint(gl.glGetError()));
}

std::vector<int> level_rgb(int l) { return {kLevelColor[l][0], kLevelColor[l][1], kLevelColor[l][2]}; }

// The answers that differ, by index.
TEST(SamplerObjects, BoundSamplersReplaceTheTextureSamplingStateAsMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, sampler_scene);
  EXPECT_EQ(rgb(pixel(ours.img, 8, 8)), level_rgb(0));
  EXPECT_EQ(rgb(pixel(ours.img, 26, 8)), level_rgb(2));                       // min LOD 2
  EXPECT_EQ(rgb(pixel(ours.img, 44, 8)), level_rgb(1));                       // LOD bias 1
  EXPECT_EQ(rgb(pixel(ours.img, 55, 1)), level_rgb(1));                       // max LOD 1
  EXPECT_EQ(rgb(pixel(ours.img, 61, 2)), level_rgb(0));                       // GL_NEAREST
  EXPECT_EQ(rgb(pixel(ours.img, 26, 34)), level_rgb(0));                      // clamped to the edge (top right)
  EXPECT_EQ(rgb(pixel(ours.img, 37, 21)), std::vector<int>({0, 255, 0}));     // the border colour
  EXPECT_EQ(rgb(pixel(ours.img, 64, 28)), std::vector<int>({255, 0, 255}));   // red + blue
  EXPECT_EQ(rgb(pixel(ours.img, 80, 28)), level_rgb(2));                      // GLSL
  EXPECT_EQ(rgb(pixel(ours.img, 14, 44)), std::vector<int>({128, 64, 191}));  // incomplete: untextured
  EXPECT_EQ(rgb(pixel(ours.img, 24, 44)), std::vector<int>({0, 255, 255}));   // complete with the sampler
  const std::vector<GLint> expect = {GL_TRUE, 0, GL_NO_ERROR};
  EXPECT_EQ(ours.answers, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, sampler_scene);
  const CompareResult r = compare_color(ours.img, theirs.img);
  EXPECT_EQ(r.raw_mismatches, 0) << "after the neighbour rule " << r.mismatches;
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

// Triangles wait in the queue for worker threads: a sampler's parameters
// changed, the sampler rebound or deleted after a draw must not reach that
// draw (each lookup reads the parameters bound when it was drawn).
TEST(SamplerObjects, SamplerChangesAfterADrawDoNotReachIt) {
  constexpr int kS = 256;
  std::vector<GLint> unused;
  Image img = render(soft_backend(), kS, kS, [&](const GLApi& gl, int w, int h) {
    setup_2d(gl, w, h);
    GLuint tex = 0;
    gl.glGenTextures(1, &tex);
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    const GLubyte red[4] = {255, 0, 0, 255};
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.glEnable(GL_TEXTURE_2D);
    GLuint smp[2];
    gl.glGenSamplers(2, smp);
    const GLfloat green[4] = {0, 1, 0, 1}, blue[4] = {0, 0, 1, 1};
    for (int i = 0; i < 2; ++i) {
      gl.glSamplerParameteri(smp[i], GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
      gl.glSamplerParameteri(smp[i], GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.glSamplerParameteri(smp[i], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.glSamplerParameterfv(smp[i], GL_TEXTURE_BORDER_COLOR, i == 0 ? green : blue);
    }
    // s = 2: the border colour of each quad's sampler
    auto strip = [&](float y0, float y1) {
      gl.glBegin(GL_QUADS);
      gl.glTexCoord2f(2, 0.5f);
      gl.glVertex2f(0, y0);
      gl.glVertex2f(float(w), y0);
      gl.glVertex2f(float(w), y1);
      gl.glVertex2f(0, y1);
      gl.glEnd();
    };
    gl.glBindSampler(0, smp[0]);
    strip(0, 64);  // green
    gl.glSamplerParameterfv(smp[0], GL_TEXTURE_BORDER_COLOR, blue);
    strip(64, 128);  // blue
    gl.glBindSampler(0, smp[1]);
    gl.glSamplerParameteri(smp[0], GL_TEXTURE_WRAP_S, GL_REPEAT);
    strip(128, 192);  // blue (smp[1])
    gl.glDeleteSamplers(1, &smp[1]);
    strip(192, 256);  // red: the texture's own REPEAT
    gl.glDeleteSamplers(1, &smp[0]);
    gl.glDeleteTextures(1, &tex);
    unused.push_back(GLint(gl.glGetError()));
  });
  for (int x : {0, 100, 255}) {
    EXPECT_EQ(rgb(pixel(img, x, 30)), std::vector<int>({0, 255, 0})) << x;
    EXPECT_EQ(rgb(pixel(img, x, 100)), std::vector<int>({0, 0, 255})) << x;
    EXPECT_EQ(rgb(pixel(img, x, 160)), std::vector<int>({0, 0, 255})) << x;
    EXPECT_EQ(rgb(pixel(img, x, 230)), std::vector<int>({255, 0, 0})) << x;
  }
  EXPECT_EQ(unused, std::vector<GLint>({GL_NO_ERROR}));
}

// Parameters (initial, set, read back in every form), names, bindings per
// unit, and glPushAttrib/glPopAttrib(GL_TEXTURE_BIT) over a binding.
void sampler_queries(const GLApi& gl, int, int, std::vector<GLint>* a) {
  GLuint s[2];
  gl.glGenSamplers(2, s);
  a->push_back(gl.glIsSampler(s[0]));
  a->push_back(gl.glIsSampler(0));
  a->push_back(gl.glIsSampler(s[1] + 100));
  auto geti = [&](GLuint smp, GLenum pname) {
    GLint v[4] = {-1, -1, -1, -1};
    gl.glGetSamplerParameteriv(smp, pname, v);
    a->push_back(v[0]);
  };
  auto getf = [&](GLuint smp, GLenum pname, int n = 1) {
    GLfloat v[4] = {-1, -1, -1, -1};
    gl.glGetSamplerParameterfv(smp, pname, v);
    for (int i = 0; i < n; ++i) a->push_back(GLint(v[i] * 1000));
  };
  const GLenum pnames[] = {GL_TEXTURE_MIN_FILTER,
                           GL_TEXTURE_MAG_FILTER,
                           GL_TEXTURE_WRAP_S,
                           GL_TEXTURE_WRAP_T,
                           GL_TEXTURE_WRAP_R,
                           GL_TEXTURE_MIN_LOD,
                           GL_TEXTURE_MAX_LOD,
                           GL_TEXTURE_LOD_BIAS,
                           GL_TEXTURE_COMPARE_MODE,
                           GL_TEXTURE_COMPARE_FUNC,
                           GL_TEXTURE_MAX_ANISOTROPY_EXT};
  for (GLenum p : pnames) geti(s[0], p);
  getf(s[0], GL_TEXTURE_BORDER_COLOR, 4);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_WRAP_T, GL_CLAMP);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
  gl.glSamplerParameterf(s[0], GL_TEXTURE_MIN_LOD, -2.0f);
  gl.glSamplerParameterf(s[0], GL_TEXTURE_MAX_LOD, 6.0f);
  gl.glSamplerParameterf(s[0], GL_TEXTURE_LOD_BIAS, 1.5f);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  gl.glSamplerParameteri(s[0], GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
  gl.glSamplerParameterf(s[0], GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.0f);
  const GLfloat border[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  gl.glSamplerParameterfv(s[0], GL_TEXTURE_BORDER_COLOR, border);
  for (GLenum p : pnames) geti(s[0], p);
  getf(s[0], GL_TEXTURE_LOD_BIAS);
  getf(s[0], GL_TEXTURE_BORDER_COLOR, 4);
  const GLint ivals[1] = {GL_LINEAR};
  gl.glSamplerParameteriv(s[1], GL_TEXTURE_MAG_FILTER, ivals);
  const GLfloat fvals[1] = {GL_CLAMP_TO_EDGE};
  gl.glSamplerParameterfv(s[1], GL_TEXTURE_WRAP_S, fvals);
  gl.glSamplerParameterf(s[1], GL_TEXTURE_MIN_FILTER, GLfloat(GL_NEAREST));
  const GLint iiv[1] = {GL_REPEAT};
  gl.glSamplerParameterIiv(s[1], GL_TEXTURE_WRAP_T, iiv);
  const GLuint iuiv[1] = {GL_MIRRORED_REPEAT};
  gl.glSamplerParameterIuiv(s[1], GL_TEXTURE_WRAP_R, iuiv);
  for (GLenum p : {GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_MIN_FILTER}) geti(s[1], p);
  GLint iv = -1;
  gl.glGetSamplerParameterIiv(s[1], GL_TEXTURE_WRAP_T, &iv);
  a->push_back(iv);
  GLuint uv = 0;
  gl.glGetSamplerParameterIuiv(s[1], GL_TEXTURE_WRAP_R, &uv);
  a->push_back(GLint(uv));
  // the texture's own parameters are untouched
  GLint tp = -1;
  gl.glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &tp);
  a->push_back(tp);
  // bindings per unit; GL_SAMPLER_BINDING answers the active unit's
  auto binding = [&]() {
    GLint v = -1;
    gl.glGetIntegerv(GL_SAMPLER_BINDING, &v);
    a->push_back(v == GLint(s[0]) ? 1000 : v == GLint(s[1]) ? 1001 : v);
  };
  binding();
  gl.glBindSampler(0, s[0]);
  gl.glBindSampler(3, s[1]);
  binding();
  gl.glActiveTexture(GL_TEXTURE3);
  binding();
  gl.glActiveTexture(GL_TEXTURE1);
  binding();
  gl.glActiveTexture(GL_TEXTURE0);
  // push/pop of the texture state over a binding
  gl.glPushAttrib(GL_TEXTURE_BIT);
  gl.glBindSampler(0, s[1]);
  binding();
  gl.glPopAttrib();
  binding();
  gl.glPushAttrib(GL_ALL_ATTRIB_BITS);
  gl.glBindSampler(0, 0);
  gl.glPopAttrib();
  binding();
  // deleting unbinds from every unit
  gl.glDeleteSamplers(2, s);
  binding();
  gl.glActiveTexture(GL_TEXTURE3);
  binding();
  gl.glActiveTexture(GL_TEXTURE0);
  a->push_back(gl.glIsSampler(s[0]));
  a->push_back(GLint(gl.glGetError()));
}

TEST(SamplerObjects, ParametersNamesAndBindingsMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, sampler_queries);
  ASSERT_GE(ours.answers.size(), 14u);
  const std::vector<GLint> initial = {GL_TRUE,   GL_FALSE,  GL_FALSE,  GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR, GL_REPEAT, GL_REPEAT, GL_REPEAT,
                                      -1000,     1000,      0,         GL_NONE,
                                      GL_LEQUAL, 1};
  EXPECT_EQ(std::vector<GLint>(ours.answers.begin(), ours.answers.begin() + 14), initial);
  EXPECT_EQ(ours.answers.back(), GLint(GL_NO_ERROR));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, sampler_queries);
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

void sampler_errors(const GLApi& gl, int, int, std::vector<GLint>* a) {
  auto err = [&]() { a->push_back(GLint(gl.glGetError())); };
  GLuint s = 0;
  gl.glGenSamplers(-1, &s);
  err();
  gl.glGenSamplers(1, &s);
  gl.glDeleteSamplers(-1, &s);
  err();
  gl.glBindSampler(0, s + 50);  // never generated
  err();
  gl.glBindSampler(200, s);  // beyond the units
  err();
  gl.glSamplerParameteri(s + 50, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_BASE_LEVEL, 0);  // texture state, not sampler state
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_PRIORITY, 0);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_RGBA);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_LINEAR);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_LINEAR);
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_LINEAR);
  err();
  gl.glSamplerParameterf(s, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0.5f);
  err();
  GLint v = 0;
  gl.glGetSamplerParameteriv(s, GL_TEXTURE_BASE_LEVEL, &v);
  err();
  gl.glGetSamplerParameteriv(s + 50, GL_TEXTURE_MIN_FILTER, &v);
  err();
  gl.glBindSampler(0, s);
  gl.glBindSampler(7, s);
  err();
  gl.glBindSampler(0, 0);
  gl.glBindSampler(7, 0);
  gl.glDeleteSamplers(1, &s);
  gl.glBindSampler(0, s);  // deleted
  err();
  gl.glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  err();
  const GLuint zero = 0;
  gl.glDeleteSamplers(1, &zero);  // 0 and unused names are ignored
  err();
}

TEST(SamplerObjects, ErrorsMatchMesa) {
  SceneRun ours = render_with_answers(soft_backend(), kW, kH, sampler_errors);
  const std::vector<GLint> expect = {
      GL_INVALID_VALUE, GL_INVALID_VALUE,     GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_INVALID_OPERATION,
      GL_INVALID_ENUM,  GL_INVALID_ENUM,      GL_INVALID_ENUM,      GL_INVALID_ENUM,  GL_INVALID_ENUM,
      GL_INVALID_ENUM,  GL_INVALID_ENUM,      GL_INVALID_VALUE,     GL_INVALID_ENUM,  GL_INVALID_OPERATION,
      GL_NO_ERROR,      GL_INVALID_OPERATION, GL_INVALID_OPERATION, GL_NO_ERROR,
  };
  EXPECT_EQ(ours.answers, expect);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  SceneRun theirs = render_with_answers(*mesa, kW, kH, sampler_errors);
  EXPECT_EQ(ours.answers, theirs.answers) << differences(ours.answers, theirs.answers);
}

}  // namespace
