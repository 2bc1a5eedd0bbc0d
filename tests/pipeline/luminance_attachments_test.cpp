// Alpha, luminance, luminance-alpha and intensity textures (unsized, sized,
// the component counts 1 and 2) as framebuffer-object colour attachments,
// which Mesa's compatibility profile counts colour-renderable: status,
// drawing, blending with the destination's colour and alpha, clears,
// glReadPixels (L and I in R, G = B = 0), glCopyTexImage2D, glCopyPixels and
// glBlitFramebuffer from it (read as the texture samples: (L, L, L, 1),
// (I, I, I, I), (0, 0, 0, A)), and the texels written back (glGetTexImage
// after unbinding), against Mesa.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "backend.h"
#include "gl_api.h"

namespace {

const GLenum kFormats[] = {GL_ALPHA,
                           GL_ALPHA8,
                           GL_ALPHA16,
                           GL_LUMINANCE,
                           GL_LUMINANCE8,
                           GL_LUMINANCE16,
                           GL_LUMINANCE_ALPHA,
                           GL_LUMINANCE8_ALPHA8,
                           GL_LUMINANCE4_ALPHA4,
                           GL_INTENSITY,
                           GL_INTENSITY8,
                           GL_INTENSITY16,
                           1,
                           2,
                           GL_RGBA};
enum Mode { kDraw, kBlendDstColor, kBlendDstAlpha, kBlendInverseDstAlpha, kClear, kModes };
int g_format = 0, g_mode = 0;
bool g_renderbuffer = false;  // a renderbuffer of the format instead of a texture

void push_pixels(const GLApi& gl, int x, int y, int w, int h, std::vector<GLint>* answers) {
  std::vector<GLubyte> px(size_t(w) * h * 4, 7);
  gl.glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (GLubyte b : px) answers->push_back(b);
}

void attachment_scene(const GLApi& gl, int w, int h, std::vector<GLint>* answers) {
  const GLenum format = kFormats[g_format];
  GLubyte init[16 * 16 * 4];
  for (int i = 0; i < 16 * 16 * 4; ++i) init[i] = GLubyte(i % 4 == 0 ? 64 : i % 4 == 1 ? 100 : i % 4 == 2 ? 150 : 200);
  GLuint tex = 0, fbo = 0, rb = 0;
  gl.glGenTextures(1, &tex);
  gl.glBindTexture(GL_TEXTURE_2D, tex);
  gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.glTexImage2D(GL_TEXTURE_2D, 0, format, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, init);
  gl.glGenFramebuffers(1, &fbo);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  if (g_renderbuffer) {
    gl.glGenRenderbuffers(1, &rb);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, format, 16, 16);
    answers->push_back(GLint(gl.glGetError()));
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    gl.glClearColor(0.25f, 0.4f, 0.6f, 0.8f);
    gl.glClear(GL_COLOR_BUFFER_BIT);
  } else {
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  }
  answers->push_back(GLint(gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)));
  push_pixels(gl, 0, 0, 1, 1, answers);
  gl.glViewport(0, 0, 16, 16);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, 16, 0, 16, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  switch (g_mode) {
    case kBlendDstColor:
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(GL_DST_COLOR, GL_ZERO);
      break;
    case kBlendDstAlpha:
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(GL_DST_ALPHA, GL_ZERO);
      break;
    case kBlendInverseDstAlpha:
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
      break;
    default: break;
  }
  if (g_mode == kClear) {
    gl.glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    gl.glClear(GL_COLOR_BUFFER_BIT);
  } else {
    gl.glColor4f(0.5f, 0.25f, 0.75f, 0.5f);
    gl.glRecti(0, 0, 8, 16);
  }
  gl.glDisable(GL_BLEND);
  push_pixels(gl, 6, 0, 4, 2, answers);  // drawn and not
  // glCopyTexImage2D from it into an RGBA8 texture
  GLuint copy = 0;
  gl.glGenTextures(1, &copy);
  gl.glBindTexture(GL_TEXTURE_2D, copy);
  gl.glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 6, 0, 4, 4, 0);
  GLubyte texels[16 * 16 * 4];
  gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  for (int i = 0; i < 4 * 4 * 4; ++i) answers->push_back(texels[i]);
  // glBlitFramebuffer and glCopyPixels from it into the window
  gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  gl.glViewport(0, 0, w, h);
  gl.glBlitFramebuffer(6, 0, 10, 2, 0, 0, 4, 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, w, 0, h, -1, 1);
  gl.glRasterPos2i(0, 4);
  gl.glCopyPixels(6, 0, 4, 2, GL_COLOR);
  gl.glBindFramebuffer(GL_FRAMEBUFFER, 0);
  push_pixels(gl, 0, 0, 4, 6, answers);
  // the texels written back
  if (!g_renderbuffer) {
    gl.glBindTexture(GL_TEXTURE_2D, tex);
    gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    for (int i = 6 * 4; i < 10 * 4; ++i) answers->push_back(texels[i]);
  }
  answers->push_back(GLint(gl.glGetError()));
  gl.glDeleteTextures(1, &tex);
  gl.glDeleteRenderbuffers(1, &rb);
  gl.glDeleteTextures(1, &copy);
  gl.glDeleteFramebuffers(1, &fbo);
}

