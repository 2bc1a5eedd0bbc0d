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
    case GL_SHORT: return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return 4;
    default: {
      PackedType p;
      return packed_type(type, &p) ? p.bytes : 0;
    }
  }
}

// RGBA slot of each component of format; -1: luminance (R = G = B).
void format_slots(GLenum format, int* slots) {
  switch (format) {
    case GL_GREEN: slots[0] = 1; break;
    case GL_BLUE: slots[0] = 2; break;
    case GL_ALPHA: slots[0] = 3; break;
    case GL_LUMINANCE: slots[0] = -1; break;
    case GL_LUMINANCE_ALPHA:
      slots[0] = -1;
      slots[1] = 3;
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
  return format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX && format != GL_DEPTH_COMPONENT;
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

// The value of one element: normalized per table 2.9 (colour, depth) or the
// integer itself (indices).
double element_value(GLenum type, uint32_t e, bool normalized) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return normalized ? e / 255.0 : e;
    case GL_BYTE: return normalized ? (2.0 * int8_t(e) + 1.0) / 255.0 : int8_t(e);
    case GL_UNSIGNED_SHORT: return normalized ? e / 65535.0 : e;
    case GL_SHORT: return normalized ? (2.0 * int16_t(e) + 1.0) / 65535.0 : int16_t(e);
    case GL_UNSIGNED_INT: return normalized ? e / 4294967295.0 : e;
    case GL_INT: return normalized ? (2.0 * int32_t(e) + 1.0) / 4294967295.0 : int32_t(e);
    default: {
      float f;
      std::memcpy(&f, &e, 4);
      return f;
    }
  }
}

// The element of a value: table 4.7 (normalized, rounded to the nearest) or
// the floored index, wrapped to the type's width.
uint32_t element_of(GLenum type, double c, bool normalized) {
  auto unorm = [&](double max) { return std::llround(std::clamp(c, 0.0, 1.0) * max); };
  auto snorm = [&](double max) { return std::llround((std::clamp(c, -1.0, 1.0) * max - 1.0) / 2.0); };
  const long long idx = static_cast<long long>(std::floor(c));
  switch (type) {
    case GL_UNSIGNED_BYTE: return uint8_t(normalized ? unorm(255.0) : idx);
    case GL_BYTE: return uint8_t(int8_t(normalized ? snorm(255.0) : idx));
    case GL_UNSIGNED_SHORT: return uint16_t(normalized ? unorm(65535.0) : idx);
    case GL_SHORT: return uint16_t(int16_t(normalized ? snorm(65535.0) : idx));
    case GL_UNSIGNED_INT: return uint32_t(normalized ? unorm(4294967295.0) : idx);
    case GL_INT: return uint32_t(int32_t(normalized ? snorm(4294967295.0) : idx));
    default: {
      float f = float(c);
      uint32_t e;
      std::memcpy(&e, &f, 4);
      return e;
    }
  }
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
  a.group = packed_type(im.type, &p) ? size_t(p.bytes) : size_t(format_components(im.format)) * element_bytes(im.type);
  a.row = pixel_row_bytes(ps, im.width, im.format, im.type);
  a.image = a.row * size_t(ps.image_height > 0 ? ps.image_height : im.height);
  a.first = size_t(ps.skip_rows) * a.row + size_t(ps.skip_images) * a.image;
  if (im.type != GL_BITMAP) a.first += size_t(ps.skip_pixels) * a.group;
  return a;
}

}  // namespace

int format_components(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB:
    case GL_BGR: return 3;
    case GL_RGBA:
    case GL_BGRA: return 4;
    default: return 0;
  }
}

GLenum validate_pixel_format_type(GLenum format, GLenum type) {
  int n = format_components(format);
  if (n == 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP)
    return (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) ? GL_NO_ERROR : GL_INVALID_ENUM;
  if (element_bytes(type) == 0) return GL_INVALID_ENUM;
  PackedType p;
  if (packed_type(type, &p)) {
    if (p.n == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
    if (p.n == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

size_t pixel_row_bytes(const PixelStore& ps, int w, GLenum format, GLenum type) {
  const size_t l = size_t(ps.row_length > 0 ? ps.row_length : w);
  const size_t a = size_t(std::max(1, ps.alignment));
  if (type == GL_BITMAP) return (l + 8 * a - 1) / (8 * a) * a;
  PackedType p;
  const size_t s = size_t(element_bytes(type));
  const size_t n = packed_type(type, &p) ? 1 : size_t(format_components(format));
  if (s >= a) return n * l * s;
  return (s * n * l + a - 1) / a * a;
}

void unpack_pixels(const ClientImage& im, const void* data, int stride, float* out) {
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
        float* o = out + ((size_t(z) * im.height + y) * im.width + x) * stride;
        if (stride == 4) {
          o[0] = o[1] = o[2] = 0.0f;
          o[3] = 1.0f;
        }
        if (im.type == GL_BITMAP) {
          const int bit = ps.skip_pixels + x;
          const uint8_t m = ps.lsb_first ? uint8_t(1u << (bit % 8)) : uint8_t(0x80u >> (bit % 8));
          o[0] = (row[bit / 8] & m) ? 1.0f : 0.0f;
          continue;
        }
        const uint8_t* g = row + size_t(x) * a.group;
        double comp[4];
        if (packed) {
          const uint32_t word = read_word(g, p.bytes, ps.swap_bytes);
          for (int k = 0; k < p.n; ++k) {
            const uint32_t mask = (1u << p.bits[k]) - 1u;
            comp[k] = double((word >> packed_shift(p, k)) & mask) / double(mask);
          }
        } else {
          for (int k = 0; k < n; ++k)
            comp[k] = element_value(im.type, read_word(g + k * s, s, ps.swap_bytes), normalized);
        }
        if (!color) {
          o[0] = float(comp[0]);
          continue;
        }
        for (int k = 0; k < n; ++k) {
          if (slots[k] < 0) o[0] = o[1] = o[2] = float(comp[k]);
          else o[slots[k]] = float(comp[k]);
        }
      }
    }
}

void pack_pixels(const ClientImage& im, const float* in, int stride, LuminanceFrom lum, void* data) {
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
        double comp[4];
        for (int k = 0; k < n; ++k) {
          if (!color) comp[k] = c[0];
          else if (slots[k] >= 0) comp[k] = clamp01(c[slots[k]]);
          else if (lum == LuminanceFrom::kRed) comp[k] = clamp01(c[0]);
          else comp[k] = std::min(1.0, double(clamp01(c[0])) + clamp01(c[1]) + clamp01(c[2]));
        }
        if (packed) {
          uint32_t word = 0;
          for (int k = 0; k < p.n; ++k) {
            const uint32_t mask = (1u << p.bits[k]) - 1u;
            word |= (uint32_t(std::lround(comp[k] * mask)) & mask) << packed_shift(p, k);
          }
          write_word(g, p.bytes, ps.swap_bytes, word);
        } else {
          for (int k = 0; k < n; ++k) write_word(g + k * s, s, ps.swap_bytes, element_of(im.type, comp[k], normalized));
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
