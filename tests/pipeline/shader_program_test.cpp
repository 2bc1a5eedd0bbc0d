// GLSL in softgl: the compiler's verdicts and logs, linking, the program
// API's errors and queries, and fragment shaders drawing through the OSMesa
// API, checked pixel by pixel against the spec's arithmetic.
#include <cmath>
#include <string>
#include <vector>

#include "shader/glsl.h"
#include "soft_context.h"

namespace {

using sgl::glsl::compile_glsl;
using sgl::glsl::ShaderStage;

std::string compile_log(const char* src, ShaderStage st, bool* ok) {
  auto c = compile_glsl(src, st);
  *ok = c.ok;
  return c.log;
}

TEST(ShaderCompile, AcceptsPiglitTextureShaders) {
  bool ok;
  std::string log = compile_log(
      "uniform sampler2D tex;\nvoid main()\n{\n gl_FragColor = 0.5 + 0.5 * texture2D(tex, gl_TexCoord[0].xy);\n}\n",
      ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok) << log;
  compile_log("uniform sampler2D tex; void main(){ gl_FragColor = texture2D(tex, gl_TexCoord[0].xy).rgba; }",
              ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok);
}

TEST(ShaderCompile, UndeclaredIdentifierNamesLineAndName) {
  bool ok;
  std::string log = compile_log("void main()\n{\n  gl_FragColor = vec4(foo);\n}\n", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("0:3("), std::string::npos) << log;
  EXPECT_NE(log.find("`foo' undeclared"), std::string::npos) << log;
}

TEST(ShaderCompile, TypeMismatchAndImplicitConversionByVersion) {
  bool ok;
  std::string log = compile_log("void main() { float x = 1; gl_FragColor = vec4(x); }", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok) << "GLSL 1.10 has no int -> float conversion";
  EXPECT_NE(log.find("cannot be assigned"), std::string::npos) << log;
  compile_log("#version 120\nvoid main() { float x = 1; gl_FragColor = vec4(x); }", ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok);
  log = compile_log("void main() { vec3 a = vec3(1.0); vec2 b = vec2(1.0); gl_FragColor = vec4(a + b, 1.0); }",
                    ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("size mismatch"), std::string::npos) << log;
}

TEST(ShaderCompile, SyntaxErrorsAndUnsupportedVersions) {
  bool ok;
  std::string log = compile_log("void main() {\n gl_FragColor = vec4(1.0)\n}\n", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("0:3("), std::string::npos) << log;
  log = compile_log("#version 140\nvoid main() {}", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("1.40 is not supported"), std::string::npos) << log;
  compile_log("void main() { discard; }", ShaderStage::kVertex, &ok);
  EXPECT_FALSE(ok);
  compile_log("attribute vec4 a; void main() { gl_FragColor = a; }", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  compile_log("void main() { gl_Color = vec4(1.0); }", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok) << "a fragment varying is read-only";
}

TEST(ShaderCompile, Preprocessor) {
  bool ok;
  const char* src =
      "#define SCALE(x) ((x) * 0.5)\n"
      "#define ONE 1.0\n"
      "#if defined(ONE) && __VERSION__ == 110\n"
      "void main() { gl_FragColor = vec4(SCALE(ONE)); }\n"
      "#else\n"
      "#error wrong branch\n"
      "#endif\n";
  std::string log = compile_log(src, ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok) << log;
  log = compile_log("#ifdef GL_ES\n#error no\n#endif\n#line 40\nvoid main() { x; }\n", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("0:40("), std::string::npos) << log;
  log = compile_log("#error stop here\nvoid main() {}\n", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("stop here"), std::string::npos) << log;
  compile_log("#extension GL_FOO_bar : require\nvoid main() {}\n", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  compile_log("#extension GL_FOO_bar : warn\nvoid main() {}\n", ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok);
}

TEST(ShaderCompile, FunctionsStructsArraysAndOverloads) {
  bool ok;
  const char* src =
      "#version 120\n"
      "struct S { vec3 c; float k; };\n"
      "float f(float x) { return x * 2.0; }\n"
      "vec2 f(vec2 x) { return x * 3.0; }\n"
      "void g(in float a, out float b, inout float c) { b = a + 1.0; c += b; }\n"
      "const float arr[3] = float[3](0.1, 0.2, 0.3);\n"
      "void main() {\n"
      "  S s = S(vec3(0.25), 0.5);\n"
      "  float b, c = 1.0;\n"
      "  g(1.0, b, c);\n"
      "  mat2x3 m = mat2x3(1.0);\n"
      "  vec3 col = m * vec2(1.0, 0.0);\n"
      "  for (int i = 0; i < 3; ++i) col.x += arr[i];\n"
      "  gl_FragColor = vec4(s.c * s.k, f(1)) + vec4(f(vec2(1.0)), c, col.x);\n"
      "}\n";
  std::string log = compile_log(src, ShaderStage::kFragment, &ok);
  EXPECT_TRUE(ok) << log;
  log =
      compile_log("float f(float x);\nvoid main() { gl_FragColor = vec4(f(1.0, 2.0)); }", ShaderStage::kFragment, &ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("no matching function"), std::string::npos) << log;
}

// ---- the API on a context ----------------------------------------------------

GLuint make_shader(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  return s;
}

GLuint make_program(const char* fs_src, const char* vs_src = nullptr, GLint* link_status = nullptr) {
  GLuint p = glCreateProgram();
  if (fs_src) glAttachShader(p, make_shader(GL_FRAGMENT_SHADER, fs_src));
  if (vs_src) glAttachShader(p, make_shader(GL_VERTEX_SHADER, vs_src));
  glLinkProgram(p);
  GLint st = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &st);
  if (link_status) *link_status = st;
  return p;
}

class ShaderProgram : public SoftGLTest {};

TEST_F(ShaderProgram, CompileStatusLogAndSourceQueries) {
  GLuint s = make_shader(GL_FRAGMENT_SHADER, "void main() {\n  gl_FragColor = nope;\n}\n");
  GLint st = 1, len = 0, type = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &st);
  glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
  glGetShaderiv(s, GL_SHADER_TYPE, &type);
  EXPECT_EQ(st, GL_FALSE);
  EXPECT_EQ(type, GL_FRAGMENT_SHADER);
  ASSERT_GT(len, 1);
  std::vector<char> log(static_cast<size_t>(len));
  GLsizei got = 0;
  glGetShaderInfoLog(s, len, &got, log.data());
  EXPECT_EQ(got, len - 1);
  EXPECT_NE(std::string(log.data()).find("0:2("), std::string::npos) << log.data();
  glGetShaderiv(s, GL_SHADER_SOURCE_LENGTH, &len);
  std::vector<char> src(static_cast<size_t>(len));
  glGetShaderSource(s, len, nullptr, src.data());
  EXPECT_EQ(std::string(src.data()), "void main() {\n  gl_FragColor = nope;\n}\n");
  EXPECT_TRUE(glIsShader(s));
  glDeleteShader(s);
  EXPECT_FALSE(glIsShader(s));
}

TEST_F(ShaderProgram, ErrorsOfTheObjectCalls) {
  GLuint s = glCreateShader(GL_VERTEX_SHADER);
  GLuint p = glCreateProgram();
  EXPECT_EQ(glCreateShader(GL_TEXTURE_2D), 0u);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCompileShader(p);  // a program's name
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCompileShader(12345);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glAttachShader(p, s);
  glAttachShader(p, s);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUseProgram(p);  // not linked
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  GLint v;
  glGetProgramiv(p, GL_COMPILE_STATUS, &v);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glUniform1f(0, 1.0f);  // no program in use
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDetachShader(p, s);
  glDetachShader(p, s);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  GLint cur = -1;
  glGetIntegerv(GL_CURRENT_PROGRAM, &cur);
  EXPECT_EQ(cur, 0);
  glDeleteShader(s);
  glDeleteProgram(p);
}

TEST_F(ShaderProgram, LinkErrors) {
  GLint st = 1;
  GLuint p = make_program("void f(); void main() { f(); gl_FragColor = vec4(1.0); }", nullptr, &st);
  EXPECT_EQ(st, GL_FALSE) << "f is never defined";
  p = make_program("void helper() {}", nullptr, &st);
  EXPECT_EQ(st, GL_FALSE) << "no main";
  GLint len = 0;
  glGetProgramiv(p, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
  glGetProgramInfoLog(p, len, nullptr, log.data());
  EXPECT_NE(std::string(log.data()).find("main"), std::string::npos) << log.data();
  make_program("varying vec3 v; void main() { gl_FragColor = vec4(v, 1.0); }",
               "void main() { gl_Position = ftransform(); }", &st);
  EXPECT_EQ(st, GL_FALSE) << "varying v is not written by the vertex shader";
}

TEST_F(ShaderProgram, UniformIntrospectionSetAndGet) {
  GLint st;
  GLuint p = make_program(
      "uniform vec4 color; uniform float k[3]; uniform mat2 m; uniform sampler2D tex; uniform float unused;\n"
      "void main() { gl_FragColor = color * k[2] + vec4(m[1], 0.0, 0.0) + texture2D(tex, vec2(0.5)) * 0.0; }",
      nullptr, &st);
  ASSERT_EQ(st, GL_TRUE);
  GLint n = 0;
  glGetProgramiv(p, GL_ACTIVE_UNIFORMS, &n);
  EXPECT_EQ(n, 4) << "unused is not active";
  bool seen_k = false;
  for (GLint i = 0; i < n; ++i) {
    char name[64];
    GLint size;
    GLenum type;
    glGetActiveUniform(p, GLuint(i), sizeof name, nullptr, &size, &type, name);
    if (std::string(name) == "k[0]") {
      seen_k = true;
      EXPECT_EQ(size, 3);
      EXPECT_EQ(type, GLenum(GL_FLOAT));
    }
  }
  EXPECT_TRUE(seen_k);
  glUseProgram(p);
  GLint color = glGetUniformLocation(p, "color"), k2 = glGetUniformLocation(p, "k[2]");
  GLint m = glGetUniformLocation(p, "m"), tex = glGetUniformLocation(p, "tex");
  EXPECT_GE(color, 0);
  EXPECT_GE(k2, 0);
  EXPECT_EQ(glGetUniformLocation(p, "unused"), -1);
  EXPECT_EQ(glGetUniformLocation(p, "gl_ModelViewMatrix"), -1);
  glUniform4f(color, 0.25f, 0.5f, 0.75f, 1.0f);
  glUniform1f(k2, 2.0f);
  const float mv[4] = {1, 2, 3, 4};
  glUniformMatrix2fv(m, 1, GL_TRUE, mv);  // transposed: columns (1, 3), (2, 4)
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glUniform1f(tex, 1.0f);  // a sampler takes glUniform1i only
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUniform1i(color, 1);  // wrong type
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glUniform1i(tex, 0);
  float got[4];
  glGetUniformfv(p, color, got);
  EXPECT_EQ(got[2], 0.75f);
  glGetUniformfv(p, m, got);
  EXPECT_EQ(got[1], 3.0f);
  EXPECT_EQ(got[2], 2.0f);
  GLint cur = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &cur);
  EXPECT_EQ(GLuint(cur), p);
  glUseProgram(0);
}

TEST_F(ShaderProgram, DeletingTheProgramInUseWaitsUntilItIsNotUsed) {
  GLint st;
  GLuint p = make_program("void main() { gl_FragColor = vec4(1.0); }", nullptr, &st);
  glUseProgram(p);
  glDeleteProgram(p);
  EXPECT_TRUE(glIsProgram(p));
  GLint del = 0;
  glGetProgramiv(p, GL_DELETE_STATUS, &del);
  EXPECT_EQ(del, GL_TRUE);
  glUseProgram(0);
  EXPECT_FALSE(glIsProgram(p));
}

void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x0, y0);
  glTexCoord2f(1, 0);
  glVertex2f(x1, y0);
  glTexCoord2f(1, 1);
  glVertex2f(x1, y1);
  glTexCoord2f(0, 1);
  glVertex2f(x0, y1);
  glEnd();
}

