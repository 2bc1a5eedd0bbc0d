// glGet* initial values and conversions, glPushAttrib/glPopAttrib,
// glPushClientAttrib, glGetString, softgl_get_proc_address.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cstring>
#include <string>
#include <vector>

namespace {

class State : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 8, 6));
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  GLint geti(GLenum p) {
    GLint v[16] = {};
    glGetIntegerv(p, v);
    return v[0];
  }
  std::vector<uint8_t> buf = std::vector<uint8_t>(8 * 6 * 4);
  OSMesaContext ctx = nullptr;
};

TEST_F(State, InitialValues) {
  struct Row {
    GLenum pname;
    GLint value;
  } rows[] = {
      {GL_MATRIX_MODE, GL_MODELVIEW},
      {GL_SHADE_MODEL, GL_SMOOTH},
      {GL_CULL_FACE_MODE, GL_BACK},
      {GL_FRONT_FACE, GL_CCW},
      {GL_DEPTH_FUNC, GL_LESS},
      {GL_DEPTH_WRITEMASK, 1},
      {GL_STENCIL_FUNC, GL_ALWAYS},
      {GL_STENCIL_VALUE_MASK, 0xFF},  // the 8-bit stencil buffer's all ones, as Mesa answers
      {GL_STENCIL_WRITEMASK, 0xFF},
      {GL_STENCIL_BACK_VALUE_MASK, 0xFF},
      {GL_STENCIL_BACK_WRITEMASK, 0xFF},
      {GL_STENCIL_FAIL, GL_KEEP},
      {GL_STENCIL_BACK_FUNC, GL_ALWAYS},
      {GL_BLEND_SRC, GL_ONE},
      {GL_BLEND_DST, GL_ZERO},
      {GL_BLEND_EQUATION, GL_FUNC_ADD},
      {GL_LOGIC_OP_MODE, GL_COPY},
      {GL_ALPHA_TEST_FUNC, GL_ALWAYS},
      {GL_DRAW_BUFFER, GL_BACK},
      {GL_READ_BUFFER, GL_BACK},
      {GL_DOUBLEBUFFER, 1},
      {GL_RED_BITS, 8},
      {GL_ALPHA_BITS, 8},
      {GL_DEPTH_BITS, 24},
      {GL_STENCIL_BITS, 8},
      {GL_ACCUM_RED_BITS, 16},
      {GL_MAX_LIGHTS, 8},
      {GL_MAX_CLIP_PLANES, 8},
      {GL_MAX_MODELVIEW_STACK_DEPTH, 32},
      {GL_MAX_PROJECTION_STACK_DEPTH, 4},
      {GL_MAX_TEXTURE_STACK_DEPTH, 4},
      {GL_MAX_ATTRIB_STACK_DEPTH, 16},
      {GL_MODELVIEW_STACK_DEPTH, 1},
      {GL_SUBPIXEL_BITS, 8},
      {GL_LINE_STIPPLE_PATTERN, 0xFFFF},
      {GL_LINE_STIPPLE_REPEAT, 1},
      {GL_PACK_ALIGNMENT, 4},
      {GL_UNPACK_ALIGNMENT, 4},
      {GL_COLOR_MATERIAL_FACE, GL_FRONT_AND_BACK},
      {GL_COLOR_MATERIAL_PARAMETER, GL_AMBIENT_AND_DIFFUSE},
      {GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR},
      {GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE},
      {GL_ACTIVE_TEXTURE, GL_TEXTURE0},
      {GL_MAX_TEXTURE_UNITS, 8},
      {GL_VERTEX_ARRAY_SIZE, 4},
      {GL_VERTEX_ARRAY_TYPE, GL_FLOAT},
      {GL_NORMAL_ARRAY_TYPE, GL_FLOAT},
      {GL_COLOR_ARRAY_SIZE, 4},
  };
  for (const Row& r : rows) EXPECT_EQ(geti(r.pname), r.value) << std::hex << "pname 0x" << r.pname;
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 8);
  EXPECT_EQ(vp[3], 6);
  glGetIntegerv(GL_SCISSOR_BOX, vp);
  EXPECT_EQ(vp[2], 8);
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, c);
  EXPECT_FLOAT_EQ(c[0], 0.2f);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 1.0f);
  EXPECT_EQ(m[1], 0.0f);
  GLboolean e = GL_TRUE;
  glGetBooleanv(GL_DEPTH_TEST, &e);
  EXPECT_EQ(e, GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  GLfloat l[4];
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, l);
  EXPECT_EQ(l[0], 1.0f);
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, l);
  EXPECT_EQ(l[0], 0.0f);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, l);
  EXPECT_FLOAT_EQ(l[0], 0.8f);
}

