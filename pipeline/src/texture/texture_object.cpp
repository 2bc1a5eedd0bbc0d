// Texture objects, image specification and texture parameters (GL 1.5
// 3.8.1-3.8.12), with the errors the reference pages list. See
// texture_state.h for the storage layout.
#include "texture/texture_object.h"
#include "raster/raster_queue.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cmath>
#include <cstring>

#include "main/display_list.h"

namespace sgl {

// ---- texel budget (texture_state.h) -----------------------------------------

namespace {
std::atomic<size_t> g_texel_bytes{0};
}  // namespace

size_t texture_budget_bytes() {  // read at every glTexImage (rare): tests may change it
  size_t mb = 1024;
  if (const char* e = std::getenv("SOFTGL_MAX_TEXTURE_MB")) {
    long v = std::atol(e);
    if (v > 0) mb = size_t(v);
  }
  return mb << 20;
}
size_t texture_bytes_in_use() { return g_texel_bytes.load(); }

TexelCharge::TexelCharge(const TexelCharge& o) : bytes(o.bytes) { g_texel_bytes += bytes; }
TexelCharge& TexelCharge::operator=(const TexelCharge& o) {
  if (this != &o) {
    g_texel_bytes += o.bytes;
    g_texel_bytes -= bytes;
    bytes = o.bytes;
  }
  return *this;
}
TexelCharge::~TexelCharge() { g_texel_bytes -= bytes; }

// Gives im room for `texels` texels (zeroed). False, with im unchanged, when
// that would go over the budget (unless `always`: derived mipmap levels).
static bool alloc_texels(TextureImage& im, size_t texels, bool always = false) {
  const size_t bytes = texels * 4 * sizeof(float);
  if (!always && g_texel_bytes.load() - im.charge.bytes + bytes > texture_budget_bytes()) return false;
  im.texels.assign(texels * 4, 0.0f);
  g_texel_bytes += bytes;
  g_texel_bytes -= im.charge.bytes;
  im.charge.bytes = bytes;
  return true;
}


// pixel_transfer.cpp (part 3): scale, bias and MAP_COLOR of 3.6.5, which
// GL 1.5 3.8.1 applies to texture images too.
void apply_color_transfer(const Context* ctx, float* rgba, size_t n);

// ---- targets and objects ------------------------------------------------------

int texture_target_index(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: case GL_PROXY_TEXTURE_1D: return kTex1D;
    case GL_TEXTURE_2D: case GL_PROXY_TEXTURE_2D: return kTex2D;
    case GL_TEXTURE_3D: case GL_PROXY_TEXTURE_3D: return kTex3D;
    case GL_TEXTURE_CUBE_MAP: case GL_PROXY_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_X: case GL_TEXTURE_CUBE_MAP_NEGATIVE_X:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Y: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Y:
    case GL_TEXTURE_CUBE_MAP_POSITIVE_Z: case GL_TEXTURE_CUBE_MAP_NEGATIVE_Z: return kTexCube;
    default: return -1;
  }
}

static bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
         target == GL_PROXY_TEXTURE_CUBE_MAP;
}

static int face_index(GLenum target) {
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
    return static_cast<int>(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  return 0;
}

TextureObject* bound_texture(Context* ctx, int unit, int t) {
  GLuint name = ctx->texture.unit[unit].binding[t];
  if (name == 0) return &ctx->textures.defaults[t];
  auto it = ctx->textures.objects.find(name);
  return it == ctx->textures.objects.end() ? &ctx->textures.defaults[t] : it->second.get();
}

static int floor_log2(int v) {
  int l = 0;
  while (v > 1) {
    v >>= 1;
    ++l;
  }
  return l;
}

static bool is_mipmap_filter(GLenum f) { return f != GL_NEAREST && f != GL_LINEAR; }

void update_completeness(TextureObject* t) {
  if (!t->dirty) return;
  t->dirty = false;
  t->complete = false;
  const TextureParams& p = t->params;
  int base = p.base_level;
  if (base >= kMaxTextureLevels) return;
  const int nfaces = t->target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
  const TextureImage& b = t->image[0][base];
  if (!b.defined()) return;
  int bw = b.width - 2 * b.border, bh = b.height - 2 * b.border, bd = b.depth - 2 * b.border;
  int dims = t->target == GL_TEXTURE_1D ? 1 : (t->target == GL_TEXTURE_3D ? 3 : 2);
  int maxdim = std::max({bw, dims > 1 ? bh : 0, dims > 2 ? bd : 0});
  int q = std::min(base + floor_log2(std::max(maxdim, 1)), std::min(p.max_level, kMaxTextureLevels - 1));
  t->max_level_used = q;
  if (bw <= 0 || (dims > 1 && bh <= 0) || (dims > 2 && bd <= 0)) return;
  // cube maps: all faces square, same size and format (3.8.10 "cube complete")
  for (int f = 1; f < nfaces; ++f) {
    const TextureImage& o = t->image[f][base];
    if (!o.defined() || o.width != b.width || o.height != b.height || o.internal_format != b.internal_format ||
        o.border != b.border)
      return;
  }
  if (is_mipmap_filter(p.min_filter)) {
    if (p.max_level < base) return;
    for (int f = 0; f < nfaces; ++f) {
      int w = bw, h = bh, d = bd;
      for (int l = base; l <= q; ++l) {
        const TextureImage& im = t->image[f][l];
        if (!im.defined() || im.internal_format != b.internal_format || im.border != b.border) return;
        if (im.width - 2 * im.border != w) return;
        if (dims > 1 && im.height - 2 * im.border != h) return;
        if (dims > 2 && im.depth - 2 * im.border != d) return;
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        d = std::max(1, d / 2);
      }
    }
  }
  t->complete = true;
}

TextureObject* effective_texture(Context* ctx, int unit, int* target) {
  const TextureUnitState& u = ctx->texture.unit[unit];
  int t;
  if (u.enabled_cube) t = kTexCube;
  else if (u.enabled_3d) t = kTex3D;
  else if (u.enabled_2d) t = kTex2D;
  else if (u.enabled_1d) t = kTex1D;
  else return nullptr;
  TextureObject* obj = bound_texture(ctx, unit, t);
  update_completeness(obj);
  if (!obj->complete) return nullptr;
  *target = t;
  return obj;
}

// ---- formats ----------------------------------------------------------------

GLenum base_internal_format(GLenum f) {
  switch (f) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: case GL_COMPRESSED_ALPHA:
      return GL_ALPHA;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE:
      return GL_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8: case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16: case GL_COMPRESSED_LUMINANCE_ALPHA:
      return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
      return GL_INTENSITY;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16: case GL_COMPRESSED_RGB:
      return GL_RGB;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16: case GL_COMPRESSED_RGBA:
      return GL_RGBA;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
      return GL_DEPTH_COMPONENT;
    default: return 0;
  }
}

