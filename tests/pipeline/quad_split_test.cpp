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
  ArraysBesideAClippedQuad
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
  }
  return "?";
}

// the quad, then one partly right of the window (x up to 40 of 32)
const GLfloat kPos[] = {4, 4, 28, 4, 28, 28, 4, 28, 30, 10, 40, 10, 40, 20, 30, 20};
const GLfloat kCol[] = {1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1};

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
                     QuadPath::ArraysBesideAClippedQuad}) {
    const Image ours = render_quad(soft_backend(), p), theirs = render_quad(*mesa, p);
    const CompareResult c = compare_color(ours, theirs);
    EXPECT_EQ(c.mismatches, 0) << name(p) << ": " << c.raw_mismatches << " px over the tolerance, centre soft "
                               << int(pixel(ours, 16, 16)[0]) << " Mesa " << int(pixel(theirs, 16, 16)[0]);
  }
}

}  // namespace
