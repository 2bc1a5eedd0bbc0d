/*
 * copy-image-names.c - ARB_copy_image's glCopyImageSubData names a texture
 * or a renderbuffer by its target. A texture deleted before the copied ones
 * are made gives the backend other names than the trace's (soft reuses a
 * freed name, Mesa does not), so the replay must map srcName and dstName as
 * textures, or as renderbuffers under GL_RENDERBUFFER. The copies are read
 * back with glGetTexImage and drawn.
 */
#include "fidelity.h"

static GLubyte texels[16 * 16 * 4];
static GLubyte pixels[64 * 64 * 4];

static void draw(void) {
  PFNGLCOPYIMAGESUBDATAPROC copy_image =
      (PFNGLCOPYIMAGESUBDATAPROC)(void (*)(void))glutGetProcAddress("glCopyImageSubData");
  GLuint freed, tex[2], rb, fbo;
  int i;
  if (!copy_image) {
    fprintf(stderr, "copy-image-names: glCopyImageSubData missing\n");
    exit(1);
  }
  for (i = 0; i < 16 * 16 * 4; ++i) texels[i] = (GLubyte)(i * 7 + i / 5);
  glGenTextures(1, &freed);
  glDeleteTextures(1, &freed);
  glGenTextures(2, tex);
  for (i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, tex[i]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, i == 0 ? texels : NULL);
  }
  /* a renderbuffer cleared through a framebuffer object */
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16, 16);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  /* texture to texture, renderbuffer to texture */
  copy_image(tex[0], GL_TEXTURE_2D, 0, 2, 2, 0, tex[1], GL_TEXTURE_2D, 0, 0, 0, 0, 12, 12, 1);
  copy_image(rb, GL_RENDERBUFFER, 0, 0, 0, 0, tex[1], GL_TEXTURE_2D, 0, 8, 8, 0, 8, 8, 1);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glViewport(0, 0, 64, 64);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  fidelity_textured_quad();
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
  glDeleteTextures(2, tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