namespace {

int format_components(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

// Packed types: element bytes and component bit sizes in name order
// (most significant first); _REV types put the first component lowest.
struct Packed {
  int bytes;
  int nbits;
  int bits[4];
  bool rev;
};

bool packed_info(GLenum type, Packed* p) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: *p = {1, 3, {3, 3, 2, 0}, false}; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: *p = {1, 3, {2, 3, 3, 0}, true}; return true;
    case GL_UNSIGNED_SHORT_5_6_5: *p = {2, 3, {5, 6, 5, 0}, false}; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: *p = {2, 3, {5, 6, 5, 0}, true}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: *p = {2, 4, {4, 4, 4, 4}, false}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: *p = {2, 4, {4, 4, 4, 4}, true}; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: *p = {2, 4, {5, 5, 5, 1}, false}; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: *p = {2, 4, {1, 5, 5, 5}, true}; return true;
    case GL_UNSIGNED_INT_8_8_8_8: *p = {4, 4, {8, 8, 8, 8}, false}; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: *p = {4, 4, {8, 8, 8, 8}, true}; return true;
    case GL_UNSIGNED_INT_10_10_10_2: *p = {4, 4, {10, 10, 10, 2}, false}; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: *p = {4, 4, {2, 10, 10, 10}, true}; return true;
    default: return false;
  }
}

// Bit size and shift of component c (format order) of a packed element.
void packed_field(const Packed& p, int c, int* size, int* shift) {
  int total = 0;
  for (int i = 0; i < p.nbits; ++i) total += p.bits[i];
  if (!p.rev) {
    int s = 0;
    for (int i = 0; i <= c; ++i) s += p.bits[i];
    *size = p.bits[c];
    *shift = total - s;
  } else {
    int s = 0;
    for (int i = 0; i < c; ++i) s += p.bits[p.nbits - 1 - i];
    *size = p.bits[p.nbits - 1 - c];
    *shift = s;
  }
}

int type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: {
      Packed p;
      return packed_info(type, &p) ? p.bytes : 0;
    }
  }
}

// Byte layout of a client image (GL 1.5 3.6.4 "Unpacking").
struct Layout {
  const uint8_t* base;
  size_t group_bytes, row_bytes, image_bytes;
  int elem_bytes, ncomp;
  bool packed;
};

Layout layout(const PixelStore& ps, int w, int h, GLenum format, GLenum type, const void* data) {
  Layout L;
  Packed pk;
  L.packed = packed_info(type, &pk);
  L.ncomp = format_components(format);
  L.elem_bytes = type_bytes(type);
  int n = L.packed ? 1 : L.ncomp;  // elements per group
  int s = L.elem_bytes;
  L.group_bytes = size_t(n) * s;
  size_t l = ps.row_length > 0 ? size_t(ps.row_length) : size_t(w);
  size_t a = size_t(ps.alignment);
  size_t k;  // elements per row
  if (size_t(s) >= a) k = n * l;
  else k = (a / s) * ((size_t(s) * n * l + a - 1) / a);
  L.row_bytes = k * s;
  size_t rows = ps.image_height > 0 ? size_t(ps.image_height) : size_t(h);
  L.image_bytes = L.row_bytes * rows;
  L.base = static_cast<const uint8_t*>(data) + size_t(ps.skip_pixels) * L.group_bytes +
           size_t(ps.skip_rows) * L.row_bytes + size_t(ps.skip_images) * L.image_bytes;
  return L;
}

uint32_t read_elem(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4];
  std::memcpy(b, p, bytes);
  if (swap) std::reverse(b, b + bytes);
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

void write_elem(uint8_t* p, int bytes, bool swap, uint32_t v) {
  uint8_t b[4];
  if (bytes == 1) b[0] = uint8_t(v);
  else if (bytes == 2) {
    uint16_t s = uint16_t(v);
    std::memcpy(b, &s, 2);
  } else {
    std::memcpy(b, &v, 4);
  }
  if (swap) std::reverse(b, b + bytes);
  std::memcpy(p, b, bytes);
}

// Component value of one element (table 3.7/2.9 conversions).
float elem_to_float(GLenum type, uint32_t e) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(e) / 255.0f;
    case GL_BYTE: return (2.0f * float(int8_t(e)) + 1.0f) / 255.0f;
    case GL_UNSIGNED_SHORT: return float(e) / 65535.0f;
    case GL_SHORT: return (2.0f * float(int16_t(e)) + 1.0f) / 65535.0f;
    case GL_UNSIGNED_INT: return float(double(e) / 4294967295.0);
    case GL_INT: return float((2.0 * double(int32_t(e)) + 1.0) / 4294967295.0);
    case GL_FLOAT: {
      float f;
      std::memcpy(&f, &e, 4);
      return f;
    }
    default: return 0.0f;
  }
}

uint32_t float_to_elem(GLenum type, float c) {
  auto un = [](float v, double max) { return uint32_t(std::lround(double(clamp01(v)) * max)); };
  auto sn = [](float v, double max) {
    double x = std::clamp(double(v), -1.0, 1.0);
    return uint32_t(int64_t(std::lround((x * max - 1.0) / 2.0)));
  };
  switch (type) {
    case GL_UNSIGNED_BYTE: return un(c, 255.0);
    case GL_BYTE: return sn(c, 255.0) & 0xFF;
    case GL_UNSIGNED_SHORT: return un(c, 65535.0);
    case GL_SHORT: return sn(c, 65535.0) & 0xFFFF;
    case GL_UNSIGNED_INT: return uint32_t(std::llround(double(clamp01(c)) * 4294967295.0));
    case GL_INT: {
      double x = std::clamp(double(c), -1.0, 1.0);
      return uint32_t(int32_t(std::llround((x * 4294967295.0 - 1.0) / 2.0)));
    }
    case GL_FLOAT: {
      uint32_t e;
      std::memcpy(&e, &c, 4);
      return e;
    }
    default: return 0;
  }
}

// Where component c (format order) of a format goes in RGBA (-1: luminance).
int component_slot(GLenum format, int c) {
  switch (format) {
    case GL_RED: return 0;
    case GL_GREEN: return 1;
    case GL_BLUE: return 2;
    case GL_ALPHA: return 3;
    case GL_DEPTH_COMPONENT: return 0;
    case GL_LUMINANCE: return -1;
    case GL_LUMINANCE_ALPHA: return c == 0 ? -1 : 3;
    case GL_RGB: case GL_RGBA: return c;
    case GL_BGR: return 2 - c;
    case GL_BGRA: return c == 3 ? 3 : 2 - c;
    default: return 0;
  }
}

}  // namespace

