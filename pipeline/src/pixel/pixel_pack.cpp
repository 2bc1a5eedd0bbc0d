// Packing and unpacking of client pixel memory for every GL 2.1 format and
// type (sections 3.6.4 and 4.3.2, tables 3.5-3.11): element sizes, the bit
// layout of the packed types, the pixel-store addressing and the
// component <-> float conversions. See pixel_pack.h.
#include "pixel/pixel_pack.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "main/buffer_objects.h"

namespace sgl {

namespace {

// A packed type's components in format order (first = R, or B for BGRA),
// with their bit widths. GL 2.1 tables 3.9-3.11: the plain types put the
// first component in the most significant bits, the _REV types in the least
// significant ones (2_10_10_10_REV: R in bits 0-9, A in bits 30-31).
struct PackedType {
  int n;        // components
  int bits[4];  // widths, first component first
  bool rev;     // first component in the least significant bits
  int bytes;
};

bool packed_type(GLenum type, PackedType* p) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: *p = {3, {3, 3, 2, 0}, false, 1}; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: *p = {3, {3, 3, 2, 0}, true, 1}; return true;
    case GL_UNSIGNED_SHORT_5_6_5: *p = {3, {5, 6, 5, 0}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: *p = {3, {5, 6, 5, 0}, true, 2}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: *p = {4, {4, 4, 4, 4}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: *p = {4, {4, 4, 4, 4}, true, 2}; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: *p = {4, {5, 5, 5, 1}, false, 2}; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: *p = {4, {5, 5, 5, 1}, true, 2}; return true;
    case GL_UNSIGNED_INT_8_8_8_8: *p = {4, {8, 8, 8, 8}, false, 4}; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: *p = {4, {8, 8, 8, 8}, true, 4}; return true;
    case GL_UNSIGNED_INT_10_10_10_2: *p = {4, {10, 10, 10, 2}, false, 4}; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: *p = {4, {10, 10, 10, 2}, true, 4}; return true;
    default: return false;
  }
}

// Shift of component i of a packed element.
int packed_shift(const PackedType& p, int i) {
  int below = 0;
  for (int k = 0; k < i; ++k) below += p.bits[k];
  return p.rev ? below : p.bytes * 8 - below - p.bits[i];
}

int element_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_HALF_FLOAT: return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
    case GL_UNSIGNED_INT_5_9_9_9_REV:
    case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_24_8: return 4;
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV: return 8;
    default: {
      PackedType p;
      return packed_type(type, &p) ? p.bytes : 0;
    }
  }
}

// RGBA slot of each component of format; -1: luminance (R = G = B).
void format_slots(GLenum format, int* slots) {
  if (const GLenum f = integer_format_color_format(format)) format = f;
  switch (format) {
    case GL_GREEN: slots[0] = 1; break;
    case GL_BLUE: slots[0] = 2; break;
    case GL_ALPHA: slots[0] = 3; break;
    case GL_LUMINANCE: slots[0] = -1; break;
    case GL_LUMINANCE_ALPHA:
      slots[0] = -1;
      slots[1] = 3;
      break;
    case GL_RG:
      slots[0] = 0;
      slots[1] = 1;
      break;
    case GL_ABGR_EXT:
      slots[0] = 3;
      slots[1] = 2;
      slots[2] = 1;
      slots[3] = 0;
      break;
    case GL_RGB:
      slots[0] = 0;
      slots[1] = 1;
      slots[2] = 2;
      break;
    case GL_BGR:
      slots[0] = 2;
      slots[1] = 1;
      slots[2] = 0;
      break;
    case GL_RGBA:
      slots[0] = 0;
      slots[1] = 1;
      slots[2] = 2;
      slots[3] = 3;
      break;
    case GL_BGRA:
      slots[0] = 2;
      slots[1] = 1;
      slots[2] = 0;
      slots[3] = 3;
      break;
    default: slots[0] = 0; break;  // red, index, stencil, depth
  }
}

