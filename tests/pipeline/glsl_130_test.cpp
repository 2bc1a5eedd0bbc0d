// GLSL 1.30 as soft implements it: the texture functions (8.7: texture,
// textureProj, textureLod, textureOffset and their combinations,
// textureGrad, texelFetch and textureSize) drawn over every wrap mode and
// filter, in/out declarations and a fragment output, the integer operators
// (5.9) and switch (6.2), compared with Mesa; the compile errors.
#include <gtest/gtest.h>

#include <string>

#include "backend.h"
#include "image_compare.h"

namespace {

constexpr int kTile = 40, kW = 6 * kTile, kH = 6 * kTile;

// An 8x8 texture: white, with coloured texels at the corners and the centre
// and a gradient along the top row, levels down to 1x1 of other colours.
void make_texture(const GLApi& gl) {
  GLuint tex = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  for (int level = 0, n = 8; n >= 1; ++level, n /= 2) {
    std::vector<GLubyte> px(size_t(n) * n * 4, 255);
    auto put = [&](int x, int y, GLubyte r, GLubyte g, GLubyte b) {
      GLubyte* p = &px[(size_t(y) * n + x) * 4];
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = 255;
    };
    if (level == 0) {
      put(0, 0, 255, 0, 0);
      put(7, 0, 0, 255, 255);
      put(0, 7, 0, 0, 255);
      put(7, 7, 255, 200, 0);
      put(3, 4, 128, 0, 128);
      for (int x = 1; x < 7; ++x) put(x, 7, GLubyte(x * 36), 100, GLubyte(255 - x * 36));
    } else {
      for (int i = 0; i < n * n; ++i) {
        px[size_t(i) * 4 + 0] = GLubyte(40 * level);
        px[size_t(i) * 4 + 1] = GLubyte(255 - 50 * level);
        px[size_t(i) * 4 + 2] = GLubyte(30 + 20 * level);
      }
    }
    gl.glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  const float border[4] = {0.1f, 0.9f, 0.5f, 0.8f};
  gl.glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
}

GLuint program_130(const GLApi& gl, const char* body) {
  std::string src = std::string("#version 130\nuniform sampler2D tex;\nvoid main() {\n") + body + "\n}\n";
  return link_fragment_program(gl, src.c_str());
}

// One tile per wrap mode (columns) and filter (rows), coordinates -1.25..2.25.
const GLenum kWraps[6] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_REPEAT};
// EXT_texture_mirror_clamp and ATI_texture_mirror_once
const GLenum kMirrorWraps[6] = {GL_MIRROR_CLAMP_EXT,         GL_MIRROR_CLAMP_TO_EDGE_EXT, GL_MIRROR_CLAMP_TO_BORDER_EXT,
                                GL_MIRROR_CLAMP_TO_EDGE_EXT, GL_MIRROR_CLAMP_EXT,         GL_MIRRORED_REPEAT};

void draw_tiles(const GLApi& gl, GLuint prog, bool mipmapped, const GLenum* wraps) {
  const GLenum filters[2] = {GLenum(mipmapped ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST),
                             GLenum(mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR)};
  gl.glUseProgram(prog);
  gl.glUniform1i(gl.glGetUniformLocation(prog, "tex"), 0);
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 6; ++col) {
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(filters[row]));
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, row ? GL_LINEAR : GL_NEAREST);
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wraps[col]));
      gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wraps[(col + 2) % 6]));
      const float x = float(col * kTile + 2), y = float(row * kTile + 2), s = kTile - 4;
      // the last column shrinks the texture (a level of detail above 0; no
      // texel boundary falls on a pixel centre there)
      const float lo = col == 5 ? -4.03f : -1.25f, hi = col == 5 ? 7.07f : 2.25f;
      gl.glBegin(GL_QUADS);
      gl.glTexCoord2f(lo, lo);
      gl.glVertex2f(x, y);
      gl.glTexCoord2f(hi, lo);
      gl.glVertex2f(x + s, y);
      gl.glTexCoord2f(hi, hi);
      gl.glVertex2f(x + s, y + s);
      gl.glTexCoord2f(lo, hi);
      gl.glVertex2f(x, y + s);
      gl.glEnd();
    }
  gl.glUseProgram(0);
}