GLenum check_format_type(GLenum format, GLenum type) {
  if (format_components(format) == 0) return GL_INVALID_ENUM;
  if (type == GL_BITMAP) return GL_INVALID_ENUM;  // COLOR_INDEX only, not supported for textures
  if (type_bytes(type) == 0) return GL_INVALID_ENUM;
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return format == GL_RGB ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return (format == GL_RGBA || format == GL_BGRA) ? GL_NO_ERROR : GL_INVALID_OPERATION;
    default: return GL_NO_ERROR;
  }
}

void unpack_image(const PixelStore& ps, int w, int h, int d, GLenum format, GLenum type, const void* data,
                  float* rgba) {
  Layout L = layout(ps, w, h, format, type, data);
  Packed pk{};
  packed_info(type, &pk);
  const bool swap = ps.swap_bytes && L.elem_bytes > 1;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j) {
      const uint8_t* row = L.base + k * L.image_bytes + j * L.row_bytes;
      for (int i = 0; i < w; ++i) {
        const uint8_t* g = row + i * L.group_bytes;
        float* out = rgba + ((size_t(k) * h + j) * w + i) * 4;
        out[0] = out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
        for (int c = 0; c < L.ncomp; ++c) {
          float v;
          if (L.packed) {
            uint32_t e = read_elem(g, L.elem_bytes, swap);
            int size, shift;
            packed_field(pk, c, &size, &shift);
            uint32_t mask = (1u << size) - 1u;
            v = float((e >> shift) & mask) / float(mask);
          } else {
            v = elem_to_float(type, read_elem(g + c * L.elem_bytes, L.elem_bytes, swap));
          }
          int slot = component_slot(format, c);
          if (slot < 0) out[0] = out[1] = out[2] = v;  // luminance to R, G, B
          else out[slot] = v;
        }
      }
    }
}

void pack_image(const PixelStore& ps, int w, int h, int d, GLenum format, GLenum type, const float* rgba,
                void* data) {
  Layout L = layout(ps, w, h, format, type, data);
  uint8_t* base = const_cast<uint8_t*>(L.base);
  Packed pk{};
  packed_info(type, &pk);
  const bool swap = ps.swap_bytes && L.elem_bytes > 1;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j) {
      uint8_t* row = base + k * L.image_bytes + j * L.row_bytes;
      for (int i = 0; i < w; ++i) {
        uint8_t* g = row + i * L.group_bytes;
        const float* in = rgba + ((size_t(k) * h + j) * w + i) * 4;
        uint32_t packed = 0;
        for (int c = 0; c < L.ncomp; ++c) {
          int slot = component_slot(format, c);
          float v = in[slot < 0 ? 0 : slot];  // luminance packs R (GetTexImage)
          if (L.packed) {
            int size, shift;
            packed_field(pk, c, &size, &shift);
            uint32_t mask = (1u << size) - 1u;
            packed |= (uint32_t(std::lround(clamp01(v) * float(mask))) & mask) << shift;
          } else {
            write_elem(g + c * L.elem_bytes, L.elem_bytes, swap, float_to_elem(type, v));
          }
        }
        if (L.packed) write_elem(g, L.elem_bytes, swap, packed);
      }
    }
}

// Converts unpacked RGBA to the stored texel of a base format.
static void to_internal(GLenum base, const float* in, float* out) {
  auto q8 = [](float v) { return std::round(clamp01(v) * 255.0f) / 255.0f; };
  float r = q8(in[0]), g = q8(in[1]), b = q8(in[2]), a = q8(in[3]);
  switch (base) {
    case GL_ALPHA: out[0] = out[1] = out[2] = 0.0f; out[3] = a; break;
    case GL_LUMINANCE: out[0] = out[1] = out[2] = r; out[3] = 1.0f; break;
    case GL_LUMINANCE_ALPHA: out[0] = out[1] = out[2] = r; out[3] = a; break;
    case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = r; break;
    case GL_RGB: out[0] = r; out[1] = g; out[2] = b; out[3] = 1.0f; break;
    case GL_DEPTH_COMPONENT: {
      float dz = float(std::round(double(clamp01(in[0])) * kDepthMax) / kDepthMax);
      out[0] = out[1] = out[2] = out[3] = dz;
      break;
    }
    default: out[0] = r; out[1] = g; out[2] = b; out[3] = a; break;
  }
}

void generate_mipmaps(TextureObject* t, int face) {
  const int base = t->params.base_level;
  if (base >= kMaxTextureLevels - 1) return;
  update_completeness(t);
  t->dirty = true;
  const int dims = t->target == GL_TEXTURE_1D ? 1 : (t->target == GL_TEXTURE_3D ? 3 : 2);
  const TextureImage& b = t->image[face][base];
  if (!b.defined()) return;
  int q = std::min(base + floor_log2(std::max({b.width - 2 * b.border, dims > 1 ? b.height - 2 * b.border : 1,
                                                dims > 2 ? b.depth - 2 * b.border : 1, 1})),
                   std::min(t->params.max_level, kMaxTextureLevels - 1));
  for (int l = base + 1; l <= q; ++l) {
    const TextureImage& src = t->image[face][l - 1];
    TextureImage& dst = t->image[face][l];
    // borders are not filtered: generated levels have none (their border texels
    // are copied from the edge)
    int sw = src.width - 2 * src.border, sh = src.height - 2 * src.border, sd = src.depth - 2 * src.border;
    int w = std::max(1, sw / 2), h = dims > 1 ? std::max(1, sh / 2) : 1, d = dims > 2 ? std::max(1, sd / 2) : 1;
    dst.border = 0;
    dst.width = w;
    dst.height = h;
    dst.depth = d;
    dst.internal_format = src.internal_format;
    dst.base_format = src.base_format;
    alloc_texels(dst, size_t(w) * h * d, true);
    int fx = sw > 1 ? 2 : 1, fy = (dims > 1 && sh > 1) ? 2 : 1, fz = (dims > 2 && sd > 1) ? 2 : 1;
    for (int k = 0; k < d; ++k)
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          float acc[4] = {0, 0, 0, 0};
          for (int dz = 0; dz < fz; ++dz)
            for (int dy = 0; dy < fy; ++dy)
              for (int dx = 0; dx < fx; ++dx) {
                const float* s = src.texel(i * fx + dx + src.border, j * fy + dy + (dims > 1 ? src.border : 0),
                                           k * fz + dz + (dims > 2 ? src.border : 0));
                for (int c = 0; c < 4; ++c) acc[c] += s[c];
              }
          float* o = &dst.texels[((size_t(k) * h + j) * w + i) * 4];
          float n = float(fx * fy * fz);
          float avg[4] = {acc[0] / n, acc[1] / n, acc[2] / n, acc[3] / n};
          to_internal(dst.base_format, avg, o);
        }
  }
}

}  // namespace sgl

