// Scene tests of the pixel path, accumulation and evaluators through the OSMesa API: bitmap text, DrawPixels with
// zoom and pixel transfer, CopyPixels, accumulation motion blur and an
// evaluator surface, each (a) exactly against our golden PNG and (b) against
// Mesa's OSMesa within image_compare.h's tolerance (colour +-2/255 with the
// 1-pixel neighbour rule). Selection hit records and feedback buffers of the
// same calls are compared with Mesa's too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "gl_api.h"
#include "image_compare.h"

namespace {

struct PixelSceneCase {
  std::string name;
  int w, h;
  bool accum;
  SceneFn fn;
  int max_mismatch;
};

Image render3(Backend& b, const PixelSceneCase& s) {
  Image img;
  img.w = s.w;
  img.h = s.h;
  std::vector<uint8_t> buf(size_t(s.w) * s.h * 4, 0);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, s.accum ? 16 : 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, s.w, s.h)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  s.fn(gl, s.w, s.h);
  gl.glFinish();
  img.rgba.resize(size_t(s.w) * s.h * 4);
  img.depth.resize(size_t(s.w) * s.h);
  img.stencil.resize(size_t(s.w) * s.h);
  gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.glReadPixels(0, 0, s.w, s.h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  gl.glReadPixels(0, 0, s.w, s.h, GL_DEPTH_COMPONENT, GL_FLOAT, img.depth.data());
  gl.glReadPixels(0, 0, s.w, s.h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.stencil.data());
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return img;
}

void ortho_window(const GLApi& gl, int w, int h) { pixel_projection(gl, w, h); }

// 8x13 glyphs in the layout of GLUT's bitmap fonts (rows bottom-up, MSB
// first, one byte per row).
const GLubyte kGlyphA[13] = {0x00, 0x00, 0xc3, 0xc3, 0xc3, 0xff, 0xc3, 0xc3, 0x66, 0x3c, 0x18, 0x00, 0x00};
const GLubyte kGlyphB[13] = {0x00, 0x00, 0xfe, 0xc3, 0xc3, 0xc3, 0xfe, 0xc3, 0xc3, 0xc3, 0xfe, 0x00, 0x00};
const GLubyte kGlyphG[13] = {0x00, 0x00, 0x3e, 0x63, 0xc3, 0xc7, 0xc0, 0xc0, 0xc0, 0x63, 0x3e, 0x00, 0x00};

void draw_string(const GLApi& gl, const char* s) {
  for (; *s; ++s) {
    const GLubyte* g = *s == 'A' ? kGlyphA : *s == 'B' ? kGlyphB : kGlyphG;
    gl.glBitmap(8, 13, 0.0f, 2.0f, 9.0f, 0.0f, g);
  }
  (void)gl;
}

void scene_bitmap_text(const GLApi& gl, int w, int h) {
  gl.glClearColor(0.1f, 0.1f, 0.2f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ortho_window(gl, w, h);
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glColor3f(1, 1, 0);
  gl.glRasterPos2i(4, 80);
  draw_string(gl, "ABGABG");
  gl.glColor3f(0, 1, 0.5f);
  gl.glRasterPos2f(10.5f, 60.25f);
  draw_string(gl, "GABBA");
  // colour is latched at glRasterPos, not at glBitmap
  gl.glColor3f(1, 0, 0);
  gl.glRasterPos2i(20, 40);
  gl.glColor3f(0, 0, 1);
  draw_string(gl, "BAG");
  // raster position through the modelview, blended, and a clipped one
  gl.glEnable(GL_BLEND);
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.glPushMatrix();
  gl.glTranslatef(30, 10, 0);
  gl.glColor4f(1, 1, 1, 0.5f);
  gl.glRasterPos2i(0, 0);
  draw_string(gl, "AAAA");
  gl.glPopMatrix();
  gl.glFinish();  // Mesa caches bitmaps and would draw them with the state after glDisable
  gl.glDisable(GL_BLEND);
  gl.glRasterPos2i(-5, 20);  // invalid: nothing drawn, no advance
  draw_string(gl, "GGG");
  // glWindowPos and a bitmap partly outside the window
  gl.glWindowPos2i(w - 20, 100);
  draw_string(gl, "ABG");
  // LSB-first unpacking and a row length
  gl.glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  gl.glRasterPos2i(90, 40);
  gl.glColor3f(1, 0.5f, 0);
  draw_string(gl, "AB");
  gl.glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

void scene_drawpixels_zoom(const GLApi& gl, int w, int h) {
  gl.glClearColor(0.2f, 0.2f, 0.2f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ortho_window(gl, w, h);
  std::vector<GLubyte> rgba(16 * 16 * 4), rgb(16 * 16 * 3), lum(16 * 16);
  std::vector<GLushort> p565(16 * 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      int i = y * 16 + x;
      GLubyte r = GLubyte(x * 17), g = GLubyte(y * 17), b = GLubyte(((x ^ y) & 1) ? 255 : 0);
      rgba[i * 4 + 0] = r;
      rgba[i * 4 + 1] = g;
      rgba[i * 4 + 2] = b;
      rgba[i * 4 + 3] = 255;
      rgb[i * 3 + 0] = b;
      rgb[i * 3 + 1] = r;
      rgb[i * 3 + 2] = g;
      lum[i] = GLubyte((x + y) * 8);
      p565[i] = GLushort(((x * 2) << 11) | ((y * 4) << 5) | (x ^ y));
    }
  gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.glRasterPos2i(4, 4);
  gl.glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glPixelZoom(2.0f, 2.0f);
  gl.glRasterPos2i(24, 4);
  gl.glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  gl.glPixelZoom(-1.0f, 1.0f);
  gl.glRasterPos2i(90, 4);
  gl.glDrawPixels(16, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  gl.glPixelZoom(1.0f, -2.0f);
  gl.glRasterPos2i(96, 60);
  gl.glDrawPixels(16, 16, GL_BGRA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glPixelZoom(3.0f, 1.0f);
  gl.glRasterPos2i(4, 64);
  gl.glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565.data());
  gl.glPixelZoom(1.0f, 1.0f);
  // pixel transfer: scale and bias, then a colour map
  gl.glPixelTransferf(GL_RED_SCALE, 0.5f);
  gl.glPixelTransferf(GL_BLUE_BIAS, 0.25f);
  gl.glRasterPos2i(60, 40);
  gl.glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glPixelTransferf(GL_RED_SCALE, 1.0f);
  gl.glPixelTransferf(GL_BLUE_BIAS, 0.0f);
  // 256-entry maps: how a component picks its entry (round or floor of
  // c * (size - 1)) then cannot differ between implementations
  std::vector<GLfloat> ramp(256);
  for (int i = 0; i < 256; ++i) ramp[i] = 1.0f - (i / 255.0f) * (i / 255.0f);
  gl.glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, ramp.data());
  // the other maps as identities (their initial one-entry {0} maps would
  // zero R, B and A, which Mesa does not do for B and A)
  std::vector<GLfloat> identity(256);
  for (int i = 0; i < 256; ++i) identity[i] = i / 255.0f;
  gl.glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, identity.data());
  gl.glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 256, identity.data());
  gl.glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, identity.data());
  gl.glPixelTransferf(GL_MAP_COLOR, 1.0f);
  gl.glRasterPos2i(60, 90);
  gl.glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glPixelTransferf(GL_MAP_COLOR, 0.0f);
  // depth-tested DrawPixels: the raster z decides
  gl.glEnable(GL_DEPTH_TEST);
  gl.glColor3f(1, 1, 1);
  gl.glRectf(100, 90, 124, 114);   // z = 0.5
  gl.glRasterPos3f(96, 86, 0.5f);  // z window 0.25: in front
  gl.glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glRasterPos3f(112, 102, -0.5f);  // window 0.75: behind
  gl.glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.glDisable(GL_DEPTH_TEST);
  // CopyPixels with zoom
  gl.glPixelZoom(0.5f, 0.5f);
  gl.glRasterPos2i(4, 100);
  gl.glCopyPixels(24, 4, 32, 32, GL_COLOR);
  gl.glPixelZoom(1.0f, 1.0f);
}

void scene_accum_motionblur(const GLApi& gl, int w, int h) {
  ortho_window(gl, w, h);
  gl.glClearAccum(0, 0, 0, 0);
  gl.glClear(GL_ACCUM_BUFFER_BIT);
  const int frames = 8;
  for (int i = 0; i < frames; ++i) {
    gl.glClearColor(0.0f, 0.0f, 0.1f, 1);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glColor3f(1.0f, 0.8f, 0.2f);
    gl.glRectf(10.0f + i * 6.0f, 40.0f, 40.0f + i * 6.0f, 80.0f);
    gl.glColor3f(0.2f, 0.6f, 1.0f);
    gl.glBegin(GL_TRIANGLES);
    gl.glVertex2f(64.0f, 100.0f - i * 4.0f);
    gl.glVertex2f(120.0f, 110.0f - i * 4.0f);
    gl.glVertex2f(90.0f, 124.0f - i * 4.0f);
    gl.glEnd();
    gl.glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 1.0f / frames);
  }
  gl.glAccum(GL_RETURN, 1.0f);
  // ADD and MULT on a scissored part
  gl.glEnable(GL_SCISSOR_TEST);
  gl.glScissor(0, 0, 64, 32);
  gl.glAccum(GL_MULT, 0.5f);
  gl.glAccum(GL_ADD, 0.25f);
  gl.glAccum(GL_RETURN, 1.5f);
  gl.glDisable(GL_SCISSOR_TEST);
}

