// The packed pixel types against the bit layouts of GL 2.1 tables 3.9-3.11,
// written out here (component, shift, width) rather than derived: the plain
// types put the first component in the most significant bits, the _REV
// types in the least significant ones. Texture uploads and readbacks
// (glTexImage2D, glGetTexImage) and the pixel path (glDrawPixels,
// glReadPixels) share one packer (pipeline/src/pixel/pixel_pack.cpp); both
// must see the same layout. Also the direct GL_RGBA/GL_UNSIGNED_BYTE read.
#include <gtest/gtest.h>
#include <softgl/osmesa.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "gl_api.h"

namespace {

struct Field {
  int shift, width;
};
struct PackedCase {
  const char* name;
  GLenum type;
  int bytes, n;
  Field f[4];  // first, second, third, fourth component of the format
};

const PackedCase kCases[] = {
    {"3_3_2", GL_UNSIGNED_BYTE_3_3_2, 1, 3, {{5, 3}, {2, 3}, {0, 2}}},
    {"2_3_3_REV", GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {{0, 3}, {3, 3}, {6, 2}}},
    {"5_6_5", GL_UNSIGNED_SHORT_5_6_5, 2, 3, {{11, 5}, {5, 6}, {0, 5}}},
    {"5_6_5_REV", GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {{0, 5}, {5, 6}, {11, 5}}},
    {"4_4_4_4", GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {{12, 4}, {8, 4}, {4, 4}, {0, 4}}},
    {"4_4_4_4_REV", GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {{0, 4}, {4, 4}, {8, 4}, {12, 4}}},
    {"5_5_5_1", GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {{11, 5}, {6, 5}, {1, 5}, {0, 1}}},
    {"1_5_5_5_REV", GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {{0, 5}, {5, 5}, {10, 5}, {15, 1}}},
    {"8_8_8_8", GL_UNSIGNED_INT_8_8_8_8, 4, 4, {{24, 8}, {16, 8}, {8, 8}, {0, 8}}},
    {"8_8_8_8_REV", GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {{0, 8}, {8, 8}, {16, 8}, {24, 8}}},
    {"10_10_10_2", GL_UNSIGNED_INT_10_10_10_2, 4, 4, {{22, 10}, {12, 10}, {2, 10}, {0, 2}}},
    {"2_10_10_10_REV", GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {{0, 10}, {10, 10}, {20, 10}, {30, 2}}},
};

// A value of component k that survives the 8-bit storage of textures and
// of the framebuffer and differs from the other components' values.
uint32_t component_value(int k, int width) {
  const uint32_t mask = (1u << width) - 1u;
  if (width == 10) return mask - 341u * uint32_t(k);  // 1023, 682, 341: multiples of 1023/3
  if (width <= 2) return width == 1 ? 1u : 2u;
  return mask - uint32_t(k);
}

// RGBA slot of component k of format.
int slot(GLenum format, int k) {
  static const int bgra[4] = {2, 1, 0, 3};
  return format == GL_BGRA ? bgra[k] : k;
}

class PixelPack : public ::testing::Test {
 protected:
  static constexpr int W = 8, H = 8;
  void SetUp() override {
    buf_.assign(W * H * 4, 0);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(ctx_);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, W, H));
  }
  void TearDown() override {
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  std::vector<uint8_t> buf_;
  OSMesaContext ctx_ = nullptr;
};

// One element of c in client memory (native byte order, as GL reads it).
std::vector<uint8_t> element_bytes(const PackedCase& c, uint32_t word) {
  std::vector<uint8_t> out(4, 0);
  if (c.bytes == 1) out[0] = uint8_t(word);
  if (c.bytes == 2) {
    uint16_t v = uint16_t(word);
    std::memcpy(out.data(), &v, 2);
  }
  if (c.bytes == 4) std::memcpy(out.data(), &word, 4);
  return out;
}

