// Context snapshots (softgl_context_snapshot / softgl_context_restore): a
// scene is drawn, snapshotted, changed in every way a later replay would
// change it (textures, display lists, matrices, enables, framebuffer
// objects, shaders, the attribute stack, the error flag, buffer objects),
// restored, and drawn on: every buffer and a set of glGet answers must be
// bit for bit those of a run that never took a snapshot, after one restore
// and after a second one from the same snapshot.
#include <gtest/gtest.h>
#include <softgl/softgl.h>

#include <cstring>
#include <vector>

#include "soft_context.h"

namespace {

constexpr int kW = 48, kH = 40;

struct Context {
  std::vector<uint8_t> buf = std::vector<uint8_t>(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  Context() {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
    OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH);
  }
  ~Context() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

const char* kFragmentShader =
    "uniform vec4 tint;\n"
    "void main() { gl_FragColor = gl_Color * tint; }\n";

void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(x0, y0, z);
  glTexCoord2f(1, 0);
  glVertex3f(x1, y0, z);
  glTexCoord2f(1, 1);
  glVertex3f(x1, y1, z);
  glTexCoord2f(0, 1);
  glVertex3f(x0, y1, z);
  glEnd();
}

// Objects 1: texture, list, framebuffer, renderbuffer, buffer, program.
GLuint g_program = 0;

// The scene before the snapshot.
void first_part() {
  glViewport(0, 0, kW, kH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kW, 0, kH, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.1f, 0.2f, 0.3f, 1);
  glClearStencil(3);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glClearAccum(0.25f, 0, 0.5f, 1);
  glClear(GL_ACCUM_BUFFER_BIT);

  uint8_t checker[8 * 8 * 4];
  for (int i = 0; i < 64; ++i) {
    uint8_t v = ((i & 1) ^ ((i >> 3) & 1)) ? 255 : 40;
    checker[i * 4 + 0] = v;
    checker[i * 4 + 1] = uint8_t(i * 4);
    checker[i * 4 + 2] = uint8_t(255 - v);
    checker[i * 4 + 3] = 200;
  }
  glBindTexture(GL_TEXTURE_2D, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  glNewList(1, GL_COMPILE);
  glEnable(GL_TEXTURE_2D);
  quad(4, 4, 28, 24, 0.2f);
  glDisable(GL_TEXTURE_2D);
  glEndList();

  // a framebuffer object: a texture colour attachment, a depth renderbuffer
  glBindTexture(GL_TEXTURE_2D, 2);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glBindTexture(GL_TEXTURE_2D, 1);
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);  // 1
  glBindFramebuffer(GL_FRAMEBUFFER, 1);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 2, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 1);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 16, 16);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 1);
  glViewport(0, 0, 16, 16);
  glClearColor(0.9f, 0.5f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(0, 1, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(14, 2);
  glVertex2f(3, 15);
  glEnd();
  // left bound and installed at the snapshot

  GLuint buffer = 1;
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const float verts[] = {30, 30, 46, 32, 38, 39};
  glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  GLuint fs = glCreateShader(GL_FRAGMENT_SHADER);
  glShaderSource(fs, 1, &kFragmentShader, nullptr);
  glCompileShader(fs);
  g_program = glCreateProgram();
  glAttachShader(g_program, fs);
  glLinkProgram(g_program);
  glUseProgram(g_program);
  glUniform4f(glGetUniformLocation(g_program, "tint"), 1, 0.5f, 0.25f, 1);
  glUseProgram(0);

  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 5, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 0);
  glPushMatrix();
  glRotatef(5, 0, 0, 1);
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1, 1, 1, 0.75f);
  glRasterPos2f(7, 9);
  glEnable(0x1234);  // GL_INVALID_ENUM, pending at the snapshot
}