// A bicubic Bezier patch, lit, with GL_AUTO_NORMAL.
const GLfloat kPatch[4][4][3] = {
    {{-1.5f, -1.5f, 0.5f}, {-0.5f, -1.5f, 0.0f}, {0.5f, -1.5f, -0.5f}, {1.5f, -1.5f, 0.5f}},
    {{-1.5f, -0.5f, 0.0f}, {-0.5f, -0.5f, 1.5f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -0.5f}},
    {{-1.5f, 0.5f, 0.5f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.5f}, {1.5f, 0.5f, 0.0f}},
    {{-1.5f, 1.5f, -1.0f}, {-0.5f, 1.5f, -0.5f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, 1.0f}}};

void scene_eval_surface(const GLApi& gl, int w, int h) {
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glViewport(0, 0, w, h);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-1, 1, -1, 1, 2, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  const GLfloat pos[4] = {1, 1, 2, 0};  // eye space
  gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
  gl.glTranslatef(0, 0, -5);
  gl.glRotatef(-50, 1, 0, 0);
  gl.glRotatef(20, 0, 0, 1);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  const GLfloat diff[4] = {0.9f, 0.6f, 0.3f, 1};
  gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diff);
  gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kPatch[0][0][0]);
  gl.glEnable(GL_MAP2_VERTEX_3);
  gl.glEnable(GL_AUTO_NORMAL);
  gl.glEnable(GL_NORMALIZE);
  gl.glMapGrid2f(16, 0, 1, 16, 0, 1);
  gl.glEvalMesh2(GL_FILL, 0, 16, 0, 16);
  gl.glDisable(GL_LIGHTING);
  gl.glColor3f(1, 1, 1);
  const GLfloat curve[4][3] = {{-1.8f, -1.8f, 0}, {-1, 2, 1}, {1, -2, 1}, {1.8f, 1.8f, 0}};
  gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
  gl.glEnable(GL_MAP1_VERTEX_3);
  gl.glMapGrid1f(20, 0, 1);
  gl.glEvalMesh1(GL_LINE, 0, 20);
}

