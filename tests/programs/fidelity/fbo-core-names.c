/*
 * fbo-core-names.c - render-to-texture through ARB_framebuffer_object's core
 * names (glGenFramebuffers, glBindFramebuffer, glFramebufferTexture2D,
 * glGenRenderbuffers, glRenderbufferStorage, glFramebufferRenderbuffer,
 * glCheckFramebufferStatus, glGenerateMipmap), as GL 1.x programs do on
 * today's drivers, with the queries they make on the way (glGetStringi,
 * glGetFramebufferAttachmentParameteriv, glGetRenderbufferParameteriv).
 *
 * The framebuffer object (a 32x32 RGBA8 texture, a DEPTH_COMPONENT24
 * renderbuffer) gets two depth-tested rectangles and is read back; then the
 * window gets the texture twice, 1:1 at level 0 and as an 8x8 minified quad
 * from the generated mipmaps, and is read back. Every edge lies on pixel
 * boundaries and the texture's four quadrants are each of one colour, so any
 * box-filtered mipmap chain and any level gives the same pixels: a replay
 * must give back both readbacks exactly. A replay that lost the core-name
 * calls (recorded them as untraced) reads the window instead of the
 * framebuffer object, and differs.
 */
#include "fidelity.h"

#define TEX 32

static void rect(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

static void textured_rect(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x0, y0);
  glTexCoord2f(1, 0);
  glVertex2f(x1, y0);
  glTexCoord2f(1, 1);
  glVertex2f(x1, y1);
  glTexCoord2f(0, 1);
  glVertex2f(x0, y1);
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
  static GLubyte fbo_pixels[TEX * TEX * 4], window_pixels[64 * 64 * 4];
  GLuint tex, fb, rb;
  GLint type = 0, width = 0;
  const GLubyte* ext;

  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenFramebuffers(1, &fb);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, TEX, TEX);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    fprintf(stderr, "fbo-core-names: framebuffer incomplete\n");
    exit(1);
  }
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                        &type);
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &width);
  if (type != GL_TEXTURE || width != TEX) {
    fprintf(stderr, "fbo-core-names: attachment type 0x%x, renderbuffer width %d\n", type, width);
    exit(1);
  }

  /* Quadrants of four colours; a nearer rectangle over the top right one
     * and a farther one (hidden by the depth test) over the bottom left. */
  pixel_projection(TEX, TEX);
  glClearColor(0.0f, 0.0f, 0.5f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3ub(255, 0, 0);
  rect(0, 0, TEX / 2, TEX / 2, 0.0f);
  glColor3ub(0, 255, 0);
  rect(TEX / 2, 0, TEX, TEX / 2, 0.0f);
  glColor3ub(255, 255, 0);
  rect(0, TEX / 2, TEX / 2, TEX, 0.0f);
  /* glOrtho(..., -1, 1): window z = (1 - z) / 2, a larger z is nearer */
  glColor3ub(255, 255, 255);
  rect(TEX / 2, TEX / 2, TEX, TEX, -0.5f);
  glColor3ub(255, 0, 255);
  rect(TEX / 2, TEX / 2, TEX, TEX, 0.5f); /* nearer: wins */
  glColor3ub(0, 255, 255);
  rect(0, 0, TEX / 2, TEX / 2, -0.5f); /* farther: hidden */
  glReadPixels(0, 0, TEX, TEX, GL_RGBA, GL_UNSIGNED_BYTE, fbo_pixels);
  glDisable(GL_DEPTH_TEST);

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, tex);
  glGenerateMipmap(GL_TEXTURE_2D);
  ext = glGetStringi(GL_EXTENSIONS, 0);
  if (!ext) {
    fprintf(stderr, "fbo-core-names: glGetStringi(GL_EXTENSIONS, 0) is NULL\n");
    exit(1);
  }

  pixel_projection(64, 64);
  glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  textured_rect(0, 0, TEX, TEX); /* level 0, one texel a pixel */
  textured_rect(40, 40, 48, 48); /* minified 4x: the generated levels */
  glDisable(GL_TEXTURE_2D);
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, window_pixels);

  glDeleteFramebuffers(1, &fb);
  glDeleteRenderbuffers(1, &rb);
  glDeleteTextures(1, &tex);
}

int main(int argc, char** argv) {
  return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH, 64, 64, draw);
}
