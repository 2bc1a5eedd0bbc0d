// Commands between glBegin and glEnd, issued directly and run from display
// lists, against Mesa (what piglit's gl-1.0-beginend-coverage probes): the
// client-state commands, whose error there the spec leaves open ("may or may
// not be generated", GL 2.1 2.8) and Mesa raises; glBitmap, glDrawPixels and
// glPixelMapuiv compiled into a list and executed inside glBegin; glBegin's
// GL_INVALID_OPERATION before a bad parameter's GL_INVALID_ENUM.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

struct Probe {
  const char* what;
  std::function<void(const GLApi&)> call;
  bool client = false;  // a client-state command: never compiled into a list
};

// Each probe: glBegin; call; glEnd; then in a GL_COMPILE list run by
// glCallList inside glBegin, then in a GL_COMPILE_AND_EXECUTE list: the
// glGetError of each of the three.
std::vector<GLint> begin_end_errors(Backend& b, const std::vector<Probe>& probes) {
  std::vector<GLint> out;
  std::vector<uint8_t> buf(8 * 8 * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, 8, 8)) return out;
  const GLApi& gl = b.gl;
  gl.glRasterPos2f(0, 0);
  for (const Probe& p : probes) {
    gl.glBegin(GL_POINTS);
    p.call(gl);
    gl.glEnd();
    out.push_back(GLint(gl.glGetError()));
    const GLuint list = gl.glGenLists(1);
    gl.glNewList(list, GL_COMPILE);
    p.call(gl);
    gl.glEndList();
    out.push_back(GLint(gl.glGetError()));
    gl.glBegin(GL_POINTS);
    gl.glCallList(list);
    gl.glEnd();
    out.push_back(GLint(gl.glGetError()));
    gl.glNewList(list, GL_COMPILE_AND_EXECUTE);
    gl.glBegin(GL_POINTS);
    p.call(gl);
    gl.glEnd();
    gl.glEndList();
    out.push_back(GLint(gl.glGetError()));
    gl.glDeleteLists(list, 1);
  }
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return out;
}

TEST(BeginEndErrors, ClientStateListedPixelCommandsAndErrorOrderMatchMesa) {
  static const GLfloat v4[4] = {0, 0, 0, 0};
  static const GLubyte bits[4] = {0xFF, 0, 0, 0};
  static const GLuint map1[1] = {0};
  const std::vector<Probe> probes = {
      {"glVertexPointer", [](const GLApi& gl) { gl.glVertexPointer(4, GL_FLOAT, 0, v4); }, true},
      {"glColorPointer", [](const GLApi& gl) { gl.glColorPointer(4, GL_FLOAT, 0, v4); }, true},
      {"glTexCoordPointer", [](const GLApi& gl) { gl.glTexCoordPointer(4, GL_FLOAT, 0, v4); }, true},
      {"glNormalPointer", [](const GLApi& gl) { gl.glNormalPointer(GL_FLOAT, 0, v4); }, true},
      {"glIndexPointer bad type", [](const GLApi& gl) { gl.glIndexPointer(GL_BYTE, 0, v4); }, true},
      {"glEdgeFlagPointer", [](const GLApi& gl) { gl.glEdgeFlagPointer(0, v4); }, true},
      {"glEnableClientState", [](const GLApi& gl) { gl.glEnableClientState(GL_VERTEX_ARRAY); }, true},
      {"glDisableClientState", [](const GLApi& gl) { gl.glDisableClientState(GL_VERTEX_ARRAY); }, true},
      {"glPush/PopClientAttrib",
       [](const GLApi& gl) {
         gl.glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
         gl.glPopClientAttrib();
       },
       true},
      {"glBitmap", [](const GLApi& gl) { gl.glBitmap(1, 1, 0, 0, 0, 0, bits); }},
      {"glDrawPixels", [](const GLApi& gl) { gl.glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, v4); }},
      {"glPixelMapuiv", [](const GLApi& gl) { gl.glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 1, map1); }},
      {"glTexGeni vector pname", [](const GLApi& gl) { gl.glTexGeni(GL_S, GL_OBJECT_PLANE, 0); }},
      {"glTexGeni mode", [](const GLApi& gl) { gl.glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); }},
      {"glTexParameteri border",
       [](const GLApi& gl) { gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0); }},
  };
  const std::vector<GLint> ours = begin_end_errors(soft_backend(), probes);
  ASSERT_EQ(ours.size(), probes.size() * 4);
  for (size_t i = 0; i < probes.size(); ++i) {
    // inside glBegin: GL_INVALID_OPERATION, directly and from a list; a
    // client-state command is executed at once while a list compiles, and
    // raises nothing then (as in Mesa), so its list adds nothing
    EXPECT_EQ(ours[i * 4], GL_INVALID_OPERATION) << probes[i].what;
    EXPECT_EQ(ours[i * 4 + 2], probes[i].client ? GL_NO_ERROR : GL_INVALID_OPERATION) << probes[i].what;
    const GLenum compiling = std::string(probes[i].what) == "glIndexPointer bad type" ? GL_INVALID_ENUM : GL_NO_ERROR;
    EXPECT_EQ(ours[i * 4 + 3], probes[i].client ? compiling : GL_INVALID_OPERATION) << probes[i].what;
  }
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const std::vector<GLint> theirs = begin_end_errors(*mesa, probes);
  ASSERT_EQ(theirs.size(), ours.size());
  const char* step[4] = {"in glBegin", "compiled", "list run in glBegin", "compile-and-execute in glBegin"};
  for (size_t i = 0; i < ours.size(); ++i) {
    // glTexParameteri(GL_TEXTURE_BORDER_COLOR) and glTexGeni(GL_OBJECT_PLANE)
    // outside glBegin: the scalar forms of vector parameters, which Mesa
    // takes; soft keeps the spec's GL_INVALID_ENUM (pipeline/README.md)
    const std::string what = probes[i / 4].what;
    if (i % 4 == 1 && (what == "glTexGeni vector pname" || what == "glTexParameteri border")) continue;
    EXPECT_EQ(ours[i], theirs[i]) << what << ", " << step[i % 4];
  }
}