// Everything that changes after the snapshot (and is undone by the restore).
void changes() {
  glGetError();                          // takes the pending error
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // uninstalls: texture 2 written back
  const GLuint two = 2, one = 1;
  glDeleteTextures(1, &two);
  glDeleteRenderbuffers(1, &one);
  glDeleteFramebuffers(1, &one);
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glEndList();
  glNewList(7, GL_COMPILE);
  glEndList();
  uint8_t red[4] = {255, 0, 0, 255};
  glBindTexture(GL_TEXTURE_2D, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 5);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  const float other[] = {0, 0, 1, 1, 2, 2};
  glBindBuffer(GL_ARRAY_BUFFER, 1);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof other, other);
  glUseProgram(g_program);
  glUniform4f(glGetUniformLocation(g_program, "tint"), 0, 0, 0, 0);
  glUseProgram(0);
  glPopAttrib();
  glPopMatrix();
  glLoadIdentity();
  glScalef(2, 2, 2);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_FOG);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glViewport(1, 1, 5, 5);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  glDrawBuffer(GL_FRONT);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawBuffer(GL_BACK);
  glRasterPos2f(0, 0);
  glColor3f(0, 0, 0);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
}

// The same continuation for every run.
void continuation() {
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  // into the framebuffer object still bound
  glColor3f(1, 0, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(15, 15);
  glVertex2f(2, 14);
  glVertex2f(12, 1);
  glEnd();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, kW, kH);
  glColor4f(1, 1, 1, 0.75f);
  glCallList(1);
  glBindTexture(GL_TEXTURE_2D, 2);  // what the framebuffer object drew
  glEnable(GL_TEXTURE_2D);
  quad(20, 10, 44, 36, -0.3f);
  glDisable(GL_TEXTURE_2D);
  glPopAttrib();
  glUseProgram(g_program);
  glBindBuffer(GL_ARRAY_BUFFER, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  glDrawBuffer(GL_FRONT);
  glColor3f(0.5f, 0.5f, 0);
  quad(0, 0, 10, 10, 0);
  glDrawBuffer(GL_BACK);
  glAccum(GL_ACCUM, 0.5f);
  uint8_t pixel[4] = {9, 8, 7, 255};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);  // at the raster position
  glPopMatrix();
  glFinish();
}

struct Capture {
  std::vector<uint8_t> color, front, stencil, accum, texture, fbo_texture;
  std::vector<uint32_t> depth;
  std::vector<float> floats;
  std::vector<GLint> ints;
  bool operator==(const Capture& o) const {
    return color == o.color && front == o.front && stencil == o.stencil && accum == o.accum && texture == o.texture &&
           fbo_texture == o.fbo_texture && depth == o.depth && floats == o.floats && ints == o.ints;
  }
};

Capture capture(Context& c) {
  Capture out;
  glFinish();
  out.color = c.buf;
  GLint w = 0, h = 0, bpv = 0;
  void* p = nullptr;
  if (OSMesaGetDepthBuffer(c.ctx, &w, &h, &bpv, &p)) {
    const uint32_t* z = static_cast<const uint32_t*>(p);
    out.depth.assign(z, z + size_t(w) * h);
  }
  if (softgl_get_stencil_buffer(c.ctx, &w, &h, &p)) {
    const uint8_t* s = static_cast<const uint8_t*>(p);
    out.stencil.assign(s, s + size_t(w) * h);
  }
  if (softgl_get_front_buffer(c.ctx, &w, &h, &p)) {
    const uint8_t* s = static_cast<const uint8_t*>(p);
    out.front.assign(s, s + size_t(w) * h * 4);
  }
  auto floats = [&](GLenum e, int n) {
    float v[16] = {};
    glGetFloatv(e, v);
    out.floats.insert(out.floats.end(), v, v + n);
  };
  auto ints = [&](GLenum e, int n) {
    GLint v[4] = {};
    glGetIntegerv(e, v);
    out.ints.insert(out.ints.end(), v, v + n);
  };
  floats(GL_MODELVIEW_MATRIX, 16);
  floats(GL_PROJECTION_MATRIX, 16);
  floats(GL_CURRENT_COLOR, 4);
  floats(GL_CURRENT_RASTER_POSITION, 4);
  floats(GL_COLOR_CLEAR_VALUE, 4);
  ints(GL_VIEWPORT, 4);
  ints(GL_MODELVIEW_STACK_DEPTH, 1);
  ints(GL_ATTRIB_STACK_DEPTH, 1);
  ints(GL_TEXTURE_BINDING_2D, 1);
  ints(GL_FRAMEBUFFER_BINDING, 1);
  ints(GL_CURRENT_PROGRAM, 1);
  ints(GL_DRAW_BUFFER, 1);
  for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_BLEND, GL_LIGHTING, GL_FOG, GL_TEXTURE_2D})
    out.ints.push_back(glIsEnabled(cap));
  for (GLuint n : {1u, 2u, 5u, 7u}) out.ints.push_back(glIsTexture(n) * 2 + glIsList(n));
  out.ints.push_back(glIsFramebuffer(1) * 2 + glIsRenderbuffer(1));
  out.ints.push_back(GLint(glGetError()));
  for (GLuint t : {1u, 2u}) {
    glBindTexture(GL_TEXTURE_2D, t);
    std::vector<uint8_t> img(16 * 16 * 4, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    (t == 1 ? out.texture : out.fbo_texture) = img;
  }
  // the accumulation buffer, last: GL_RETURN writes the colour buffer
  glDisable(GL_BLEND);
  glAccum(GL_RETURN, 1.0f);
  out.accum.resize(size_t(kW) * kH * 4);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, out.accum.data());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  return out;
}