using namespace sgl;

namespace {

bool power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

// Validates a size of an image of the given border (GL 1.5: 2^k + 2*border).
bool valid_size(int v, int border, int max) {
  if (v < 0 || v > max + 2 * border) return false;
  if (v == 0) return true;
  return power_of_two(v - 2 * border);
}

int max_size_for(int t) {
  return t == kTex3D ? kMax3DTextureSize : (t == kTexCube ? kMaxCubeTextureSize : kMaxTextureSize);
}

bool valid_image_target(GLenum target, int dims) {
  switch (dims) {
    case 1: return target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D;
    case 2:
      return target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP ||
             (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z);
    default: return target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D;
  }
}

TextureObject* target_object(Context* ctx, GLenum target) {
  int t = texture_target_index(target);
  if (is_proxy(target)) return &ctx->textures.proxies[t];
  return bound_texture(ctx, ctx->texture.active, t);
}

// Shared body of glTexImage1D/2D/3D: level state, storage, mipmap generation.
void tex_image(Context* ctx, int dims, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h,
               GLsizei d, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  raster_flush(ctx);  // queued triangles may sample this texture
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!valid_image_target(target, dims)) SGL_ERROR(GL_INVALID_ENUM, );
  GLenum ferr = check_format_type(format, type);
  if (ferr == GL_INVALID_ENUM) SGL_ERROR(GL_INVALID_ENUM, );
  int t = texture_target_index(target);
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  GLenum base = base_internal_format(GLenum(internal_format));
  if (base == 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (border != 0 && border != 1) SGL_ERROR(GL_INVALID_VALUE, );
  if (w < 0 || h < 0 || d < 0) SGL_ERROR(GL_INVALID_VALUE, );
  const bool proxy = is_proxy(target);
  // proxies: sizes beyond the limits are not errors but leave the level empty
  int maxs = max_size_for(t) >> level;
  bool size_ok = valid_size(w, border, std::max(maxs, 1)) && (dims < 2 || valid_size(h, border, std::max(maxs, 1))) &&
                 (dims < 3 || valid_size(d, border, std::max(maxs, 1)));
  if (!proxy && !(valid_size(w, border, max_size_for(t)) && (dims < 2 || valid_size(h, border, max_size_for(t))) &&
                  (dims < 3 || valid_size(d, border, max_size_for(t)))))
    SGL_ERROR(GL_INVALID_VALUE, );
  if ((target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) ||
      target == GL_PROXY_TEXTURE_CUBE_MAP)
    if (w != h) SGL_ERROR(GL_INVALID_VALUE, );
  if (ferr != GL_NO_ERROR) SGL_ERROR(ferr, );
  if ((format == GL_DEPTH_COMPONENT) != (base == GL_DEPTH_COMPONENT)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (base == GL_DEPTH_COMPONENT && t != kTex1D && t != kTex2D) SGL_ERROR(GL_INVALID_OPERATION, );
  TextureObject* obj = target_object(ctx, target);
  int face = face_index(target);
  TextureImage& im = obj->image[face][level];
  obj->dirty = true;
  if (dims < 2) h = 1;
  if (dims < 3) d = 1;
  if (proxy) {
    im = TextureImage{};
    if (size_ok) {
      im.width = w;
      im.height = h;
      im.depth = d;
      im.border = border;
      im.internal_format = GLenum(internal_format);
      im.base_format = base;
    }
    return;
  }
  size_t n = size_t(w) * h * d;
  if (!alloc_texels(im, n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  im.width = w;
  im.height = h;
  im.depth = d;
  im.border = border;
  im.internal_format = GLenum(internal_format);
  im.base_format = base;
  if (pixels && n) {
    std::vector<float> tmp(n * 4);
    unpack_image(ctx->pixel_store.unpack, w, h, d, format, type, pixels, tmp.data());
    if (base != GL_DEPTH_COMPONENT) apply_color_transfer(ctx, tmp.data(), n);
    for (size_t i = 0; i < n; ++i) to_internal(base, &tmp[i * 4], &im.texels[i * 4]);
  }
  if (obj->params.generate_mipmap && level == obj->params.base_level) generate_mipmaps(obj, face);
}

void tex_sub_image(Context* ctx, int dims, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w,
                   GLsizei h, GLsizei d, GLenum format, GLenum type, const GLvoid* pixels) {
  raster_flush(ctx);  // queued triangles may sample this texture
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!valid_image_target(target, dims) || is_proxy(target)) SGL_ERROR(GL_INVALID_ENUM, );
  GLenum ferr = check_format_type(format, type);
  if (ferr == GL_INVALID_ENUM) SGL_ERROR(GL_INVALID_ENUM, );
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  if (w < 0 || h < 0 || d < 0) SGL_ERROR(GL_INVALID_VALUE, );
  TextureObject* obj = target_object(ctx, target);
  int face = face_index(target);
  TextureImage& im = obj->image[face][level];
  if (!im.defined() && im.base_format == 0) SGL_ERROR(GL_INVALID_OPERATION, );
  if (dims < 2) {
    h = 1;
    yo = 0;
  }
  if (dims < 3) {
    d = 1;
    zo = 0;
  }
  int b = im.border;
  int by = dims > 1 ? b : 0, bz = dims > 2 ? b : 0;
  if (xo < -b || xo + w > im.width - b || yo < -by || yo + h > im.height - by || zo < -bz || zo + d > im.depth - bz)
    SGL_ERROR(GL_INVALID_VALUE, );
  if (ferr != GL_NO_ERROR) SGL_ERROR(ferr, );
  if ((format == GL_DEPTH_COMPONENT) != (im.base_format == GL_DEPTH_COMPONENT)) SGL_ERROR(GL_INVALID_OPERATION, );
  size_t n = size_t(w) * h * d;
  if (n == 0 || !pixels) return;
  std::vector<float> tmp(n * 4);
  unpack_image(ctx->pixel_store.unpack, w, h, d, format, type, pixels, tmp.data());
  if (im.base_format != GL_DEPTH_COMPONENT) apply_color_transfer(ctx, tmp.data(), n);
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        float* dst = const_cast<float*>(im.texel(xo + b + i, yo + by + j, zo + bz + k));
        to_internal(im.base_format, &tmp[((size_t(k) * h + j) * w + i) * 4], dst);
      }
  obj->dirty = true;
  if (obj->params.generate_mipmap && level == obj->params.base_level) generate_mipmaps(obj, face);
}

// Reads a w x h rectangle of the read buffer (colour RGBA or depth) as RGBA floats.
void read_framebuffer(Context* ctx, int x, int y, int w, int h, bool depth, std::vector<float>* out) {
  raster_flush(ctx);
  out->assign(size_t(w) * h * 4, 0.0f);
  Framebuffer& fb = ctx->fb;
  const ColorBuffer* cb = (ctx->pixel_mode.read_buffer == GL_FRONT || ctx->pixel_mode.read_buffer == GL_FRONT_LEFT ||
                           ctx->pixel_mode.read_buffer == GL_LEFT)
                              ? &fb.front_buffer()
                              : &fb.back;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int px = x + i, py = y + j;
      float* o = &(*out)[(size_t(j) * w + i) * 4];
      if (px < 0 || py < 0 || px >= fb.width || py >= fb.height) continue;  // undefined: zeros
      if (depth) {
        if (fb.has_depth()) o[0] = float(double(*fb.depth_at(px, py)) / kDepthMax);
      } else if (cb->data) {
        uint8_t p[4];
        cb->read(px, py, p);  // alpha 1.0 without alpha bits
        for (int c = 0; c < 4; ++c) o[c] = p[c] / 255.0f;
      }
    }
}

void copy_tex_image(Context* ctx, int dims, GLenum target, GLint level, GLenum internal_format, GLint x, GLint y,
                    GLsizei w, GLsizei h, GLint border) {
  raster_flush(ctx);  // queued triangles may sample this texture
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (is_proxy(target) || !valid_image_target(target, dims)) SGL_ERROR(GL_INVALID_ENUM, );
  GLenum base = base_internal_format(internal_format);
  if (base == 0 || internal_format == 1 || internal_format == 2 || internal_format == 3 || internal_format == 4)
    SGL_ERROR(GL_INVALID_VALUE, );
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  if (border != 0 && border != 1) SGL_ERROR(GL_INVALID_VALUE, );
  int t = texture_target_index(target);
  if (!valid_size(w, border, max_size_for(t)) || (dims > 1 && !valid_size(h, border, max_size_for(t))))
    SGL_ERROR(GL_INVALID_VALUE, );
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z && w != h)
    SGL_ERROR(GL_INVALID_VALUE, );
  if (base == GL_DEPTH_COMPONENT && !ctx->fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
  if (dims < 2) h = 1;
  std::vector<float> rgba;
  read_framebuffer(ctx, x, y, w, h, base == GL_DEPTH_COMPONENT, &rgba);
  if (base != GL_DEPTH_COMPONENT) apply_color_transfer(ctx, rgba.data(), size_t(w) * h);
  TextureObject* obj = target_object(ctx, target);
  int face = face_index(target);
  TextureImage& im = obj->image[face][level];
  if (!alloc_texels(im, size_t(w) * h)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  im.width = w;
  im.height = h;
  im.depth = 1;
  im.border = border;
  im.internal_format = internal_format;
  im.base_format = base;
  for (size_t i = 0; i < size_t(w) * h; ++i) to_internal(base, &rgba[i * 4], &im.texels[i * 4]);
  obj->dirty = true;
  if (obj->params.generate_mipmap && level == obj->params.base_level) generate_mipmaps(obj, face);
}

void copy_tex_sub_image(Context* ctx, int dims, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x,
                        GLint y, GLsizei w, GLsizei h) {
  raster_flush(ctx);  // queued triangles may sample this texture
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (is_proxy(target) || !valid_image_target(target, dims)) SGL_ERROR(GL_INVALID_ENUM, );
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  TextureObject* obj = target_object(ctx, target);
  int face = face_index(target);
  TextureImage& im = obj->image[face][level];
  if (im.base_format == 0) SGL_ERROR(GL_INVALID_OPERATION, );
  if (dims < 2) {
    h = 1;
    yo = 0;
  }
  if (dims < 3) zo = 0;
  int b = im.border, by = dims > 1 ? b : 0, bz = dims > 2 ? b : 0;
  if (xo < -b || xo + w > im.width - b || yo < -by || yo + h > im.height - by || zo < -bz || zo >= im.depth - bz)
    SGL_ERROR(GL_INVALID_VALUE, );
  if (im.base_format == GL_DEPTH_COMPONENT && !ctx->fb.has_depth()) SGL_ERROR(GL_INVALID_OPERATION, );
  std::vector<float> rgba;
  read_framebuffer(ctx, x, y, w, h, im.base_format == GL_DEPTH_COMPONENT, &rgba);
  if (im.base_format != GL_DEPTH_COMPONENT) apply_color_transfer(ctx, rgba.data(), size_t(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      to_internal(im.base_format, &rgba[(size_t(j) * w + i) * 4],
                  const_cast<float*>(im.texel(xo + b + i, yo + by + j, zo + bz)));
  obj->dirty = true;
  if (obj->params.generate_mipmap && level == obj->params.base_level) generate_mipmaps(obj, face);
}

// Display-list form of the image commands: the client image is unpacked at
// compile time (with the unpack state of that moment) into tight RGBA floats.
struct ListImage {
  std::vector<float> rgba;
  GLenum format, type;
};
bool list_image(Context* ctx, int w, int h, int d, GLenum format, GLenum type, const void* pixels, ListImage* out) {
  if (check_format_type(format, type) != GL_NO_ERROR || !pixels || w <= 0 || h <= 0 || d <= 0) return false;
  std::vector<float> tmp(size_t(w) * h * d * 4);
  unpack_image(ctx->pixel_store.unpack, w, h, d, format, type, pixels, tmp.data());
  if (format == GL_DEPTH_COMPONENT) {
    out->rgba.resize(size_t(w) * h * d);
    for (size_t i = 0; i < out->rgba.size(); ++i) out->rgba[i] = tmp[i * 4];
    out->format = GL_DEPTH_COMPONENT;
  } else {
    out->rgba = std::move(tmp);
    out->format = GL_RGBA;
  }
  out->type = GL_FLOAT;
  return true;
}

// Runs fn with a tight unpack state (alignment 1, no skips, no swap).
template <typename F>
void with_tight_unpack(Context* ctx, F fn) {
  PixelStore saved = ctx->pixel_store.unpack;
  ctx->pixel_store.unpack = PixelStore{};
  ctx->pixel_store.unpack.alignment = 1;
  fn();
  ctx->pixel_store.unpack = saved;
}

#define SGL_DLIST_IMAGE(w, h, d, format, type, pixels, call_with_img)                        \
  do {                                                                                       \
    ::sgl::Context* dl_ctx_ = ::sgl::current_context();                                      \
    if (dl_ctx_ && ::sgl::dlist_active(dl_ctx_)) {                                           \
      ListImage img_;                                                                        \
      bool ok_ = list_image(dl_ctx_, w, h, d, format, type, pixels, &img_);                  \
      if (!ok_) {                                                                            \
        img_.format = format;                                                                \
        img_.type = type;                                                                    \
      }                                                                                      \
      ::sgl::dlist_record(dl_ctx_, [=]() {                                                   \
        ::sgl::Context* c_ = ::sgl::current_context();                                       \
        if (!c_) return;                                                                     \
        const GLvoid* px_ = ok_ ? static_cast<const GLvoid*>(img_.rgba.data()) : nullptr;    \
        GLenum fmt_ = img_.format, typ_ = img_.type;                                         \
        with_tight_unpack(c_, [&] { call_with_img; });                                       \
      });                                                                                    \
      return;                                                                                \
    }                                                                                        \
  } while (0)

// ---- parameters ------------------------------------------------------------

bool valid_wrap(GLenum w) {
  return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER ||
         w == GL_MIRRORED_REPEAT;
}

bool valid_param_target(GLenum target) {
  return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D || target == GL_TEXTURE_3D ||
         target == GL_TEXTURE_CUBE_MAP;
}

int param_count(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }

void tex_parameter(Context* ctx, GLenum target, GLenum pname, const float* p, bool ints, const GLint* ip) {
  raster_flush(ctx);  // queued triangles may sample this texture
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!valid_param_target(target)) SGL_ERROR(GL_INVALID_ENUM, );
  TextureObject* obj = bound_texture(ctx, ctx->texture.active, texture_target_index(target));
  TextureParams& tp = obj->params;
  GLenum e = GLenum(ints ? ip[0] : GLint(p[0]));
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR && e != GL_NEAREST_MIPMAP_NEAREST && e != GL_LINEAR_MIPMAP_NEAREST &&
          e != GL_NEAREST_MIPMAP_LINEAR && e != GL_LINEAR_MIPMAP_LINEAR)
        SGL_ERROR(GL_INVALID_ENUM, );
      tp.min_filter = e;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR) SGL_ERROR(GL_INVALID_ENUM, );
      tp.mag_filter = e;
      break;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
      if (!valid_wrap(e)) SGL_ERROR(GL_INVALID_ENUM, );
      (pname == GL_TEXTURE_WRAP_S ? tp.wrap_s : pname == GL_TEXTURE_WRAP_T ? tp.wrap_t : tp.wrap_r) = e;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      for (int i = 0; i < 4; ++i)
        tp.border_color[i] = clamp01(ints ? float((2.0 * ip[i] + 1.0) / 4294967295.0) : p[i]);
      break;
    case GL_TEXTURE_PRIORITY: tp.priority = clamp01(ints ? float(ip[0]) : p[0]); break;
    case GL_TEXTURE_MIN_LOD: tp.min_lod = ints ? float(ip[0]) : p[0]; break;
    case GL_TEXTURE_MAX_LOD: tp.max_lod = ints ? float(ip[0]) : p[0]; break;
    case GL_TEXTURE_LOD_BIAS: tp.lod_bias = ints ? float(ip[0]) : p[0]; break;
    case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL: {
      float v = ints ? float(ip[0]) : p[0];
      if (v < 0) SGL_ERROR(GL_INVALID_VALUE, );
      (pname == GL_TEXTURE_BASE_LEVEL ? tp.base_level : tp.max_level) = int(v);
      break;
    }
    case GL_GENERATE_MIPMAP: tp.generate_mipmap = (ints ? ip[0] : p[0]) != 0; break;
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA) SGL_ERROR(GL_INVALID_ENUM, );
      tp.depth_mode = e;
      break;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) SGL_ERROR(GL_INVALID_ENUM, );
      tp.compare_mode = e;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (e < GL_NEVER || e > GL_ALWAYS) SGL_ERROR(GL_INVALID_ENUM, );
      tp.compare_func = e;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  obj->dirty = true;
}

