// Which diagonal a smooth-shaded GL_QUADS quad is split along, against
// Mesa's: GL 2.1 section 3.5.1 asks only for a convex combination of the
// vertices' values over a polygon of more than three edges, and Mesa 22
// draws an unclipped quad of glBegin/glEnd or glDrawArrays as (a, b, c),
// (a, c, d), but one run from a display list as (a, b, d), (b, c, d) (the
// list stores its quads as triangles). A quad with red and blue at a and c
// and black at b and d shows the diagonal: purple along a-c, black along
// b-d. xscreensaver's pipes draws its elbows as lit quads in lists, and its
// highlights differed by up to 25/255 before soft split them as Mesa does.
// A glBegin/glEnd or draw command of quads of which one vertex lies outside
// the clip volume goes through Mesa's clipping stage whole: every quad of
// it, inside ones too, is split along b-d (piglit's quad-invariance).
#include <gtest/gtest.h>

#include <string>

#include "backend.h"
#include "gl_api.h"
#include "image_compare.h"

namespace {

enum class QuadPath {
  Immediate,
  Arrays,
  CalledList,
  ArraysInCalledList,
  CompileAndExecute,
  CalledListOfLines,
  ImmediateBesideAClippedQuad,
  ArraysBesideAClippedQuad,
  Elements,
  ElementsInCalledList
};

const char* name(QuadPath p) {
  switch (p) {
    case QuadPath::Immediate: return "immediate";
    case QuadPath::Arrays: return "glDrawArrays";
    case QuadPath::CalledList: return "glCallList of glBegin/glEnd";
    case QuadPath::ArraysInCalledList: return "glCallList of glDrawArrays";
    case QuadPath::CompileAndExecute: return "GL_COMPILE_AND_EXECUTE";
    case QuadPath::CalledListOfLines: return "glCallList, GL_LINE polygon mode";
    case QuadPath::ImmediateBesideAClippedQuad: return "glBegin/glEnd with a quad partly outside";
    case QuadPath::ArraysBesideAClippedQuad: return "glDrawArrays with a quad partly outside";
    case QuadPath::Elements: return "glDrawElements";
    case QuadPath::ElementsInCalledList: return "glCallList of glDrawElements";
  }
  return "?";
}

// the quad, then one partly right of the window (x up to 40 of 32)
const GLfloat kPos[] = {4, 4, 28, 4, 28, 28, 4, 28, 30, 10, 40, 10, 40, 20, 30, 20};
const GLfloat kCol[] = {1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1};

const GLubyte kQuadIndices[] = {0, 1, 2, 3};

void quad(const GLApi& gl, int quads = 1) {
  gl.glBegin(GL_QUADS);
  for (int i = 0; i < 4 * quads; ++i) {
    gl.glColor4fv(kCol + 4 * i);
    gl.glVertex2fv(kPos + 2 * i);
  }
  gl.glEnd();
}

void quad_scene(const GLApi& gl, int w, int h, QuadPath path) {
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glShadeModel(GL_SMOOTH);
  gl.glVertexPointer(2, GL_FLOAT, 0, kPos);
  gl.glColorPointer(4, GL_FLOAT, 0, kCol);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);
  const GLuint list = gl.glGenLists(1);
  switch (path) {
    case QuadPath::Immediate: quad(gl); break;
    case QuadPath::Arrays: gl.glDrawArrays(GL_QUADS, 0, 4); break;
    case QuadPath::ImmediateBesideAClippedQuad: quad(gl, 2); break;
    case QuadPath::ArraysBesideAClippedQuad: gl.glDrawArrays(GL_QUADS, 0, 8); break;
    case QuadPath::Elements: gl.glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, kQuadIndices); break;
    case QuadPath::ElementsInCalledList:
      gl.glNewList(list, GL_COMPILE);
      gl.glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, kQuadIndices);
      gl.glEndList();
      gl.glCallList(list);
      break;
    case QuadPath::CalledList:
    case QuadPath::CalledListOfLines:
      gl.glNewList(list, GL_COMPILE);
      quad(gl);
      gl.glEndList();
      if (path == QuadPath::CalledListOfLines) gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      gl.glCallList(list);
      break;
    case QuadPath::ArraysInCalledList:
      gl.glNewList(list, GL_COMPILE);
      gl.glDrawArrays(GL_QUADS, 0, 4);
      gl.glEndList();
      gl.glCallList(list);
      break;
    case QuadPath::CompileAndExecute:
      gl.glNewList(list, GL_COMPILE_AND_EXECUTE);
      quad(gl);
      gl.glEndList();
      break;
  }
  gl.glDeleteLists(list, 1);
}

