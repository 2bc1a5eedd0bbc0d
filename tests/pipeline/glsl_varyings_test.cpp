// GLSL user varyings (GLSL 1.10 4.3.6): values the vertex shader writes,
// interpolated perspective-correct over triangles, lines and points and
// read by the fragment shader, beside gl_TexCoord; GLSL 1.30's flat ones,
// gl_ClipDistance and EXT_gpu_shader4's gl_PrimitiveID; compared with Mesa.
#include <gtest/gtest.h>

#include <string>

#include "backend.h"
#include "image_compare.h"

namespace {

constexpr int kW = 96, kH = 64;

// A float, a vec2, a vec3 in a struct-free mix, a float array and a mat2,
// beside gl_TexCoord[1] and gl_Color: every kind of varying the fragment
// stage can read.
const char kVertex[] = R"(
attribute float shade;
varying float v_shade;
varying vec2 v_uv;
varying vec3 v_tint;
varying float v_steps[2];
varying mat2 v_rot;
void main() {
  v_shade = shade;
  v_uv = gl_Vertex.xy / vec2(96.0, 64.0);
  v_tint = vec3(gl_Vertex.x / 96.0, 1.0 - gl_Vertex.y / 64.0, 0.5);
  v_steps[0] = gl_Vertex.x / 128.0;
  v_steps[1] = 0.25;
  v_rot = mat2(0.5, gl_Vertex.y / 64.0, 0.25, 0.75);
  gl_TexCoord[1] = vec4(0.0, 0.0, gl_Vertex.y / 64.0, 1.0);
  gl_FrontColor = gl_Color;
  gl_Position = ftransform();
}
)";

const char kFragment[] = R"(
varying float v_shade;
varying vec2 v_uv;
varying vec3 v_tint;
varying float v_steps[2];
varying mat2 v_rot;
void main() {
  vec2 r = v_rot * v_uv;
  gl_FragColor = vec4(v_tint.r * v_shade + v_steps[0] * 0.25, v_tint.g * gl_Color.g + r.x * 0.2,
                      gl_TexCoord[1].z * 0.5 + r.y * 0.5, v_steps[1] + 0.5);
}
)";

void varyings_scene(const GLApi& gl, int w, int h) {
  gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::string log;
  const GLuint prog = link_program(gl, kVertex, kFragment, {{1, "shade"}}, &log);
  gl.glUseProgram(prog);
  // perspective: the varyings must be interpolated perspective-correct
  gl.glViewport(0, 0, w, h);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(0, 0.5 * w, 0, 0.5 * h, 1, 4);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glBegin(GL_TRIANGLES);
  gl.glColor3f(1, 1, 1);
  gl.glVertexAttrib1f(1, 1.0f);
  gl.glVertex3f(2 * 4.0f, 2 * 4.0f, -2.0f);
  gl.glColor3f(0, 0.5f, 1);
  gl.glVertexAttrib1f(1, 0.2f);
  gl.glVertex3f(4 * 60.0f, 4 * 8.0f, -4.0f);
  gl.glColor3f(1, 0, 0);
  gl.glVertexAttrib1f(1, 0.6f);
  gl.glVertex3f(1 * 30.0f, 1 * 60.0f, -1.0f);
  gl.glEnd();
  // window coordinates for the lines and points; one triangle clipped
  pixel_projection(gl, w, h);
  gl.glBegin(GL_TRIANGLES);
  gl.glVertexAttrib1f(1, 0.9f);
  gl.glColor3f(0, 1, 0);
  gl.glVertex2f(70, 10);
  gl.glVertexAttrib1f(1, 0.1f);
  gl.glVertex2f(130, 30);
  gl.glVertexAttrib1f(1, 0.5f);
  gl.glVertex2f(80, 70);
  gl.glEnd();
  gl.glBegin(GL_LINES);
  gl.glVertexAttrib1f(1, 0.0f);
  gl.glVertex2f(4.5f, 50.5f);
  gl.glVertexAttrib1f(1, 1.0f);
  gl.glVertex2f(60.5f, 58.5f);
  gl.glEnd();
  gl.glPointSize(3);
  gl.glBegin(GL_POINTS);
  gl.glVertexAttrib1f(1, 0.75f);
  gl.glVertex2f(88.5f, 4.5f);
  gl.glEnd();
  gl.glUseProgram(0);
  gl.glDeleteProgram(prog);
}