TEST_F(ShaderProgram, FragmentShaderComputesEachPixel) {
  GLint st;
  // red = x / 64, green = y / 64 from gl_FragCoord; blue from a uniform
  GLuint p = make_program(
      "uniform float b;\n"
      "void main() { gl_FragColor = vec4(gl_FragCoord.x / 64.0, gl_FragCoord.y / 64.0, b, 1.0); }",
      nullptr, &st);
  ASSERT_EQ(st, GL_TRUE);
  glUseProgram(p);
  glUniform1f(glGetUniformLocation(p, "b"), 0.5f);
  quad(0, 0, 64, 64);
  glUseProgram(0);
  for (int y = 0; y < H; y += 7)
    for (int x = 0; x < W; x += 5) {
      const uint8_t* c = px(x, y);
      ASSERT_EQ(c[0], uint8_t((x + 0.5f) / 64.0f * 255.0f + 0.5f)) << x << "," << y;
      ASSERT_EQ(c[1], uint8_t((y + 0.5f) / 64.0f * 255.0f + 0.5f)) << x << "," << y;
      ASSERT_EQ(c[2], 128);
      ASSERT_EQ(c[3], 255);
    }
}

TEST_F(ShaderProgram, FragmentShaderReadsFixedFunctionVaryingsAndDiscards) {
  GLint st;
  GLuint p = make_program(
      "void main() {\n"
      "  if (gl_TexCoord[0].x < 0.5) discard;\n"
      "  gl_FragColor = gl_Color * 0.5;\n"
      "}",
      nullptr, &st);
  ASSERT_EQ(st, GL_TRUE);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(p);
  glColor4f(1, 0.5f, 0, 1);
  quad(0, 0, 64, 64);
  glUseProgram(0);
  const uint8_t* left = px(10, 30);
  EXPECT_EQ(left[2], 255) << "discarded: the clear colour stays";
  const uint8_t* right = px(50, 30);
  EXPECT_EQ(right[0], 128);
  EXPECT_EQ(right[1], 64);
  EXPECT_EQ(right[2], 0);
}

