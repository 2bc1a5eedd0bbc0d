/*
 * compressed-textures.c - prog-fidelity-compressed-textures: textures given
 * as S3TC (DXT1 RGB and RGBA, DXT3, DXT5) and RGTC (RED, SIGNED_RED, RG)
 * blocks with glCompressedTexImage2D, one 8x8 image of four blocks each
 * (both DXT1 modes, every 2- and 3-bit index), a block replaced with
 * glCompressedTexSubImage2D, each drawn on a quad (GL_REPLACE, NEAREST,
 * blended over grey for the alpha formats) and read back with glReadPixels;
 * the level's GL_TEXTURE_COMPRESSED_IMAGE_SIZE and glGetCompressedTexImage.
 */
#include <string.h>

#include "fidelity.h"

/* four colour blocks: c0 > c1 (four colours), c0 <= c1 (three and black or transparent) */
static const unsigned char colour_blocks[4][8] = {
    {0x1f, 0xf8, 0xe0, 0x07, 0xe4, 0x1b, 0x4e, 0xb1},
    {0xe0, 0x07, 0x1f, 0xf8, 0x1b, 0xe4, 0xb1, 0x4e},
    {0x00, 0x00, 0xff, 0xff, 0x39, 0x93, 0xc6, 0x6c},
    {0x55, 0xad, 0x55, 0xad, 0xff, 0x00, 0xaa, 0x55},
};
/* interpolated blocks: a0 > a1 (eight values), a0 <= a1 (six, 0 and max) */
static const unsigned char value_blocks[4][8] = {
    {0xf0, 0x10, 0x88, 0xc6, 0xfa, 0x05, 0x39, 0x77},
    {0x20, 0xd0, 0x88, 0xc6, 0xfa, 0x05, 0x39, 0x77},
    {0x80, 0x7f, 0x53, 0x97, 0x2e, 0xd1, 0x64, 0x0b},
    {0x05, 0x85, 0xff, 0x00, 0x24, 0x92, 0x49, 0xb6},
};

static void draw(void) {
  static const GLenum formats[] = {GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                                   GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                                   GL_COMPRESSED_RGBA_S3TC_DXT3_EXT,
                                   GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
                                   GL_COMPRESSED_RED_RGTC1,
                                   GL_COMPRESSED_SIGNED_RED_RGTC1,
                                   GL_COMPRESSED_RG_RGTC2};
  static unsigned char data[4 * 16], back[4 * 16], pixels[32 * 32 * 4];
  GLuint tex;
  GLint size = 0;
  size_t f;
  int b, block_bytes;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
  for (f = 0; f < sizeof formats / sizeof formats[0]; ++f) {
    const GLenum fmt = formats[f];
    const int dxt = fmt <= GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    block_bytes = fmt == GL_COMPRESSED_RGB_S3TC_DXT1_EXT || fmt == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT ||
                          fmt == GL_COMPRESSED_RED_RGTC1 || fmt == GL_COMPRESSED_SIGNED_RED_RGTC1
                      ? 8
                      : 16;
    for (b = 0; b < 4; ++b) {
      unsigned char* o = data + b * block_bytes;
      if (block_bytes == 8) {
        memcpy(o, dxt ? colour_blocks[b] : value_blocks[b], 8);
      } else if (dxt) {
        memcpy(o, value_blocks[b], 8); /* DXT3: explicit alphas; DXT5: interpolated */
        memcpy(o + 8, colour_blocks[b], 8);
      } else {
        memcpy(o, value_blocks[b], 8);
        memcpy(o + 8, value_blocks[3 - b], 8);
      }
    }
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, fmt, 8, 8, 0, 4 * block_bytes, data);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &size);
    glClear(GL_COLOR_BUFFER_BIT);
    if (fmt != GL_COMPRESSED_RGB_S3TC_DXT1_EXT) glEnable(GL_BLEND);
    fidelity_textured_quad();
    glDisable(GL_BLEND);
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    /* the top-right block replaced by the first one */
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, fmt, block_bytes, data);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
    glClear(GL_COLOR_BUFFER_BIT);
    fidelity_textured_quad();
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    printf("0x%x: %d bytes, block 3 %s, pixel (20, 20) %d %d %d %d, error 0x%x\n", fmt, size,
           memcmp(back + 3 * block_bytes, data, (size_t)block_bytes) == 0 ? "replaced" : "kept",
           pixels[(20 * 32 + 20) * 4], pixels[(20 * 32 + 20) * 4 + 1], pixels[(20 * 32 + 20) * 4 + 2],
           pixels[(20 * 32 + 20) * 4 + 3], glGetError());
  }
  glDeleteTextures(1, &tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 32, 32, draw); }