void lookups_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  make_texture(gl);
  // rows 0-3: textureOffset() without mipmaps, the wrap modes and the
  // mirror-once ones; rows 4-5: texture() with mipmaps
  const GLuint plain = program_130(gl, "gl_FragColor = texture(tex, gl_TexCoord[0].xy);");
  const GLuint offset = program_130(gl, "gl_FragColor = textureOffset(tex, gl_TexCoord[0].xy, ivec2(-3, 3));");
  gl.glMatrixMode(GL_MODELVIEW);
  draw_tiles(gl, offset, false, kWraps);
  gl.glTranslatef(0, float(2 * kTile), 0);
  draw_tiles(gl, offset, false, kMirrorWraps);
  gl.glTranslatef(0, float(2 * kTile), 0);
  draw_tiles(gl, plain, true, kWraps);
  gl.glDeleteProgram(plain);
  gl.glDeleteProgram(offset);
}

void other_lookups_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  make_texture(gl);
  const char* bodies[] = {
      "gl_FragColor = textureProj(tex, vec3(gl_TexCoord[0].xy * 2.0, 2.0));",
      "gl_FragColor = textureLod(tex, gl_TexCoord[0].xy, 1.0);",
      "gl_FragColor = textureProjOffset(tex, vec4(gl_TexCoord[0].xy, 0.0, 1.0), ivec2(2, -1));",
      "gl_FragColor = textureLodOffset(tex, gl_TexCoord[0].xy, 0.0, ivec2(1, 1));",
      "gl_FragColor = textureGrad(tex, gl_TexCoord[0].xy, vec2(0.2, 0.0), vec2(0.0, 0.2));",
      "gl_FragColor = texelFetch(tex, ivec2(gl_TexCoord[0].xy * 8.0), 0) * 0.5 + "
      "texelFetch(tex, ivec2(gl_TexCoord[0].xy * 4.0), 1) * 0.5;",
      "ivec2 a = textureSize(tex, 0), b = textureSize(tex, 2);\n"
      "gl_FragColor = vec4(float(a.x) / 16.0, float(a.y) / 32.0, float(b.x) / 4.0, 1.0);",
      "gl_FragColor = texture(tex, gl_TexCoord[0].xy, 1.5);",
  };
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  for (int i = 0; i < 8; ++i) {
    const GLuint prog = program_130(gl, bodies[i]);
    gl.glUseProgram(prog);
    const float x = float((i % 4) * kTile + 2), y = float((i / 4) * kTile + 2), s = kTile - 4;
    gl.glBegin(GL_QUADS);
    gl.glTexCoord2f(0.0f, 0.0f);
    gl.glVertex2f(x, y);
    gl.glTexCoord2f(1.0f, 0.0f);
    gl.glVertex2f(x + s, y);
    gl.glTexCoord2f(1.0f, 1.0f);
    gl.glVertex2f(x + s, y + s);
    gl.glTexCoord2f(0.0f, 1.0f);
    gl.glVertex2f(x, y + s);
    gl.glEnd();
    gl.glUseProgram(0);
    gl.glDeleteProgram(prog);
  }
}

void expect_like_mesa(const char* name, const Image& ours, const SceneFn& scene) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, scene);
  const CompareResult r = compare_color(ours, theirs);
  std::printf("MESA_COMPARE %-16s pixels=%d color_raw=%d color=%d\n", name, kW * kH, r.raw_mismatches, r.mismatches);
  if (std::getenv("GLSL_TEXTURE_PNG")) {
    write_png(std::string("/tmp/") + name + ".soft.png", ours);
    write_png(std::string("/tmp/") + name + ".mesa.png", theirs);
  }
  EXPECT_EQ(r.mismatches, 0) << name << "\n" << failing_pixels(ours, theirs, r);
}

TEST(GlslTextureFunctions, TextureAndTextureOffsetOverEveryWrapAndFilterMatchMesa) {
  Image ours = render(soft_backend(), kW, kH, lookups_scene);
  // a tile of each row is drawn (not the clear colour)
  EXPECT_NE(rgb(pixel(ours, kTile / 2, kTile / 2)), (std::vector<int>{128, 128, 128}));
  EXPECT_NE(rgb(pixel(ours, kTile / 2, 3 * kTile + kTile / 2)), (std::vector<int>{128, 128, 128}));
  EXPECT_NE(rgb(pixel(ours, kTile / 2, 5 * kTile + kTile / 2)), (std::vector<int>{128, 128, 128}));
  expect_like_mesa("glsl_lookups", ours, lookups_scene);
}

