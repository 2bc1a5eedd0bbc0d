// The textured span loops (raster/triangle_textured.cpp, raster/textured_span.h) must give the same bits as
// the general per-fragment path. GL_POLYGON_STIPPLE with its initial
// all-ones pattern changes no pixel but sends every fragment down the
// general path; without it, eligible triangles take the textured loops
// (checked with textured_rows_eligible, so the comparison cannot pass by
// both sides taking one path).
#include <gtest/gtest.h>

#include <bit>
#include <softgl/softgl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "main/context.h"
#include "raster/fragment_ops.h"
#include "raster/raster_queue.h"
#if defined(__x86_64__)
#include "raster/simd512.h"
#else
namespace sgl {
inline bool cpu_has_avx512() { return false; }
}  // namespace sgl
#endif

namespace {

struct TexCase {
  GLenum filter;           // GL_NEAREST or GL_LINEAR (mag filter; also the min filter unless mip)
  GLenum wrap;             // wrap_s; wrap_t is the next one in kWraps
  GLenum format;           // internal format and format of the image
  GLenum env;              // GL_MODULATE ... GL_ADD, or GL_COMBINE (see combine)
  int combine = 0;         // GL_COMBINE: 0 INTERPOLATE, 1 DOT3_RGBA, 2 ADD_SIGNED with a crossbar to unit 1
  bool two_units = false;  // unit 1 modulates a second texture (with a border)
  GLenum mip = 0;          // a mipmap min filter: unit 0 gets a full mipmap chain and a LOD bias
  float bias = 0.25f;      // that LOD bias
  int border = 0;          // unit 0's image border (without mipmaps)
  float scale = 1.0f;      // unit 0's coordinates scaled (minified: the last levels)
  bool flat = false, blend = false, fog = false, alpha = false, stencil = false;
  bool blend_multiply = false;          // with blend: GL_DST_COLOR, GL_SRC_COLOR (a lightmap pass's blend)
  GLenum blend_src = 0, blend_dst = 0;  // with blend: these functions instead
  // 0: an RGBA window; 1: no alpha bits (SOFTGL_ALPHA_BITS 0); 2: RGBA with
  // alpha 1.0 never written (cleared to 1, alpha write mask off: a partial
  // mask, the general path), what a window without alpha bits reads
  int window = 0;
};

struct Scene {
  std::vector<uint8_t> color;
  std::vector<uint32_t> depth;
  std::vector<uint8_t> stencil;
  bool eligible = false;
  bool eight_lanes = false;   // textured_rows_eight_lanes
  std::vector<uint8_t> read;  // with c.window: glReadPixels GL_RGBA of the colour buffer
};

constexpr GLenum kWraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};

GLenum next_wrap(GLenum w) {
  for (size_t i = 0; i < std::size(kWraps); ++i)
    if (kWraps[i] == w) return kWraps[(i + 1) % std::size(kWraps)];
  return GL_REPEAT;
}