TEST_F(ShaderProgram, SamplerReadsTheUnitsTexture) {
  // 2x2 texture: red, green / blue, white; NEAREST
  const uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  GLuint tex;
  glGenTextures(1, &tex);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glActiveTexture(GL_TEXTURE0);
  GLint st;
  GLuint p = make_program(
      "uniform sampler2D tex; void main() { gl_FragColor = 0.5 + 0.5 * texture2D(tex, gl_TexCoord[0].xy); }", nullptr,
      &st);
  ASSERT_EQ(st, GL_TRUE);
  glUseProgram(p);
  glUniform1i(glGetUniformLocation(p, "tex"), 1);  // unit 1, never enabled: shaders ignore the enables
  quad(0, 0, 64, 64);
  glUseProgram(0);
  const uint8_t* a = px(10, 10);
  EXPECT_EQ(a[0], 255);
  EXPECT_EQ(a[1], 128);
  const uint8_t* b = px(50, 10);
  EXPECT_EQ(b[0], 128);
  EXPECT_EQ(b[1], 255);
  const uint8_t* c = px(10, 50);
  EXPECT_EQ(c[2], 255);
  EXPECT_EQ(c[0], 128);
  glDeleteTextures(1, &tex);
}

TEST_F(ShaderProgram, UniformsAndUseProgramCompileIntoDisplayLists) {
  GLint st;
  GLuint p = make_program("uniform vec4 c; void main() { gl_FragColor = c; }", nullptr, &st);
  ASSERT_EQ(st, GL_TRUE);
  glUseProgram(p);
  GLint loc = glGetUniformLocation(p, "c");
  glUseProgram(0);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glUseProgram(p);
  glUniform4f(loc, 0, 1, 0, 1);
  quad(0, 0, 64, 64);
  glUseProgram(0);
  glEndList();
  GLint cur = -1;
  glGetIntegerv(GL_CURRENT_PROGRAM, &cur);
  EXPECT_EQ(cur, 0) << "compiled, not executed";
  glCallList(list);
  EXPECT_EQ(px(20, 20)[1], 255);
  EXPECT_EQ(px(20, 20)[0], 0);
  glDeleteLists(list, 1);
}

