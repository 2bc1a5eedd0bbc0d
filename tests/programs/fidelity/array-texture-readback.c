/*
 * array-texture-readback.c - glGetTexImage of a 2D array texture (16 layers
 * of 256x256 RGBA8, 4 MiB): the replay sizes the destination from the
 * level, and must count every layer (a 3D image under the pack state), not
 * one (it wrote 4 MiB into 256 KiB and crashed osmesa). One layer of the
 * texels it returned is uploaded as a 2D texture and drawn, and the picture
 * read back; the replay must give it back exactly.
 */
#include "fidelity.h"

#include <string.h>

enum { kSize = 256, kLayers = 16 };

static void draw(void) {
  static GLubyte texels[kLayers * kSize * kSize * 4], back[kLayers * kSize * kSize * 4];
  static GLubyte pixels[32 * 32 * 4];
  GLuint tex[2];
  int i;
  for (i = 0; i < kLayers * kSize * kSize; ++i) {
    texels[4 * i] = (GLubyte)(i / (kSize * kSize) * 16);
    texels[4 * i + 1] = (GLubyte)(i % kSize);
    texels[4 * i + 2] = (GLubyte)(i / kSize % kSize);
    texels[4 * i + 3] = 255;
  }
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D_ARRAY_EXT, tex[0]);
  glTexImage3D(GL_TEXTURE_2D_ARRAY_EXT, 0, GL_RGBA8, kSize, kSize, kLayers, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  memset(back, 0, sizeof back);
  glGetTexImage(GL_TEXTURE_2D_ARRAY_EXT, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
  /* layer 11 as a 2D texture over the window */
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, back + 11 * kSize * kSize * 4);
  glViewport(0, 0, 32, 32);
  glClear(GL_COLOR_BUFFER_BIT);
  fidelity_textured_quad();
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glDeleteTextures(2, tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