bool is_color_format(GLenum format) {
  return format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX && format != GL_DEPTH_COMPONENT &&
         format != GL_DEPTH_STENCIL;
}

// The packed depth-stencil types of EXT_packed_depth_stencil and
// ARB_depth_buffer_float: one group a word (24-bit depth over 8-bit
// stencil) or two (a float depth, then a word with the stencil in its low 8 bits).
bool depth_stencil_type(GLenum type) {
  return type == GL_UNSIGNED_INT_24_8 || type == GL_FLOAT_32_UNSIGNED_INT_24_8_REV;
}

// An element of `bytes` bytes (1, 2 or 4) as an unsigned word, bytes swapped first if asked.
uint32_t read_word(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4];
  std::memcpy(b, p, bytes);
  if (swap && bytes > 1) std::reverse(b, b + bytes);
  if (bytes == 1) return b[0];
  if (bytes == 2) {
    uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

void write_word(uint8_t* p, int bytes, bool swap, uint32_t v) {
  uint8_t b[4];
  if (bytes == 1) {
    b[0] = uint8_t(v);
  } else if (bytes == 2) {
    uint16_t s = uint16_t(v);
    std::memcpy(b, &s, 2);
  } else {
    std::memcpy(b, &v, 4);
  }
  if (swap && bytes > 1) std::reverse(b, b + bytes);
  std::memcpy(p, b, bytes);
}

// The value of one element: normalized (unsigned types per table 2.9,
// signed ones as c / (2^(b-1) - 1), at least -1: the rule of GL 4.2 and of
// the signed normalized textures, EXT_texture_snorm) or the integer itself
// (indices).
double element_value(GLenum type, uint32_t e, bool normalized) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return normalized ? e / 255.0 : e;
    case GL_BYTE: return normalized ? std::max(int8_t(e) / 127.0, -1.0) : int8_t(e);
    case GL_UNSIGNED_SHORT: return normalized ? e / 65535.0 : e;
    case GL_SHORT: return normalized ? std::max(int16_t(e) / 32767.0, -1.0) : int16_t(e);
    case GL_UNSIGNED_INT: return normalized ? e / 4294967295.0 : e;
    case GL_INT: return normalized ? std::max(int32_t(e) / 2147483647.0, -1.0) : int32_t(e);
    case GL_HALF_FLOAT: return half_to_float(uint16_t(e));
    default: {
      float f;
      std::memcpy(&f, &e, 4);
      return f;
    }
  }
}

// The value of a depth element: signed integers by GL 2.1's table 2.9,
// (2c + 1) / (2^b - 1), in float arithmetic, except that 0 stays 0, as
// Mesa's depth unpacking converts them (its colour unpacking follows
// GL 4.2, as element_value); every other type as element_value. Clamped to
// [0, 1] later.
double depth_element_value(GLenum type, uint32_t e) {
  switch (type) {
    case GL_BYTE: return int8_t(e) == 0 ? 0.0 : (2.0f * float(int8_t(e)) + 1.0f) * (1.0f / 255.0f);
    case GL_SHORT: return int16_t(e) == 0 ? 0.0 : (2.0f * float(int16_t(e)) + 1.0f) * (1.0f / 65535.0f);
    case GL_INT: return int32_t(e) == 0 ? 0.0 : float((2.0f * float(int32_t(e)) + 1.0f) * (1.0 / 4294967294.0));
    default: return element_value(type, e, true);
  }
}