TEST(GlslTextureFunctions, ProjLodGradFetchAndSizeMatchMesa) {
  Image ours = render(soft_backend(), kW, kH, other_lookups_scene);
  // textureSize: (8, 8) at level 0, 2 at level 2
  EXPECT_EQ(rgb(pixel(ours, 2 * kTile + kTile / 2, kTile + kTile / 2)), (std::vector<int>{128, 64, 128}));
  expect_like_mesa("glsl_lookups2", ours, other_lookups_scene);
}

// Compiles one fragment shader: its status and log.
bool compiles(const GLApi& gl, const char* src, std::string* log) {
  const GLuint sh = gl.glCreateShader(GL_FRAGMENT_SHADER);
  gl.glShaderSource(sh, 1, &src, nullptr);
  gl.glCompileShader(sh);
  GLint ok = 0;
  gl.glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  char buf[1024] = {0};
  gl.glGetShaderInfoLog(sh, sizeof buf, nullptr, buf);
  *log = buf;
  gl.glDeleteShader(sh);
  return ok == GL_TRUE;
}

// The offsets must be constant; the 1.30 names are no
// built-ins before #version 130 (a 1.10 shader may call a variable
// `texture'); GLSL 1.30's in and out declarations.
TEST(GlslTextureFunctions, VersionsAndCompileErrors) {
  for (Backend* b : {&soft_backend(), mesa_backend()}) {
    if (!b) continue;
    render(*b, 8, 8, [&](const GLApi& gl, int, int) {
      std::string log;
      EXPECT_TRUE(compiles(gl,
                           "uniform sampler2D texture;\n"
                           "void main() { gl_FragColor = texture2D(texture, vec2(0.5)); }",
                           &log))
          << b->name << ": " << log;
      EXPECT_FALSE(compiles(gl,
                            "#version 120\nuniform sampler2D t;\n"
                            "void main() { gl_FragColor = texture(t, vec2(0.5)); }",
                            &log))
          << b->name;
      EXPECT_FALSE(compiles(gl,
                            "#version 130\nuniform sampler2D t; uniform int k;\n"
                            "void main() { gl_FragColor = textureOffset(t, vec2(0.5), ivec2(k, 0)); }",
                            &log))
          << b->name;
      // beyond GL_MAX_PROGRAM_TEXEL_OFFSET: undefined results, not an error
      EXPECT_TRUE(compiles(gl,
                           "#version 130\nuniform sampler2D t;\n"
                           "void main() { gl_FragColor = textureOffset(t, vec2(0.5), ivec2(8, 0)); }",
                           &log))
          << b->name << ": " << log;
      EXPECT_TRUE(compiles(gl,
                           "#version 130\nuniform sampler2D t;\n"
                           "void main() { gl_FragColor = textureOffset(t, vec2(0.5), ivec2(7, -8)); }",
                           &log))
          << b->name << ": " << log;
      EXPECT_FALSE(compiles(gl,
                            "#version 130\nuniform samplerCube t;\n"
                            "void main() { gl_FragColor = textureOffset(t, vec3(0.5), ivec2(1, 0)); }",
                            &log))
          << b->name;
      EXPECT_TRUE(compiles(gl, "#version 130\nin vec4 v;\nout vec4 c;\nvoid main() { c = v; }", &log))
          << b->name << ": " << log;
      EXPECT_FALSE(compiles(gl, "#version 120\nin vec4 v;\nvoid main() { gl_FragColor = v; }", &log)) << b->name;
    });
  }
}

// A GLSL 1.30 fragment output and in/out varyings draw as gl_FragColor does.
void outputs_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  const char* vs =
      "#version 130\nin vec4 position;\nout vec3 tint;\n"
      "void main() { tint = position.xyz / 64.0; gl_Position = gl_ModelViewProjectionMatrix * position; }";
  const char* fs = "#version 130\nin vec3 tint;\nout vec4 colour;\nvoid main() { colour = vec4(tint, 1.0); }";
  const GLuint p = link_program(gl, vs, fs, {{0, "position"}});
  gl.glUseProgram(p);
  gl.glBegin(GL_TRIANGLES);
  gl.glVertex2f(4, 4);
  gl.glVertex2f(60, 10);
  gl.glVertex2f(20, 60);
  gl.glEnd();
  gl.glUseProgram(0);
  gl.glDeleteProgram(p);
}

