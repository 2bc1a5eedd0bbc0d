// Display lists: the same commands direct and through a list give identical
// buffers; compile-time copies (pointer data, unpack state, client arrays);
// immediate commands; nesting; glCallLists types; errors and queries.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <vector>

#include "soft_context.h"

namespace {

// A lit, textured, fogged little scene exercising many listable commands.
void commands() {
  static const GLfloat light_pos[4] = {1, 2, 3, 0}, mat[4] = {0.9f, 0.4f, 0.2f, 1}, fog_c[4] = {0.1f, 0.2f, 0.3f, 1};
  static const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1f, -0.05f, 0, 1};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.2f, 0.1f, 0.0f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2);
  glFogf(GL_FOG_END, 8);
  glFogfv(GL_FOG_COLOR, fog_c);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glMultMatrixf(m);
  glTranslatef(0, 0, -4);
  glRotatef(30, 1, 1, 0);
  glPushMatrix();
  glScalef(1.5f, 1, 1);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 8; ++i) {
    float x = -1 + i * 0.25f;
    glNormal3f(0, 0.3f * x, 1);
    glColor3f(0.5f + 0.5f * x, 0.5f, 0.2f);
    glTexCoord2f(x, 0);
    glVertex3f(x, -1, 0.2f * x);
    glTexCoord2f(x, 1);
    glVertex3f(x, 1, -0.2f * x);
  }
  glEnd();
  glPopMatrix();
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glColor3f(1, 1, 0);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

void upload_texture() {
  GLubyte img[4 * 4 * 3];
  for (int i = 0; i < 48; ++i) img[i] = GLubyte(i * 5);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
}

std::vector<uint8_t> render(const std::function<void()>& fn) {
  SoftContext sc(48, 48);
  fn();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glFinish();  // OSMesa: rendering reaches the buffer by glFinish/glFlush
  return sc.buf;
}

TEST(DisplayList, CompileAndCallEqualsDirect) {
  auto direct = render([] {
    upload_texture();
    commands();
  });
  auto compiled = render([] {
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    upload_texture();
    commands();
    glEndList();
    std::vector<uint8_t> before(48 * 48 * 4);
    glCallList(l);
  });
  auto compile_exec = render([] {
    glNewList(5, GL_COMPILE_AND_EXECUTE);
    upload_texture();
    commands();
    glEndList();
  });
  auto twice = render([] {
    glNewList(5, GL_COMPILE);
    upload_texture();
    commands();
    glEndList();
    glCallList(5);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(5);
  });
  EXPECT_EQ(direct, compiled);
  EXPECT_EQ(direct, compile_exec);
  EXPECT_EQ(direct, twice);
}

TEST(DisplayList, CompileModeDoesNotExecute) {
  SoftContext sc(4, 4);
  sc.ortho_pixels();
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 4, 4);
  glEnable(GL_BLEND);
  glEndList();
  glFinish();
  EXPECT_EQ(sc.pixel(1, 1)[0], 0);
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  glFinish();
  EXPECT_EQ(c[1], 1.0f);  // still white
  glCallList(1);
  glFinish();
  EXPECT_EQ(sc.pixel(1, 1)[0], 255);
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
}