TEST_F(State, IntegerConversionOfColors) {
  glClearColor(1, 0, 0.5f, 0);
  GLint v[4];
  glGetIntegerv(GL_COLOR_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 2147483647);
  EXPECT_EQ(v[1], 0);  // (0 * (2^32-1) - 1) / 2 truncated toward zero
  GLdouble d[4];
  glGetDoublev(GL_COLOR_CLEAR_VALUE, d);
  EXPECT_DOUBLE_EQ(d[2], 0.5);
}

TEST_F(State, LightPositionStoredInEyeCoordinates) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  GLfloat p[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, p);
  GLfloat q[4];
  glGetLightfv(GL_LIGHT0, GL_POSITION, q);
  EXPECT_FLOAT_EQ(q[0], 2);
  EXPECT_FLOAT_EQ(q[1], 3);
  EXPECT_FLOAT_EQ(q[2], 4);
  GLdouble eq[4] = {0, 1, 0, 0};
  glClipPlane(GL_CLIP_PLANE0, eq);
  GLdouble out[4];
  glGetClipPlane(GL_CLIP_PLANE0, out);
  EXPECT_DOUBLE_EQ(out[3], -2);  // y_obj >= 0  <=>  y_eye - 2 >= 0
}

TEST_F(State, PushPopAttrib) {
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // DEPTH_BUFFER_BIT not pushed: stays
  glClearColor(1, 1, 1, 1);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_BLEND), GL_FALSE);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);  // ENABLE_BIT restores it
  EXPECT_EQ(geti(GL_BLEND_SRC), GL_ONE);
  EXPECT_EQ(geti(GL_DEPTH_FUNC), GL_GREATER);
  GLfloat c[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  EXPECT_EQ(c[0], 0.0f);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 0);

  glPushAttrib(GL_LIGHTING_BIT | GL_CURRENT_BIT | GL_VIEWPORT_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_LIGHT3);
  glShadeModel(GL_FLAT);
  glColor3f(0, 1, 0);
  glViewport(1, 1, 2, 2);
  glStencilFunc(GL_EQUAL, 3, 1);
  glPopAttrib();
  EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_FALSE);
  EXPECT_EQ(geti(GL_SHADE_MODEL), GL_SMOOTH);
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[1], 1.0f);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(geti(GL_STENCIL_FUNC), GL_ALWAYS);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[0], 0);
}

TEST_F(State, PushPopClientAttrib) {
  GLfloat v[3];
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 12, v);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPopClientAttrib();
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
  EXPECT_EQ(geti(GL_VERTEX_ARRAY_STRIDE), 0);
  EXPECT_EQ(geti(GL_PACK_ALIGNMENT), 1);  // pixel store not pushed
}

TEST_F(State, MatrixStacksAndTranspose) {
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(1, 2, 3);
  EXPECT_EQ(geti(GL_MODELVIEW_STACK_DEPTH), 2);
  GLfloat t[16];
  glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, t);
  EXPECT_EQ(t[3], 1.0f);
  EXPECT_EQ(t[7], 2.0f);
  glPopMatrix();
  const GLfloat rowmajor[16] = {1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
  glLoadTransposeMatrixf(rowmajor);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 5.0f);
  glMatrixMode(GL_TEXTURE);
  glActiveTexture(GL_TEXTURE2);
  glScalef(2, 2, 2);
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  EXPECT_EQ(m[0], 2.0f);
  glActiveTexture(GL_TEXTURE0);
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  EXPECT_EQ(m[0], 1.0f);
}

TEST_F(State, Strings) {
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "gltape");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "gltape soft");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VERSION)), "1.5");
  const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  ASSERT_NE(ext, nullptr);
  EXPECT_NE(std::strstr(ext, "GL_EXT_blend_minmax"), nullptr);
}