template <typename T>
void get_tex_parameter(Context* ctx, GLenum target, GLenum pname, T* out) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  if (!valid_param_target(target)) SGL_ERROR(GL_INVALID_ENUM, );
  TextureObject* obj = bound_texture(ctx, ctx->texture.active, texture_target_index(target));
  const TextureParams& tp = obj->params;
  auto put = [&](double v) { out[0] = static_cast<T>(v); };
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: put(tp.min_filter); break;
    case GL_TEXTURE_MAG_FILTER: put(tp.mag_filter); break;
    case GL_TEXTURE_WRAP_S: put(tp.wrap_s); break;
    case GL_TEXTURE_WRAP_T: put(tp.wrap_t); break;
    case GL_TEXTURE_WRAP_R: put(tp.wrap_r); break;
    case GL_TEXTURE_BORDER_COLOR:
      for (int i = 0; i < 4; ++i) {
        if constexpr (std::is_same_v<T, GLint>)
          out[i] = static_cast<GLint>((double(tp.border_color[i]) * 4294967295.0 - 1.0) / 2.0);
        else
          out[i] = tp.border_color[i];
      }
      break;
    case GL_TEXTURE_PRIORITY: put(tp.priority); break;
    case GL_TEXTURE_RESIDENT: put(GL_TRUE); break;
    case GL_TEXTURE_MIN_LOD: put(tp.min_lod); break;
    case GL_TEXTURE_MAX_LOD: put(tp.max_lod); break;
    case GL_TEXTURE_LOD_BIAS: put(tp.lod_bias); break;
    case GL_TEXTURE_BASE_LEVEL: put(tp.base_level); break;
    case GL_TEXTURE_MAX_LEVEL: put(tp.max_level); break;
    case GL_GENERATE_MIPMAP: put(tp.generate_mipmap ? 1 : 0); break;
    case GL_DEPTH_TEXTURE_MODE: put(tp.depth_mode); break;
    case GL_TEXTURE_COMPARE_MODE: put(tp.compare_mode); break;
    case GL_TEXTURE_COMPARE_FUNC: put(tp.compare_func); break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