int components(GLenum format) {
  switch (format) {
    case GL_RGBA: return 4;
    case GL_RGB: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

void upload(unsigned* st, int w, int h, int border, GLenum format) {
  std::vector<uint8_t> texels(size_t(w + 2 * border) * (h + 2 * border) * components(format));
  for (uint8_t& b : texels) {
    *st = *st * 1664525u + 1013904223u;
    b = uint8_t(*st >> 24);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum data_format = format == GL_INTENSITY ? GL_LUMINANCE : format;  // no GL_INTENSITY pixel format
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), w + 2 * border, h + 2 * border, border, data_format, GL_UNSIGNED_BYTE,
               texels.data());
}

Scene draw(bool general, const TexCase& c, unsigned seed) {
  const int W = 67, H = 45;  // odd sizes: partial bands
  Scene r;
  r.color.assign(size_t(W) * H * 4, 0);
  const int attribs[] = {SOFTGL_ALPHA_BITS, c.window == 1 ? 0 : 8, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8, 0};
  OSMesaContext ctx =
      c.window ? OSMesaCreateContextAttribs(attribs, nullptr) : OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  OSMesaMakeCurrent(ctx, r.color.data(), GL_UNSIGNED_BYTE, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  if (c.window == 2) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  }
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearDepth(0.75);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(c.flat ? GL_FLAT : GL_SMOOTH);
  unsigned st = seed;
  GLuint tex[2];
  glGenTextures(2, tex);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  upload(&st, 16, 8, c.mip ? 0 : c.border, c.format);
  if (c.mip) {
    for (int level = 1, w = 8, h = 4; w >= 1; ++level, w /= 2, h = std::max(1, h / 2)) {
      std::vector<uint8_t> texels(size_t(w) * h * components(c.format), uint8_t(40 * level));
      const GLenum data_format = c.format == GL_INTENSITY ? GL_LUMINANCE : c.format;
      glTexImage2D(GL_TEXTURE_2D, level, GLint(c.format), w, h, 0, data_format, GL_UNSIGNED_BYTE, texels.data());
    }
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, c.bias);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(c.mip ? c.mip : c.filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(c.filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(c.wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(next_wrap(c.wrap)));
  const float border[4] = {0.9f, 0.1f, 0.5f, 0.3f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glEnable(GL_TEXTURE_2D);
  const float env_color[4] = {0.2f, 0.7f, 0.4f, 0.6f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(c.env));
  if (c.env == GL_COMBINE) {
    if (c.combine == 0) {
      glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
      glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    } else if (c.combine == 1) {
      glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    } else {
      glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
      glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PRIMARY_COLOR);
      glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE);
      glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    }
  }
  if (c.two_units) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    upload(&st, 8, 4, 1, GL_RGB);  // with a border: texels outside the interior
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
  }
  if (c.blend) {
    glEnable(GL_BLEND);
    if (c.blend_src) glBlendFunc(c.blend_src, c.blend_dst);
    else if (c.blend_multiply) glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR);
    else glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (c.fog) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.25f);
  }
  if (c.alpha) {
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.3f);
  }
  if (c.stencil) {
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 2, 0xFF);
    glStencilOp(GL_INCR, GL_DECR_WRAP, GL_INCR);
  }
  if (general) glEnable(GL_POLYGON_STIPPLE);
  {
    sgl::Context* sc = sgl::current_context();
    r.eligible = sgl::textured_rows_eligible(sc, sgl::make_fragment_state(sc, false));
    r.eight_lanes = sgl::textured_rows_eight_lanes(sc, sgl::make_fragment_state(sc, false));
  }
  auto rnd = [&st] {
    st = st * 1664525u + 1013904223u;
    return float(st >> 8) / float(1u << 24);
  };
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3 * 60; ++i) {
    glColor4f(rnd() * 1.2f - 0.1f, rnd(), rnd(), rnd());
    // coordinates beyond [0, 1] (the wrap modes), q != 1 (the division)
    const float q = 0.5f + rnd();
    glMultiTexCoord4f(GL_TEXTURE0, (rnd() * 3 - 1) * q * c.scale, (rnd() * 3 - 1) * q * c.scale, 0.0f, q);
    glMultiTexCoord2f(GL_TEXTURE1, rnd() * 2 - 0.5f, rnd() * 2 - 0.5f);
    glVertex3f(rnd() * 4 - 2, rnd() * 4 - 2, -1.5f - rnd() * 8);
  }
  glEnd();
  glFinish();
  r.stencil.assign(size_t(W) * H, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (c.window) {
    r.read.assign(size_t(W) * H * 4, 0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, r.read.data());
  }
  glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r.stencil.data());
  GLint w, h, bpv;
  void* d;
  OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &d);
  r.depth.assign(static_cast<uint32_t*>(d), static_cast<uint32_t*>(d) + size_t(W) * H);
  glDeleteTextures(2, tex);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return r;
}