TEST(ProcAddress, ImplementedOnly) {
  EXPECT_EQ(softgl_get_proc_address("glVertex3f"), reinterpret_cast<void*>(&glVertex3f));
  EXPECT_EQ(softgl_get_proc_address("glMultiTexCoord4sv"), reinterpret_cast<void*>(&glMultiTexCoord4sv));
  EXPECT_EQ(softgl_get_proc_address("glBlendColorEXT"), reinterpret_cast<void*>(&glBlendColor));
  EXPECT_EQ(softgl_get_proc_address("glNoSuchFunction"), nullptr);
  EXPECT_EQ(softgl_get_proc_address("glXSwapBuffers"), nullptr);
  EXPECT_EQ(softgl_get_proc_address(nullptr), nullptr);
  // every generated vertex variant family is present
  for (const char* n : {"glVertex2s", "glVertex4dv", "glColor3b", "glColor4usv", "glNormal3bv", "glTexCoord1i",
                        "glSecondaryColor3ubv", "glFogCoordd", "glEdgeFlagv", "glIndexubv", "glMultiTexCoord1d"})
    EXPECT_NE(softgl_get_proc_address(n), nullptr) << n;
}

TEST(VertexVariants, Conversions) {
  std::vector<uint8_t> b(16);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 2, 2));
  GLfloat v[4];
  glColor4ub(255, 0, 51, 255);
  glGetFloatv(GL_CURRENT_COLOR, v);
  EXPECT_FLOAT_EQ(v[2], 0.2f);
  glColor3b(127, -128, 0);  // (2c + 1) / 255
  glGetFloatv(GL_CURRENT_COLOR, v);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[1], -1.0f);
  EXPECT_FLOAT_EQ(v[3], 1.0f);
  glNormal3s(32767, 0, -32768);
  glGetFloatv(GL_CURRENT_NORMAL, v);
  EXPECT_FLOAT_EQ(v[0], 1.0f);
  EXPECT_FLOAT_EQ(v[2], -1.0f);
  glTexCoord2i(3, 4);  // not normalized, r = 0, q = 1
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
  EXPECT_EQ(v[0], 3.0f);
  EXPECT_EQ(v[3], 1.0f);
  glMultiTexCoord3s(GL_TEXTURE1, 5, 6, 7);
  glActiveTexture(GL_TEXTURE1);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, v);
  EXPECT_EQ(v[2], 7.0f);
  glFogCoordf(2.5f);
  glGetFloatv(GL_CURRENT_FOG_COORD, v);
  EXPECT_EQ(v[0], 2.5f);
  glEdgeFlag(GL_FALSE);
  GLboolean ef = GL_TRUE;
  glGetBooleanv(GL_EDGE_FLAG, &ef);
  EXPECT_EQ(ef, GL_FALSE);
  glSecondaryColor3ub(255, 0, 0);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
  EXPECT_EQ(v[0], 1.0f);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

// GL 3.0's enumeration of the extension list, which programs written for GL
// 3 drivers use: GL_NUM_EXTENSIONS names, each glGetStringi one of
// GL_EXTENSIONS' words in order; an index past the end is INVALID_VALUE,
// another name INVALID_ENUM.
TEST_F(State, ExtensionsByIndexAreTheExtensionString) {
  auto get_stringi = reinterpret_cast<const GLubyte* (*)(GLenum, GLuint)>(softgl_get_proc_address("glGetStringi"));
  ASSERT_NE(get_stringi, nullptr);
  std::string all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)), joined;
  const GLint n = geti(0x821D /* GL_NUM_EXTENSIONS */);
  ASSERT_GT(n, 10);
  for (GLint i = 0; i < n; ++i) {
    const GLubyte* name = get_stringi(GL_EXTENSIONS, GLuint(i));
    ASSERT_NE(name, nullptr) << i;
    joined += (i ? " " : "") + std::string(reinterpret_cast<const char*>(name));
  }
  EXPECT_EQ(joined, all);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_stringi(GL_EXTENSIONS, GLuint(n)), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(get_stringi(GL_VENDOR, 0), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

}  // namespace