// A glDrawArrays or glDrawElements compiled into a list and the list run
// inside glBegin/glEnd: GL_INVALID_OPERATION, nothing drawn, the vertices
// beside it in the list still part of the open primitive (piglit's
// dlist-beginend).
void listed_draw_in_begin(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  const float v[8] = {0, 0, float(w), 0, float(w), float(h), 0, float(h)};
  const GLubyte idx[4] = {0, 1, 2, 3};
  gl.glVertexPointer(2, GL_FLOAT, 0, v);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  for (int elements = 0; elements < 2; ++elements) {
    gl.glClear(GL_COLOR_BUFFER_BIT);
    const GLuint list = gl.glGenLists(1);
    gl.glNewList(list, GL_COMPILE);
    gl.glColor3f(0, 1, 0);
    for (int i = 0; i < 4; ++i) gl.glVertex2f(v[2 * i], v[2 * i + 1]);
    gl.glColor3f(1, 0, 0);
    if (elements) gl.glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx);
    else gl.glDrawArrays(GL_QUADS, 0, 4);
    gl.glEndList();
    gl.glBegin(GL_QUADS);
    gl.glCallList(list);
    gl.glEnd();
    answers->push_back(GLint(gl.glGetError()));
    GLubyte px[4] = {0, 0, 0, 0};
    gl.glReadPixels(w / 2, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    answers->push_back(px[0]);
    answers->push_back(px[1]);
    // run outside glBegin the same list draws its arrays
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glCallList(list);
    answers->push_back(GLint(gl.glGetError()));
    gl.glReadPixels(w / 2, h / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    answers->push_back(px[0]);
    gl.glDeleteLists(list, 1);
  }
  gl.glDisableClientState(GL_VERTEX_ARRAY);
}

TEST(BeginEndErrors, ListedDrawsRunInsideBeginRaiseAndDrawNothingAsMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 16, 16, listed_draw_in_begin);
  EXPECT_EQ(ours.answers, (std::vector<GLint>{GL_INVALID_OPERATION, 0, 255, GL_NO_ERROR, 255, GL_INVALID_OPERATION, 0,
                                              255, GL_NO_ERROR, 255}));
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  const SceneRun theirs = render_with_answers(*mesa, 16, 16, listed_draw_in_begin);
  EXPECT_EQ(differences(ours.answers, theirs.answers), "");
}

}  // namespace
