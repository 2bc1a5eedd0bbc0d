// ARB/EXT_provoking_vertex: which vertex's colour a flat-shaded primitive
// takes, for each of the ten glBegin modes under both conventions, drawn
// immediately, from arrays and from a display list, against Mesa's pixels;
// and the extension's state and errors against Mesa's answers. Every vertex
// has its own colour, so a primitive's colour names its provoking vertex.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

const GLenum kModes[] = {GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP,  GL_TRIANGLES, GL_TRIANGLE_STRIP,
                         GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};
enum class Path { Immediate, Arrays, List };

// Eight vertices on two rows (a zig-zag, so strips and fans make several
// primitives), each with its own colour.
constexpr int kVerts = 8;
const GLfloat kPos[kVerts * 2] = {4, 4, 12, 28, 20, 4, 28, 28, 36, 4, 44, 28, 52, 4, 60, 28};
const GLfloat kFanPos[kVerts * 2] = {32, 4, 60, 8, 60, 30, 40, 30, 24, 30, 4, 30, 4, 8, 20, 4};
const GLfloat kQuadPos[kVerts * 2] = {4, 4, 28, 4, 28, 28, 4, 28, 36, 4, 60, 4, 60, 28, 36, 28};
const GLfloat kQuadStripPos[kVerts * 2] = {4, 4, 4, 28, 20, 4, 20, 28, 40, 4, 40, 28, 60, 4, 60, 28};
const GLubyte kCol[kVerts * 3] = {255, 0, 0,   0, 255, 0,   0,   0,  255, 255, 255, 0,
                                  255, 0, 255, 0, 255, 255, 128, 64, 0,   255, 255, 255};

const GLfloat* positions(GLenum mode) {
  switch (mode) {
    case GL_TRIANGLE_FAN:
    case GL_POLYGON: return kFanPos;
    case GL_QUADS: return kQuadPos;
    case GL_QUAD_STRIP: return kQuadStripPos;
    default: return kPos;
  }
}

void scene(const GLApi& gl, int w, int h, GLenum mode, GLenum convention, Path path) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glShadeModel(GL_FLAT);
  const GLfloat* pos = positions(mode);
  const GLuint list = gl.glGenLists(1);
  if (path == Path::List) {
    gl.glNewList(list, GL_COMPILE);
    gl.glProvokingVertex(convention);
  } else {
    gl.glProvokingVertex(convention);
  }
  if (path == Path::Arrays) {
    gl.glVertexPointer(2, GL_FLOAT, 0, pos);
    gl.glColorPointer(3, GL_UNSIGNED_BYTE, 0, kCol);
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glEnableClientState(GL_COLOR_ARRAY);
    gl.glDrawArrays(mode, 0, kVerts);
    gl.glDisableClientState(GL_VERTEX_ARRAY);
    gl.glDisableClientState(GL_COLOR_ARRAY);
  } else {
    gl.glBegin(mode);
    for (int i = 0; i < kVerts; ++i) {
      gl.glColor3ubv(kCol + 3 * i);
      gl.glVertex2fv(pos + 2 * i);
    }
    gl.glEnd();
  }
  if (path == Path::List) {
    gl.glEndList();
    gl.glCallList(list);
  }
  gl.glDeleteLists(list, 1);
}

std::string describe(GLenum mode, GLenum convention, Path path) {
  static const char* const modes[] = {"points",         "lines",        "line strip", "line loop",  "triangles",
                                      "triangle strip", "triangle fan", "quads",      "quad strip", "polygon"};
  return std::string(modes[mode]) + (convention == GL_FIRST_VERTEX_CONVENTION ? ", first" : ", last") +
         (path == Path::Immediate ? ", glBegin/glEnd"
          : path == Path::Arrays  ? ", glDrawArrays"
                                  : ", display list");
}

TEST(ProvokingVertex, FlatColoursMatchMesaForEveryModeAndConvention) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  int first_differs_from_last = 0;
  for (GLenum mode : kModes)
    for (Path path : {Path::Immediate, Path::Arrays, Path::List}) {
      Image by_convention[2];
      for (GLenum convention : {GL_FIRST_VERTEX_CONVENTION, GL_LAST_VERTEX_CONVENTION}) {
        auto draw = [&](const GLApi& gl, int w, int h) { scene(gl, w, h, mode, convention, path); };
        const Image ours = render(soft_backend(), 64, 32, draw), theirs = render(*mesa, 64, 32, draw);
        const CompareResult c = compare_color(ours, theirs);
        EXPECT_EQ(c.raw_mismatches, 0) << describe(mode, convention, path);
        by_convention[convention == GL_FIRST_VERTEX_CONVENTION ? 0 : 1] = ours;
      }
      if (by_convention[0].rgba != by_convention[1].rgba) ++first_differs_from_last;
    }
  // lines, strips, loops, triangles and fans change colour with the
  // convention (6 modes x 3 paths); quads and polygons do not
  EXPECT_EQ(first_differs_from_last, 18);
}

void state_scene(const GLApi& gl, int, int, std::vector<GLint>* answers) {
  auto get = [&](GLenum pname) {
    GLint v = -1;
    gl.glGetIntegerv(pname, &v);
    answers->push_back(v);
    answers->push_back(static_cast<GLint>(gl.glGetError()));
  };
  get(GL_PROVOKING_VERTEX);
  get(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION);
  gl.glProvokingVertex(GL_TRIANGLES);  // GL_INVALID_ENUM
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  gl.glBegin(GL_TRIANGLES);
  gl.glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);  // GL_INVALID_OPERATION
  gl.glEnd();
  answers->push_back(static_cast<GLint>(gl.glGetError()));
  get(GL_PROVOKING_VERTEX);
  const GLuint list = gl.glGenLists(1);
  gl.glNewList(list, GL_COMPILE);
  gl.glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);  // compiled, not executed
  gl.glEndList();
  get(GL_PROVOKING_VERTEX);
  gl.glCallList(list);
  get(GL_PROVOKING_VERTEX);
  gl.glDeleteLists(list, 1);
  gl.glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
  get(GL_PROVOKING_VERTEX);
}

TEST(ProvokingVertex, StateAndErrorsMatchMesa) {
  const SceneRun ours = render_with_answers(soft_backend(), 8, 8, state_scene);
  const std::vector<GLint> expected = {GL_LAST_VERTEX_CONVENTION,
                                       0,
                                       GL_FALSE,
                                       0,
                                       GL_INVALID_ENUM,
                                       GL_INVALID_OPERATION,
                                       GL_LAST_VERTEX_CONVENTION,
                                       0,
                                       GL_LAST_VERTEX_CONVENTION,
                                       0,
                                       GL_FIRST_VERTEX_CONVENTION,
                                       0,
                                       GL_LAST_VERTEX_CONVENTION,
                                       0};
  EXPECT_EQ(ours.answers, expected);
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  EXPECT_EQ(render_with_answers(*mesa, 8, 8, state_scene).answers, ours.answers);
}

}  // namespace
