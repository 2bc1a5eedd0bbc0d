#include "raster/fragment_ops.h"
#include "raster/raster_queue.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "main/shader_state.h"

#include "raster/fog.h"
#include "texture/texture_env.h"
#include "texture/texture_object.h"
#include "texture/texture_sample.h"
#include "tnl/primitive.h"

namespace sgl {

int draw_color_buffers(Context* ctx, ColorBuffer* out[2]) {
  Framebuffer& fb = ctx->fb;
  switch (ctx->color.draw_buffer) {
    case GL_NONE: return 0;
    case GL_FRONT:
    case GL_FRONT_LEFT: out[0] = &fb.front_buffer(); return 1;
    case GL_FRONT_AND_BACK:
    case GL_LEFT:
      out[0] = &fb.front_buffer();
      out[1] = &fb.back;
      return 2;
    default: out[0] = &fb.back; return 1;  // GL_BACK(_LEFT), or a framebuffer object's colour attachment
  }
}

FragmentState make_fragment_state(Context* ctx, bool back_face) {
  FragmentState fs{};
  fs.nbuffers = draw_color_buffers(ctx, fs.buffers);
  fs.color_sum =
      ctx->fog.color_sum || (ctx->lighting.enabled && ctx->lighting.color_control == GL_SEPARATE_SPECULAR_COLOR);
  fs.back_face = back_face;
  // each unit's texture (fs.tex[u] stays null, tex_target[u] 0, where none)
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!unit_target_enabled(ctx->texture.unit[u])) continue;
    const TextureParams* sp = nullptr;
    TextureObject* t = effective_texture(ctx, u, &fs.tex_target[u], &sp);
    if (!t) continue;
    fs.tex[u] = t;
    fs.tex_params[u] = sp;
    fs.texturing = true;
    fs.tex_units = u + 1;
    if (texture_needs_lod(*sp)) fs.lod_units |= 1u << u;
  }
  fs.fog = ctx->fog.enabled;
  fs.program = nullptr;
  if (ProgramObject* p = ctx->program_flags.fragment ? active_program(ctx) : nullptr) {
    if (p->exe->stage[1]) {
      update_state_uniforms(ctx, p);
      fs.program = p->exe->stage[1].get();
      fs.uniforms = p->uniforms.data();
      bind_samplers(ctx, &fs.samplers);
      fs.texturing = false;
      fs.color_sum = false;
      fs.fog = false;
      fs.lod_units = 0;
      bool lod = fs.program->uses_derivatives;
      for (int u = 0; u < kMaxTextureUnits; ++u)
        for (int t = 0; t <= kTexCube; ++t)
          lod = lod || (fs.samplers.tex[u][t] && texture_needs_lod(*fs.samplers.params[u][t]));
      fs.program_neighbours = lod;
      fs.primitive_id = fs.program->reads_primitive_id ? primitive_number(ctx) : 0;
    }
  }
  return fs;
}

namespace {

// The fragment program's memory with the inputs of fragment f written.
void load_fragment_inputs(const glsl::StageExecutable& p, const FragmentState& fs, const Fragment& f, float* mem) {
  std::memset(mem, 0, sizeof(float) * size_t(p.memory_size));
  auto put = [&](int slot, const float* v, int n) {
    if (p.off[slot] >= 0) std::memcpy(mem + p.off[slot], v, sizeof(float) * size_t(n));
  };
  put(glsl::kColorIn, f.color.v, 4);
  put(glsl::kSecondaryColorIn, f.secondary.v, 4);
  if (p.off[glsl::kTexCoordVar] >= 0)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      std::memcpy(mem + p.off[glsl::kTexCoordVar] + 4 * u, f.texcoord[u].v, 16);
  put(glsl::kFogFragCoordVar, &f.fogcoord, 1);
  for (const glsl::VaryingSlot& y : p.varyings)
    for (int i = 0; i < y.size; ++i) {
      const int k = y.slot + i;
      mem[y.fs_offset + i] = f.texcoord[k / 4][k % 4];
    }
  const float coord[4] = {float(f.x) + 0.5f, float(f.y) + 0.5f, float(f.z), f.inv_w};
  put(glsl::kFragCoordIn, coord, 4);
  const float front = fs.back_face ? 0.0f : 1.0f;
  put(glsl::kFrontFacingIn, &front, 1);
  const float pc[2] = {f.point_coord[0], f.point_coord[1]};
  put(glsl::kPointCoordIn, pc, 2);
  const float id = float(fs.primitive_id);
  put(glsl::kPrimitiveIdIn, &id, 1);
  // gl_FragDepth starts as the fragment's depth (GL 2.1 3.11.2)
  const float z = float(f.z);
  put(glsl::kFragDepthOut, &z, 1);
}

}  // namespace