template <typename T>
void get_tex_level_parameter(Context* ctx, GLenum target, GLint level, GLenum pname, T* out) {
  if (ctx->in_begin) SGL_ERROR(GL_INVALID_OPERATION, );
  int t = texture_target_index(target);
  if (t < 0 || target == GL_TEXTURE_CUBE_MAP) SGL_ERROR(GL_INVALID_ENUM, );
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  const TextureImage& im = target_object(ctx, target)->image[face_index(target)][level];
  const GLenum b = im.base_format;
  auto has = [&](int c) {  // 0..3 RGBA, 4 luminance, 5 intensity, 6 depth
    switch (c) {
      case 0: case 1: case 2: return b == GL_RGB || b == GL_RGBA;
      case 3: return b == GL_ALPHA || b == GL_LUMINANCE_ALPHA || b == GL_RGBA;
      case 4: return b == GL_LUMINANCE || b == GL_LUMINANCE_ALPHA;
      case 5: return b == GL_INTENSITY;
      default: return b == GL_DEPTH_COMPONENT;
    }
  };
  double v;
  switch (pname) {
    case GL_TEXTURE_WIDTH: v = im.width; break;
    case GL_TEXTURE_HEIGHT: v = im.height; break;
    case GL_TEXTURE_DEPTH: v = im.depth; break;
    case GL_TEXTURE_BORDER: v = im.border; break;
    case GL_TEXTURE_INTERNAL_FORMAT: v = im.internal_format; break;
    case GL_TEXTURE_RED_SIZE: v = has(0) ? 8 : 0; break;
    case GL_TEXTURE_GREEN_SIZE: v = has(1) ? 8 : 0; break;
    case GL_TEXTURE_BLUE_SIZE: v = has(2) ? 8 : 0; break;
    case GL_TEXTURE_ALPHA_SIZE: v = has(3) ? 8 : 0; break;
    case GL_TEXTURE_LUMINANCE_SIZE: v = has(4) ? 8 : 0; break;
    case GL_TEXTURE_INTENSITY_SIZE: v = has(5) ? 8 : 0; break;
    case GL_TEXTURE_DEPTH_SIZE: v = has(6) ? 24 : 0; break;
    case GL_TEXTURE_COMPRESSED: v = 0; break;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE: SGL_ERROR(GL_INVALID_OPERATION, );
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  out[0] = static_cast<T>(v);
}

}  // namespace