uint32_t element_word(const PackedCase& c, const uint8_t* p) {
  if (c.bytes == 1) return p[0];
  if (c.bytes == 2) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

TEST_F(PixelPack, PackedTypesFollowTheSpecLayoutInTexturesAndThePixelPath) {
  for (const PackedCase& c : kCases) {
    for (GLenum format : {GLenum(GL_RGB), GLenum(GL_RGBA), GLenum(GL_BGRA)}) {
      if ((c.n == 3) != (format == GL_RGB)) continue;
      SCOPED_TRACE(std::string(c.name) + (format == GL_RGB ? " RGB" : format == GL_RGBA ? " RGBA" : " BGRA"));
      uint32_t word = 0;
      uint8_t expect[4] = {0, 0, 0, 255};
      for (int k = 0; k < c.n; ++k) {
        const uint32_t v = component_value(k, c.f[k].width);
        word |= v << c.f[k].shift;
        expect[slot(format, k)] = uint8_t(std::lround(v * 255.0 / double((1u << c.f[k].width) - 1u)));
      }
      const std::vector<uint8_t> client = element_bytes(c, word);

      // texture upload, read back as RGBA bytes and in the packed type
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, format, c.type, client.data());
      ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
      uint8_t rgba[4] = {0, 0, 0, 0};
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(rgba[i], expect[i]) << "texture component " << i;
      uint8_t back[4] = {0, 0, 0, 0};
      glGetTexImage(GL_TEXTURE_2D, 0, format, c.type, back);
      EXPECT_EQ(element_word(c, back), word) << "glGetTexImage";

      // glDrawPixels of the same element, glReadPixels as RGBA bytes and in the packed type
      glWindowPos2i(0, 0);
      glDrawPixels(1, 1, format, c.type, client.data());
      uint8_t fb[4] = {0, 0, 0, 0};
      glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, fb);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(fb[i], expect[i]) << "framebuffer component " << i;
      uint8_t read[4] = {0, 0, 0, 0};
      glReadPixels(0, 0, 1, 1, format, c.type, read);
      EXPECT_EQ(element_word(c, read), word) << "glReadPixels";
    }
  }
}

// glGetTexImage with a packed type packs into the whole pack state: row
// length and skips address the groups, the bytes between them are untouched.
TEST_F(PixelPack, TextureReadbackOfARevTypeHonoursThePackState) {
  const uint16_t texels[4] = {0x4321, 0x8765, 0xCBA9, 0x0FED};  // 4_4_4_4_REV: R in bits 0-3
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, texels);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glPixelStorei(GL_PACK_ROW_LENGTH, 3);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  std::vector<uint16_t> out(3 * 3, 0xEEEE);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, out.data());
  const std::vector<uint16_t> expect = {0xEEEE, 0xEEEE, 0xEEEE,  // skipped row
                                        0xEEEE, 0x4321, 0x8765,  // skip pixel, row 0
                                        0xEEEE, 0xCBA9, 0x0FED};
  EXPECT_EQ(out, expect);
  uint8_t rgba[4];
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, texels);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(rgba[0], 0x33);  // BGRA: B in bits 0-3, G 4-7, R 8-11, A 12-15
  EXPECT_EQ(rgba[1], 0x22);
  EXPECT_EQ(rgba[2], 0x11);
  EXPECT_EQ(rgba[3], 0x44);
}

// The direct GL_RGBA/GL_UNSIGNED_BYTE read and the general one (taken with
// a red bias of 1/1024: less than half a step, so the same bytes) write the
// same bytes under the pack state, and neither writes the groups outside
// the window.
TEST_F(PixelPack, DirectRgba8ReadMatchesTheGeneralPath) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 5);  // 20 bytes a row, 24 aligned to 8
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  std::vector<uint8_t> direct(24 * 3, 0xEE), general(24 * 3, 0xEE);
  glReadPixels(W - 2, H - 1, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, direct.data());
  glPixelTransferf(GL_RED_BIAS, 1.0f / 1024.0f);
  glReadPixels(W - 2, H - 1, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, general.data());
  glPixelTransferf(GL_RED_BIAS, 0.0f);
  EXPECT_EQ(direct, general);
  const uint8_t clear[4] = {51, 102, 153, 204};
  for (size_t i = 0; i < direct.size(); ++i) {
    const bool in_window = i >= 24 && i < 24 + 8;  // row 0 (after the skipped one), columns W-2 and W-1
    EXPECT_EQ(direct[i], in_window ? clear[i % 4] : 0xEE) << "byte " << i;
  }
}

}  // namespace
