/*
 * texture-formats.c - prog-fidelity-texture-formats: the texture internal
 * formats a GL 1.x program finds on a GL 3+ driver (ARB_texture_rg,
 * ARB_texture_float, EXT_texture_snorm, EXT_texture_sRGB,
 * EXT_texture_shared_exponent, EXT_packed_float, DEPTH_COMPONENT32F) and
 * EXT_texture_swizzle. Each 4x4 image is uploaded, read back with
 * glGetTexImage as GL_FLOAT and GL_UNSIGNED_BYTE, its internal format
 * queried, and drawn on a quad (GL_REPLACE, NEAREST) read back with
 * glReadPixels; then GL_RG through glDrawPixels. The values
 * are ones every implementation stores alike (representable in the packed
 * formats; no signed byte -128, whose readback is implementation-defined).
 */
#include "fidelity.h"

struct format_case {
  GLenum internal_format, format, type;
};

static float fl[16 * 4];
static signed char sb[16 * 4];
static unsigned char ub[16 * 4];

static const void* data_of(GLenum type) {
  if (type == GL_FLOAT) return fl;
  if (type == GL_BYTE) return sb;
  return ub;
}

static void fill(void) {
  /* exact in 16-bit floats, RGB9_E5 (a common exponent) and 6/5-bit mantissas */
  static const float values[8] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 1.5f, 0.375f, 0.125f};
  int i;
  for (i = 0; i < 16 * 4; ++i) {
    fl[i] = values[(i * 5 + i / 4) % 8];
    sb[i] = (signed char)((i * 37) % 255 - 127); /* -127..127 */
    ub[i] = (unsigned char)((i * 67 + 13) % 256);
  }
  fl[3] = -0.5f; /* negative and large values: float formats keep them, others clamp */
  fl[7] = 3.0f;
}

static void draw(void) {
  static const struct format_case cases[] = {
      {GL_RG8, GL_RG, GL_UNSIGNED_BYTE},
      {GL_R16, GL_RED, GL_UNSIGNED_BYTE},
      {GL_R16F, GL_RED, GL_FLOAT},
      {GL_RG32F, GL_RG, GL_FLOAT},
      {GL_RGBA32F_ARB, GL_RGBA, GL_FLOAT},
      {GL_RGB16F_ARB, GL_RGB, GL_FLOAT},
      {GL_LUMINANCE_ALPHA32F_ARB, GL_LUMINANCE_ALPHA, GL_FLOAT},
      {GL_R8_SNORM, GL_RED, GL_BYTE},
      {GL_RGBA8_SNORM, GL_RGBA, GL_BYTE},
      {GL_SRGB8, GL_RGB, GL_UNSIGNED_BYTE},
      {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE},
      {GL_SLUMINANCE8, GL_LUMINANCE, GL_UNSIGNED_BYTE},
      {GL_RGB9_E5, GL_RGB, GL_FLOAT},
      {GL_R11F_G11F_B10F, GL_RGB, GL_FLOAT},
  };
  static float fback[16 * 4];
  static unsigned char ubback[16 * 4], pixels[64 * 64 * 4];
  static const GLint swizzle[4] = {GL_BLUE, GL_ALPHA, GL_ONE, GL_RED};
  const float depth[16] = {0.0f, 0.1f, 0.123456789f, 0.5f, 0.75f, 1.0f,  0.3f,  0.9f,
                           0.2f, 0.4f, 0.6f,         0.8f, 0.05f, 0.95f, 0.33f, 0.66f};
  GLint iv[4];
  GLuint tex;
  size_t i;
  unsigned char rg[8 * 8 * 2];
  fill();
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    const struct format_case* c = &cases[i];
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)c->internal_format, 4, 4, 0, c->format, c->type, data_of(c->type));
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, iv);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, fback);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ubback);
    glClear(GL_COLOR_BUFFER_BIT);
    fidelity_textured_quad();
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    printf("0x%x: internal format 0x%x, texel 1 %g %g %g %g, error 0x%x\n", c->internal_format, iv[0], fback[4],
           fback[5], fback[6], fback[7], glGetError());
  }
  /* the swizzle of the last texture: (B, A, 1, R) */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, ub);
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, iv);
  glClear(GL_COLOR_BUFFER_BIT);
  fidelity_textured_quad();
  glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  printf("swizzle 0x%x 0x%x 0x%x 0x%x, error 0x%x\n", iv[0], iv[1], iv[2], iv[3], glGetError());
  /* a float depth texture keeps float precision */
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, fback);
  printf("depth32f: %.9g, error 0x%x\n", fback[2], glGetError());
  /* GL_RG through the pixel path */
  for (i = 0; i < sizeof rg; ++i) rg[i] = (unsigned char)(i * 29);
  glWindowPos2i(8, 8);
  glDrawPixels(8, 8, GL_RG, GL_UNSIGNED_BYTE, rg);
  glReadPixels(8, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  printf("RG pixels: %d %d %d, error 0x%x\n", pixels[4], pixels[5], pixels[6], glGetError());
  glDeleteTextures(1, &tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