void expect_same(const TexCase& c, const char* what) {
  for (unsigned seed : {3u, 11u}) {
    const Scene a = draw(true, c, seed), b = draw(false, c, seed);
    EXPECT_FALSE(a.eligible) << what;
    EXPECT_TRUE(b.eligible) << what;
    // on a CPU with AVX-512 the textured loops go eight pixels at a time
    EXPECT_EQ(b.eight_lanes, sgl::cpu_has_avx512()) << what;
    EXPECT_TRUE(a.color == b.color && a.depth == b.depth && a.stencil == b.stencil) << what << " seed " << seed;
    // and the scene draws something textured: not only the clear colour
    EXPECT_NE(std::count(b.depth.begin(), b.depth.end(), b.depth[0]), ptrdiff_t(b.depth.size())) << what;
  }
}

TEST(TexturedPath, EnvModesFormatsAndFiltersSameBitsAsTheGeneralPath) {
  const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA};
  const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  int n = 0;
  for (GLenum filter : {GL_NEAREST, GL_LINEAR})
    for (GLenum env : envs)
      for (GLenum format : formats) {
        TexCase c{filter, kWraps[n % std::size(kWraps)], format, env};
        ++n;
        expect_same(c, ("filter " + std::to_string(filter) + " env " + std::to_string(env) + " format " +
                        std::to_string(format))
                           .c_str());
      }
}

TEST(TexturedPath, WrapModesSameBitsAsTheGeneralPath) {
  for (int border : {0, 1})
    for (GLenum filter : {GL_NEAREST, GL_LINEAR})
      for (GLenum wrap : kWraps) {
        TexCase c{filter, wrap, GL_RGBA, GL_MODULATE};
        c.border = border;
        expect_same(c, ("filter " + std::to_string(filter) + " wrap " + std::to_string(wrap) + " border " +
                        std::to_string(border))
                           .c_str());
      }
}

TEST(TexturedPath, CombineAndTwoUnitsSameBitsAsTheGeneralPath) {
  for (int combine : {0, 1, 2})
    for (bool two : {false, true}) {
      TexCase c{GL_LINEAR, GL_REPEAT, GL_RGBA, GL_COMBINE};
      c.combine = combine;
      c.two_units = two;
      expect_same(c, ("combine " + std::to_string(combine) + " two units " + std::to_string(two)).c_str());
    }
}

// Fog, blending, flat shading, the alpha test (colour before the tests) and
// the stencil test (the tests before texturing), alone and together.
TEST(TexturedPath, FragmentOpsSameBitsAsTheGeneralPath) {
  for (int bits = 0; bits < 32; ++bits) {
    TexCase c{GLenum(bits % 3 == 0 ? GL_NEAREST : GL_LINEAR), GL_REPEAT, GL_RGBA, GL_MODULATE};
    c.flat = bits & 1;
    c.blend = bits & 2;
    c.fog = bits & 4;
    c.alpha = bits & 8;
    c.stencil = bits & 16;
    c.two_units = bits == 31;
    c.blend_multiply = c.blend && (bits & 4) && !(bits & 16);
    expect_same(c, ("fragment ops " + std::to_string(bits)).c_str());
  }
}

// Mipmaps, and min != mag filters: the level of detail per pixel, with and
// without a LOD bias (without one, magnified pixels need no log2 in the
// eight-lane spans), alone and with a second unit.
TEST(TexturedPath, MipmapsSameBitsAsTheGeneralPath) {
  for (GLenum mip : {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                     GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_NEAREST})
    for (GLenum mag : {GL_NEAREST, GL_LINEAR})
      for (float bias : {0.25f, 0.0f, -0.75f}) {
        if (mip == mag) continue;  // no level of detail: the tests above
        TexCase c{mag, GL_REPEAT, GL_RGB, GL_MODULATE};
        c.mip = mip;
        c.bias = bias;
        c.scale = bias == 0.0f ? 40.0f : 1.0f;
        c.two_units = mip == GL_LINEAR_MIPMAP_LINEAR && bias < 0.0f;
        expect_same(c, ("min " + std::to_string(mip) + " mag " + std::to_string(mag) + " bias " + std::to_string(bias) +
                        " scale " + std::to_string(c.scale))
                           .c_str());
      }
}