TEST(GlslVaryings, UserVaryingsOfEveryShapeMatchMesa) {
  std::string log;
  Image ours = render(soft_backend(), kW, kH, [&](const GLApi& gl, int w, int h) {
    const GLuint p = link_program(gl, kVertex, kFragment, {{1, "shade"}}, &log);
    GLint linked = 0;
    gl.glGetProgramiv(p, GL_LINK_STATUS, &linked);
    gl.glDeleteProgram(p);
    EXPECT_EQ(linked, GL_TRUE) << log;
    varyings_scene(gl, w, h);
  });
  // the varyings reach the fragments: the perspective triangle is not the clear colour
  EXPECT_NE(rgb(pixel(ours, 20, 14)), (std::vector<int>{26, 26, 26}));
  EXPECT_NE(rgb(pixel(ours, 88, 4)), (std::vector<int>{26, 26, 26}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, kH, varyings_scene);
  const CompareResult r = compare_color(ours, theirs);
  EXPECT_EQ(r.mismatches, 0) << failing_pixels(ours, theirs, r);
  EXPECT_LE(r.raw_mismatches, 8);
}

// A varying the fragment stage reads must be written by the vertex stage,
// with the same type; and they share gl_MaxVaryingFloats with gl_TexCoord.
TEST(GlslVaryings, LinkErrors) {
  render(soft_backend(), 8, 8, [](const GLApi& gl, int, int) {
    GLint st = 1;
    std::string log;
    GLuint p = link_program(gl, "void main() { gl_Position = ftransform(); }",
                            "varying vec4 v; void main() { gl_FragColor = v; }", {}, &log);
    gl.glGetProgramiv(p, GL_LINK_STATUS, &st);
    EXPECT_EQ(st, GL_FALSE);
    EXPECT_NE(log.find("not written by vertex shader"), std::string::npos) << log;
    gl.glDeleteProgram(p);
    p = link_program(gl, "varying vec3 v; void main() { v = vec3(1.0); gl_Position = ftransform(); }",
                     "varying vec4 v; void main() { gl_FragColor = v; }", {}, &log);
    gl.glGetProgramiv(p, GL_LINK_STATUS, &st);
    EXPECT_EQ(st, GL_FALSE);
    EXPECT_NE(log.find("declared as type"), std::string::npos) << log;
    gl.glDeleteProgram(p);
    // 7 vec4s and gl_TexCoord[1] (two units): 36 of 32 floats
    p = link_program(gl,
                     "varying vec4 v[7]; void main() { for (int i = 0; i < 7; ++i) v[i] = vec4(0.5); "
                     "gl_Position = ftransform(); }",
                     "varying vec4 v[7]; void main() { gl_FragColor = v[6] + gl_TexCoord[1]; }", {}, &log);
    gl.glGetProgramiv(p, GL_LINK_STATUS, &st);
    EXPECT_EQ(st, GL_FALSE);
    EXPECT_NE(log.find("too many varying components"), std::string::npos) << log;
    gl.glDeleteProgram(p);
    // 7 vec4s and gl_TexCoord[0]: exactly 32
    p = link_program(gl,
                     "varying vec4 v[7]; void main() { for (int i = 0; i < 7; ++i) v[i] = vec4(0.5); "
                     "gl_Position = ftransform(); }",
                     "varying vec4 v[7]; void main() { gl_FragColor = v[6] + gl_TexCoord[0]; }", {}, &log);
    gl.glGetProgramiv(p, GL_LINK_STATUS, &st);
    EXPECT_EQ(st, GL_TRUE) << log;
    gl.glDeleteProgram(p);
  });
}

// Every primitive mode, flat and smooth varyings side by side, two clip
// distances (one of them disabled), gl_PrimitiveID.
const char kVertex130[] = R"(#version 130
in vec2 pos;
in vec4 col;
flat out vec4 v_flat;
out vec4 v_smooth;
void main() {
  gl_Position = gl_ModelViewProjectionMatrix * vec4(pos, 0.0, 1.0);
  gl_ClipDistance[0] = 90.0 - pos.x - 0.25 * pos.y;
  gl_ClipDistance[2] = pos.y - 3.0;
  gl_ClipDistance[1] = -1.0;  // its plane stays disabled
  v_flat = col;
  v_smooth = col;
}
)";