TEST_F(ShaderProgram, BuiltinFunctionsAndStateUniforms) {
  GLint st;
  // each channel a built-in's known value
  GLuint p = make_program(
      "#version 120\n"
      "void main() {\n"
      "  float r = clamp(length(vec2(3.0, 4.0)) / 10.0, 0.0, 1.0);\n"             // 0.5
      "  float g = dot(normalize(vec3(1.0, 0.0, 0.0)), vec3(0.25, 9.0, 9.0));\n"  // 0.25
      "  float b = smoothstep(0.0, 1.0, 0.5) + step(2.0, 1.0);\n"                 // 0.5
      "  float a = gl_ModelViewMatrix[3][0];\n"                                   // the translation's x
      "  gl_FragColor = vec4(r, g, b, a);\n"
      "}",
      nullptr, &st);
  ASSERT_EQ(st, GL_TRUE);
  glUseProgram(p);
  glPushMatrix();
  glTranslatef(0.75f, 0, 0);
  quad(0, 0, 63, 63);
  glPopMatrix();
  glUseProgram(0);
  const uint8_t* c = px(30, 30);
  EXPECT_EQ(c[0], 128);
  EXPECT_EQ(c[1], 64);
  EXPECT_EQ(c[2], 128);
  EXPECT_EQ(c[3], 191);
}