// The element of a value: normalized types round to the nearest (table 4.7
// for the unsigned ones, c = round(f (2^(b-1) - 1)) for the signed ones),
// each saturating to its range; indices are floored and wrap to the type.
uint32_t element_of(GLenum type, double c, bool normalized) {
  auto unorm = [&](double max) { return std::llround(std::clamp(c, 0.0, 1.0) * max); };
  auto snorm = [&](double max) { return std::llround(std::clamp(c, -1.0, 1.0) * max); };
  const long long idx = static_cast<long long>(std::floor(c));
  switch (type) {
    case GL_UNSIGNED_BYTE: return uint8_t(normalized ? unorm(255.0) : idx);
    case GL_BYTE: return uint8_t(int8_t(normalized ? snorm(127.0) : idx));
    case GL_UNSIGNED_SHORT: return uint16_t(normalized ? unorm(65535.0) : idx);
    case GL_SHORT: return uint16_t(int16_t(normalized ? snorm(32767.0) : idx));
    case GL_UNSIGNED_INT: return uint32_t(normalized ? unorm(4294967295.0) : idx);
    case GL_INT: return uint32_t(int32_t(normalized ? snorm(2147483647.0) : idx));
    case GL_HALF_FLOAT: return float_to_half(float(c));
    default: {
      float f = float(c);
      uint32_t e;
      std::memcpy(&e, &f, 4);
      return e;
    }
  }
}

// The packed float types: three components in one 32-bit word.
bool packed_float_type(GLenum type) {
  return type == GL_UNSIGNED_INT_5_9_9_9_REV || type == GL_UNSIGNED_INT_10F_11F_11F_REV;
}

// Where the groups of an image lie: the first group and the steps between
// groups, rows and images.
struct Addressing {
  size_t group, row, image;
  size_t first;  // byte offset of group (0, 0, 0); for GL_BITMAP of its row
};

Addressing addressing(const ClientImage& im) {
  const PixelStore& ps = im.store;
  Addressing a;
  PackedType p;
  a.group = packed_type(im.type, &p)     ? size_t(p.bytes)
            : packed_float_type(im.type) ? size_t(4)
            : depth_stencil_type(im.type) || im.format == GL_DEPTH_STENCIL
                ? size_t(element_bytes(im.type))
                : size_t(format_components(im.format)) * element_bytes(im.type);
  a.row = pixel_row_bytes(ps, im.width, im.format, im.type);
  a.image = a.row * size_t(ps.image_height > 0 ? ps.image_height : im.height);
  a.first = size_t(ps.skip_rows) * a.row + size_t(ps.skip_images) * a.image;
  if (im.type != GL_BITMAP) a.first += size_t(ps.skip_pixels) * a.group;
  return a;
}

}  // namespace

uint16_t float_to_half(float f) {
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const uint32_t sign = (x >> 16) & 0x8000u, ax = x & 0x7FFFFFFFu;
  if (ax > 0x7F800000u) return uint16_t(sign | 0x7E00u);   // NaN
  if (ax >= 0x477FF000u) return uint16_t(sign | 0x7C00u);  // 65520 and above round to infinity
  if (ax < 0x38800000u) {                                  // below 2^-14: a denormal (or the smallest normal)
    float v;
    std::memcpy(&v, &ax, 4);
    return uint16_t(sign | uint32_t(std::nearbyint(double(v) * 16777216.0)));
  }
  const uint32_t mant = ax & 0x7FFFFFu;
  uint32_t h = ((((ax >> 23) - 127u + 15u)) << 10) | (mant >> 13);
  const uint32_t rest = mant & 0x1FFFu;
  if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h;  // to nearest even (a carry moves the exponent)
  return uint16_t(sign | h);
}

float half_to_float(uint16_t h) {
  const int e = (h >> 10) & 31, m = h & 1023;
  double v;
  if (e == 0) v = std::ldexp(double(m), -24);
  else if (e == 31) v = m ? std::nan("") : HUGE_VAL;
  else v = std::ldexp(1.0 + m / 1024.0, e - 15);
  return float((h & 0x8000u) ? -v : v);
}

