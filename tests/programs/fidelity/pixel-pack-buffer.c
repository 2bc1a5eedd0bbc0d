/*
 * pixel-pack-buffer.c - glReadPixels and glGetTexImage into a pixel pack
 * buffer at offset 0 (NULL), whose contents are then uploaded from the same
 * buffer bound as the unpack buffer and drawn: the replay must run both
 * reads into the buffer (with or without --verify: the buffer's contents
 * change), not skip them as readbacks with nothing recorded. Each drawn
 * result is read back into client memory; the replay must give back every
 * readback exactly.
 */
#include "fidelity.h"

static GLubyte pixels[32 * 32 * 4];

static void draw(void) {
  GLuint buffer, textures[2];
  int i;
  glViewport(0, 0, 32, 32);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  /* a picture: four coloured quadrants */
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) {
    float x = (float)(i % 2) - 1, y = (float)(i / 2) - 1;
    glColor3f(i & 1 ? 1.0f : 0.2f, i & 2 ? 1.0f : 0.4f, 0.6f);
    glVertex2f(x, y);
    glVertex2f(x + 1, y);
    glVertex2f(x + 1, y + 1);
    glVertex2f(x, y + 1);
  }
  glEnd();

  glGenBuffers(1, &buffer);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
  glBufferData(GL_PIXEL_PACK_BUFFER, sizeof pixels, NULL, GL_STREAM_COPY);
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

  /* the picture back as a texture from the buffer, drawn mirrored */
  glGenTextures(2, textures);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glScalef(-1, 1, 1);
  fidelity_textured_quad();
  glLoadIdentity();
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

  /* the texture's image through glGetTexImage into the buffer, uploaded to a
   * second texture, drawn upside down */
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glScalef(1, -1, 1);
  fidelity_textured_quad();
  glLoadIdentity();
  glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glDeleteTextures(2, textures);
  glDeleteBuffers(1, &buffer);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