size_t differing_bytes(const Capture& a, const Capture& b) {
  auto diff = [](const auto& x, const auto& y) {
    size_t n = x.size() != y.size() ? 1 : 0;
    for (size_t i = 0; i < x.size() && i < y.size(); ++i) n += x[i] != y[i];
    return n;
  };
  return diff(a.color, b.color) + diff(a.front, b.front) + diff(a.stencil, b.stencil) + diff(a.accum, b.accum) +
         diff(a.texture, b.texture) + diff(a.fbo_texture, b.fbo_texture) + diff(a.depth, b.depth) +
         diff(a.floats, b.floats) + diff(a.ints, b.ints);
}

}  // namespace

TEST(ContextSnapshot, RestoreContinuesBitForBitAsWithoutSnapshot) {
  Capture reference;
  {
    Context c;
    first_part();
    continuation();
    reference = capture(c);
  }
  ASSERT_FALSE(reference.depth.empty());
  ASSERT_FALSE(reference.stencil.empty());
  {
    // the changes do change the result (so the restore has undone something)
    Context c;
    first_part();
    changes();
    glEnable(0x1234);
    continuation();
    EXPECT_GT(differing_bytes(capture(c), reference), 1000u);
  }
  Context c;
  first_part();
  softgl_snapshot* snap = softgl_context_snapshot(c.ctx);
  ASSERT_TRUE(snap);
  EXPECT_GT(softgl_snapshot_bytes(snap), size_t(kW) * kH * 4);
  changes();
  ASSERT_TRUE(softgl_context_restore(c.ctx, snap));
  continuation();
  Capture once = capture(c);
  EXPECT_EQ(differing_bytes(once, reference), 0u);
  EXPECT_TRUE(once == reference);
  // the context changed (continuation, capture, more changes) after the
  // snapshot: none of it reached the snapshot
  changes();
  ASSERT_TRUE(softgl_context_restore(c.ctx, snap));
  continuation();
  Capture twice = capture(c);
  EXPECT_EQ(differing_bytes(twice, reference), 0u);
  softgl_snapshot_free(snap);
}

// A snapshot restored into another context made with the same attributes
// continues as the original would.
TEST(ContextSnapshot, RestoresIntoAnotherContext) {
  Capture reference;
  {
    Context c;
    first_part();
    continuation();
    reference = capture(c);
  }
  softgl_snapshot* snap = nullptr;
  {
    Context c;
    first_part();
    snap = softgl_context_snapshot(c.ctx);
    ASSERT_TRUE(snap);
  }
  Context other;
  ASSERT_TRUE(softgl_context_restore(other.ctx, snap));
  softgl_snapshot_free(snap);
  continuation();
  EXPECT_EQ(differing_bytes(capture(other), reference), 0u);
}