TEST_F(ShaderProgram, LimitsAndStrings) {
  GLint v = 0;
  glGetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &v);
  EXPECT_GE(v, 2);
  glGetIntegerv(GL_MAX_VERTEX_ATTRIBS, &v);
  EXPECT_GE(v, 16);
  glGetIntegerv(GL_MAX_VARYING_FLOATS, &v);
  EXPECT_GE(v, 32);
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &v);
  EXPECT_GE(v, 64);
  const char* ver = reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION));
  ASSERT_TRUE(ver);
  EXPECT_EQ(std::string(ver), "1.20");
  std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(ext.find("GL_ARB_fragment_shader"), std::string::npos);
}

TEST_F(ShaderProgram, VertexShaderTransformsWithAUniformMatrixAndAnAttribute) {
  GLint st;
  GLuint p = make_program(nullptr,
                          "uniform mat4 m;\n"
                          "attribute vec4 shade;\n"
                          "void main() { gl_Position = m * gl_Vertex; gl_FrontColor = shade; }",
                          &st);
  ASSERT_EQ(st, GL_TRUE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(p);
  GLint shade = glGetAttribLocation(p, "shade");
  ASSERT_GE(shade, 1);
  const float half[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // the centre half of the window
  glUniformMatrix4fv(glGetUniformLocation(p, "m"), 1, GL_FALSE, half);
  glVertexAttrib4f(GLuint(shade), 0, 1, 0, 1);
  glBegin(GL_QUADS);  // the whole clip square, in clip coordinates: the fixed matrices are not applied
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  glUseProgram(0);
  EXPECT_EQ(px(32, 32)[1], 255);
  EXPECT_EQ(px(16, 16)[1], 255);
  EXPECT_EQ(px(47, 47)[1], 255);
  EXPECT_EQ(px(15, 32)[1], 0);
  EXPECT_EQ(px(48, 32)[1], 0);
  float cur[4];
  glGetVertexAttribfv(GLuint(shade), GL_CURRENT_VERTEX_ATTRIB, cur);
  EXPECT_EQ(cur[1], 1.0f);
}

TEST_F(ShaderProgram, GenericAttributeArraysFeedTheVertexShader) {
  GLint st;
  GLuint p = make_program("void main() { gl_FragColor = gl_TexCoord[0]; }",
                          "attribute vec2 pos;\nattribute vec4 tc;\n"
                          "void main() { gl_Position = vec4(pos / 32.0 - 1.0, 0.0, 1.0); gl_TexCoord[0] = tc; }",
                          &st);
  ASSERT_EQ(st, GL_TRUE);
  glBindAttribLocation(p, 0, "pos");
  glLinkProgram(p);
  glUseProgram(p);
  GLint tc = glGetAttribLocation(p, "tc");
  ASSERT_GE(tc, 1);
  EXPECT_EQ(glGetAttribLocation(p, "pos"), 0);
  const float pos[8] = {0, 0, 32, 0, 32, 32, 0, 32};
  const GLubyte col[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, pos);
  glVertexAttribPointer(GLuint(tc), 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, col);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(GLuint(tc));
  glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
  glDisableVertexAttribArray(0);
  glDisableVertexAttribArray(GLuint(tc));
  glUseProgram(0);
  EXPECT_EQ(px(10, 10)[0], 255);
  EXPECT_EQ(px(40, 40)[0], 0);
  GLint enabled = 1;
  glGetVertexAttribiv(GLuint(tc), GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
  EXPECT_EQ(enabled, 0);
}

}  // namespace
