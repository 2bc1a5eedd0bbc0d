// Per-fragment operations in GL 1.5 order (section 4.1): scissor (applied by
// the rasterizer's rectangle), alpha test, stencil test, depth test,
// blending, dithering (the identity here: we never dither), logic op,
// colour mask, then the write to each draw buffer.
#pragma once
#include <cmath>
#include <array>
#include <cstdint>

#include "main/context.h"
#include "shader/glsl.h"

namespace sgl {

struct Fragment {
  int x, y;
  double z;  // window z, offset applied, not yet clamped
  Vec4 color;
  Vec4 secondary;
  Vec4 texcoord[kMaxTextureUnits];            // texturing
  float fogcoord;                             // fog
  float coverage = 1.0f;                      // antialiasing: multiplies alpha (GL 1.5 3.12)
  float tex_deriv[kMaxTextureUnits][6] = {};  // d(s/q,t/q,r/q)/dx, /dy for the LOD
  // A fragment program's neighbours (x+1, y) and (x, y+1), interpolated
  // past the edge as a 2x2 quad's would be, for its derivatives and texture
  // LOD; null where the primitive gives none (lines, points, pixels).
  float inv_w = 1.0f;                   // gl_FragCoord.w: 1 / w_clip
  float point_coord[2] = {0.5f, 0.5f};  // gl_PointCoord
  const Fragment* right = nullptr;
  const Fragment* up = nullptr;
};

// Per-primitive choices taken once, not per fragment.
struct FragmentState {
  ColorBuffer* buffers[2];
  int nbuffers;
  bool color_sum;
  bool back_face;                        // selects the back stencil state
  bool texturing;                        // some unit has an enabled, complete texture
  TextureObject* tex[kMaxTextureUnits];  // per unit, null when off (chosen per primitive)
  int tex_target[kMaxTextureUnits];
  // The sampling state each unit's lookups read: the bound sampler object's
  // params (ARB_sampler_objects; they wait for the queue before changing),
  // else &tex[u]->params.
  const TextureParams* tex_params[kMaxTextureUnits];
  int tex_units;       // 1 + the last unit with a texture (tex[u] null from there on): per-unit loops stop there
  bool fog;            // GL_FOG
  unsigned lod_units;  // bit u: unit u's texture needs the level of detail (mipmaps or min != mag filter)
  // The fragment shader of the program in use (null: the fixed stage):
  // it replaces texturing, colour sum and fog. Its uniform block is read in
  // place (whatever changes it waits for the queue first); the samplers are
  // copied here.
  const glsl::StageExecutable* program;
  const float* uniforms;
  bool program_neighbours;  // it needs right/up (derivatives or a texture's LOD)
  int primitive_id;         // gl_PrimitiveID: the primitive's number in its glBegin or draw command
  glsl::SamplerBinding samplers;
};

// Runs fs.program on f: false when it discards; the colour in *color, and
// f.z replaced when it writes gl_FragDepth.
bool run_fragment_program(const FragmentState& fs, Fragment& f, Vec4* color);

FragmentState make_fragment_state(Context* ctx, bool back_face);

// The colour buffers the draw buffer names (GL_FRONT_AND_BACK: front and
// back; a framebuffer object's attachment: the installed back); their count.
int draw_color_buffers(Context* ctx, ColorBuffer* out[2]);

// Everything the per-fragment operations read besides the fragment: pointers
// into the context (fragments processed at once) or into a queued triangle's
// own copies (raster_queue.h), so that worker threads never read state the
// calling thread goes on changing.
struct FragmentOps {
  const ColorBufferState* cb;
  const DepthState* depth;
  const StencilState* stencil;
  const FogState* fog;
  const TexEnvState* env[kMaxTextureUnits];  // per unit; read only for units that texture
  Framebuffer* fb;
  uint64_t* samples_passed;  // the active occlusion query's counter, else null
};
// (env only of fs's units with a texture)
FragmentOps context_fragment_ops(Context* ctx, const FragmentState& fs);

// Runs texturing/colour sum and all per-fragment operations.
void process_fragment(Context* ctx, const FragmentState& fs, Fragment& f);
// The same with the state given: no flush of queued work, no context.
void process_fragment_ops(const FragmentOps& ops, const FragmentState& fs, Fragment& f);

// What a rasterizer that hands over one fragment at a time (lines, points,
// bitmaps, pixel rectangles) gives its fragments to: made once per
// primitive (queued work flushed, the state gathered, whether a pixel is
// watched), so that with no history asked for a fragment costs the
// per-fragment operations alone.
class FragmentSink {
 public:
  FragmentSink(Context* ctx, const FragmentState& fs);
  void operator()(Fragment& f) {
    if (watched_) [[unlikely]] {
      put_watched(f);
      return;
    }
    process_fragment_ops(ops_, fs_, f);
  }