bool run_fragment_program(const FragmentState& fs, Fragment& f, Vec4* color) {
  const glsl::StageExecutable& p = *fs.program;
  thread_local std::vector<float> mem, probe_mem;
  thread_local std::vector<float> rec_x, rec_y;
  mem.resize(size_t(p.memory_size) + 1);
  glsl::Invocation inv{};
  inv.exe = &p;
  inv.uniforms = fs.uniforms;
  inv.samplers = &fs.samplers;
  const bool neighbours = fs.program_neighbours && f.right && f.up;
  if (neighbours) {
    probe_mem.resize(mem.size());
    rec_x.clear();
    rec_y.clear();
    glsl::Invocation probe = inv;
    probe.memory = probe_mem.data();
    probe.probe = true;
    load_fragment_inputs(p, fs, *f.right, probe_mem.data());
    probe.record = &rec_x;
    glsl::run_invocation(&probe);
    load_fragment_inputs(p, fs, *f.up, probe_mem.data());
    probe.record = &rec_y;
    glsl::run_invocation(&probe);
    inv.dx = &rec_x;
    inv.dy = &rec_y;
  }
  inv.memory = mem.data();
  load_fragment_inputs(p, fs, f, mem.data());
  if (!glsl::run_invocation(&inv)) return false;
  const int src = p.color_output;
  if (src >= 0) std::memcpy(color->v, mem.data() + src, 16);
  else *color = vec4(0, 0, 0, 0);
  if (p.writes_depth && p.off[glsl::kFragDepthOut] >= 0)
    f.z = double(std::clamp(mem[size_t(p.off[glsl::kFragDepthOut])], 0.0f, 1.0f));
  return true;
}

uint8_t stencil_op(GLenum op, uint8_t v, uint8_t ref) {
  switch (op) {
    case GL_ZERO: return 0;
    case GL_REPLACE: return ref;
    case GL_INCR: return v == 255 ? 255 : uint8_t(v + 1);
    case GL_DECR: return v == 0 ? 0 : uint8_t(v - 1);
    case GL_INCR_WRAP: return uint8_t(v + 1);
    case GL_DECR_WRAP: return uint8_t(v - 1);
    case GL_INVERT: return uint8_t(~v);
    default: return v;  // GL_KEEP
  }
}

