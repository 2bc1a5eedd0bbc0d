// Texture state that lives in the Context: per-unit texture environment,
// texture coordinate generation and bindings (all GL_TEXTURE_BIT), texture
// objects and their images, and the display-list table.
//
// Texture storage layout: every texel of every internal format is kept as
// four values (R, G, B, A) after conversion to the base internal format
// (table 3.15: LUMINANCE keeps R, ALPHA keeps A ...), quantized as the
// internal format stores them (texture_format.h: the GL 1.5 colour formats
// to 8 bits, so results match an RGBA8 implementation, depth to 24 bits,
// the float, signed, 16-bit and packed formats to theirs; sRGB components
// decoded to linear) and with the components the base format lacks already
// filled in as sampling reads them (RED -> (R, 0, 0, 1), L -> (L, L, L, 1)).
// The values are four floats per texel, or, for the unsigned normalized
// formats of at most 8 bits a component (texture_format.h:
// texel_code_bits), four bytes per texel, the components' codes, that
// stand for the same floats (unorm_code_table): a quarter of the memory a
// lookup reads. Codes are kept where the textured rows go eight lanes
// (AVX-512), floats elsewhere (texture_image.cpp: texel_codes_wanted).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "main/object_map.h"
#include "main/vecmath.h"

namespace sgl {

// i / 255.0f for every 8-bit code i: the float a stored 8-bit component
// stands for (texels, colour buffers). Constant-initialized: the divisions
// are done by the compiler, correctly rounded as the machine's are.
constexpr std::array<float, 256> unorm8_to_float() {
  std::array<float, 256> v{};
  for (int i = 0; i < 256; ++i) v[i] = float(i) / 255.0f;
  return v;
}
inline constexpr std::array<float, 256> kUnorm8ToFloat = unorm8_to_float();

// The float each code i of a b-bit unsigned normalized component stands for
// as quantize_unorm stores it, float(double(i) / (2^b - 1)), for 3, 5 and
// 6 bits (64 entries; those past 2^b - 1 unused).
constexpr std::array<float, 64> unorm_code_floats(int bits) {
  std::array<float, 64> v{};
  const double max = double((1 << bits) - 1);
  for (int i = 0; i < 64 && i < (1 << bits); ++i) v[size_t(i)] = float(double(i) / max);
  return v;
}
inline constexpr std::array<float, 64> kUnorm3ToFloat = unorm_code_floats(3);
inline constexpr std::array<float, 64> kUnorm5ToFloat = unorm_code_floats(5);
inline constexpr std::array<float, 64> kUnorm6ToFloat = unorm_code_floats(6);
// The table of codes `bits` wide (3, 5, 6 or 8).
inline const float* unorm_code_table(int bits) {
  switch (bits) {
    case 3: return kUnorm3ToFloat.data();
    case 5: return kUnorm5ToFloat.data();
    case 6: return kUnorm6ToFloat.data();
    default: return kUnorm8ToFloat.data();
  }
}

// Sizes as llvmpipe's (programs recorded on Mesa ask for them; storage is
// bounded by the texel budget, SOFTGL_MAX_TEXTURE_MB, not by these).
constexpr int kMaxTextureSize = 16384;  // 1D/2D, log2 = 14
constexpr int kMax3DTextureSize = 2048;
constexpr int kMaxArrayTextureLayers = 2048;  // GL_MAX_ARRAY_TEXTURE_LAYERS, as llvmpipe's
constexpr int kMaxCubeTextureSize = 16384;
constexpr int kMaxTextureLevels = 15;  // levels 0..14 for 16384
constexpr float kMaxTextureLodBias = 16.0f;
constexpr float kMaxTextureMaxAnisotropy = 16.0f;  // EXT_texture_filter_anisotropic (lookups stay isotropic)
constexpr int kMaxListNesting = 64;

// Indices of the texture targets of a unit (bindings, defaults).
// kTexRect: ARB_texture_rectangle (after the four GLSL samplers know, glsl.h);
// kTex1DArray, kTex2DArray: GL 3.0's array textures (EXT_texture_array's
// targets; no fixed-function or GLSL 1.20 lookup reads them).
enum TexTarget {
  kTex1D = 0,
  kTex2D = 1,
  kTex3D = 2,
  kTexCube = 3,
  kTexRect = 4,
  kTex1DArray = 5,
  kTex2DArray = 6,
  kTexTargetCount = 7
};
constexpr int kMaxRectangleTextureSize = 16384;  // GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB

struct TexEnvState {
  GLenum mode = GL_MODULATE;
  Vec4 color{{0, 0, 0, 0}};
  float lod_bias = 0.0f;
  GLenum combine_rgb = GL_MODULATE, combine_alpha = GL_MODULATE;
  GLenum source_rgb[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum source_alpha[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum operand_rgb[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  GLenum operand_alpha[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgb_scale = 1.0f, alpha_scale = 1.0f;
};

struct TexGenCoord {
  GLenum mode = GL_EYE_LINEAR;
  Vec4 object_plane{{0, 0, 0, 0}};
  Vec4 eye_plane{{0, 0, 0, 0}};  // stored transformed by the inverse modelview
};

struct TexGenState {
  TexGenCoord coord[4];  // S, T, R, Q
  TexGenState() {
    coord[0].object_plane = coord[0].eye_plane = vec4(1, 0, 0, 0);
    coord[1].object_plane = coord[1].eye_plane = vec4(0, 1, 0, 0);
  }
};

// One mipmap level of one face. Sizes include the border.
// Texel storage counted against the process-wide budget
// (SOFTGL_MAX_TEXTURE_MB, default 1024 MiB of float RGBA texels): a
// glTexImage that would go over it fails with GL_OUT_OF_MEMORY, so a hostile
// trace cannot exhaust the machine with textures.
struct TexelCharge {
  size_t bytes = 0;
  TexelCharge() = default;
  TexelCharge(const TexelCharge& o);
  TexelCharge& operator=(const TexelCharge& o);
  ~TexelCharge();
  // Context snapshots (context_snapshot.cpp): a snapshot's copies are not
  // counted (uncount), a restored context's are again (count)
  void uncount();
  void count(size_t b);
};
size_t texture_budget_bytes();
size_t texture_bytes_in_use();

struct TextureImage {
  int width = 0, height = 0, depth = 0, border = 0;
  GLenum internal_format = 1;  // as given to glTexImage (1 is the GL default)
  GLenum base_format = 0;      // GL_ALPHA ... GL_RGBA, GL_DEPTH_COMPONENT; 0: no image
  // The texels, RGBA per texel, row-major, images bottom-up: four floats
  // each (texels), or with `coded` four codes each (texel_codes), code i of
  // component c standing for code_value[c][i]. Read them through
  // texel_values (or texel / texel_code by storage), write them through
  // write_texel.
  std::vector<float> texels;
  std::vector<uint8_t> texel_codes;
  bool coded = false;
  // each component's code width (3, 5, 6 or 8: 1-, 2- and 4-bit codes are
  // kept as the 8-bit codes of the same floats) and unorm_code_table of it
  uint8_t code_bits[4] = {8, 8, 8, 8};
  const float* code_value[4] = {kUnorm8ToFloat.data(), kUnorm8ToFloat.data(), kUnorm8ToFloat.data(),
                                kUnorm8ToFloat.data()};
  // 1 / (2^b - 1) in double: float(code * code_scale[c]) is code_value[c][code]
  // for every code (the vector loops' conversion, raster/textured_span.h)
  alignas(32) double code_scale[4] = {1.0 / 255.0, 1.0 / 255.0, 1.0 / 255.0, 1.0 / 255.0};
  // The blocks glCompressedTexImage gave (texture_compressed.h), kept for
  // glGetCompressedTexImage; empty once anything else writes the level.
  std::vector<uint8_t> blocks;
  TexelCharge charge;  // 16 bytes a texel whatever the storage (the budget's unit), counted
  bool defined() const { return base_format != 0 && width > 0; }
  size_t texel_index(int i, int j, int k) const { return (static_cast<size_t>(k) * height + j) * width + i; }
  size_t texel_count() const { return (coded ? texel_codes.size() : texels.size()) / 4; }
  // float storage (!coded)
  const float* texel(int i, int j, int k) const { return &texels[texel_index(i, j, k) * 4]; }
  // coded storage
  const uint8_t* texel_code(int i, int j, int k) const { return &texel_codes[texel_index(i, j, k) * 4]; }
  // The four floats of texel n, either storage.
  void texel_values(size_t n, float* out) const {
    if (coded) {
      const uint8_t* p = &texel_codes[n * 4];
      for (int c = 0; c < 4; ++c) out[c] = code_value[c][p[c]];
    } else {
      for (int c = 0; c < 4; ++c) out[c] = texels[n * 4 + c];
    }
  }
};

// Writes the four floats v to texel n of im. A coded image given a value
// that is no code's float (a NaN, a -0.0, an unquantized value) is first
// turned into float storage, so that what is read back is always v.
void write_texel(TextureImage& im, size_t n, const float* v);
// A coded image's texels as four floats each (the same values).
void use_float_storage(TextureImage& im);

struct TextureParams {
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT, wrap_r = GL_REPEAT;
  Vec4 border_color{{0, 0, 0, 0}};
  float min_lod = -1000.0f, max_lod = 1000.0f, lod_bias = 0.0f;
  int base_level = 0, max_level = 1000;
  float priority = 1.0f;
  // EXT_texture_filter_anisotropic: kept and answered; lookups stay
  // isotropic (one footprint, a degree of 1 within the bound the spec allows)
  float max_anisotropy = 1.0f;
  bool generate_mipmap = false;
  GLenum depth_mode = GL_LUMINANCE, compare_mode = GL_NONE, compare_func = GL_LEQUAL;
  // EXT_texture_swizzle: the component each of R, G, B, A of a lookup takes
  GLenum swizzle[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
  bool swizzled() const {
    return swizzle[0] != GL_RED || swizzle[1] != GL_GREEN || swizzle[2] != GL_BLUE || swizzle[3] != GL_ALPHA;
  }
  // ARB_texture_rectangle's initial state: clamped to the edge, no mipmaps
  void set_rectangle_defaults() {
    min_filter = GL_LINEAR;
    wrap_s = wrap_t = wrap_r = GL_CLAMP_TO_EDGE;
    max_level = 0;
  }
};

struct TextureObject {
  GLuint name = 0;
  GLenum target = 0;  // 0 until first bound
  TextureParams params;
  TextureImage image[6][kMaxTextureLevels];  // [face][level]; faces > 0 for cube maps only
  // completeness cache (texture_object.cpp), recomputed when dirty
  bool dirty = true;
  bool complete = false;          // complete under its own minifying filter
  bool base_complete = false;     // the base level (and cube faces) as a non-mipmapped filter needs
  bool mipmaps_complete = false;  // and levels base..q as a mipmapped filter needs
  int max_level_used = 0;         // q of GL 1.5 section 3.8.10
  // complete under its own minifying filter by the images alone, every
  // format counted (ARB_copy_image's completeness, as Mesa takes it)
  bool complete_aside_from_format = false;
  // ARB_texture_storage: glTexStorage* made levels 0..immutable_levels-1;
  // glTexImage* are then GL_INVALID_OPERATION and q stays below that count
  bool immutable = false;
  int immutable_levels = 0;
};

// ARB_sampler_objects: a sampler's state is the sampling part of
// TextureParams (filters, wraps, border colour, LOD range and bias,
// anisotropy, compare mode and function); the rest of params is unused.
// While one is bound to a unit its state replaces the texture's there.
struct SamplerObject {
  GLuint name = 0;
  TextureParams params;
};

struct TextureTable {
  ObjectMap<TextureObject> objects;
  TextureObject defaults[kTexTargetCount];  // the objects named 0
  TextureObject proxies[kTexTargetCount];   // proxy targets: level state only
  TextureTable() {
    const GLenum t[kTexTargetCount] = {
        GL_TEXTURE_1D,       GL_TEXTURE_2D,      GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_RECTANGLE_ARB,
        GL_TEXTURE_1D_ARRAY, GL_TEXTURE_2D_ARRAY};
    for (int i = 0; i < kTexTargetCount; ++i) defaults[i].target = proxies[i].target = t[i];
    defaults[kTexRect].params.set_rectangle_defaults();
    proxies[kTexRect].params.set_rectangle_defaults();
  }
};

// What glPushAttrib keeps beyond TextureState: the parameters of every bound
// texture object (GL_TEXTURE_BIT) and every unit's texture enables
// (GL_ENABLE_BIT).
struct SavedTextureParams {
  int unit, target;
  GLuint name;
  TextureParams params;
};
struct TexturePushState {
  std::vector<SavedTextureParams> params;
  static constexpr int kUnits = 8, kEnables = 9;
  bool enables[kUnits][kEnables] = {};  // [unit][1D, 2D, 3D, cube, rectangle, gen S, T, R, Q]
};

// Display lists (display_list.cpp). A list is a sequence of recorded
// commands, each a closure over copies of its arguments.
struct DisplayList {
  std::vector<std::function<void()>> commands;
};

struct ListState {
  std::map<GLuint, std::shared_ptr<DisplayList>> lists;  // defined names (possibly empty lists)
  std::shared_ptr<DisplayList> compiling;                // list being built, null outside NewList/EndList
  GLuint compiling_name = 0;
  GLenum mode = 0;     // GL_COMPILE or GL_COMPILE_AND_EXECUTE
  int executing = 0;   // > 0 while commands run from a list (no recording)
  int call_depth = 0;  // glCallList nesting
  GLuint base = 0;     // glListBase (GL_LIST_BIT)
};

}  // namespace sgl