// Not taken inside glBegin/glEnd, while a list is compiled or a buffer is
// mapped; not restored into a context of another size or other buffers.
TEST(ContextSnapshot, RefusedWhereItCannotBeTaken) {
  Context c;
  glBegin(GL_POINTS);
  EXPECT_EQ(softgl_context_snapshot(c.ctx), nullptr);
  glEnd();
  glNewList(1, GL_COMPILE);
  EXPECT_EQ(softgl_context_snapshot(c.ctx), nullptr);
  glEndList();
  glBindBuffer(GL_ARRAY_BUFFER, 1);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);
  glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
  EXPECT_EQ(softgl_context_snapshot(c.ctx), nullptr);
  glUnmapBuffer(GL_ARRAY_BUFFER);
  softgl_snapshot* snap = softgl_context_snapshot(c.ctx);
  ASSERT_TRUE(snap);
  std::vector<uint8_t> small(16 * 16 * 4);
  OSMesaMakeCurrent(c.ctx, small.data(), GL_UNSIGNED_BYTE, 16, 16);
  EXPECT_FALSE(softgl_context_restore(c.ctx, snap));
  OSMesaMakeCurrent(c.ctx, c.buf.data(), GL_UNSIGNED_BYTE, kW, kH);
  OSMesaContext no_stencil = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, nullptr);
  std::vector<uint8_t> buf(size_t(kW) * kH * 4);
  OSMesaMakeCurrent(no_stencil, buf.data(), GL_UNSIGNED_BYTE, kW, kH);
  EXPECT_FALSE(softgl_context_restore(no_stencil, snap));
  OSMesaMakeCurrent(c.ctx, c.buf.data(), GL_UNSIGNED_BYTE, kW, kH);
  OSMesaDestroyContext(no_stencil);
  EXPECT_TRUE(softgl_context_restore(c.ctx, snap));
  softgl_snapshot_free(snap);
  glGetError();
}

namespace {

GLuint g_select[64];

// A framebuffer object of renderbuffers (RGBA8, depth-stencil) installed, and
// selection mode with a name on the stack, at the snapshot.
void renderbuffer_scene() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 16, 0, 16, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  GLuint fb = 0, rb[2] = {};
  glGenFramebuffers(1, &fb);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 16);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 16, 16);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  glViewport(0, 0, 16, 16);
  glClearColor(0.2f, 0.4f, 0.6f, 1);
  glClearStencil(9);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  quad(1, 1, 9, 12, 0.5f);
  glSelectBuffer(64, g_select);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(7);
  quad(2, 2, 6, 6, 0.25f);
}

void renderbuffer_changes() {
  glPopName();
  glRenderMode(GL_RENDER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLuint rb = 1;
  glDeleteRenderbuffers(1, &rb);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// The hits and the framebuffer object's colour, depth-tested, after more drawing.
std::vector<GLuint> renderbuffer_continuation() {
  std::memset(g_select, 0, sizeof g_select);
  glPushName(9);
  quad(8, 8, 12, 12, -0.25f);
  std::vector<GLuint> out;
  GLint hits = glRenderMode(GL_RENDER);
  out.push_back(GLuint(hits));
  out.insert(out.end(), g_select, g_select + 64);
  glColor3f(0, 1, 0);
  quad(0, 0, 16, 16, 0.75f);  // behind the red quad: depth-tested
  glColor3f(0, 0, 1);
  quad(4, 4, 14, 14, 0.0f);
  std::vector<uint8_t> px(16 * 16 * 4);
  glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  std::vector<uint8_t> st(16 * 16);
  glReadPixels(0, 0, 16, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st.data());
  out.insert(out.end(), px.begin(), px.end());
  out.insert(out.end(), st.begin(), st.end());
  GLint binding = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &binding);
  out.push_back(GLuint(binding));
  out.push_back(glIsRenderbuffer(1));
  out.push_back(glGetError());
  return out;
}

}  // namespace

TEST(ContextSnapshot, RenderbufferAttachmentsAndSelectionModeRestored) {
  std::vector<GLuint> reference;
  {
    Context c;
    renderbuffer_scene();
    reference = renderbuffer_continuation();
  }
  ASSERT_EQ(reference[0], 2u) << "two hits: names 7 and 7 9";
  Context c;
  renderbuffer_scene();
  softgl_snapshot* snap = softgl_context_snapshot(c.ctx);
  ASSERT_TRUE(snap);
  for (int round = 0; round < 2; ++round) {
    renderbuffer_changes();
    ASSERT_TRUE(softgl_context_restore(c.ctx, snap));
    EXPECT_TRUE(renderbuffer_continuation() == reference) << "round " << round;
  }
  softgl_snapshot_free(snap);
}