float blend_factor_rgb(GLenum f, const float* s, const float* d, const float* c, int k) {
  switch (f) {
    case GL_ZERO: return 0.0f;
    case GL_ONE: return 1.0f;
    case GL_SRC_COLOR: return s[k];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[k];
    case GL_DST_COLOR: return d[k];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[k];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return c[k];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - c[k];
    case GL_CONSTANT_ALPHA: return c[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - c[3];
    case GL_SRC_ALPHA_SATURATE: return std::min(s[3], 1.0f - d[3]);
    default: return 0.0f;
  }
}

float blend_factor_alpha(GLenum f, const float* s, const float* d, const float* c) {
  switch (f) {
    case GL_SRC_COLOR: return s[3];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[3];
    case GL_DST_COLOR: return d[3];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return c[3];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - c[3];
    case GL_SRC_ALPHA_SATURATE: return 1.0f;
    default: return blend_factor_rgb(f, s, d, c, 3);
  }
}

float blend_equation(GLenum eq, float s, float sf, float d, float df) {
  switch (eq) {
    case GL_FUNC_SUBTRACT: return s * sf - d * df;
    case GL_FUNC_REVERSE_SUBTRACT: return d * df - s * sf;
    case GL_MIN: return std::min(s, d);
    case GL_MAX: return std::max(s, d);
    default: return s * sf + d * df;
  }
}

uint8_t logic_op(GLenum op, uint8_t s, uint8_t d) {
  switch (op) {
    case GL_CLEAR: return 0;
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & ~d;
    case GL_COPY: return s;
    case GL_AND_INVERTED: return ~s & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return ~(s | d);
    case GL_EQUIV: return ~(s ^ d);
    case GL_INVERT: return ~d;
    case GL_OR_REVERSE: return s | ~d;
    case GL_COPY_INVERTED: return ~s;
    case GL_OR_INVERTED: return ~s | d;
    case GL_NAND: return ~(s & d);
    case GL_SET: return 0xFF;
    default: return s;
  }
}

void blend_pixel(const ColorBufferState& cb, const float* s, const uint8_t* px, uint8_t* out, bool dst_alpha) {
  float d[4] = {kUnorm8ToFloat[px[0]], kUnorm8ToFloat[px[1]], kUnorm8ToFloat[px[2]],
                dst_alpha ? kUnorm8ToFloat[px[3]] : 1.0f};
  const float* cc = cb.blend_color.v;
  for (int k = 0; k < 3; ++k) {
    float r = blend_equation(cb.blend_eq_rgb, s[k], blend_factor_rgb(cb.blend_src_rgb, s, d, cc, k), d[k],
                             blend_factor_rgb(cb.blend_dst_rgb, s, d, cc, k));
    out[k] = float_to_u8(r);
  }
  float a = blend_equation(cb.blend_eq_a, s[3], blend_factor_alpha(cb.blend_src_a, s, d, cc), d[3],
                           blend_factor_alpha(cb.blend_dst_a, s, d, cc));
  out[3] = float_to_u8(a);
}

bool alpha_test_passes(const ColorBufferState& cb, float a) {
  return compare_func(cb.alpha_func, alpha_test_units(a), alpha_test_units(cb.alpha_ref));
}

FragmentOps context_fragment_ops(Context* ctx, const FragmentState& fs) {
  FragmentOps ops;
  ops.cb = &ctx->color;
  ops.depth = &ctx->depth;
  ops.stencil = &ctx->stencil;
  ops.fog = &ctx->fog;
  for (int u = 0; u < fs.tex_units; ++u) ops.env[u] = &ctx->texture.unit[u].env;
  ops.fb = &ctx->fb;
  ops.samples_passed = ctx->queries.active ? &ctx->queries.samples_passed : nullptr;
  return ops;
}

void process_fragment(Context* ctx, const FragmentState& fs, Fragment& f) {
  FragmentSink put(ctx, fs);
  put(f);
}

FragmentSink::FragmentSink(Context* ctx, const FragmentState& fs)
    : ctx_(ctx), fs_(fs), ops_((raster_flush(ctx), context_fragment_ops(ctx, fs))), watched_(bool(ctx->pixel_watch)) {}

void FragmentSink::put_watched(Fragment& f) {
  if (watched_fragment(ctx_, f.x, f.y)) {
    record_fragment(ops_, fs_, f, ctx_->pixel_watch->kind, ctx_->scissor.enabled, true, ctx_->pixel_watch.get());
    return;
  }
  process_fragment_ops(ops_, fs_, f);
}

namespace {

// The per-fragment operations of GL 1.5 section 4.1 on fragment f. Plain
// (kRecord false): on the framebuffer's pixel in place. Recording: on a
// copy of the pixel, with what each operation did in *rec; the copy is
// written back only when `apply`.
template <bool kRecord>
inline void fragment_operations(const FragmentOps& ops, const FragmentState& fs, Fragment& f, softgl_fragment* rec,
                                bool apply) {
  // Colour sum (GL 1.5 3.9): secondary added to primary (RGB only).
  // Texturing (3.8.13) comes first, fog (3.10) after the colour sum.
  Vec4 c;
  if (fs.program) {
    if (!run_fragment_program(fs, f, &c)) {  // discard
      if constexpr (kRecord) rec->discarded = GL_TRUE;
      return;
    }
  } else {
    c = fs.texturing ? apply_texturing(ops.env, fs, f, f.color) : f.color;
  }
  if (fs.color_sum)
    for (int k = 0; k < 3; ++k) c[k] = clamp01(c[k] + f.secondary[k]);
  if (fs.fog) c = apply_fog(*ops.fog, f.fogcoord, c);
  for (int k = 0; k < 4; ++k) c[k] = clamp01(c[k]);
  c[3] *= f.coverage;  // smooth points, lines and polygons
  if constexpr (kRecord) {
    std::memcpy(rec->shaded, c.v, sizeof rec->shaded);
    rec->z = f.z;
  }

  const ColorBufferState& cb = *ops.cb;
  if (cb.alpha_test && !alpha_test_passes(cb, c[3])) {
    if constexpr (kRecord) rec->alpha_test = SOFTGL_STAGE_FAILED;
    return;
  }
  if constexpr (kRecord) rec->alpha_test = cb.alpha_test ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_OFF;

  Framebuffer& fb = *ops.fb;
  const bool stencil_on = ops.stencil->test && fb.has_stencil();
  const StencilFace& sf = ops.stencil->face[fs.back_face ? ops.stencil->back_index() : 0];
  uint8_t stencil_copy = 0;
  uint8_t* sp = stencil_on ? fb.stencil_at(f.x, f.y) : nullptr;
  if constexpr (kRecord) {
    if (sp) {
      stencil_copy = *sp;
      sp = &stencil_copy;
    }
  }
  uint8_t sref = static_cast<uint8_t>(std::clamp(sf.ref, 0, 255));
  auto write_stencil = [&](GLenum op) { stencil_write(sp, op, sref, sf.write_mask); };
  // Writes back what the recording changed (when applying) and notes the
  // stored values after the fragment.
  uint32_t depth_copy = 0;
  uint32_t* dp = nullptr;
  auto finish = [&]() {
    if constexpr (kRecord) {
      if (sp) {
        rec->stencil_after = *sp;
        if (apply) *fb.stencil_at(f.x, f.y) = *sp;
      }
      if (dp) {
        rec->depth_after = *dp;
        if (apply) *fb.depth_at(f.x, f.y) = *dp;
      }
    }
  };
  if (stencil_on) {
    uint32_t m = sf.value_mask & 0xFF;
    const bool pass = compare_func(sf.func, sref & m, *sp & m);
    if constexpr (kRecord) {
      rec->stencil_test = pass ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_FAILED;
      rec->stencil_func = sf.func;
      rec->stencil_ref = sref & m;
      rec->stencil_stored = *sp & m;
    }
    if (!pass) {
      write_stencil(sf.fail);
      finish();
      return;
    }
  }
  if (ops.depth->test && fb.has_depth()) {
    uint32_t z = depth_to_u24(f.z);
    dp = fb.depth_at(f.x, f.y);
    if constexpr (kRecord) {
      depth_copy = *dp;
      dp = &depth_copy;
    }
    const bool pass = compare_func(ops.depth->func, z, *dp);
    if constexpr (kRecord) {
      rec->depth_test = pass ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_FAILED;
      rec->depth_func = ops.depth->func;
      rec->depth_fragment = z;
      rec->depth_stored = *dp;
    }
    if (!pass) {
      if (stencil_on) write_stencil(sf.zfail);
      finish();
      return;
    }
    if (ops.depth->mask) *dp = z;
  }
  if (stencil_on) write_stencil(sf.zpass);
  if (ops.samples_passed && (!kRecord || apply)) ++*ops.samples_passed;  // occlusion query (queries.cpp)
  finish();

  const bool mask_all = cb.color_mask[0] && cb.color_mask[1] && cb.color_mask[2] && cb.color_mask[3];
  if constexpr (kRecord) {
    rec->blend = !cb.logic_op && cb.blend ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_OFF;
    rec->logic_op = cb.logic_op ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_OFF;
  }
  for (int bi = 0; bi < fs.nbuffers; ++bi) {
    uint8_t* px = fs.buffers[bi]->pixel(f.x, f.y);
    uint8_t px_copy[4];
    if constexpr (kRecord) {
      std::memcpy(px_copy, px, 4);
      if (bi == 0) std::memcpy(rec->color_before, px, 4);
      px = px_copy;
    }
    uint8_t out[4];
    if (cb.logic_op) {
      for (int k = 0; k < 4; ++k) out[k] = logic_op(cb.logic_op_mode, float_to_u8(c[k]), px[k]);
    } else if (cb.blend) {
      blend_pixel(cb, c.v, px, out, fs.buffers[bi]->alpha);
    } else {
      for (int k = 0; k < 4; ++k) out[k] = float_to_u8(c[k]);
    }
    if (mask_all) {
      px[0] = out[0];
      px[1] = out[1];
      px[2] = out[2];
      px[3] = out[3];
    } else {
      for (int k = 0; k < 4; ++k)
        if (cb.color_mask[k]) px[k] = out[k];
    }
    if constexpr (kRecord) {
      if (bi == 0) std::memcpy(rec->color_after, px, 4);
      if (apply) std::memcpy(fs.buffers[bi]->pixel(f.x, f.y), px, 4);
    }
  }
}

}  // namespace

void process_fragment_ops(const FragmentOps& ops, const FragmentState& fs, Fragment& f) {
  fragment_operations<false>(ops, fs, f, nullptr, false);
}

bool watched_fragment(const Context* ctx, int x, int y) {
  const PixelWatch& w = *ctx->pixel_watch;
  return x == w.x && y == w.y && !ctx->fbo.installed;
}

void record_fragment(const FragmentOps& ops, const FragmentState& fs, Fragment f, GLenum kind, bool scissor_on,
                     bool apply, PixelWatch* watch) {
  softgl_fragment rec{};
  rec.kind = kind;
  rec.primitive = watch->primitive == 0 ? 0 : watch->primitive - 1;
  rec.back_facing = fs.back_face ? GL_TRUE : GL_FALSE;
  std::memcpy(rec.color, f.color.v, sizeof rec.color);
  std::memcpy(rec.secondary, f.secondary.v, sizeof rec.secondary);
  for (int u = 0; u < kMaxTextureUnits && u < 4; ++u) {
    std::memcpy(rec.texcoord[u], f.texcoord[u].v, sizeof rec.texcoord[u]);
    if (fs.texturing && fs.tex[u]) rec.textured_units |= 1u << u;
  }
  rec.coverage = f.coverage;
  rec.z = f.z;
  rec.scissor = scissor_on ? SOFTGL_STAGE_PASSED : SOFTGL_STAGE_OFF;
  rec.alpha_test = rec.stencil_test = rec.depth_test = SOFTGL_STAGE_NOT_REACHED;
  rec.blend = rec.logic_op = SOFTGL_STAGE_NOT_REACHED;
  rec.alpha_func = ops.cb->alpha_func;
  rec.alpha_ref = ops.cb->alpha_ref;
  Framebuffer& fb = *ops.fb;
  if (fb.has_stencil()) rec.stencil_before = rec.stencil_after = *fb.stencil_at(f.x, f.y);
  if (fb.has_depth()) rec.depth_stored = rec.depth_after = *fb.depth_at(f.x, f.y);
  if (fs.nbuffers > 0) {
    std::memcpy(rec.color_before, fs.buffers[0]->pixel(f.x, f.y), 4);
    std::memcpy(rec.color_after, rec.color_before, 4);
  }
  if (!(ops.stencil->test && fb.has_stencil())) rec.stencil_test = SOFTGL_STAGE_OFF;
  if (!(ops.depth->test && fb.has_depth())) rec.depth_test = SOFTGL_STAGE_OFF;
  fragment_operations<true>(ops, fs, f, &rec, apply);
  watch->add(rec);
}

void record_scissored_fragment(const FragmentOps& ops, const FragmentState& fs, const Fragment& f, GLenum kind,
                               PixelWatch* watch) {
  softgl_fragment rec{};
  rec.kind = kind;
  rec.primitive = watch->primitive == 0 ? 0 : watch->primitive - 1;
  rec.back_facing = fs.back_face ? GL_TRUE : GL_FALSE;
  std::memcpy(rec.color, f.color.v, sizeof rec.color);
  std::memcpy(rec.secondary, f.secondary.v, sizeof rec.secondary);
  rec.coverage = f.coverage;
  rec.z = f.z;
  rec.scissor = SOFTGL_STAGE_FAILED;
  rec.alpha_test = rec.stencil_test = rec.depth_test = rec.blend = rec.logic_op = SOFTGL_STAGE_NOT_REACHED;
  Framebuffer& fb = *ops.fb;
  if (fb.has_stencil()) rec.stencil_before = rec.stencil_after = *fb.stencil_at(f.x, f.y);
  if (fb.has_depth()) rec.depth_after = *fb.depth_at(f.x, f.y);
  if (fs.nbuffers > 0) {
    std::memcpy(rec.color_before, fs.buffers[0]->pixel(f.x, f.y), 4);
    std::memcpy(rec.color_after, rec.color_before, 4);
  }
  watch->add(rec);
}

void PixelWatch::add(const softgl_fragment& rec) {
  if (records.size() >= kMaxRecords) {
    records.pop_front();
    ++dropped;
  }
  records.push_back(rec);
}

}  // namespace sgl
