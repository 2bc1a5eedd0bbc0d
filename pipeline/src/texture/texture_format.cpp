// Texture internal formats and the quantization of their texels: see
// texture_format.h.
#include "texture/texture_format.h"

#include <algorithm>
#include <cmath>

#include "pixel/pixel_pack.h"

namespace sgl {

namespace {

struct FormatEntry {
  GLenum internal_format;
  TextureFormat format;
};

constexpr TexelCoding U = TexelCoding::kUnorm, S = TexelCoding::kSnorm, H = TexelCoding::kHalf, F = TexelCoding::kFloat,
                      SRGB = TexelCoding::kSrgb;

// GL 1.5 table 3.16 (and the generic compressed names, stored uncompressed),
// ARB_texture_rg, ARB_texture_float, EXT_texture_snorm, EXT_texture_sRGB,
// EXT_texture_shared_exponent, EXT_packed_float, ARB_depth_buffer_float.
// The sized formats of GL 1.5 keep 8 bits a component (as an RGBA8
// implementation does); the newer ones keep what their names say.
const FormatEntry kFormats[] = {
    {GL_ALPHA, {GL_ALPHA, U, 8}},
    {GL_ALPHA4, {GL_ALPHA, U, 8}},
    {GL_ALPHA8, {GL_ALPHA, U, 8}},
    {GL_ALPHA12, {GL_ALPHA, U, 8}},
    {GL_ALPHA16, {GL_ALPHA, U, 8}},
    {GL_COMPRESSED_ALPHA, {GL_ALPHA, U, 8}},
    {1, {GL_LUMINANCE, U, 8}},
    {GL_LUMINANCE, {GL_LUMINANCE, U, 8}},
    {GL_LUMINANCE4, {GL_LUMINANCE, U, 8}},
    {GL_LUMINANCE8, {GL_LUMINANCE, U, 8}},
    {GL_LUMINANCE12, {GL_LUMINANCE, U, 8}},
    {GL_LUMINANCE16, {GL_LUMINANCE, U, 8}},
    {GL_COMPRESSED_LUMINANCE, {GL_LUMINANCE, U, 8}},
    {2, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE_ALPHA, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE4_ALPHA4, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE6_ALPHA2, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE8_ALPHA8, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE12_ALPHA4, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE12_ALPHA12, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_LUMINANCE16_ALPHA16, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_COMPRESSED_LUMINANCE_ALPHA, {GL_LUMINANCE_ALPHA, U, 8}},
    {GL_INTENSITY, {GL_INTENSITY, U, 8}},
    {GL_INTENSITY4, {GL_INTENSITY, U, 8}},
    {GL_INTENSITY8, {GL_INTENSITY, U, 8}},
    {GL_INTENSITY12, {GL_INTENSITY, U, 8}},
    {GL_INTENSITY16, {GL_INTENSITY, U, 8}},
    {GL_COMPRESSED_INTENSITY, {GL_INTENSITY, U, 8}},
    {3, {GL_RGB, U, 8}},
    {GL_RGB, {GL_RGB, U, 8}},
    {GL_R3_G3_B2, {GL_RGB, U, 8}},
    {GL_RGB4, {GL_RGB, U, 8}},
    {GL_RGB5, {GL_RGB, U, 8}},
    {GL_RGB8, {GL_RGB, U, 8}},
    {GL_RGB10, {GL_RGB, U, 8}},
    {GL_RGB12, {GL_RGB, U, 8}},
    {GL_RGB16, {GL_RGB, U, 8}},
    {GL_COMPRESSED_RGB, {GL_RGB, U, 8}},
    {4, {GL_RGBA, U, 8}},
    {GL_RGBA, {GL_RGBA, U, 8}},
    {GL_RGBA2, {GL_RGBA, U, 8}},
    {GL_RGBA4, {GL_RGBA, U, 8}},
    {GL_RGB5_A1, {GL_RGBA, U, 8}},
    {GL_RGBA8, {GL_RGBA, U, 8}},
    {GL_RGB10_A2, {GL_RGBA, U, 8}},
    {GL_RGBA12, {GL_RGBA, U, 8}},
    {GL_RGBA16, {GL_RGBA, U, 8}},
    {GL_COMPRESSED_RGBA, {GL_RGBA, U, 8}},
    {GL_DEPTH_COMPONENT, {GL_DEPTH_COMPONENT, TexelCoding::kDepth24, 24}},
    {GL_DEPTH_COMPONENT16, {GL_DEPTH_COMPONENT, TexelCoding::kDepth24, 24}},
    {GL_DEPTH_COMPONENT24, {GL_DEPTH_COMPONENT, TexelCoding::kDepth24, 24}},
    {GL_DEPTH_COMPONENT32, {GL_DEPTH_COMPONENT, TexelCoding::kDepth24, 24}},
    // ARB_texture_rg (the integer formats need EXT_texture_integer: not accepted)
    {GL_RED, {GL_RED, U, 8}},
    {GL_R8, {GL_RED, U, 8}},
    {GL_R16, {GL_RED, U, 16}},
    {GL_COMPRESSED_RED, {GL_RED, U, 8}},
    {GL_RG, {GL_RG, U, 8}},
    {GL_RG8, {GL_RG, U, 8}},
    {GL_RG16, {GL_RG, U, 16}},
    {GL_COMPRESSED_RG, {GL_RG, U, 8}},
    {GL_R16F, {GL_RED, H, 16}},
    {GL_R32F, {GL_RED, F, 32}},
    {GL_RG16F, {GL_RG, H, 16}},
    {GL_RG32F, {GL_RG, F, 32}},
    // ARB_texture_float
    {GL_RGBA32F_ARB, {GL_RGBA, F, 32}},
    {GL_RGB32F_ARB, {GL_RGB, F, 32}},
    {GL_ALPHA32F_ARB, {GL_ALPHA, F, 32}},
    {GL_INTENSITY32F_ARB, {GL_INTENSITY, F, 32}},
    {GL_LUMINANCE32F_ARB, {GL_LUMINANCE, F, 32}},
    {GL_LUMINANCE_ALPHA32F_ARB, {GL_LUMINANCE_ALPHA, F, 32}},
    {GL_RGBA16F_ARB, {GL_RGBA, H, 16}},
    {GL_RGB16F_ARB, {GL_RGB, H, 16}},
    {GL_ALPHA16F_ARB, {GL_ALPHA, H, 16}},
    {GL_INTENSITY16F_ARB, {GL_INTENSITY, H, 16}},
    {GL_LUMINANCE16F_ARB, {GL_LUMINANCE, H, 16}},
    {GL_LUMINANCE_ALPHA16F_ARB, {GL_LUMINANCE_ALPHA, H, 16}},
    // EXT_texture_snorm
    {GL_RED_SNORM, {GL_RED, S, 8}},
    {GL_R8_SNORM, {GL_RED, S, 8}},
    {GL_R16_SNORM, {GL_RED, S, 16}},
    {GL_RG_SNORM, {GL_RG, S, 8}},
    {GL_RG8_SNORM, {GL_RG, S, 8}},
    {GL_RG16_SNORM, {GL_RG, S, 16}},
    {GL_RGB_SNORM, {GL_RGB, S, 8}},
    {GL_RGB8_SNORM, {GL_RGB, S, 8}},
    {GL_RGB16_SNORM, {GL_RGB, S, 16}},
    {GL_RGBA_SNORM, {GL_RGBA, S, 8}},
    {GL_RGBA8_SNORM, {GL_RGBA, S, 8}},
    {GL_RGBA16_SNORM, {GL_RGBA, S, 16}},
    {GL_ALPHA_SNORM, {GL_ALPHA, S, 8}},
    {GL_ALPHA8_SNORM, {GL_ALPHA, S, 8}},
    {GL_ALPHA16_SNORM, {GL_ALPHA, S, 16}},
    {GL_LUMINANCE_SNORM, {GL_LUMINANCE, S, 8}},
    {GL_LUMINANCE8_SNORM, {GL_LUMINANCE, S, 8}},
    {GL_LUMINANCE16_SNORM, {GL_LUMINANCE, S, 16}},
    {GL_LUMINANCE_ALPHA_SNORM, {GL_LUMINANCE_ALPHA, S, 8}},
    {GL_LUMINANCE8_ALPHA8_SNORM, {GL_LUMINANCE_ALPHA, S, 8}},
    {GL_LUMINANCE16_ALPHA16_SNORM, {GL_LUMINANCE_ALPHA, S, 16}},
    {GL_INTENSITY_SNORM, {GL_INTENSITY, S, 8}},
    {GL_INTENSITY8_SNORM, {GL_INTENSITY, S, 8}},
    {GL_INTENSITY16_SNORM, {GL_INTENSITY, S, 16}},
    // EXT_texture_sRGB (the generic compressed names stored uncompressed)
    {GL_SRGB, {GL_RGB, SRGB, 8}},
    {GL_SRGB8, {GL_RGB, SRGB, 8}},
    {GL_COMPRESSED_SRGB, {GL_RGB, SRGB, 8}},
    {GL_SRGB_ALPHA, {GL_RGBA, SRGB, 8}},
    {GL_SRGB8_ALPHA8, {GL_RGBA, SRGB, 8}},
    {GL_COMPRESSED_SRGB_ALPHA, {GL_RGBA, SRGB, 8}},
    {GL_SLUMINANCE, {GL_LUMINANCE, SRGB, 8}},
    {GL_SLUMINANCE8, {GL_LUMINANCE, SRGB, 8}},
    {GL_COMPRESSED_SLUMINANCE, {GL_LUMINANCE, SRGB, 8}},
    {GL_SLUMINANCE_ALPHA, {GL_LUMINANCE_ALPHA, SRGB, 8}},
    {GL_SLUMINANCE8_ALPHA8, {GL_LUMINANCE_ALPHA, SRGB, 8}},
    {GL_COMPRESSED_SLUMINANCE_ALPHA, {GL_LUMINANCE_ALPHA, SRGB, 8}},
    // EXT_texture_shared_exponent, EXT_packed_float, ARB_depth_buffer_float
    {GL_RGB9_E5, {GL_RGB, TexelCoding::kSharedExp, 9}},
    {GL_R11F_G11F_B10F, {GL_RGB, TexelCoding::kPackedFloat, 11}},
    {GL_DEPTH_COMPONENT32F, {GL_DEPTH_COMPONENT, TexelCoding::kDepthFloat, 32}},
};

float quantize_unorm(float v, int bits) {
  if (bits == 8) return std::round(clamp01(v) * 255.0f) / 255.0f;
  const double max = double((1u << bits) - 1u);
  return float(std::round(double(clamp01(v)) * max) / max);
}

float quantize_snorm(float v, int bits) {
  if (!(v == v)) return 0.0f;
  const double max = double((1u << (bits - 1)) - 1u);
  return float(std::max(std::round(std::clamp(double(v), -1.0, 1.0) * max) / max, -1.0));
}

// The linear value of each 8-bit sRGB code.
struct SrgbTable {
  float v[256];
  SrgbTable() {
    for (int i = 0; i < 256; ++i) v[i] = srgb_to_linear(float(i) / 255.0f);
  }
};
const SrgbTable& srgb_table() {
  static const SrgbTable t;
  return t;
}

float store_srgb(float v, TexelSource src) {
  if (src == TexelSource::kLinear) v = linear_to_srgb(clamp01(v));
  return srgb_table().v[int(std::lround(clamp01(v) * 255.0f))];
}

// The 8-bit code of a stored (decoded) sRGB component, as a normalized value.
float srgb_code(float linear) { return float(std::lround(clamp01(linear_to_srgb(clamp01(linear))) * 255.0f)) / 255.0f; }

bool has_component(GLenum base, int c) {
  switch (c) {
    case 0: return base == GL_RED || base == GL_RG || base == GL_RGB || base == GL_RGBA;
    case 1: return base == GL_RG || base == GL_RGB || base == GL_RGBA;
    case 2: return base == GL_RGB || base == GL_RGBA;
    case 3: return base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA;
    case 4: return base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA;
    case 5: return base == GL_INTENSITY;
    default: return base == GL_DEPTH_COMPONENT;
  }
}

}  // namespace

const TextureFormat* texture_format(GLenum internal_format) {
  for (const FormatEntry& e : kFormats)
    if (e.internal_format == internal_format) return &e.format;
  return nullptr;
}

float srgb_to_linear(float c) {
  const double v = c;
  return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

float linear_to_srgb(float c) {
  const double v = c;
  return float(v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

float round_to_half(float v) { return half_to_float(float_to_half(v)); }

void store_texel(const TextureFormat& f, const float* in, float* out, TexelSource src) {
  float q[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  switch (f.coding) {
    case TexelCoding::kUnorm:
      for (int k = 0; k < 4; ++k) q[k] = quantize_unorm(in[k], f.bits);
      break;
    case TexelCoding::kSnorm:
      for (int k = 0; k < 4; ++k) q[k] = quantize_snorm(in[k], f.bits);
      break;
    case TexelCoding::kHalf:
      for (int k = 0; k < 4; ++k) q[k] = round_to_half(in[k]);
      break;
    case TexelCoding::kFloat:
      for (int k = 0; k < 4; ++k) q[k] = in[k];
      break;
    case TexelCoding::kSrgb:
      for (int k = 0; k < 3; ++k) q[k] = store_srgb(in[k], src);
      q[3] = quantize_unorm(in[3], 8);
      break;
    case TexelCoding::kSharedExp:
      unpack_rgb9e5(pack_rgb9e5(in), q);
      q[3] = 1.0f;
      break;
    case TexelCoding::kPackedFloat:
      unpack_r11g11b10f(pack_r11g11b10f(in), q);
      q[3] = 1.0f;
      break;
    case TexelCoding::kDepth24: {
      const float dz = float(std::round(double(clamp01(in[0])) * kDepthMax) / kDepthMax);
      out[0] = out[1] = out[2] = out[3] = dz;
      return;
    }
    case TexelCoding::kDepthFloat: out[0] = out[1] = out[2] = out[3] = clamp01(in[0]); return;
  }
  const float r = q[0], g = q[1], b = q[2], a = q[3];
  switch (f.base) {
    case GL_ALPHA:
      out[0] = out[1] = out[2] = 0.0f;
      out[3] = a;
      break;
    case GL_LUMINANCE:
      out[0] = out[1] = out[2] = r;
      out[3] = 1.0f;
      break;
    case GL_LUMINANCE_ALPHA:
      out[0] = out[1] = out[2] = r;
      out[3] = a;
      break;
    case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = r; break;
    case GL_RED:
      out[0] = r;
      out[1] = out[2] = 0.0f;
      out[3] = 1.0f;
      break;
    case GL_RG:
      out[0] = r;
      out[1] = g;
      out[2] = 0.0f;
      out[3] = 1.0f;
      break;
    case GL_RGB:
      out[0] = r;
      out[1] = g;
      out[2] = b;
      out[3] = 1.0f;
      break;
    default:
      out[0] = r;
      out[1] = g;
      out[2] = b;
      out[3] = a;
      break;
  }
}

void texel_to_client(const TextureFormat& f, const float* s, float* o) {
  switch (f.base) {
    case GL_ALPHA:
      o[0] = o[1] = o[2] = 0.0f;
      o[3] = s[3];
      break;
    case GL_LUMINANCE:
    case GL_INTENSITY:
    case GL_RED:
      o[0] = s[0];
      o[1] = o[2] = 0.0f;
      o[3] = 1.0f;
      break;
    case GL_LUMINANCE_ALPHA:
      o[0] = s[0];
      o[1] = o[2] = 0.0f;
      o[3] = s[3];
      break;
    case GL_RG:
      o[0] = s[0];
      o[1] = s[1];
      o[2] = 0.0f;
      o[3] = 1.0f;
      break;
    case GL_RGB:
      o[0] = s[0];
      o[1] = s[1];
      o[2] = s[2];
      o[3] = 1.0f;
      break;
    default:
      for (int k = 0; k < 4; ++k) o[k] = s[k];
      break;
  }
  if (f.coding == TexelCoding::kSrgb) {
    const int n = (f.base == GL_RGB || f.base == GL_RGBA) ? 3 : 1;
    for (int k = 0; k < n; ++k) o[k] = srgb_code(o[k]);
  }
}

int texture_component_bits(const TextureFormat& f, int c) {
  if (!has_component(f.base, c)) return 0;
  switch (f.coding) {
    case TexelCoding::kSrgb: return 8;
    case TexelCoding::kSharedExp: return 9;
    case TexelCoding::kPackedFloat: return c == 2 ? 10 : 11;
    default: return f.bits;
  }
}

GLenum texture_component_type(const TextureFormat& f, int c) {
  if (!has_component(f.base, c)) return GL_NONE;
  switch (f.coding) {
    case TexelCoding::kUnorm:
    case TexelCoding::kSrgb:
    case TexelCoding::kDepth24: return GL_UNSIGNED_NORMALIZED;
    case TexelCoding::kSnorm: return GL_SIGNED_NORMALIZED;
    default: return GL_FLOAT;
  }
}

}  // namespace sgl