Image render_quad(Backend& b, QuadPath path) {
  return render(b, 32, 32, [path](const GLApi& gl, int w, int h) { quad_scene(gl, w, h, path); });
}

TEST(QuadSplit, CalledListsSplitAlongTheSecondDiagonal) {
  // soft alone: the centre is purple where the quad is split along a-c,
  // nearly black along b-d
  for (QuadPath p : {QuadPath::Immediate, QuadPath::Arrays, QuadPath::CompileAndExecute}) {
    const Image img = render_quad(soft_backend(), p);
    EXPECT_GT(pixel(img, 16, 16)[0], 100) << name(p);
  }
  for (QuadPath p : {QuadPath::CalledList, QuadPath::ArraysInCalledList, QuadPath::ImmediateBesideAClippedQuad,
                     QuadPath::ArraysBesideAClippedQuad}) {
    const Image img = render_quad(soft_backend(), p);
    EXPECT_LT(pixel(img, 16, 16)[0], 20) << name(p);
  }
  // in GL_LINE mode the diagonal is no edge: only the outline is drawn
  const Image lines = render_quad(soft_backend(), QuadPath::CalledListOfLines);
  EXPECT_EQ(rgb(pixel(lines, 16, 16)), (std::vector<int>{0, 0, 0}));
}

TEST(QuadSplit, MatchesMesaOnEveryPath) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  for (QuadPath p : {QuadPath::Immediate, QuadPath::Arrays, QuadPath::CalledList, QuadPath::ArraysInCalledList,
                     QuadPath::CompileAndExecute, QuadPath::CalledListOfLines, QuadPath::ImmediateBesideAClippedQuad,
                     QuadPath::ArraysBesideAClippedQuad, QuadPath::Elements, QuadPath::ElementsInCalledList}) {
    const Image ours = render_quad(soft_backend(), p), theirs = render_quad(*mesa, p);
    const CompareResult c = compare_color(ours, theirs);
    EXPECT_EQ(c.mismatches, 0) << name(p) << ": " << c.raw_mismatches << " px over the tolerance, centre soft "
                               << int(pixel(ours, 16, 16)[0]) << " Mesa " << int(pixel(theirs, 16, 16)[0]);
  }
}

}  // namespace

namespace {

// Quad strips and polygons of smoothly shaded vertices, drawn immediately,
// from arrays and from indices: how each is split into triangles shows in
// the interpolated colours.
void strip_and_polygon_scene(const GLApi& gl, int w, int h, GLenum mode, int path) {
  static const GLfloat strip[] = {4, 4, 4, 28, 16, 4, 16, 28, 28, 4, 28, 28};
  static const GLfloat polygon[] = {16, 2, 30, 10, 26, 28, 6, 28, 2, 10};
  static const GLfloat colors[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1};
  static const GLubyte indices[] = {0, 1, 2, 3, 4, 5};
  const GLfloat* pos = mode == GL_QUAD_STRIP ? strip : polygon;
  const int n = mode == GL_QUAD_STRIP ? 6 : 5;
  pixel_projection(gl, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glShadeModel(GL_SMOOTH);
  gl.glVertexPointer(2, GL_FLOAT, 0, pos);
  gl.glColorPointer(3, GL_FLOAT, 0, colors);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);
  if (path == 0) {
    gl.glBegin(mode);
    for (int i = 0; i < n; ++i) {
      gl.glColor3fv(colors + 3 * i);
      gl.glVertex2fv(pos + 2 * i);
    }
    gl.glEnd();
  } else if (path == 1) {
    gl.glDrawArrays(mode, 0, n);
  } else {
    gl.glDrawElements(mode, n, GL_UNSIGNED_BYTE, indices);
  }
}

TEST(QuadSplit, QuadStripsAndPolygonsMatchMesaOnEveryPath) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  static const char* const paths[] = {"glBegin/glEnd", "glDrawArrays", "glDrawElements"};
  for (GLenum mode : {GL_QUAD_STRIP, GL_POLYGON})
    for (int path = 0; path < 3; ++path) {
      auto scene = [&](const GLApi& gl, int w, int h) { strip_and_polygon_scene(gl, w, h, mode, path); };
      const Image ours = render(soft_backend(), 32, 32, scene), theirs = render(*mesa, 32, 32, scene);
      const CompareResult c = compare_color(ours, theirs);
      EXPECT_EQ(c.mismatches, 0) << (mode == GL_QUAD_STRIP ? "quad strip, " : "polygon, ") << paths[path] << ": "
                                 << c.raw_mismatches << " px over the tolerance";
    }
}

}  // namespace
