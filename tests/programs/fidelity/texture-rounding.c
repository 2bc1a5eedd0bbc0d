/*
 * texture-rounding.c - prog-fidelity-texture-rounding: how client values
 * become stored texels where implementations may round differently, and
 * Mesa's llvmpipe (which records the traces) does it its own way:
 * - the sized internal formats of GL 1.x whose components are narrower or
 *   wider than 8 bits (RGB4, RGB5, R3_G3_B2, RGBA2, RGBA4, RGB5_A1, RGB10,
 *   RGB10_A2, LUMINANCE4_ALPHA4, RGB16, ALPHA12, DEPTH_COMPONENT16),
 *   uploaded from GL_RGB/GL_FLOAT, GL_RGBA/GL_FLOAT and GL_RGBA/
 *   GL_UNSIGNED_SHORT values between the codes of those widths;
 * - the 8-bit signed normalized formats from GL_SHORT, GL_INT,
 *   GL_UNSIGNED_INT and GL_FLOAT values (none that Mesa stores as the code
 *   -128, which another implementation may store as -127: both are -1).
 * Each 8x8 image's component sizes are queried, it is read back with
 * glGetTexImage as GL_FLOAT and drawn on a quad (GL_REPLACE, NEAREST) read
 * back with glReadPixels. A replay that stores these formats at other
 * widths, or rounds to them otherwise, reads other values back.
 */
#include "fidelity.h"

struct narrow_case {
  GLenum internal_format, format, type;
};

static float rgb[64 * 3], rgba[64 * 4], depth[64];
static unsigned short us[64 * 4];
static short ss[64 * 4];
static int si[64 * 4];
static unsigned ui[64 * 4];
static float sf[64 * 4];

static const void* data_of(GLenum format, GLenum type) {
  if (format == GL_DEPTH_COMPONENT) return depth;
  if (type == GL_UNSIGNED_SHORT) return us;
  if (type == GL_SHORT) return ss;
  if (type == GL_INT) return si;
  if (type == GL_UNSIGNED_INT) return ui;
  if (format == GL_RED) return sf;
  return format == GL_RGB ? (const void*)rgb : (const void*)rgba;
}

static void fill(void) {
  int i;
  for (i = 0; i < 64 * 4; ++i) {
    /* spread over [0, 1], off every 2-, 3-, 4-, 5-, 8- and 10-bit code */
    const float v = (float)((i * 37) % 251) / 250.0f + 0.0013f * (float)(i % 3);
    rgba[i] = v > 1.0f ? 1.0f : v;
    us[i] = (unsigned short)((i * 4099 + 77) % 65536);
    ss[i] = (short)((i * 2311) % 65280 - 32512); /* -32512..32767: above the shorts Mesa stores as code -128 */
    si[i] = (int)(((unsigned)i * 2654435761u) >> 1) - 0x3FFFFFFF * (i % 2); /* both signs */
    ui[i] = (unsigned)i * 2654435761u;
    sf[i] = ((float)(i % 64) - 31.5f) / 31.0f + (float)(i % 5) * 0.5f / 127.0f; /* ties of 127ths */
    if (i < 64 * 3) rgb[i] = rgba[i];
    if (i < 64) depth[i] = (float)i / 63.0f * 0.999f + 0.00037f;
  }
}

static void draw(void) {
  static const struct narrow_case cases[] = {
      {GL_RGB4, GL_RGB, GL_FLOAT},
      {GL_RGB5, GL_RGB, GL_FLOAT},
      {GL_RGB5, GL_RGBA, GL_FLOAT},
      {GL_R3_G3_B2, GL_RGB, GL_FLOAT},
      {GL_R3_G3_B2, GL_RGBA, GL_UNSIGNED_SHORT},
      {GL_RGBA2, GL_RGBA, GL_FLOAT},
      {GL_RGBA4, GL_RGBA, GL_UNSIGNED_SHORT},
      {GL_RGB5_A1, GL_RGBA, GL_FLOAT},
      {GL_RGB5_A1, GL_RGBA, GL_UNSIGNED_SHORT},
      {GL_RGB10, GL_RGB, GL_FLOAT},
      {GL_RGB10_A2, GL_RGBA, GL_FLOAT},
      {GL_RGB10_A2, GL_RGBA, GL_UNSIGNED_SHORT},
      {GL_LUMINANCE4_ALPHA4, GL_RGBA, GL_UNSIGNED_SHORT},
      {GL_RGB16, GL_RGB, GL_FLOAT},
      {GL_ALPHA12, GL_RGBA, GL_FLOAT},
      {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT, GL_FLOAT},
      {GL_RGBA8_SNORM, GL_RGBA, GL_SHORT},
      {GL_RGBA8_SNORM, GL_RGBA, GL_INT},
      {GL_RGBA8_SNORM, GL_RGBA, GL_UNSIGNED_INT},
      {GL_R8_SNORM, GL_RED, GL_FLOAT},
  };
  static const GLenum sizes[6] = {GL_TEXTURE_RED_SIZE,   GL_TEXTURE_GREEN_SIZE,     GL_TEXTURE_BLUE_SIZE,
                                  GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_DEPTH_SIZE};
  static float back[64 * 4];
  static unsigned char pixels[64 * 64 * 4];
  GLint bits[6];
  GLuint tex;
  size_t i, k;
  fill();
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    const struct narrow_case* c = &cases[i];
    const int is_depth = c->format == GL_DEPTH_COMPONENT;
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)c->internal_format, 8, 8, 0, c->format, c->type, data_of(c->format, c->type));
    for (k = 0; k < 6; ++k) glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, sizes[k], &bits[k]);
    glGetTexImage(GL_TEXTURE_2D, 0, is_depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT, back);
    if (!is_depth) {
      glClear(GL_COLOR_BUFFER_BIT);
      fidelity_textured_quad();
      glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    }
    printf("0x%x from 0x%x/0x%x: bits %d %d %d %d L%d D%d, texel 9 %.6f %.6f %.6f %.6f, error 0x%x\n",
           c->internal_format, c->format, c->type, bits[0], bits[1], bits[2], bits[3], bits[4], bits[5], back[36],
           back[37], back[38], back[39], glGetError());
  }
  glDeleteTextures(1, &tex);
}

int main(int argc, char** argv) { return fidelity_main(argc, argv, GLUT_RGBA | GLUT_DOUBLE, 64, 64, draw); }