extern "C" {

void glGenTextures(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->textures.objects.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  auto& objs = ctx->textures.objects;
  GLuint next = 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (objs.count(next)) ++next;
    auto o = std::make_unique<TextureObject>();
    o->name = next;
    objs[next] = std::move(o);  // name reserved, target set on first bind
    names[i] = next++;
  }
}

void glDeleteTextures(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  raster_flush(ctx);  // queued triangles may sample these textures
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (name == 0) continue;
    // deleting a bound texture rebinds 0 on every unit and target
    for (auto& u : ctx->texture.unit)
      for (GLuint& b : u.binding)
        if (b == name) b = 0;
    for (auto& rec : ctx->attrib_stack)
      for (auto& u : rec.texture.unit)
        for (GLuint& b : u.binding)
          if (b == name) b = 0;
    ctx->textures.objects.erase(name);
  }
}

GLboolean glIsTexture(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  if (name == 0) return GL_FALSE;
  auto it = ctx->textures.objects.find(name);
  return it != ctx->textures.objects.end() && it->second->target != 0 ? GL_TRUE : GL_FALSE;
}

void glBindTexture(GLenum target, GLuint name) {
  SGL_DLIST(glBindTexture(target, name));
  SGL_OUTSIDE_BEGIN();
  int t = texture_target_index(target);
  if (t < 0 || target != (t == kTex1D ? GL_TEXTURE_1D : t == kTex2D ? GL_TEXTURE_2D
                          : t == kTex3D ? GL_TEXTURE_3D : GL_TEXTURE_CUBE_MAP))
    SGL_ERROR(GL_INVALID_ENUM, );
  if (name != 0) {
    auto& slot = ctx->textures.objects[name];
    if (!slot) {
      slot = std::make_unique<TextureObject>();
      slot->name = name;
    }
    if (slot->target == 0) {
      slot->target = target;
    } else if (slot->target != target) {
      SGL_ERROR(GL_INVALID_OPERATION, );
    }
  }
  ctx->texture.unit[ctx->texture.active].binding[t] = name;
}

void glPrioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* prio) {
  {
    Context* c = current_context();
    if (c && dlist_active(c)) {
      std::vector<GLuint> nm;
      std::vector<GLclampf> pr;
      if (n > 0 && names && prio) {
        nm.assign(names, names + n);
        pr.assign(prio, prio + n);
      }
      dlist_record(c, [=]() { glPrioritizeTextures(n, nm.data(), pr.data()); });
      return;
    }
  }
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei i = 0; i < n; ++i) {
    auto it = ctx->textures.objects.find(names[i]);
    if (it != ctx->textures.objects.end() && prio) it->second->params.priority = clamp01(prio[i]);
  }
}

GLboolean glAreTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, GL_FALSE);
  for (GLsizei i = 0; i < n; ++i) {
    auto it = ctx->textures.objects.find(names[i]);
    if (names[i] == 0 || it == ctx->textures.objects.end() || it->second->target == 0)
      SGL_ERROR(GL_INVALID_VALUE, GL_FALSE);
  }
  (void)residences;  // all resident: the array is left untouched (GL 1.5 3.8.12)
  return GL_TRUE;
}