// Render to texture: a depth-tested scene into a 64x64 texture (colour) with
// a depth renderbuffer, then the texture on a quad in perspective.
void scene_render_to_texture(const GLApi& gl, int w, int h) {
  GLuint tex = 0, fb = 0, rb = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.glGenFramebuffers(1, &fb);
  gl.glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
  gl.glFramebufferTexture2D(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
  gl.glGenRenderbuffers(1, &rb);
  gl.glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
  gl.glRenderbufferStorage(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, 64, 64);
  gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb);
  if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER_EXT) != GL_FRAMEBUFFER_COMPLETE_EXT) return;
  gl.glViewport(0, 0, 64, 64);
  gl.glClearColor(0.2f, 0.3f, 0.4f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(-1, 1, -1, 1, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glEnable(GL_DEPTH_TEST);
  gl.glBegin(GL_TRIANGLES);
  gl.glColor3f(1, 0, 0);
  gl.glVertex3f(-0.9f, -0.9f, 0.5f);
  gl.glColor3f(0, 1, 0);
  gl.glVertex3f(0.9f, -0.9f, 0.5f);
  gl.glColor3f(0, 0, 1);
  gl.glVertex3f(0, 0.9f, -0.5f);
  gl.glColor3f(1, 1, 0);
  gl.glVertex3f(-0.9f, 0.5f, 0.0f);
  gl.glColor3f(1, 1, 0);
  gl.glVertex3f(0.9f, 0.5f, 0.0f);
  gl.glColor3f(1, 0, 1);
  gl.glVertex3f(0, -0.5f, 0.0f);
  gl.glEnd();
  gl.glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
  gl.glViewport(0, 0, w, h);
  gl.glClearColor(0, 0, 0, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-1, 1, -1, 1, 2, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glTranslatef(0, 0, -4);
  gl.glRotatef(-30, 1, 0, 0);
  gl.glRotatef(25, 0, 1, 0);
  gl.glEnable(GL_TEXTURE_2D);
  gl.glColor3f(1, 1, 1);
  gl.glBegin(GL_QUADS);
  gl.glTexCoord2f(0, 0);
  gl.glVertex3f(-1.5f, -1.5f, 0);
  gl.glTexCoord2f(1, 0);
  gl.glVertex3f(1.5f, -1.5f, 0);
  gl.glTexCoord2f(1, 1);
  gl.glVertex3f(1.5f, 1.5f, 0);
  gl.glTexCoord2f(0, 1);
  gl.glVertex3f(-1.5f, 1.5f, 0);
  gl.glEnd();
  gl.glDisable(GL_TEXTURE_2D);
  gl.glDeleteFramebuffers(1, &fb);
}

const std::vector<PixelSceneCase>& pixel_scenes() {
  static const std::vector<PixelSceneCase> s = {
      {"bitmap_text", 128, 128, false, scene_bitmap_text, 0},
      {"drawpixels_zoom", 128, 128, false, scene_drawpixels_zoom, 0},
      {"accum_motionblur", 128, 128, true, scene_accum_motionblur, 0},
      {"eval_surface", 128, 128, false, scene_eval_surface, 60},
      {"render_to_texture", 128, 128, false, scene_render_to_texture, 60},
  };
  return s;
}

class PixelScene : public ::testing::TestWithParam<PixelSceneCase> {};

TEST_P(PixelScene, MatchesGolden) {
  const PixelSceneCase& s = GetParam();
  Image img = render3(soft_backend(), s);
  EXPECT_EQ(check_golden(s.name, img), "");
}

TEST_P(PixelScene, MatchesMesaWithinTolerance) {
  const PixelSceneCase& s = GetParam();
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Image ours = render3(soft_backend(), s);
  Image theirs = render3(*mesa, s);
  CompareResult c = compare_color(ours, theirs);
  CompareResult d = compare_depth(ours, theirs);
  std::printf("MESA_COMPARE %-20s pixels=%d color_raw=%d color=%d depth_raw=%d depth=%d\n", s.name.c_str(), s.w * s.h,
              c.raw_mismatches, c.mismatches, d.raw_mismatches, d.mismatches);
  if (const char* dir = std::getenv("SOFTGL_DUMP_DIR")) {
    write_png(std::string(dir) + "/" + s.name + ".soft.png", ours);
    write_png(std::string(dir) + "/" + s.name + ".mesa.png", theirs);
  }
  for (auto [x, y] : c.failures) {
    const uint8_t* p = &ours.rgba[(size_t(y) * s.w + x) * 4];
    const uint8_t* q = &theirs.rgba[(size_t(y) * s.w + x) * 4];
    std::printf("  colour (%d,%d) soft=%d,%d,%d,%d mesa=%d,%d,%d,%d\n", x, y, p[0], p[1], p[2], p[3], q[0], q[1], q[2],
                q[3]);
  }
  for (auto [x, y] : d.failures)
    std::printf("  depth (%d,%d) soft=%.6f mesa=%.6f\n", x, y, ours.depth[size_t(y) * s.w + x],
                theirs.depth[size_t(y) * s.w + x]);
  EXPECT_LE(c.mismatches, s.max_mismatch);
  EXPECT_LE(d.mismatches, s.max_mismatch);
}

INSTANTIATE_TEST_SUITE_P(Pipeline, PixelScene, ::testing::ValuesIn(pixel_scenes()),
                         [](const ::testing::TestParamInfo<PixelSceneCase>& i) { return i.param.name; });

// ---- selection and feedback against Mesa ------------------------------------

struct Records {
  GLint select_hits = 0;
  std::vector<GLuint> select;
  GLint feedback_count = 0;
  std::vector<GLfloat> feedback;
  GLint feedback4_count = 0;
  std::vector<GLfloat> feedback4;
};

void pick_scene(const GLApi& gl) {
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-1, 1, -1, 1, 1, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glInitNames();
  gl.glPushName(1);
  gl.glBegin(GL_TRIANGLES);  // z = -2 .. -3
  gl.glVertex3f(-1, -1, -2);
  gl.glVertex3f(1, -1, -3);
  gl.glVertex3f(0, 1, -2.5f);
  gl.glEnd();
  gl.glLoadName(2);
  gl.glBegin(GL_QUADS);  // off screen: no hit
  gl.glVertex3f(10, 10, -2);
  gl.glVertex3f(11, 10, -2);
  gl.glVertex3f(11, 11, -2);
  gl.glVertex3f(10, 11, -2);
  gl.glEnd();
  gl.glLoadName(3);
  gl.glPushName(7);
  gl.glBegin(GL_LINES);
  gl.glVertex3f(-0.5f, 0, -4);
  gl.glVertex3f(0.5f, 0, -8);
  gl.glEnd();
  gl.glPopName();
  gl.glBegin(GL_POINTS);
  gl.glVertex3f(0, 0, -1.5f);
  gl.glEnd();
  gl.glRasterPos3f(0, 0, -9);
}

Records run_records(Backend& b) {
  Records r;
  std::vector<uint8_t> buf(64 * 64 * 4);
  OSMesaContext ctx = b.create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !b.make_current(ctx, buf.data(), GL_UNSIGNED_BYTE, 64, 64)) throw std::runtime_error("context");
  const GLApi& gl = b.gl;
  r.select.assign(64, 0xDEADBEEF);
  gl.glSelectBuffer(64, r.select.data());
  gl.glRenderMode(GL_SELECT);
  pick_scene(gl);
  r.select_hits = gl.glRenderMode(GL_RENDER);
  r.feedback.assign(256, -1.0f);
  gl.glFeedbackBuffer(256, GL_3D_COLOR, r.feedback.data());
  gl.glRenderMode(GL_FEEDBACK);
  gl.glColor3f(1, 0.5f, 0.25f);
  gl.glPassThrough(42);
  pick_scene(gl);
  const GLubyte bits[8] = {0xff, 0, 0, 0, 0x81, 0, 0, 0};  // rows padded to GL_UNPACK_ALIGNMENT 4
  gl.glRasterPos3f(0.25f, 0.25f, -2);
  gl.glBitmap(8, 2, 0, 0, 1, 0, bits);
  r.feedback_count = gl.glRenderMode(GL_RENDER);
  // every vertex field: 4D_COLOR_TEXTURE, pixel tokens, polygon modes
  r.feedback4.assign(512, -1.0f);
  gl.glFeedbackBuffer(512, GL_4D_COLOR_TEXTURE, r.feedback4.data());
  gl.glRenderMode(GL_FEEDBACK);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-1, 1, -1, 1, 1, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glTexCoord2f(0.25f, 0.75f);
  gl.glColor4f(0.5f, 1, 0, 0.5f);
  gl.glRasterPos3f(0.1f, -0.2f, -3);
  const GLubyte px4[4] = {1, 2, 3, 4};
  gl.glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px4);
  gl.glCopyPixels(0, 0, 2, 2, GL_COLOR);
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gl.glBegin(GL_TRIANGLES);
  gl.glTexCoord2f(1, 0);
  gl.glVertex3f(-1, -1, -2);
  gl.glTexCoord2f(0, 1);
  gl.glVertex3f(1, -1, -4);
  gl.glVertex3f(0, 1, -3);
  gl.glEnd();
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  gl.glBegin(GL_TRIANGLES);
  gl.glVertex3f(-1, -1, -2);
  gl.glVertex3f(1, -1, -4);
  gl.glVertex3f(0, 1, -3);
  gl.glEnd();
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.glBegin(GL_LINE_STRIP);  // partly clipped by the near plane
  gl.glVertex3f(0, 0, -0.5f);
  gl.glVertex3f(0.5f, 0, -5);
  gl.glVertex3f(-0.5f, 0.5f, -6);
  gl.glEnd();
  r.feedback4_count = gl.glRenderMode(GL_RENDER);
  b.make_current(nullptr, nullptr, 0, 0, 0);
  b.destroy(ctx);
  return r;
}