const char kFragment130[] = R"(#version 130
#extension GL_EXT_gpu_shader4 : require
flat in vec4 v_flat;
in vec4 v_smooth;
out vec4 colour;
void main() {
  colour = vec4(v_flat.r, v_smooth.g, float(gl_PrimitiveID) / 8.0, 1.0);
}
)";

void glsl130_scene(const GLApi& gl, int w, int h) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  const GLuint p = link_program(gl, kVertex130, kFragment130, {{0, "pos"}, {1, "col"}});
  gl.glUseProgram(p);
  gl.glEnable(GL_CLIP_PLANE0);
  gl.glEnable(GL_CLIP_PLANE2);
  const GLenum modes[6] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_LINE_LOOP, GL_POINTS};
  for (int m = 0; m < 6; ++m) {
    // 8 vertices in a zig-zag band of row m (10 pixels high)
    float pos[16];
    GLubyte col[32];
    for (int i = 0; i < 8; ++i) {
      pos[2 * i] = 4.5f + 12.0f * float(i) + (m == 2 && i > 0 ? float(i % 2) * 3.0f : 0.0f);
      pos[2 * i + 1] = 1.5f + 10.0f * float(m) + ((i % 2) ? 8.0f : 0.0f);
      if (m == 2 && i == 0) pos[2 * i + 1] = 1.5f + 10.0f * float(m) + 4.0f;  // the fan's centre
      if (m == 3) {                                                           // quads: (0,1,3,2)-shaped boxes
        const int q = i / 4, k = i % 4;
        pos[2 * i] = 4.5f + 24.0f * float(q) + ((k == 1 || k == 2) ? 20.0f : 0.0f);
        pos[2 * i + 1] = 1.5f + 10.0f * float(m) + (k >= 2 ? 8.0f : 0.0f);
      }
      col[4 * i + 0] = GLubyte(30 * i + 10);
      // quads keep green constant: how a quad splits into triangles is the
      // implementation's (Mesa splits differently with clip distances)
      col[4 * i + 1] = GLubyte(m == 3 ? 200 - 100 * (i / 4) : 250 - 30 * i);
      col[4 * i + 2] = 0;
      col[4 * i + 3] = 255;
    }
    gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, pos);
    gl.glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, col);
    gl.glEnableVertexAttribArray(0);
    gl.glEnableVertexAttribArray(1);
    gl.glPointSize(3);
    gl.glDrawArrays(modes[m], 0, m == 0 ? 6 : 8);
  }
  // glBegin/glEnd counts primitives from its glBegin
  gl.glBegin(GL_LINES);
  for (int i = 0; i < 4; ++i) {
    gl.glVertexAttrib4f(1, 0.9f, 0.2f * float(i), 0, 1);
    gl.glVertexAttrib2f(0, 4.5f + 20.0f * float(i), 62.5f);
    gl.glVertexAttrib4f(1, 0.1f, 0.2f * float(i) + 0.1f, 0, 1);
    gl.glVertexAttrib2f(0, 20.5f + 20.0f * float(i), 68.5f);
  }
  gl.glEnd();
  gl.glDisableVertexAttribArray(0);
  gl.glDisableVertexAttribArray(1);
  gl.glDisable(GL_CLIP_PLANE0);
  gl.glDisable(GL_CLIP_PLANE2);
  gl.glUseProgram(0);
  gl.glDeleteProgram(p);
}