void glTexImage1D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLint border, GLenum format, GLenum type,
                  const GLvoid* pixels) {
  SGL_DLIST_IMAGE(w, 1, 1, format, type, pixels, glTexImage1D(target, level, ifmt, w, border, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_image(ctx, 1, target, level, ifmt, w, 1, 1, border, format, type, pixels);
}
void glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLint border, GLenum format,
                  GLenum type, const GLvoid* pixels) {
  if (is_proxy(target)) {  // proxy commands are executed immediately (5.4)
    SGL_GET_CTX();
    tex_image(ctx, 2, target, level, ifmt, w, h, 1, border, format, type, pixels);
    return;
  }
  SGL_DLIST_IMAGE(w, h, 1, format, type, pixels,
                  glTexImage2D(target, level, ifmt, w, h, border, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_image(ctx, 2, target, level, ifmt, w, h, 1, border, format, type, pixels);
}
void glTexImage3D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h, GLsizei d, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  SGL_DLIST_IMAGE(w, h, d, format, type, pixels,
                  glTexImage3D(target, level, ifmt, w, h, d, border, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_image(ctx, 3, target, level, ifmt, w, h, d, border, format, type, pixels);
}
void glTexSubImage1D(GLenum target, GLint level, GLint xo, GLsizei w, GLenum format, GLenum type,
                     const GLvoid* pixels) {
  SGL_DLIST_IMAGE(w, 1, 1, format, type, pixels, glTexSubImage1D(target, level, xo, w, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_sub_image(ctx, 1, target, level, xo, 0, 0, w, 1, 1, format, type, pixels);
}
void glTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h, GLenum format,
                     GLenum type, const GLvoid* pixels) {
  SGL_DLIST_IMAGE(w, h, 1, format, type, pixels,
                  glTexSubImage2D(target, level, xo, yo, w, h, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_sub_image(ctx, 2, target, level, xo, yo, 0, w, h, 1, format, type, pixels);
}
void glTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w, GLsizei h, GLsizei d,
                     GLenum format, GLenum type, const GLvoid* pixels) {
  SGL_DLIST_IMAGE(w, h, d, format, type, pixels,
                  glTexSubImage3D(target, level, xo, yo, zo, w, h, d, fmt_, typ_, px_));
  SGL_GET_CTX();
  tex_sub_image(ctx, 3, target, level, xo, yo, zo, w, h, d, format, type, pixels);
}

void glCopyTexImage1D(GLenum target, GLint level, GLenum ifmt, GLint x, GLint y, GLsizei w, GLint border) {
  SGL_DLIST(glCopyTexImage1D(target, level, ifmt, x, y, w, border));
  SGL_GET_CTX();
  copy_tex_image(ctx, 1, target, level, ifmt, x, y, w, 1, border);
}
void glCopyTexImage2D(GLenum target, GLint level, GLenum ifmt, GLint x, GLint y, GLsizei w, GLsizei h,
                      GLint border) {
  SGL_DLIST(glCopyTexImage2D(target, level, ifmt, x, y, w, h, border));
  SGL_GET_CTX();
  copy_tex_image(ctx, 2, target, level, ifmt, x, y, w, h, border);
}
void glCopyTexSubImage1D(GLenum target, GLint level, GLint xo, GLint x, GLint y, GLsizei w) {
  SGL_DLIST(glCopyTexSubImage1D(target, level, xo, x, y, w));
  SGL_GET_CTX();
  copy_tex_sub_image(ctx, 1, target, level, xo, 0, 0, x, y, w, 1);
}
void glCopyTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLint x, GLint y, GLsizei w, GLsizei h) {
  SGL_DLIST(glCopyTexSubImage2D(target, level, xo, yo, x, y, w, h));
  SGL_GET_CTX();
  copy_tex_sub_image(ctx, 2, target, level, xo, yo, 0, x, y, w, h);
}
void glCopyTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x, GLint y, GLsizei w,
                         GLsizei h) {
  SGL_DLIST(glCopyTexSubImage3D(target, level, xo, yo, zo, x, y, w, h));
  SGL_GET_CTX();
  copy_tex_sub_image(ctx, 3, target, level, xo, yo, zo, x, y, w, h);
}

void glTexParameterf(GLenum target, GLenum pname, GLfloat p) {
  SGL_DLIST(glTexParameterf(target, pname, p));
  SGL_GET_CTX();
  if (pname == GL_TEXTURE_BORDER_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  tex_parameter(ctx, target, pname, &p, false, nullptr);
}
void glTexParameteri(GLenum target, GLenum pname, GLint p) {
  SGL_DLIST(glTexParameteri(target, pname, p));
  SGL_GET_CTX();
  if (pname == GL_TEXTURE_BORDER_COLOR) SGL_ERROR(GL_INVALID_ENUM, );
  tex_parameter(ctx, target, pname, nullptr, true, &p);
}
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, param_count(pname), glTexParameterfv(target, pname, dl_data_));
  SGL_GET_CTX();
  tex_parameter(ctx, target, pname, p, false, nullptr);
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, param_count(pname), glTexParameteriv(target, pname, dl_data_));
  SGL_GET_CTX();
  tex_parameter(ctx, target, pname, nullptr, true, p);
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* out) {
  SGL_GET_CTX();
  get_tex_parameter(ctx, target, pname, out);
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* out) {
  SGL_GET_CTX();
  get_tex_parameter(ctx, target, pname, out);
}
void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* out) {
  SGL_GET_CTX();
  get_tex_level_parameter(ctx, target, level, pname, out);
}
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* out) {
  SGL_GET_CTX();
  get_tex_level_parameter(ctx, target, level, pname, out);
}

void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  SGL_OUTSIDE_BEGIN();
  int t = texture_target_index(target);
  if (t < 0 || is_proxy(target) || target == GL_TEXTURE_CUBE_MAP) SGL_ERROR(GL_INVALID_ENUM, );
  GLenum ferr = check_format_type(format, type);
  if (ferr == GL_INVALID_ENUM) SGL_ERROR(GL_INVALID_ENUM, );
  if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  if (ferr != GL_NO_ERROR) SGL_ERROR(ferr, );
  const TextureImage& im = target_object(ctx, target)->image[face_index(target)][level];
  if (!im.defined()) return;
  if ((format == GL_DEPTH_COMPONENT) != (im.base_format == GL_DEPTH_COMPONENT)) SGL_ERROR(GL_INVALID_OPERATION, );
  // GL 1.5 table 6.1: L -> R, I -> R, missing G/B are 0 and A is 1.
  size_t n = size_t(im.width) * im.height * im.depth;
  std::vector<float> rgba(n * 4);
  for (size_t i = 0; i < n; ++i) {
    const float* s = &im.texels[i * 4];
    float* o = &rgba[i * 4];
    switch (im.base_format) {
      case GL_ALPHA: o[0] = o[1] = o[2] = 0; o[3] = s[3]; break;
      case GL_LUMINANCE: case GL_INTENSITY: o[0] = s[0]; o[1] = o[2] = 0; o[3] = 1; break;
      case GL_LUMINANCE_ALPHA: o[0] = s[0]; o[1] = o[2] = 0; o[3] = s[3]; break;
      case GL_RGB: o[0] = s[0]; o[1] = s[1]; o[2] = s[2]; o[3] = 1; break;
      default: std::memcpy(o, s, sizeof(float) * 4); break;
    }
  }
  pack_image(ctx->pixel_store.pack, im.width, im.height, im.depth, format, type, rgba.data(), pixels);
}

// No compressed formats are supported (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0).
void glCompressedTexImage1D(GLenum, GLint, GLenum, GLsizei, GLint, GLsizei, const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_ENUM);
}
void glCompressedTexImage2D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLint, GLsizei, const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_ENUM);
}
void glCompressedTexImage3D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLsizei, GLint, GLsizei, const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_ENUM);
}
void glCompressedTexSubImage1D(GLenum, GLint, GLint, GLsizei, GLenum, GLsizei, const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_OPERATION);
}
void glCompressedTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLsizei, const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_OPERATION);
}
void glCompressedTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLsizei,
                               const GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_OPERATION);
}
void glGetCompressedTexImage(GLenum, GLint, GLvoid*) {
  SGL_OUTSIDE_BEGIN();
  set_error(ctx, GL_INVALID_OPERATION);
}

}  // extern "C"