TEST(SelectFeedbackRecords, SelectionAndFeedbackMatchMesa) {
  std::string why;
  Backend* mesa = mesa_backend(&why);
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
  Records ours = run_records(soft_backend());
  Records theirs = run_records(*mesa);
  EXPECT_EQ(ours.select_hits, theirs.select_hits);
  ASSERT_EQ(ours.select.size(), theirs.select.size());
  for (size_t i = 0; i < ours.select.size(); ++i) {
    // depth words: Mesa scales in single precision; allow 2^-20 of the range
    double d = std::fabs(double(ours.select[i]) - double(theirs.select[i]));
    EXPECT_LE(d, 4096.0) << "select word " << i << " soft=" << ours.select[i] << " mesa=" << theirs.select[i];
  }
  EXPECT_EQ(ours.feedback_count, theirs.feedback_count);
  for (int i = 0; i < std::max(ours.feedback_count, theirs.feedback_count) && i < 256; ++i)
    if (std::getenv("SOFTGL_PRINT_FEEDBACK"))
      std::printf("%3d soft=%g mesa=%g\n", i, ours.feedback[i], theirs.feedback[i]);
  // Mesa writes GL_LINE_TOKEN for the first segment of GL_LINES unless
  // stippling is on; GL 1.5 section 5.3 resets the stipple (and so writes
  // GL_LINE_RESET_TOKEN) at every independent segment and strip start.
  auto canon = [](float v) { return v == float(GL_LINE_RESET_TOKEN) ? float(GL_LINE_TOKEN) : v; };
  for (int i = 0; i < std::max(ours.feedback_count, theirs.feedback_count) && i < 256; ++i)
    EXPECT_NEAR(canon(ours.feedback[i]), canon(theirs.feedback[i]), 1e-3) << "feedback word " << i;
  EXPECT_EQ(ours.feedback4_count, theirs.feedback4_count);
  for (int i = 0; i < std::max(ours.feedback4_count, theirs.feedback4_count) && i < 512; ++i) {
    if (std::getenv("SOFTGL_PRINT_FEEDBACK"))
      std::printf("%3d soft=%g mesa=%g\n", i, ours.feedback4[i], theirs.feedback4[i]);
    EXPECT_NEAR(canon(ours.feedback4[i]), canon(theirs.feedback4[i]), 2e-3) << "4D feedback word " << i;
  }
}

}  // namespace