TEST(GlslVaryings, FlatVaryingsClipDistancesAndPrimitiveIdMatchMesa) {
  Image ours = render(soft_backend(), kW, 72, glsl130_scene);
  // the first triangle's flat red is its last vertex's (70); the clip
  // distance cuts the strip's last triangle between x = 83.5 and 85.5
  EXPECT_EQ(pixel(ours, 16, 4)[0], 70);
  EXPECT_NE(rgb(pixel(ours, 83, 18)), (std::vector<int>{26, 26, 26}));
  EXPECT_EQ(rgb(pixel(ours, 85, 18)), (std::vector<int>{26, 26, 26}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image theirs = render(*mesa, kW, 72, glsl130_scene);
  const CompareResult r = compare_color(ours, theirs);
  if (std::getenv("GLSL_VARYINGS_PNG")) {
    write_png("/tmp/glsl130.soft.png", ours);
    write_png("/tmp/glsl130.mesa.png", theirs);
  }
  EXPECT_EQ(r.mismatches, 0) << failing_pixels(ours, theirs, r);
  EXPECT_LE(r.raw_mismatches, 8);
}

// ARB_vertex_array_bgra's errors and queries, and its byte order, as Mesa.
TEST(GlslVaryings, BgraArraysErrorsQueriesAndOrderMatchMesa) {
  auto run = [](Backend& b) {
    std::vector<GLint> answers;
    Image img = render(b, 8, 8, [&](const GLApi& gl, int w, int h) {
      pixel_projection(gl, w, h);
      const GLubyte c[4] = {10, 20, 30, 255};
      const float v[8] = {0, 0, 8, 0, 8, 8, 0, 8};
      gl.glVertexAttribPointer(1, GL_BGRA, GL_UNSIGNED_BYTE, GL_FALSE, 0, c);  // not normalized
      answers.push_back(GLint(gl.glGetError()));
      gl.glVertexAttribPointer(1, GL_BGRA, GL_SHORT, GL_TRUE, 0, c);
      answers.push_back(GLint(gl.glGetError()));
      gl.glVertexAttribPointer(1, GL_BGR, GL_UNSIGNED_BYTE, GL_TRUE, 0, c);
      answers.push_back(GLint(gl.glGetError()));
      gl.glVertexAttribPointer(1, GL_BGRA, GL_UNSIGNED_BYTE, GL_TRUE, 0, c);
      answers.push_back(GLint(gl.glGetError()));
      GLint size = 0;
      gl.glGetVertexAttribiv(1, GL_VERTEX_ATTRIB_ARRAY_SIZE, &size);
      answers.push_back(size);
      gl.glColorPointer(GL_BGRA, GL_FLOAT, 0, c);
      answers.push_back(GLint(gl.glGetError()));
      gl.glSecondaryColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, c);
      answers.push_back(GLint(gl.glGetError()));
      gl.glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, c);
      gl.glGetIntegerv(GL_COLOR_ARRAY_SIZE, &size);
      answers.push_back(size);
      gl.glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, &size);
      answers.push_back(size);
      // one colour for all four vertices: stride 0 would step; repeat it
      const GLubyte quad[16] = {10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255, 10, 20, 30, 255};
      gl.glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, quad);
      gl.glVertexPointer(2, GL_FLOAT, 0, v);
      gl.glEnableClientState(GL_VERTEX_ARRAY);
      gl.glEnableClientState(GL_COLOR_ARRAY);
      gl.glDrawArrays(GL_QUADS, 0, 4);
      gl.glDisableClientState(GL_VERTEX_ARRAY);
      gl.glDisableClientState(GL_COLOR_ARRAY);
    });
    return std::make_pair(answers, img);
  };
  auto [ours, ours_img] = run(soft_backend());
  EXPECT_EQ(rgb(pixel(ours_img, 4, 4)), (std::vector<int>{30, 20, 10}));
  EXPECT_EQ(ours[3], GL_NO_ERROR);
  EXPECT_EQ(ours[4], GL_BGRA);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  auto [theirs, theirs_img] = run(*mesa);
  EXPECT_EQ(differences(ours, theirs), "");
  EXPECT_EQ(rgb(pixel(theirs_img, 4, 4)), rgb(pixel(ours_img, 4, 4)));
}