TEST(DisplayList, DataCopiedAtCompileTime) {
  SoftContext sc(4, 4);
  sc.ortho_pixels();
  GLfloat colour[4] = {0, 1, 0, 1};
  GLfloat verts[8] = {0, 0, 4, 0, 4, 4, 0, 4};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glNewList(1, GL_COMPILE);
  glColor4fv(colour);
  glDrawArrays(GL_QUADS, 0, 4);  // arrays dereferenced now
  glEndList();
  colour[0] = 1;
  verts[2] = verts[4] = 1;  // shrink the client array: the list must not see it
  glDisableClientState(GL_VERTEX_ARRAY);
  glCallList(1);
  glFinish();
  EXPECT_EQ(sc.pixel(3, 3)[0], 0);
  EXPECT_EQ(sc.pixel(3, 3)[1], 255);
  // glTexImage2D: the unpack state of compile time applies; glPixelStorei itself is not compiled
  const GLubyte img[8] = {0, 0, 0, 0, 200, 0, 0, 0};  // with alignment 4, texel 1 starts at byte 4
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glNewList(2, GL_COMPILE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // executed immediately
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  glEndList();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glCallList(2);
  GLubyte out[2];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, out);
  glFinish();
  EXPECT_EQ(out[1], 200);
  GLint v = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
  glFinish();
  EXPECT_EQ(v, 1);  // the caller's state, untouched by the list
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(DisplayList, ImmediateCommandsAndQueries) {
  SoftContext sc;
  glNewList(7, GL_COMPILE);
  GLint v = 0;
  glGetIntegerv(GL_LIST_INDEX, &v);
  EXPECT_EQ(v, 7);
  glGetIntegerv(GL_LIST_MODE, &v);
  EXPECT_EQ(v, GL_COMPILE);
  GLuint t = 0;
  glGenTextures(1, &t);  // executed, not compiled
  EXPECT_NE(t, 0u);
  EXPECT_TRUE(glIsList(7) == GL_FALSE);  // defined only at glEndList
  glEndList();
  EXPECT_TRUE(glIsList(7));
  glGetIntegerv(GL_LIST_INDEX, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_MAX_LIST_NESTING, &v);
  EXPECT_GE(v, 64);
  GLuint base = glGenLists(3);
  EXPECT_TRUE(glIsList(base) && glIsList(base + 2));
  glDeleteLists(base, 3);
  EXPECT_FALSE(glIsList(base + 1));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// glGenLists gives the names after the highest in use (as Mesa does); only
// past 2^32 - 1 does it look for a free block from 1.
TEST(DisplayList, GenListsGivesTheNamesAfterTheHighest) {
  SoftContext sc;
  EXPECT_EQ(glGenLists(3), 1u);
  EXPECT_EQ(glGenLists(1), 4u);
  glDeleteLists(2, 1);
  EXPECT_EQ(glGenLists(1), 5u);  // 2 is free, but 5 follows the highest
  glNewList(0xFFFFFFF0u, GL_COMPILE);
  glEndList();
  EXPECT_EQ(glGenLists(15), 0xFFFFFFF1u);  // up to 2^32 - 1
  EXPECT_EQ(glGenLists(1), 2u);            // nothing above: the first free name from 1
  EXPECT_EQ(glGenLists(2), 6u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(DisplayList, Errors) {
  SoftContext sc;
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glNewList(1, GL_FILL);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glNewList(1, GL_COMPILE);
  glNewList(2, GL_COMPILE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glEnable(GL_LINE);  // compiled: the error comes when the list runs
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glEndList();
  glCallList(1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGenLists(-1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glCallLists(1, GL_DOUBLE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCallList(12345);  // undefined lists are ignored
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(DisplayList, NestingCallListsAndBase) {
  SoftContext sc;
  // list 10 increments the modelview x translation by 1; list 11 calls it twice
  glNewList(10, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glEndList();
  glNewList(11, GL_COMPILE);
  glCallList(10);
  glCallList(10);
  glEndList();
  glNewList(12, GL_COMPILE);
  glCallList(12);  // recursive: stops at the nesting limit
  glTranslatef(0, 1, 0);
  glEndList();
  auto tx = [] {
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    return std::make_pair(m[12], m[13]);
  };
  glCallList(11);
  EXPECT_EQ(tx().first, 2.0f);
  glLoadIdentity();
  glListBase(10);
  const GLubyte u8[3] = {0, 1, 0};
  glCallLists(3, GL_UNSIGNED_BYTE, u8);
  EXPECT_EQ(tx().first, 4.0f);
  glLoadIdentity();
  const GLubyte two[4] = {0, 0, 0, 1};  // GL_2_BYTES: 0, 1
  glCallLists(2, GL_2_BYTES, two);
  EXPECT_EQ(tx().first, 3.0f);
  glLoadIdentity();
  const GLfloat fl[1] = {1.0f};
  glCallLists(1, GL_FLOAT, fl);
  EXPECT_EQ(tx().first, 2.0f);
  glLoadIdentity();
  glListBase(0);
  glCallList(12);
  EXPECT_EQ(tx().second, 64.0f);  // one translation per nesting level
  GLint v = 0;
  glPushAttrib(GL_LIST_BIT);
  glListBase(99);
  glPopAttrib();
  glGetIntegerv(GL_LIST_BASE, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
