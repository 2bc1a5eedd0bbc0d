// The internal formats of texture images: for every internal format softgl
// accepts, its base internal format (GL 3.0 table 3.15/3.16: RED, RG, RGB,
// RGBA, ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, DEPTH_COMPONENT) and
// how its components are stored (unsigned or signed normalized of some
// width, half or single float, sRGB-encoded 8 bits, RGB9_E5, the unsigned
// 11/11/10-bit floats of R11F_G11F_B10F, 24-bit or float depth).
//
// Texels are kept as four floats, or the 8-bit codes of those floats
// (texel_code_bits; texture_state.h), already quantized as the
// format stores them and already in the form sampling reads: missing
// components filled in (RED -> (R, 0, 0, 1), L -> (L, L, L, 1) ...) and sRGB
// components decoded to linear, so that every sampler (texture_sample.cpp,
// the textured span loops, GLSL) and every filter sees the same values.
// glGetTexImage gets the stored (sRGB-encoded) values back through
// texel_to_client.
//
//   const TextureFormat* f = texture_format(GL_SRGB8_ALPHA8);  // null: not accepted
//   store_texel(*f, rgba_in, texel, TexelSource::kClient);
#pragma once
#include <cstdint>

#include "main/context.h"

namespace sgl {

enum class TexelCoding : uint8_t {
  kUnorm,        // bits-wide unsigned normalized
  kSnorm,        // bits-wide signed normalized, c / (2^(bits-1) - 1), at least -1
  kHalf,         // IEEE half float (ARB_texture_float, ARB_texture_rg *16F)
  kFloat,        // single float, unclamped
  kSrgb,         // 8-bit sRGB-encoded R, G, B (L); alpha 8-bit linear (EXT_texture_sRGB)
  kSharedExp,    // RGB9_E5 (EXT_texture_shared_exponent)
  kPackedFloat,  // R11F_G11F_B10F (EXT_packed_float)
  kDepthUnorm,   // depth as a bits-wide unsigned normalized value (the DEPTH_COMPONENT formats of GL 1.4)
  kDepthFloat,   // DEPTH_COMPONENT32F (ARB_depth_buffer_float): a float in [0, 1]
  kInt,          // bits-wide signed integer (EXT_texture_integer, GL 3.0 table 3.16): see store_integer_texel
  kUint,         // bits-wide unsigned integer (the same, and ARB_texture_rgb10_a2ui)
};

// How generated mipmap levels (glGenerateMipmap, GL_GENERATE_MIPMAP) filter
// 2x2 (2, 2x2x2) texels of the level above, where GL 3.0 3.8.9 leaves the
// filter to the implementation: as Mesa's llvmpipe does for the format, so
// that a trace recorded there reads back the same levels.
enum class MipmapRule : uint8_t {
  kAverage,          // the average of the stored values, rounded as the format stores a value
  kCodeAverage,      // the average of the codes, rounded half up (the 4-bit formats)
  kCodeAverageMid,   // the same, halves rounded down but for the middle of the range, up (R3_G3_B2)
  kUnorm8Pairs,      // llvmpipe's render of the level (5- and 6-bit formats): each code widened to
                     // 8 bits by repeating its bits, averaged in pairs rounding up ((a + b + 1) >> 1),
                     // along x, then y (then z), and narrowed by dropping the low bits
  kEncodedTruncate,  // Mesa's CPU path (SLUMINANCE, SLUMINANCE_ALPHA): the stored 8-bit codes, sRGB
                     // encoded, averaged and truncated (not converted to linear)
  kFloatLerp,        // llvmpipe's float render (signed normalized formats): each code times the float
                     // 1/max, halfway lerps a + 0.5 (b - a) in single precision along x, then y (then
                     // z), times max and rounded to the nearest code, ties to even
};

struct TextureFormat {
  GLenum base;  // base internal format
  TexelCoding coding;
  // Bits of each stored component, R G B A (luminance and intensity in R,
  // depth in R): kUnorm/kSnorm/kDepthUnorm the width of the stored code,
  // kHalf 16, kFloat 32 (the sizes glGetTexLevelParameter reports). The
  // unsized and GL 1.x sized formats keep what Mesa's llvmpipe stores for
  // them (RGB5 5 bits, RGB10_A2 10/10/10/2, ALPHA4 8, RGB12 16...), so that
  // a trace recorded there samples the same texels here.
  uint8_t bits[4];
  // The packed depth-stencil formats (GL_DEPTH_STENCIL, DEPTH24_STENCIL8,
  // DEPTH32F_STENCIL8) report 8 stencil bits; their base is DEPTH_COMPONENT,
  // the stencil indices uploaded are not kept (sampling reads the depth;
  // glGetTexImage of GL_DEPTH_STENCIL gives stencil 0).
  uint8_t stencil_bits;
  MipmapRule mipmap = MipmapRule::kAverage;
};

// Whether a pixel format carries depth (GL_DEPTH_COMPONENT, GL_DEPTH_STENCIL):
// the formats a depth texture takes and gives.
inline bool is_depth_pixel_format(GLenum format) { return format == GL_DEPTH_COMPONENT || format == GL_DEPTH_STENCIL; }

// Whether images of format f keep their texels as codes
// (TextureImage::coded): the unsigned normalized formats whose components
// are at most 8 bits wide; bits gets each component's code width
// (TextureImage::code_bits). A component of 1, 2, 4 or 8 bits (or none:
// filled with 0 or 1) keeps the 8-bit code of its value: c / (2^b - 1) is
// c * (255 / (2^b - 1)) / 255, and the float quantize_unorm gives for it is
// that code's kUnorm8ToFloat (checked for every code: tests/pipeline
// TexelStorage.*); one of 3, 5 or 6 bits keeps its own code. write_texel
// falls back to floats for a value no code stands for.
inline bool texel_code_bits(const TextureFormat& f, uint8_t bits[4]) {
  if (f.coding != TexelCoding::kUnorm) return false;
  for (int k = 0; k < 4; ++k) {
    const int b = f.bits[k];
    if (b == 0 || b == 1 || b == 2 || b == 4 || b == 8) bits[k] = 8;
    else if (b == 3 || b == 5 || b == 6) bits[k] = uint8_t(b);
    else return false;
  }
  return true;
}

// The format of an internal format given to glTexImage/glCopyTexImage, or
// null when softgl does not accept it (GL_INVALID_VALUE).
const TextureFormat* texture_format(GLenum internal_format);

// Where the values given to store_texel come from: client memory or the
// framebuffer (components as encoded for the format: sRGB values are
// decoded), or levels being filtered from stored texels (linear: sRGB values
// are re-encoded before they are quantized).
// kClientRgbaFloat: client GL_RGBA/GL_FLOAT pixels, which Mesa packs into
// formats narrower than 8 bits directly (every other client format goes
// through 8 bits first; see store_texel). kClientUnorm8: client
// GL_UNSIGNED_BYTE components (no pixel transfer), which Mesa widens to the
// codes of wider formats by repeating their bits (8 -> 10 bits: c << 2 | c >> 6).
enum class TexelSource { kClient, kClientRgbaFloat, kClientUnorm8, kLinear };

// The stored texel of an RGBA value: quantized as the format stores it and
// expanded to the base format (missing components as table 3.20 gives them).
void store_texel(const TextureFormat& f, const float* rgba, float* texel, TexelSource src);

// The stored texel of a client RGBA group of `type` (unpacked to doubles,
// no pixel transfer) in a signed normalized format, as Mesa converts client
// integers to those codes: a wider signed integer is shifted right (GL_SHORT
// 0x1FF -> 8-bit code 1, not round(511 / 32767 * 127) = 2), a wider unsigned
// one rounded in integers, a float rounded to even in float arithmetic.
void store_snorm_texel_from_client(const TextureFormat& f, const double* rgba, GLenum type, float* texel);

// The texel of a generated mipmap level from n (1, 2, 4 or 8) stored texels
// of the level above, in x, then y, then z order (pairs along x first), as
// f.mipmap filters them (integer formats: 0, unfiltered, as Mesa leaves them).
void filter_mipmap_texel(const TextureFormat& f, const float* const* texels, int n, float* texel);

// The RGBA a texel gives glGetTexImage (GL 3.0 table 6.1: L and I in R,
// missing G/B 0 and A 1), sRGB components encoded again.
void texel_to_client(const TextureFormat& f, const float* texel, float* rgba);

// The integer formats (kInt, kUint). Their texels keep the integers
// themselves: each of the four floats of a texel holds the 32 bits of an
// int32 (kInt) or uint32 (kUint), not a value, so that 32-bit components
// stay exact; only these functions read or write them. Such a texture is
// never complete for sampling (texture_object.cpp): fixed-function texturing
// of an integer texture is undefined (GL 3.0 section 3.8) and soft's GLSL
// 1.20 has no integer samplers.
inline bool is_integer_format(const TextureFormat& f) {
  return f.coding == TexelCoding::kInt || f.coding == TexelCoding::kUint;
}
// The stored texel of integer components (R, G, B, A; missing ones 0, 0, 0,
// 1): each clamped to its width's range, then expanded to the base format
// as table 3.20 gives it (L -> L, L, L, 1 ...).
void store_integer_texel(const TextureFormat& f, const int64_t* rgba, float* texel);
// The integer RGBA a texel gives glGetTexImage (table 6.1, as texel_to_client).
void integer_texel_to_client(const TextureFormat& f, const float* texel, int64_t* rgba);

// Sizes (bits) and component types for glGetTexLevelParameter.
// component: 0..3 R G B A, 4 luminance, 5 intensity, 6 depth.
int texture_component_bits(const TextureFormat& f, int component);
GLenum texture_component_type(const TextureFormat& f, int component);  // GL_NONE, GL_UNSIGNED_NORMALIZED, GL_INT ...

// The sRGB transfer functions of EXT_texture_sRGB (exposed for tests).
float srgb_to_linear(float c);
float linear_to_srgb(float c);
// A float rounded to the nearest IEEE half (to even; infinity past the largest).
float round_to_half(float v);

}  // namespace sgl
