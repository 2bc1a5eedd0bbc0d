/*
 * unpack-skip-images-2d.c - prog-fidelity-unpack-skip-images-2d:
 * GL_UNPACK_SKIP_IMAGES and GL_UNPACK_IMAGE_HEIGHT apply to 3D images only
 * (GL 2.1 3.8.1). With both set, 2D and 1D textures are uploaded
 * (glTexImage2D, glTexSubImage2D, glTexImage1D, also compiled into a display
 * list) and drawn, and a 3D texture's slice is read with them applied; each
 * result read back with glReadPixels. A replay that skips images of a 2D
 * upload reads past the image (other colours).
 */
#include "fidelity.h"

static unsigned char texels[2 * 16 * 16 * 4];

static void quad(GLenum target) {
  glEnable(target);
  glBegin(GL_QUADS);
  glTexCoord3f(0, 0, 0.75f);
  glVertex2f(-1, -1);
  glTexCoord3f(1, 0, 0.75f);
  glVertex2f(1, -1);
  glTexCoord3f(1, 1, 0.75f);
  glVertex2f(1, 1);
  glTexCoord3f(0, 1, 0.75f);
  glVertex2f(-1, 1);
  glEnd();
  glDisable(target);
}

static void draw(void) {
  static unsigned char pixels[32 * 32 * 4];
  GLuint tex[3], list;
  int i;
  for (i = 0; i < (int)sizeof texels; ++i) texels[i] = (unsigned char)(i * 7 + i / 1024 * 100);
  glGenTextures(3, tex);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 16);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  quad(GL_TEXTURE_2D);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, texels + 64);
  quad(GL_TEXTURE_2D);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, texels + 512);
  glEndList();
  glCallList(list);
  quad(GL_TEXTURE_2D);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glBindTexture(GL_TEXTURE_1D, tex[1]);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels + 4);
  quad(GL_TEXTURE_1D);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  /* a 3D texture of one slice: the slice is the second image of the client data */
  glBindTexture(GL_TEXTURE_3D, tex[2]);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  quad(GL_TEXTURE_3D);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  printf("pixel 5: %d %d %d %d, error 0x%x\n", pixels[20], pixels[21], pixels[22], pixels[23], glGetError());
  glDeleteLists(list, 1);
  glDeleteTextures(3, tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