TEST(GlslTextureFunctions, FragmentOutputsAndInOutVaryingsMatchMesa) {
  Image ours = render(soft_backend(), 64, 64, outputs_scene);
  EXPECT_EQ(rgb(pixel(ours, 20, 20)), (std::vector<int>{82, 82, 0}));  // 20.5 / 64
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, 64, 64, outputs_scene);
  EXPECT_EQ(compare_color(ours, theirs).raw_mismatches, 0);
}

// Every integer operator and compound assignment, and switch with
// fall-through, default, break and a nested loop, per pixel.
void integer_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  const GLuint prog = link_fragment_program(gl, R"(#version 130
out vec4 colour;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int a = p.x * 7 + p.y * 3;
  int m = a % 11;
  int bits = (a & 0x5A) | (p.y << 2) ^ (a >> 3);
  int n = ~p.x & 15;
  ivec2 v = ivec2(a, a + 5) % ivec2(4, 6);
  int acc = 0;
  switch (p.y % 5) {
    case 0: acc = 10;
    case 1: acc += 20; break;
    case 3:
      for (int i = 0; i < 4; ++i) {
        if (i == 2) continue;
        acc += i;
      }
      break;
    default: acc = 200;
  }
  int c = a;
  c %= 13; c <<= 2; c |= 1; c &= 0x3F; c ^= 2; c >>= 1;
  colour = vec4(float(m) / 10.0, float(bits & 255) / 255.0, float(n + v.x + v.y + c) / 64.0, float(acc) / 255.0);
}
)");
  gl.glUseProgram(prog);
  gl.glBegin(GL_QUADS);
  gl.glVertex2f(0, 0);
  gl.glVertex2f(float(w), 0);
  gl.glVertex2f(float(w), float(h));
  gl.glVertex2f(0, float(h));
  gl.glEnd();
  gl.glUseProgram(0);
  gl.glDeleteProgram(prog);
}

TEST(GlslIntegerOperators, OperatorsAndSwitchMatchMesa) {
  Image ours = render(soft_backend(), 32, 32, integer_scene);
  // pixel (3, 1): a = 24, m = 2, acc = 20 (case 1)
  EXPECT_EQ(pixel(ours, 3, 1)[0], 51);
  EXPECT_EQ(pixel(ours, 3, 1)[3], 20);
  EXPECT_EQ(pixel(ours, 3, 3)[3], 4);    // case 3: 0 + 1 + 3
  EXPECT_EQ(pixel(ours, 3, 2)[3], 200);  // default
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, 32, 32, integer_scene);
  const CompareResult r = compare_color(ours, theirs);
  EXPECT_EQ(r.raw_mismatches, 0) << failing_pixels(ours, theirs, r);
}

TEST(GlslIntegerOperators, CompileErrors) {
  for (Backend* b : {&soft_backend(), mesa_backend()}) {
    if (!b) continue;
    render(*b, 8, 8, [&](const GLApi& gl, int, int) {
      std::string log;
      EXPECT_FALSE(compiles(gl, "#version 120\nvoid main() { int a = 5 % 3; gl_FragColor = vec4(float(a)); }", &log))
          << b->name;
      EXPECT_FALSE(compiles(gl, "#version 130\nvoid main() { float a = 5.0 % 3.0; gl_FragColor = vec4(a); }", &log))
          << b->name;
      EXPECT_FALSE(compiles(gl,
                            "#version 130\nuniform int k;\nvoid main() { switch (k) { case k: break; } "
                            "gl_FragColor = vec4(1.0); }",
                            &log))
          << b->name;
      EXPECT_FALSE(compiles(gl,
                            "#version 130\nuniform int k;\nvoid main() { switch (k) { case 1: break; case 1: break; } "
                            "gl_FragColor = vec4(1.0); }",
                            &log))
          << b->name;
      EXPECT_TRUE(compiles(gl,
                           "#version 130\nuniform int k;\nvoid main() { vec4 c = vec4(0.0); switch (k) { case 1: "
                           "c.r = 1.0; break; default: c.g = 1.0; } gl_FragColor = c; }",
                           &log))
          << b->name << ": " << log;
    });
  }
}

}  // namespace