// A window without alpha bits: the textured loops (eight lanes with
// AVX-512) still take its triangles, blend with a destination alpha of 1.0
// and read back alpha 1.0: the bytes of the alpha-masked RGBA window
// (general path), and of the general path in the window without alpha bits.
// The clear stores alpha 0.4 and every blended triangle its own alpha: a
// blend reading the stored byte would see them.
TEST(TexturedPath, AlphaLessWindowSameBitsAsTheGeneralPath) {
  const GLenum blends[][2] = {{GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA},
                              {GL_DST_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                              {GL_SRC_ALPHA_SATURATE, GL_ONE},
                              {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}};
  for (const auto& bf : blends)
    for (bool fog : {false, true})
      for (unsigned seed : {5u, 13u}) {
        TexCase c{GL_LINEAR, GL_REPEAT, GL_RGBA, GL_MODULATE};
        c.blend = true;
        c.blend_src = bf[0];
        c.blend_dst = bf[1];
        c.fog = fog;
        c.window = 2;
        const Scene ref = draw(true, c, seed);
        c.window = 1;
        const Scene gen = draw(true, c, seed), tex = draw(false, c, seed);
        const std::string what = "blend " + std::to_string(bf[0]) + "," + std::to_string(bf[1]) + " fog " +
                                 std::to_string(fog) + " seed " + std::to_string(seed);
        EXPECT_FALSE(ref.eligible) << what;
        EXPECT_TRUE(tex.eligible) << what;
        EXPECT_EQ(tex.eight_lanes, sgl::cpu_has_avx512()) << what;
        EXPECT_TRUE(tex.read == ref.read && tex.depth == ref.depth) << what;
        EXPECT_TRUE(gen.read == ref.read) << what;
        int opaque = 0;
        for (size_t i = 0; i < tex.read.size(); i += 4) opaque += tex.read[i + 3] == 255;
        EXPECT_EQ(opaque, int(tex.read.size() / 4)) << what;
        // the scene draws something (with the first and third blend, over
        // a destination alpha of 1.0, the colour stays the clear colour)
        EXPECT_NE(std::count(tex.depth.begin(), tex.depth.end(), tex.depth[0]), ptrdiff_t(tex.depth.size())) << what;
      }
}

// What is not eligible: a partial colour mask, a cube map.
TEST(TexturedPath, ColourMasksAndCubeMapsTakeTheGeneralPath) {
  std::vector<uint8_t> buf(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16);
  unsigned st = 1;
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  upload(&st, 4, 4, 0, GL_RGB);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  sgl::Context* sc = sgl::current_context();
  EXPECT_TRUE(sgl::textured_rows_eligible(sc, sgl::make_fragment_state(sc, false)));
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  EXPECT_FALSE(sgl::textured_rows_eligible(sc, sgl::make_fragment_state(sc, false)));
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  GLuint cube;
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  const uint8_t texel[3] = {10, 20, 30};
  for (int f = 0; f < 6; ++f)
    glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  ASSERT_TRUE(sgl::make_fragment_state(sc, false).texturing);
  EXPECT_FALSE(sgl::textured_rows_eligible(sc, sgl::make_fragment_state(sc, false)));
  glDeleteTextures(1, &cube);
  glDeleteTextures(1, &t);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace

// The eight-lane rows skip s / q and t / q where q is 1 in every lane: x / 1
// is x for every float but a signalling NaN (quieted), and the rows' s and t
// are results of arithmetic (conversions from double), never signalling.
TEST(TexturedPath, DivisionByOneKeepsEveryQuietFloat) {
  volatile float one = 1.0f;  // not folded
  const float d = one;
  uint64_t differed = 0;
  for (uint64_t u = 0; u <= 0xFFFFFFFFu; ++u) {
    const uint32_t bits = uint32_t(u);
    const bool signalling_nan =
        (bits & 0x7F800000u) == 0x7F800000u && (bits & 0x007FFFFFu) != 0 && (bits & 0x00400000u) == 0;
    if (signalling_nan) continue;
    // bit casts, not memcpy/memcmp: those are calls in Debug and sanitizer
    // builds (ASan intercepts memcmp), 2^32 of them
    differed += std::bit_cast<uint32_t>(std::bit_cast<float>(bits) / d) != bits;
  }
  EXPECT_EQ(differed, 0u);
}