 private:
  void put_watched(Fragment& f);
  Context* ctx_;
  const FragmentState& fs_;
  FragmentOps ops_;
  bool watched_;
};

// Pixel history (pixel_watch.h). Whether fragment (x, y) is the watched
// pixel of the window framebuffer (ctx->pixel_watch set).
bool watched_fragment(const Context* ctx, int x, int y);
// Runs the per-fragment operations on f as process_fragment_ops does and
// records what each did in ctx's watch; the framebuffer is changed only
// when `apply` (false: a dry run, the drawing itself comes after).
void record_fragment(const FragmentOps& ops, const FragmentState& fs, Fragment f, GLenum kind, bool scissor_on,
                     bool apply, PixelWatch* watch);
// Records a fragment the scissor test kills (nothing else runs).
void record_scissored_fragment(const FragmentOps& ops, const FragmentState& fs, const Fragment& f, GLenum kind,
                               PixelWatch* watch);
// Counts a primitive about to be drawn, of kind SOFTGL_FRAGMENT_*.
inline void watch_primitive(Context* ctx, GLenum kind) {
  if (ctx->pixel_watch) [[unlikely]] {
    ctx->pixel_watch->kind = kind;
    ++ctx->pixel_watch->primitive;
  }
}

// The alpha test of a fragment whose clamped alpha is a. GL 2.1 section
// 4.1.4: the reference value is converted to fixed point as an A component
// is (2.14.9), and the fragment's alpha is rounded to the nearest integer of
// that scale too; both are compared in the colour buffer's 8-bit units
// (alpha_test_units, halves to even), as Mesa does: alpha 2.9/255 fails
// GL_GREATER 0.01 (3 > 3 is false), 2.5/255 counts as 2. NaN stays NaN
// (passes only GL_NOTEQUAL and GL_ALWAYS).
inline float alpha_test_units(float a) { return std::nearbyint(a * 255.0f); }
bool alpha_test_passes(const ColorBufferState& cb, float a);

// Blending of the clamped source colour s with the stored RGBA8 pixel px;
// dst_alpha false (a buffer without alpha bits, framebuffer.h): the
// destination alpha is 1.0, whatever px[3] holds.
void blend_pixel(const ColorBufferState& cb, const float* s, const uint8_t* px, uint8_t* out, bool dst_alpha);
// GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA with GL_FUNC_ADD for both colour and
// alpha: the blending the SIMD spans do in vectors.
inline bool blend_is_over(const ColorBufferState& cb) {
  return cb.blend_src_rgb == GL_SRC_ALPHA && cb.blend_dst_rgb == GL_ONE_MINUS_SRC_ALPHA &&
         cb.blend_src_a == GL_SRC_ALPHA && cb.blend_dst_a == GL_ONE_MINUS_SRC_ALPHA && cb.blend_eq_rgb == GL_FUNC_ADD &&
         cb.blend_eq_a == GL_FUNC_ADD;
}

// (kUnorm8ToFloat, texture_state.h: a stored component as blending reads it)
// blend_pixel for blend_is_over(cb), in place: the same operations
// (s * a + d * (1 - a), then float_to_u8) without the per-pixel choice of
// factors and equations.
__attribute__((always_inline)) inline void blend_pixel_over(const float* s, uint8_t* px, bool dst_alpha);

// Exposed for unit tests.
uint8_t stencil_op(GLenum op, uint8_t value, uint8_t ref);
// The stencil write of a fragment: op's result under the write mask.
inline void stencil_write(uint8_t* sp, GLenum op, uint8_t ref, GLuint write_mask) {
  const uint8_t nv = stencil_op(op, *sp, ref), wm = static_cast<uint8_t>(write_mask);
  *sp = static_cast<uint8_t>((*sp & ~wm) | (nv & wm));
}
// a func b ("fragment vs stored"): the depth and stencil tests (integers)
// and the alpha test (floats; every predicate but NOTEQUAL is false for NaN)
template <typename T>
inline bool compare_func(GLenum func, T a, T b) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < b;
    case GL_EQUAL: return a == b;
    case GL_LEQUAL: return a <= b;
    case GL_GREATER: return a > b;
    case GL_NOTEQUAL: return a != b;
    case GL_GEQUAL: return a >= b;
    default: return true;  // GL_ALWAYS
  }
}
float blend_factor_rgb(GLenum f, const float* s, const float* d, const float* c, int channel);
float blend_factor_alpha(GLenum f, const float* s, const float* d, const float* c);
float blend_equation(GLenum eq, float s, float sf, float d, float df);
uint8_t logic_op(GLenum op, uint8_t s, uint8_t d);
// NaN gives 0 (what the SIMD spans give too).
inline uint8_t float_to_u8(float c) {
  if (!(c > 0.0f)) return 0;
  c = clamp01(c);
  return static_cast<uint8_t>(c * 255.0f + 0.5f);
}
inline uint32_t depth_to_u24(double z) {
  if (!(z > 0.0)) return 0;  // NaN too
  if (z >= 1.0) return kDepthMax;
  return static_cast<uint32_t>(z * kDepthMax + 0.5);
}

__attribute__((always_inline)) inline void blend_pixel_over(const float* s, uint8_t* px, bool dst_alpha) {
  const float sa = s[3], da = dst_alpha ? kUnorm8ToFloat[px[3]] : 1.0f, f = 1.0f - sa;
  const float r = s[0] * sa + kUnorm8ToFloat[px[0]] * f, g = s[1] * sa + kUnorm8ToFloat[px[1]] * f,
              b = s[2] * sa + kUnorm8ToFloat[px[2]] * f, a = s[3] * sa + da * f;
  px[0] = float_to_u8(r);
  px[1] = float_to_u8(g);
  px[2] = float_to_u8(b);
  px[3] = float_to_u8(a);
}

}  // namespace sgl