void compare_every_format_and_mode(bool renderbuffer) {
  g_renderbuffer = renderbuffer;
  std::string why;
  Backend* mesa = mesa_backend(&why);
  for (g_format = 0; g_format < int(sizeof kFormats / sizeof kFormats[0]); ++g_format)
    for (g_mode = 0; g_mode < kModes; ++g_mode) {
      char what[64];
      std::snprintf(what, sizeof what, "format 0x%04X, mode %d", kFormats[g_format], g_mode);
      const SceneRun ours = render_with_answers(soft_backend(), 16, 16, attachment_scene);
      ASSERT_FALSE(ours.answers.empty());
      if (renderbuffer && kFormats[g_format] <= 4) {  // not renderbuffer formats
        EXPECT_EQ(ours.answers[0], GL_INVALID_ENUM) << what;
        continue;
      }
      EXPECT_EQ(ours.answers[renderbuffer ? 1 : 0], GL_FRAMEBUFFER_COMPLETE) << what;
      EXPECT_EQ(ours.answers.back(), GL_NO_ERROR) << what;
      if (!mesa) continue;
      const SceneRun theirs = render_with_answers(*mesa, 16, 16, attachment_scene);
      ASSERT_EQ(ours.answers.size(), theirs.answers.size()) << what;
      // LUMINANCE4_ALPHA4 holds 8 bits while attached (as RGBA4 does; Mesa
      // renders 4): only its status and the texels written back, quantized
      // to 4 bits, are compared
      const bool narrow = kFormats[g_format] == GL_LUMINANCE4_ALPHA4;
      if (narrow && renderbuffer) continue;
      const size_t written_back = ours.answers.size() - 17;
      int off = 0;
      for (size_t i = 0; i < ours.answers.size(); ++i)
        if ((!narrow || i < 2 || i >= written_back) && std::abs(ours.answers[i] - theirs.answers[i]) > 1) ++off;
      // blending rounds a code off llvmpipe's at some values, as it does for RGBA (1/255)
      EXPECT_EQ(off, 0) << what << differences(ours.answers, theirs.answers);
    }
  if (!mesa) GTEST_SKIP() << "Mesa OSMesa not available: " << why;
}

TEST(LuminanceAttachments, TexturesDrawBlendClearAndReadAsMesa) { compare_every_format_and_mode(false); }

// The same formats as renderbuffers (glRenderbufferStorage takes them, as Mesa).
TEST(LuminanceAttachments, RenderbuffersDrawBlendClearAndReadAsMesa) { compare_every_format_and_mode(true); }

}  // namespace