// GL_VERTEX_PROGRAM_POINT_SIZE (gl_PointSize sizes points, the point
// parameters' attenuation skipped) and GL_VERTEX_PROGRAM_TWO_SIDE
// (gl_BackColor on back faces), each on and off, and their enable state.
void program_size_and_sides(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  const char* vs =
      "uniform float size; void main() { gl_Position = ftransform(); gl_PointSize = size;"
      " gl_FrontColor = vec4(1.0, 0.0, 0.0, 1.0); gl_BackColor = vec4(0.0, 0.0, 1.0, 1.0); }";
  const char* fs = "void main() { gl_FragColor = gl_Color; }";
  const GLuint p = link_program(gl, vs, fs);
  gl.glUseProgram(p);
  gl.glUniform1f(gl.glGetUniformLocation(p, "size"), 7.0f);
  answers->push_back(gl.glIsEnabled(GL_VERTEX_PROGRAM_POINT_SIZE));
  const GLfloat att[3] = {0.0f, 0.0f, 4.0f};
  gl.glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  gl.glPointSize(3);
  for (int on = 0; on < 2; ++on) {
    if (on) gl.glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
    gl.glBegin(GL_POINTS);
    gl.glVertex2f(8.5f + 16.0f * on, 8.5f);
    gl.glEnd();
  }
  answers->push_back(gl.glIsEnabled(GL_VERTEX_PROGRAM_POINT_SIZE));
  gl.glPushAttrib(GL_ENABLE_BIT);
  gl.glDisable(GL_VERTEX_PROGRAM_POINT_SIZE);
  gl.glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
  gl.glPopAttrib();
  answers->push_back(gl.glIsEnabled(GL_VERTEX_PROGRAM_POINT_SIZE));
  answers->push_back(gl.glIsEnabled(GL_VERTEX_PROGRAM_TWO_SIDE));
  // clockwise triangles: back faces
  for (int on = 0; on < 2; ++on) {
    if (on) gl.glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    const float x = 4.0f + 16.0f * on;
    gl.glBegin(GL_TRIANGLES);
    gl.glVertex2f(x, 20);
    gl.glVertex2f(x, 30);
    gl.glVertex2f(x + 12, 20);
    gl.glEnd();
  }
  gl.glDisable(GL_VERTEX_PROGRAM_TWO_SIDE);
  gl.glDisable(GL_VERTEX_PROGRAM_POINT_SIZE);
  gl.glUseProgram(0);
  gl.glDeleteProgram(p);
}

TEST(GlslVaryings, ProgramPointSizeAndTwoSidedColoursMatchMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 40, 32, program_size_and_sides);
  EXPECT_EQ(ours.answers, (std::vector<GLint>{GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE}));
  // the point of size 7 reaches x = 24.5 +- 3.5; the other has glPointSize's 3, not attenuated
  EXPECT_EQ(rgb(pixel(ours.img, 27, 8)), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours.img, 9, 8)), (std::vector<int>{255, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours.img, 11, 8)), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(rgb(pixel(ours.img, 6, 22)), (std::vector<int>{255, 0, 0}));  // two-side off: the front colour
  EXPECT_EQ(rgb(pixel(ours.img, 22, 22)), (std::vector<int>{0, 0, 255}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 40, 32, program_size_and_sides);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
  const CompareResult r = compare_color(ours.img, theirs.img);
  EXPECT_EQ(r.raw_mismatches, 0) << failing_pixels(ours.img, theirs.img, r);
}

}  // namespace