namespace {

// An unsigned float of 5 exponent bits (bias 15) and `mbits` mantissa bits
// (EXT_packed_float): negatives give 0, values past the largest finite one
// that one; the mantissa is truncated (the extension leaves the rounding to
// the implementation).
uint32_t unsigned_float_bits(float v, int mbits) {
  if (v != v) return (31u << mbits) | 1u;
  if (v <= 0.0f) return 0;
  if (std::isinf(v)) return 31u << mbits;
  const double one = std::ldexp(1.0, mbits);
  if (double(v) >= (2.0 - 1.0 / one) * 32768.0) return (30u << mbits) | (uint32_t(one) - 1u);
  int e;
  std::frexp(double(v), &e);  // v = f 2^e, f in [0.5, 1)
  --e;
  if (e < -14) return uint32_t(std::floor(double(v) * std::ldexp(one, 14)));
  return (uint32_t(e + 15) << mbits) | uint32_t(std::floor((std::ldexp(double(v), -e) - 1.0) * one));
}

float unsigned_float_value(uint32_t bits, int mbits) {
  const uint32_t e = bits >> mbits, m = bits & ((1u << mbits) - 1u);
  const double one = std::ldexp(1.0, mbits);
  if (e == 0) return float(std::ldexp(m / one, -14));
  if (e == 31) return m ? std::nanf("") : HUGE_VALF;
  return float(std::ldexp(1.0 + m / one, int(e) - 15));
}

}  // namespace

uint32_t pack_r11g11b10f(const float rgb[3]) {
  return unsigned_float_bits(rgb[0], 6) | (unsigned_float_bits(rgb[1], 6) << 11) |
         (unsigned_float_bits(rgb[2], 5) << 22);
}

void unpack_r11g11b10f(uint32_t w, float rgb[3]) {
  rgb[0] = unsigned_float_value(w & 0x7FFu, 6);
  rgb[1] = unsigned_float_value((w >> 11) & 0x7FFu, 6);
  rgb[2] = unsigned_float_value(w >> 22, 5);
}

// EXT_texture_shared_exponent's encoding: N = 9 mantissa bits, bias B = 15, Emax = 31.
uint32_t pack_rgb9e5(const float rgb[3]) {
  constexpr int N = 9, B = 15;
  const double max = double((1 << N) - 1) / double(1 << N) * std::ldexp(1.0, 31 - B);
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = rgb[k] > 0.0f ? std::min(double(rgb[k]), max) : 0.0;  // NaN: 0
  const double m = std::max({c[0], c[1], c[2]});
  int exp_shared = (m > 0.0 ? std::max(-B - 1, int(std::floor(std::log2(m)))) : -B - 1) + 1 + B;
  double scale = std::ldexp(1.0, exp_shared - B - N);
  if (std::floor(m / scale + 0.5) == double(1 << N)) {
    ++exp_shared;
    scale *= 2.0;
  }
  uint32_t w = uint32_t(exp_shared) << 27;
  for (int k = 0; k < 3; ++k) w |= uint32_t(std::floor(c[k] / scale + 0.5)) << (9 * k);
  return w;
}

void unpack_rgb9e5(uint32_t w, float rgb[3]) {
  const int e = int(w >> 27);
  for (int k = 0; k < 3; ++k) rgb[k] = float(std::ldexp(double((w >> (9 * k)) & 511u), e - 15 - 9));
}

GLenum integer_format_color_format(GLenum format) {
  switch (format) {
    case GL_RED_INTEGER: return GL_RED;
    case GL_GREEN_INTEGER: return GL_GREEN;
    case GL_BLUE_INTEGER: return GL_BLUE;
    case GL_ALPHA_INTEGER: return GL_ALPHA;
    case GL_RG_INTEGER: return GL_RG;
    case GL_RGB_INTEGER: return GL_RGB;
    case GL_RGBA_INTEGER: return GL_RGBA;
    case GL_BGR_INTEGER: return GL_BGR;
    case GL_BGRA_INTEGER: return GL_BGRA;
    case GL_LUMINANCE_INTEGER_EXT: return GL_LUMINANCE;
    case GL_LUMINANCE_ALPHA_INTEGER_EXT: return GL_LUMINANCE_ALPHA;
    default: return 0;
  }
}

