/*
 * fbo-blit.c - a framebuffer object with a DEPTH24_STENCIL8 renderbuffer on
 * GL_DEPTH_STENCIL_ATTACHMENT and two colour renderbuffers, drawn with the
 * stencil test, then read through GL_READ_FRAMEBUFFER alone (glReadPixels
 * of its second attachment, glCopyTexSubImage2D) and blitted to the window
 * (EXT_framebuffer_blit): colour, depth and stencil 2x magnified and
 * mirrored with GL_NEAREST, and a scissored GL_LINEAR blit of a quadrant
 * whose four texels are one colour. Every readback (the framebuffer object's,
 * the window's colour, depth and stencil) must come back the same on replay.
 */
#include "fidelity.h"

#define FBO 16

static void rect(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

static void pixel_projection(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void draw(void) {
  static GLubyte second[FBO * FBO * 4], window_rgba[64 * 64 * 4], window_stencil[64 * 64];
  static GLuint window_depth[64 * 64];
  static const float colors[4][3] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 1}};
  GLuint fb, rb[3], tex;
  int q;

  glGenFramebuffers(1, &fb);
  glGenRenderbuffers(3, rb);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  for (q = 0; q < 2; ++q) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb[q]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, FBO, FBO);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + q, GL_RENDERBUFFER, rb[q]);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, FBO, FBO);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[2]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    fprintf(stderr, "fbo-blit: framebuffer incomplete\n");
    exit(1);
  }
  pixel_projection(FBO, FBO);
  glClearColor(0, 0, 0, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  for (q = 0; q < 4; ++q) {
    float x = (q % 2) * FBO / 2.0f, y = (q / 2) * FBO / 2.0f;
    glStencilFunc(GL_ALWAYS, q + 1, 0xFF);
    glColor3fv(colors[q]);
    rect(x, y, x + FBO / 2.0f, y + FBO / 2.0f, -0.75f + 0.5f * q);
  }
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_DEPTH_TEST);
  glDrawBuffer(GL_COLOR_ATTACHMENT1);
  glColor3f(0, 0, 1);
  rect(0, 0, FBO, FBO / 2.0f, 0);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);

  /* the window draws, the framebuffer object is read */
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  pixel_projection(64, 64);
  glClearColor(0.25f, 0.25f, 0.25f, 1);
  glClearDepth(0.5);
  glClearStencil(7);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, FBO, FBO, GL_RGBA, GL_UNSIGNED_BYTE, second);
  glBlitFramebuffer(0, 0, FBO, FBO, 2 * FBO, 0, 0, 2 * FBO, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBlitFramebuffer(0, 0, FBO, FBO, 2 * FBO, 2 * FBO, 0, 4 * FBO,
                    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
  glEnable(GL_SCISSOR_TEST);
  glScissor(36, 4, 20, 20);
  glBlitFramebuffer(0, 0, 8, 8, 32, 0, 64, 32, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glDisable(GL_SCISSOR_TEST);

  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 8, 8);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(40, 40);
  glTexCoord2f(1, 0);
  glVertex2f(56, 40);
  glTexCoord2f(1, 1);
  glVertex2f(56, 56);
  glTexCoord2f(0, 1);
  glVertex2f(40, 56);
  glEnd();
  glDisable(GL_TEXTURE_2D);

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, window_rgba);
  glReadPixels(0, 0, 64, 64, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, window_depth);
  glReadPixels(0, 0, 64, 64, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, window_stencil);
  glDeleteTextures(1, &tex);
  glDeleteFramebuffers(1, &fb);
  glDeleteRenderbuffers(3, rb);
}

int main(int argc, char** argv) {
  return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL, 64, 64, draw);
}