int format_components(GLenum format) {
  if (const GLenum f = integer_format_color_format(format)) format = f;
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA:
    case GL_RG:
    case GL_DEPTH_STENCIL: return 2;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_RGBA:
    case GL_BGRA:
    case GL_ABGR_EXT: return 4;
    default: return 0;
  }
}

GLenum validate_integer_format_type(GLenum format, GLenum type) {
  const GLenum f = integer_format_color_format(format);
  if (f == 0) return GL_INVALID_ENUM;
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_UNSIGNED_INT:
    case GL_INT: return GL_NO_ERROR;
    default: break;
  }
  PackedType p;
  if (!packed_type(type, &p)) return GL_INVALID_ENUM;  // float, half, packed float, depth-stencil types
  if (p.n == 3 && f != GL_RGB) return GL_INVALID_OPERATION;
  if (p.n == 4 && f != GL_RGBA && f != GL_BGRA) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

GLenum validate_pixel_format_type(GLenum format, GLenum type) {
  if (integer_format_color_format(format)) return GL_INVALID_ENUM;  // the texture image commands only
  int n = format_components(format);
  if (n == 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP)
    return (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) ? GL_NO_ERROR : GL_INVALID_ENUM;
  if (element_bytes(type) == 0) return GL_INVALID_ENUM;
  if (format == GL_DEPTH_STENCIL) return depth_stencil_type(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
  if (depth_stencil_type(type)) return GL_INVALID_OPERATION;
  PackedType p;
  if (packed_type(type, &p)) {
    if (p.n == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
    if (p.n == 4 && format != GL_RGBA && format != GL_BGRA && format != GL_ABGR_EXT) return GL_INVALID_OPERATION;
  }
  if (packed_float_type(type) && format != GL_RGB) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

size_t pixel_row_bytes(const PixelStore& ps, int w, GLenum format, GLenum type) {
  const size_t l = size_t(ps.row_length > 0 ? ps.row_length : w);
  const size_t a = size_t(std::max(1, ps.alignment));
  if (type == GL_BITMAP) return (l + 8 * a - 1) / (8 * a) * a;
  PackedType p;
  const size_t s = size_t(element_bytes(type));
  const size_t n = (packed_type(type, &p) || packed_float_type(type) || depth_stencil_type(type))
                       ? 1
                       : size_t(format_components(format));
  if (s >= a) return n * l * s;
  return (s * n * l + a - 1) / a * a;
}

namespace {

template <typename Out>
void unpack_pixels_to(const ClientImage& im, const void* data, int stride, Out* out) {
  const PixelStore& ps = im.store;
  const Addressing a = addressing(im);
  const uint8_t* base = static_cast<const uint8_t*>(data) + a.first;
  const bool color = is_color_format(im.format);
  const bool normalized = color || im.format == GL_DEPTH_COMPONENT;
  PackedType p;
  const bool packed = packed_type(im.type, &p);
  const int n = format_components(im.format);
  const int s = element_bytes(im.type);
  int slots[4];
  format_slots(im.format, slots);
  for (int z = 0; z < im.depth; ++z)
    for (int y = 0; y < im.height; ++y) {
      const uint8_t* row = base + size_t(z) * a.image + size_t(y) * a.row;
      for (int x = 0; x < im.width; ++x) {
        Out* o = out + ((size_t(z) * im.height + y) * im.width + x) * stride;
        if (stride == 4) {
          o[0] = o[1] = o[2] = Out(0);
          o[3] = Out(1);
        }
        if (im.type == GL_BITMAP) {
          const int bit = ps.skip_pixels + x;
          const uint8_t m = ps.lsb_first ? uint8_t(1u << (bit % 8)) : uint8_t(0x80u >> (bit % 8));
          o[0] = (row[bit / 8] & m) ? Out(1) : Out(0);
          continue;
        }
        const uint8_t* g = row + size_t(x) * a.group;
        if (im.format == GL_DEPTH_STENCIL) {  // depth first, stencil index second
          const uint32_t w0 = read_word(g, 4, ps.swap_bytes);
          if (im.type == GL_UNSIGNED_INT_24_8) {
            o[0] = Out(double(w0 >> 8) / 16777215.0);
            o[1] = Out(w0 & 0xFFu);
          } else {
            float f;
            std::memcpy(&f, &w0, 4);
            o[0] = Out(std::clamp(f, 0.0f, 1.0f));
            o[1] = Out(read_word(g + 4, 4, ps.swap_bytes) & 0xFFu);
          }
          if (stride == 4) o[2] = Out(0);
          continue;
        }
        double comp[4] = {0, 0, 0, 0};
        if (packed) {
          const uint32_t word = read_word(g, p.bytes, ps.swap_bytes);
          for (int k = 0; k < p.n; ++k) {
            const uint32_t mask = (1u << p.bits[k]) - 1u;
            comp[k] = double((word >> packed_shift(p, k)) & mask) / double(mask);
          }
        } else if (packed_float_type(im.type)) {
          const uint32_t word = read_word(g, 4, ps.swap_bytes);
          float rgb[3];
          if (im.type == GL_UNSIGNED_INT_5_9_9_9_REV) unpack_rgb9e5(word, rgb);
          else unpack_r11g11b10f(word, rgb);
          for (int k = 0; k < 3; ++k) comp[k] = rgb[k];
        } else if (im.format == GL_DEPTH_COMPONENT) {
          comp[0] = depth_element_value(im.type, read_word(g, s, ps.swap_bytes));
        } else if (!normalized && (im.type == GL_INT || im.type == GL_UNSIGNED_INT)) {
          // a 32-bit index as its low 24 bits, which a float keeps exactly: the
          // stored index is its low bits (masked to the buffer's), as Mesa's
          // integer indices give them, also after GL_INDEX_SHIFT/OFFSET
          comp[0] = double(read_word(g, s, ps.swap_bytes) & 0xFFFFFFu);
        } else {
          for (int k = 0; k < n; ++k)
            comp[k] = element_value(im.type, read_word(g + k * s, s, ps.swap_bytes), normalized);
        }
        if (!color) {
          o[0] = Out(comp[0]);
          continue;
        }
        for (int k = 0; k < n; ++k) {
          if (slots[k] < 0) o[0] = o[1] = o[2] = Out(comp[k]);
          else o[slots[k]] = Out(comp[k]);
        }
      }
    }
}

}  // namespace

void unpack_pixels(const ClientImage& im, const void* data, int stride, float* out) {
  unpack_pixels_to(im, data, stride, out);
}

void unpack_pixels(const ClientImage& im, const void* data, int stride, double* out) {
  unpack_pixels_to(im, data, stride, out);
}

void pack_pixels(const ClientImage& im, const float* in, int stride, LuminanceFrom lum, void* data, ColorClamp clamp) {
  const PixelStore& ps = im.store;
  const Addressing a = addressing(im);
  uint8_t* base = static_cast<uint8_t*>(data) + a.first;
  const bool color = is_color_format(im.format);
  const bool normalized = color || im.format == GL_DEPTH_COMPONENT;
  PackedType p;
  const bool packed = packed_type(im.type, &p);
  const int n = format_components(im.format);
  const int s = element_bytes(im.type);
  int slots[4];
  format_slots(im.format, slots);
  for (int z = 0; z < im.depth; ++z)
    for (int y = 0; y < im.height; ++y) {
      uint8_t* row = base + size_t(z) * a.image + size_t(y) * a.row;
      for (int x = 0; x < im.width; ++x) {
        const float* c = in + ((size_t(z) * im.height + y) * im.width + x) * stride;
        if (im.type == GL_BITMAP) {
          const int bit = ps.skip_pixels + x;
          uint8_t* byte = row + bit / 8;
          const uint8_t m = ps.lsb_first ? uint8_t(1u << (bit % 8)) : uint8_t(0x80u >> (bit % 8));
          if (long(std::floor(c[0])) & 1) *byte |= m;
          else *byte &= uint8_t(~m);
          continue;
        }
        uint8_t* g = row + size_t(x) * a.group;
        if (im.format == GL_DEPTH_STENCIL) {  // depth in c[0], stencil index in c[1]
          const double dz = std::clamp(double(c[0]), 0.0, 1.0);
          const uint32_t st = uint32_t(static_cast<long long>(std::floor(c[1]))) & 0xFFu;
          if (im.type == GL_UNSIGNED_INT_24_8) {
            write_word(g, 4, ps.swap_bytes, uint32_t(std::llround(dz * 16777215.0)) << 8 | st);
          } else {
            const float f = float(dz);
            uint32_t w0;
            std::memcpy(&w0, &f, 4);
            write_word(g, 4, ps.swap_bytes, w0);
            write_word(g + 4, 4, ps.swap_bytes, st);
          }
          continue;
        }
        double comp[4] = {0, 0, 0, 0};
        auto cl = [&](float v) { return clamp == ColorClamp::kToUnit ? double(clamp01(v)) : double(v); };
        for (int k = 0; k < n; ++k) {
          if (!color) comp[k] = c[0];
          else if (slots[k] >= 0) comp[k] = cl(c[slots[k]]);
          else if (lum == LuminanceFrom::kRed) comp[k] = cl(c[0]);
          else comp[k] = std::min(1.0, double(clamp01(c[0])) + clamp01(c[1]) + clamp01(c[2]));
        }
        if (packed) {
          uint32_t word = 0;
          for (int k = 0; k < p.n; ++k) {
            const uint32_t mask = (1u << p.bits[k]) - 1u;
            word |= (uint32_t(std::lround(std::clamp(comp[k], 0.0, 1.0) * mask)) & mask) << packed_shift(p, k);
          }
          write_word(g, p.bytes, ps.swap_bytes, word);
        } else if (packed_float_type(im.type)) {
          const float rgb[3] = {float(comp[0]), float(comp[1]), float(comp[2])};
          const uint32_t word = im.type == GL_UNSIGNED_INT_5_9_9_9_REV ? pack_rgb9e5(rgb) : pack_r11g11b10f(rgb);
          write_word(g, 4, ps.swap_bytes, word);
        } else {
          for (int k = 0; k < n; ++k) write_word(g + k * s, s, ps.swap_bytes, element_of(im.type, comp[k], normalized));
        }
      }
    }
}

void unpack_integer_pixels(const ClientImage& im, const void* data, int64_t* out) {
  const PixelStore& ps = im.store;
  const Addressing a = addressing(im);
  const uint8_t* base = static_cast<const uint8_t*>(data) + a.first;
  PackedType p;
  const bool packed = packed_type(im.type, &p);
  const int n = format_components(im.format), s = element_bytes(im.type);
  int slots[4];
  format_slots(im.format, slots);
  for (int z = 0; z < im.depth; ++z)
    for (int y = 0; y < im.height; ++y) {
      const uint8_t* row = base + size_t(z) * a.image + size_t(y) * a.row;
      for (int x = 0; x < im.width; ++x) {
        int64_t* o = out + ((size_t(z) * im.height + y) * im.width + x) * 4;
        o[0] = o[1] = o[2] = 0;
        o[3] = 1;
        const uint8_t* g = row + size_t(x) * a.group;
        int64_t comp[4] = {0, 0, 0, 0};
        if (packed) {
          const uint32_t word = read_word(g, p.bytes, ps.swap_bytes);
          for (int k = 0; k < p.n; ++k) comp[k] = (word >> packed_shift(p, k)) & ((1u << p.bits[k]) - 1u);
        } else {
          for (int k = 0; k < n; ++k) {
            const uint32_t e = read_word(g + k * s, s, ps.swap_bytes);
            switch (im.type) {
              case GL_BYTE: comp[k] = int8_t(e); break;
              case GL_SHORT: comp[k] = int16_t(e); break;
              case GL_INT: comp[k] = int32_t(e); break;
              default: comp[k] = e; break;
            }
          }
        }
        for (int k = 0; k < n; ++k) {
          if (slots[k] < 0) o[0] = o[1] = o[2] = comp[k];
          else o[slots[k]] = comp[k];
        }
      }
    }
}

void pack_integer_pixels(const ClientImage& im, const int64_t* in, void* data) {
  const PixelStore& ps = im.store;
  const Addressing a = addressing(im);
  uint8_t* base = static_cast<uint8_t*>(data) + a.first;
  PackedType p;
  const bool packed = packed_type(im.type, &p);
  const int n = format_components(im.format), s = element_bytes(im.type);
  int slots[4];
  format_slots(im.format, slots);
  for (int z = 0; z < im.depth; ++z)
    for (int y = 0; y < im.height; ++y) {
      uint8_t* row = base + size_t(z) * a.image + size_t(y) * a.row;
      for (int x = 0; x < im.width; ++x) {
        const int64_t* c = in + ((size_t(z) * im.height + y) * im.width + x) * 4;
        uint8_t* g = row + size_t(x) * a.group;
        int64_t comp[4];
        for (int k = 0; k < n; ++k) comp[k] = c[slots[k] < 0 ? 0 : slots[k]];
        if (packed) {
          uint32_t word = 0;
          for (int k = 0; k < p.n; ++k) {
            const int64_t mask = (int64_t(1) << p.bits[k]) - 1;
            word |= uint32_t(std::clamp<int64_t>(comp[k], 0, mask)) << packed_shift(p, k);
          }
          write_word(g, p.bytes, ps.swap_bytes, word);
          continue;
        }
        for (int k = 0; k < n; ++k) {
          int64_t lo = 0, hi = 0;
          switch (im.type) {
            case GL_BYTE: lo = INT8_MIN, hi = INT8_MAX; break;
            case GL_UNSIGNED_BYTE: hi = UINT8_MAX; break;
            case GL_SHORT: lo = INT16_MIN, hi = INT16_MAX; break;
            case GL_UNSIGNED_SHORT: hi = UINT16_MAX; break;
            case GL_INT: lo = INT32_MIN, hi = INT32_MAX; break;
            default: hi = UINT32_MAX; break;
          }
          write_word(g + k * s, s, ps.swap_bytes, uint32_t(std::clamp(comp[k], lo, hi)));
        }
      }
    }
}

size_t client_image_bytes(const ClientImage& im) {
  if (im.width <= 0 || im.height <= 0 || im.depth <= 0) return 0;
  const Addressing a = addressing(im);
  const size_t last_row =
      im.type == GL_BITMAP ? (size_t(im.store.skip_pixels) + size_t(im.width) + 7) / 8 : size_t(im.width) * a.group;
  return a.first + size_t(im.depth - 1) * a.image + size_t(im.height - 1) * a.row + last_row;
}

bool unpack_source(Context* ctx, const ClientImage& im, const void** pixels) {
  return pixel_buffer_address(ctx, GL_PIXEL_UNPACK_BUFFER, *pixels, client_image_bytes(im), pixels);
}

bool pack_destination(Context* ctx, const ClientImage& im, void** pixels) {
  const void* out = nullptr;
  if (!pixel_buffer_address(ctx, GL_PIXEL_PACK_BUFFER, *pixels, client_image_bytes(im), &out)) return false;
  *pixels = const_cast<void*>(out);
  return true;
}

std::vector<uint8_t> unpack_bitmap(const PixelStore& ps, int w, int h, const void* data) {
  std::vector<uint8_t> out(size_t(w) * h, 0);
  if (!data) return out;
  ClientImage im{ps, w, h, 1, GL_COLOR_INDEX, GL_BITMAP};
  im.store.skip_images = 0;
  std::vector<float> bits(out.size());
  unpack_pixels(im, data, 1, bits.data());
  for (size_t i = 0; i < out.size(); ++i) out[i] = bits[i] != 0.0f ? 1 : 0;
  return out;
}

}  // namespace sgl
