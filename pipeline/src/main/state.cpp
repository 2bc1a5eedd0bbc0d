// Context creation defaults, glEnable/glDisable/glIsEnabled, glGetError,
// glHint, glFlush/glFinish and the simple per-fragment / rasterization state
// setters, each with the errors its reference page lists.
#include <algorithm>
#include <cmath>

#include "framebuffer/framebuffer_object.h"
#include "main/context.h"
#include "raster/raster_queue.h"
#include "tnl/vertex.h"
#include "main/display_list.h"

namespace sgl {

static thread_local Context* t_current = nullptr;
Context* current_context() { return t_current; }
void set_current_context(Context* ctx) { t_current = ctx; }

// The evaluator caps (tnl/evaluators.cpp reads them through get_enable).
static const GLenum kMiscCaps[] = {
    GL_AUTO_NORMAL,          GL_MAP1_COLOR_4,         GL_MAP1_INDEX,           GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,        GL_MAP1_VERTEX_4,        GL_MAP2_COLOR_4,         GL_MAP2_INDEX,
    GL_MAP2_NORMAL,          GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3,        GL_MAP2_VERTEX_4,
};

void init_context_state(Context* ctx) {
  for (GLenum c : kMiscCaps) ctx->misc_enables.push_back({c, false});
  // The stencil masks start at the 8-bit stencil buffer's all ones, 0xFF, as
  // Mesa's do (the spec's "all ones": only the low s bits ever count), so
  // their queries answer 255 as on the capturing driver.
  for (StencilFace& f : ctx->stencil.face) f.value_mask = f.write_mask = 0xFFu;
}

// Every server-side capability of glEnable/glDisable/glIsEnabled with its
// state slot, listed once: glPushAttrib(GL_ENABLE_BIT) saves them in this
// order, followed by the lights, the clip planes and the evaluator caps.
struct Capability {
  GLenum cap;
  bool* (*slot)(Context*);
};
#define SGL_CAP(name, member)                            \
  {                                                      \
    name, [](Context* c) -> bool* { return &c->member; } \
  }
#define SGL_UNIT_CAP(name, member)                                                                  \
  {                                                                                                 \
    name, [](Context* c) -> bool* {                                                                 \
      return active_unit_has_coordinates(c) ? &c->texture.unit[c->texture.active].member : nullptr; \
    }                                                                                               \
  }
static const Capability kCapabilities[] = {
    SGL_CAP(GL_ALPHA_TEST, color.alpha_test),
    SGL_CAP(GL_BLEND, color.blend),
    SGL_CAP(GL_COLOR_LOGIC_OP, color.logic_op),
    SGL_CAP(GL_INDEX_LOGIC_OP, color.index_logic_op),
    SGL_CAP(GL_COLOR_MATERIAL, lighting.color_material),
    SGL_CAP(GL_CULL_FACE, polygon.cull),
    SGL_CAP(GL_DEPTH_TEST, depth.test),
    SGL_CAP(GL_DITHER, color.dither),
    SGL_CAP(GL_LIGHTING, lighting.enabled),
    SGL_CAP(GL_LINE_SMOOTH, line.smooth),
    SGL_CAP(GL_LINE_STIPPLE, line.stipple),
    SGL_CAP(GL_NORMALIZE, transform.normalize),
    SGL_CAP(GL_RESCALE_NORMAL, transform.rescale_normal),
    SGL_CAP(GL_POINT_SMOOTH, point.smooth),
    SGL_CAP(GL_POINT_SPRITE, point.sprite),
    SGL_CAP(GL_VERTEX_PROGRAM_POINT_SIZE, vertex_program.point_size),
    SGL_CAP(GL_VERTEX_PROGRAM_TWO_SIDE, vertex_program.two_side),
    SGL_CAP(GL_POLYGON_OFFSET_FILL, polygon.offset_fill),
    SGL_CAP(GL_POLYGON_OFFSET_LINE, polygon.offset_line),
    SGL_CAP(GL_POLYGON_OFFSET_POINT, polygon.offset_point),
    SGL_CAP(GL_POLYGON_SMOOTH, polygon.smooth),
    SGL_CAP(GL_POLYGON_STIPPLE, polygon.stipple),
    SGL_CAP(GL_SCISSOR_TEST, scissor.enabled),
    SGL_CAP(GL_STENCIL_TEST, stencil.test),
    SGL_CAP(GL_STENCIL_TEST_TWO_SIDE_EXT, stencil.two_side),
    SGL_CAP(GL_COLOR_SUM, fog.color_sum),
    SGL_CAP(GL_FOG, fog.enabled),
    SGL_CAP(GL_MULTISAMPLE, multisample.multisample),
    SGL_CAP(GL_SAMPLE_ALPHA_TO_COVERAGE, multisample.sample_alpha_to_coverage),
    SGL_CAP(GL_SAMPLE_ALPHA_TO_ONE, multisample.sample_alpha_to_one),
    SGL_CAP(GL_SAMPLE_COVERAGE, multisample.sample_coverage),
    SGL_UNIT_CAP(GL_TEXTURE_1D, enabled_1d),
    SGL_UNIT_CAP(GL_TEXTURE_2D, enabled_2d),
    SGL_UNIT_CAP(GL_TEXTURE_3D, enabled_3d),
    SGL_UNIT_CAP(GL_TEXTURE_CUBE_MAP, enabled_cube),
    SGL_UNIT_CAP(GL_TEXTURE_RECTANGLE_ARB, enabled_rect),
    SGL_UNIT_CAP(GL_TEXTURE_GEN_S, gen_s),
    SGL_UNIT_CAP(GL_TEXTURE_GEN_T, gen_t),
    SGL_UNIT_CAP(GL_TEXTURE_GEN_R, gen_r),
    SGL_UNIT_CAP(GL_TEXTURE_GEN_Q, gen_q),
};
#undef SGL_CAP
#undef SGL_UNIT_CAP

const std::vector<GLenum>& all_enable_caps() {
  static const std::vector<GLenum> caps = [] {
    std::vector<GLenum> v;
    for (const Capability& c : kCapabilities) v.push_back(c.cap);
    for (int i = 0; i < kMaxLights; ++i) v.push_back(GL_LIGHT0 + i);
    for (int i = 0; i < kMaxClipPlanes; ++i) v.push_back(GL_CLIP_PLANE0 + i);
    for (GLenum c : kMiscCaps) v.push_back(c);
    return v;
  }();
  return caps;
}

bool is_texture_unit_cap(GLenum cap) {
  switch (cap) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP:
    case GL_TEXTURE_RECTANGLE_ARB:
    case GL_TEXTURE_GEN_S:
    case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R:
    case GL_TEXTURE_GEN_Q: return true;
    default: return false;
  }
}

// One accessor for every server-side capability: reads or writes it.
static bool* cap_slot(Context* ctx, GLenum cap) {
  for (const Capability& c : kCapabilities)
    if (c.cap == cap) return c.slot(ctx);
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &ctx->lighting.light[cap - GL_LIGHT0].enabled;
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes)
    return &ctx->transform.clip_enabled[cap - GL_CLIP_PLANE0];
  for (auto& e : ctx->misc_enables)
    if (e.first == cap) return &e.second;
  return nullptr;
}

bool get_enable(Context* ctx, GLenum cap, bool* value) {
  bool* s = cap_slot(ctx, cap);
  if (!s) return false;
  *value = *s;
  return true;
}

bool set_enable(Context* ctx, GLenum cap, bool value) {
  bool* s = cap_slot(ctx, cap);
  if (!s) return false;
  bool was = *s;
  *s = value;
  if (cap == GL_COLOR_MATERIAL && value && !was) apply_color_material(ctx);
  return true;
}

}  // namespace sgl

using namespace sgl;

static bool valid_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

static bool valid_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP:
    case GL_ZERO:
    case GL_REPLACE:
    case GL_INCR:
    case GL_DECR:
    case GL_INVERT:
    case GL_INCR_WRAP:
    case GL_DECR_WRAP: return true;
    default: return false;
  }
}

static bool valid_blend_factor(GLenum f, bool is_src) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA: return true;
    case GL_SRC_ALPHA_SATURATE: return is_src;
    default: return false;
  }
}

static bool valid_blend_eq(GLenum e) {
  return e == GL_FUNC_ADD || e == GL_FUNC_SUBTRACT || e == GL_FUNC_REVERSE_SUBTRACT || e == GL_MIN || e == GL_MAX;
}

static bool valid_face(GLenum f) { return f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK; }

extern "C" {

// The client arrays, which glEnable/glDisable switch as glEnableClientState
// and glDisableClientState do in Mesa's compatibility profile (and in the
// other desktop drivers of GL 1.x programs): the spec's GL_INVALID_ENUM would
// leave the arrays of a program that relies on it off in a replay.
static bool client_array_cap(GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY:
    case GL_NORMAL_ARRAY:
    case GL_COLOR_ARRAY:
    case GL_INDEX_ARRAY:
    case GL_TEXTURE_COORD_ARRAY:
    case GL_EDGE_FLAG_ARRAY:
    case GL_FOG_COORD_ARRAY:
    case GL_SECONDARY_COLOR_ARRAY: return true;
    default: return false;
  }
}

void glEnable(GLenum cap) {
  SGL_DLIST(glEnable(cap));
  SGL_OUTSIDE_BEGIN();
  if (set_enable(ctx, cap, true)) return;
  if (is_texture_unit_cap(cap)) set_error(ctx, GL_INVALID_OPERATION);  // an image unit beyond the fixed ones
  else if (client_array_cap(cap)) glEnableClientState(cap);
  else set_error(ctx, GL_INVALID_ENUM);
}
void glDisable(GLenum cap) {
  SGL_DLIST(glDisable(cap));
  SGL_OUTSIDE_BEGIN();
  if (set_enable(ctx, cap, false)) return;
  if (is_texture_unit_cap(cap)) set_error(ctx, GL_INVALID_OPERATION);  // an image unit beyond the fixed ones
  else if (client_array_cap(cap)) glDisableClientState(cap);
  else set_error(ctx, GL_INVALID_ENUM);
}
GLboolean glIsEnabled(GLenum cap) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  bool v = false;
  if (!get_enable(ctx, cap, &v)) {
    // client-side capabilities are queried here too
    switch (cap) {
      case GL_VERTEX_ARRAY: return ctx->client.vertex.enabled;
      case GL_NORMAL_ARRAY: return ctx->client.normal.enabled;
      case GL_COLOR_ARRAY: return ctx->client.color.enabled;
      case GL_SECONDARY_COLOR_ARRAY: return ctx->client.secondary.enabled;
      case GL_INDEX_ARRAY: return ctx->client.index.enabled;
      case GL_FOG_COORD_ARRAY: return ctx->client.fogcoord.enabled;
      case GL_EDGE_FLAG_ARRAY: return ctx->client.edgeflag.enabled;
      case GL_TEXTURE_COORD_ARRAY: return ctx->client.texcoord[ctx->client.client_active].enabled;
      default: set_error(ctx, is_texture_unit_cap(cap) ? GL_INVALID_OPERATION : GL_INVALID_ENUM); return GL_FALSE;
    }
  }
  return v ? GL_TRUE : GL_FALSE;
}

GLenum glGetError(void) {
  SGL_OUTSIDE_BEGIN(GL_NO_ERROR);
  GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

void glFlush(void) {
  SGL_OUTSIDE_BEGIN();
  raster_flush(ctx);
}
void glFinish(void) {
  SGL_OUTSIDE_BEGIN();
  raster_flush(ctx);
}

void glHint(GLenum target, GLenum mode) {
  SGL_DLIST(glHint(target, mode));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) SGL_ERROR(GL_INVALID_ENUM, );
  HintState& h = ctx->hint;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: h.perspective = mode; break;
    case GL_POINT_SMOOTH_HINT: h.point = mode; break;
    case GL_LINE_SMOOTH_HINT: h.line = mode; break;
    case GL_POLYGON_SMOOTH_HINT: h.polygon = mode; break;
    case GL_FOG_HINT: h.fog = mode; break;
    case GL_GENERATE_MIPMAP_HINT: h.generate_mipmap = mode; break;
    case GL_TEXTURE_COMPRESSION_HINT: h.texture_compression = mode; break;
    default: set_error(ctx, GL_INVALID_ENUM);
  }
}

void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  SGL_DLIST(glClearColor(r, g, b, a));
  SGL_OUTSIDE_BEGIN();
  ctx->color.clear_color = vec4(clamp01(r), clamp01(g), clamp01(b), clamp01(a));
}
void glClearIndex(GLfloat c) {
  SGL_DLIST(glClearIndex(c));
  SGL_OUTSIDE_BEGIN();
  ctx->color.clear_index = c;
}
void glClearDepth(GLclampd d) {
  SGL_DLIST(glClearDepth(d));
  SGL_OUTSIDE_BEGIN();
  ctx->depth.clear = d < 0 ? 0 : (d > 1 ? 1 : d);
}
void glClearStencil(GLint s) {
  SGL_DLIST(glClearStencil(s));
  SGL_OUTSIDE_BEGIN();
  ctx->stencil.clear = s;
}
void glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  SGL_DLIST(glClearAccum(r, g, b, a));
  SGL_OUTSIDE_BEGIN();
  auto c = [](float v) { return std::clamp(v, -1.0f, 1.0f); };
  ctx->accum.clear = vec4(c(r), c(g), c(b), c(a));
}

void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  SGL_DLIST(glColorMask(r, g, b, a));
  SGL_OUTSIDE_BEGIN();
  ctx->color.color_mask[0] = r;
  ctx->color.color_mask[1] = g;
  ctx->color.color_mask[2] = b;
  ctx->color.color_mask[3] = a;
}
void glIndexMask(GLuint m) {
  SGL_DLIST(glIndexMask(m));
  SGL_OUTSIDE_BEGIN();
  ctx->color.index_mask = m;
}
void glDepthMask(GLboolean f) {
  SGL_DLIST(glDepthMask(f));
  SGL_OUTSIDE_BEGIN();
  ctx->depth.mask = f;
}
void glDepthFunc(GLenum f) {
  SGL_DLIST(glDepthFunc(f));
  SGL_OUTSIDE_BEGIN();
  if (!valid_func(f)) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->depth.func = f;
}

// The faces (bit i: StencilState::face[i]) a glStencil*Separate call sets,
// and those glStencilFunc/Op/Mask set: front and back, or with
// glActiveStencilFaceEXT(GL_BACK) the two-side back face alone (as Mesa).
static unsigned separate_faces(GLenum face) { return face == GL_FRONT ? 1u : face == GL_BACK ? 2u : 3u; }
static unsigned active_faces(const Context* ctx) { return ctx->stencil.active_face == 2 ? 4u : 3u; }

static void stencil_func(Context* ctx, unsigned faces, GLenum func, GLint ref, GLuint mask) {
  for (int f = 0; f < 3; ++f) {
    if (!(faces & (1u << f))) continue;
    ctx->stencil.face[f].func = func;
    ctx->stencil.face[f].ref = ref;
    ctx->stencil.face[f].value_mask = mask;
  }
}
static void stencil_op(Context* ctx, unsigned faces, GLenum sfail, GLenum zfail, GLenum zpass) {
  for (int f = 0; f < 3; ++f) {
    if (!(faces & (1u << f))) continue;
    ctx->stencil.face[f].fail = sfail;
    ctx->stencil.face[f].zfail = zfail;
    ctx->stencil.face[f].zpass = zpass;
  }
}
static void stencil_mask(Context* ctx, unsigned faces, GLuint mask) {
  for (int f = 0; f < 3; ++f)
    if (faces & (1u << f)) ctx->stencil.face[f].write_mask = mask;
}

void glStencilFuncSeparate(GLenum face, GLenum func, GLint ref, GLuint mask) {
  SGL_DLIST(glStencilFuncSeparate(face, func, ref, mask));
  SGL_OUTSIDE_BEGIN();
  if (!valid_face(face) || !valid_func(func)) SGL_ERROR(GL_INVALID_ENUM, );
  stencil_func(ctx, separate_faces(face), func, ref, mask);
}
void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  SGL_DLIST(glStencilFunc(func, ref, mask));
  SGL_OUTSIDE_BEGIN();
  if (!valid_func(func)) SGL_ERROR(GL_INVALID_ENUM, );
  stencil_func(ctx, active_faces(ctx), func, ref, mask);
}
// ATI_separate_stencil: the front and back functions, one reference and mask.
void glStencilFuncSeparateATI(GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask) {
  SGL_DLIST(glStencilFuncSeparateATI(frontfunc, backfunc, ref, mask));
  SGL_OUTSIDE_BEGIN();
  if (!valid_func(frontfunc) || !valid_func(backfunc)) SGL_ERROR(GL_INVALID_ENUM, );
  stencil_func(ctx, 1u, frontfunc, ref, mask);
  stencil_func(ctx, 2u, backfunc, ref, mask);
}
void glStencilOpSeparate(GLenum face, GLenum sfail, GLenum zfail, GLenum zpass) {
  SGL_DLIST(glStencilOpSeparate(face, sfail, zfail, zpass));
  SGL_OUTSIDE_BEGIN();
  if (!valid_face(face) || !valid_stencil_op(sfail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass))
    SGL_ERROR(GL_INVALID_ENUM, );
  stencil_op(ctx, separate_faces(face), sfail, zfail, zpass);
}
void glStencilOp(GLenum sfail, GLenum zfail, GLenum zpass) {
  SGL_DLIST(glStencilOp(sfail, zfail, zpass));
  SGL_OUTSIDE_BEGIN();
  if (!valid_stencil_op(sfail) || !valid_stencil_op(zfail) || !valid_stencil_op(zpass)) SGL_ERROR(GL_INVALID_ENUM, );
  stencil_op(ctx, active_faces(ctx), sfail, zfail, zpass);
}
void glStencilMaskSeparate(GLenum face, GLuint mask) {
  SGL_DLIST(glStencilMaskSeparate(face, mask));
  SGL_OUTSIDE_BEGIN();
  if (!valid_face(face)) SGL_ERROR(GL_INVALID_ENUM, );
  stencil_mask(ctx, separate_faces(face), mask);
}
void glStencilMask(GLuint mask) {
  SGL_DLIST(glStencilMask(mask));
  SGL_OUTSIDE_BEGIN();
  stencil_mask(ctx, active_faces(ctx), mask);
}
// EXT_stencil_two_side: which face glStencilFunc/Op/Mask and the
// GL_STENCIL_* queries address.
void glActiveStencilFaceEXT(GLenum face) {
  SGL_DLIST(glActiveStencilFaceEXT(face));
  SGL_OUTSIDE_BEGIN();
  if (face != GL_FRONT && face != GL_BACK) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->stencil.active_face = face == GL_BACK ? 2 : 0;
}

void glAlphaFunc(GLenum func, GLclampf ref) {
  SGL_DLIST(glAlphaFunc(func, ref));
  SGL_OUTSIDE_BEGIN();
  if (!valid_func(func)) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->color.alpha_func = func;
  ctx->color.alpha_ref = clamp01(ref);
}

void glBlendFuncSeparate(GLenum srgb, GLenum drgb, GLenum sa, GLenum da) {
  SGL_DLIST(glBlendFuncSeparate(srgb, drgb, sa, da));
  SGL_OUTSIDE_BEGIN();
  // GL 1.4+: SRC_ALPHA_SATURATE is a source factor only; SRC_COLOR and
  // ONE_MINUS_SRC_COLOR are valid as source factors since 1.4.
  if (!valid_blend_factor(srgb, true) || !valid_blend_factor(drgb, false) || !valid_blend_factor(sa, true) ||
      !valid_blend_factor(da, false))
    SGL_ERROR(GL_INVALID_ENUM, );
  ctx->color.blend_src_rgb = srgb;
  ctx->color.blend_dst_rgb = drgb;
  ctx->color.blend_src_a = sa;
  ctx->color.blend_dst_a = da;
}
void glBlendFunc(GLenum s, GLenum d) { glBlendFuncSeparate(s, d, s, d); }
void glBlendEquation(GLenum mode) {
  SGL_DLIST(glBlendEquation(mode));
  SGL_OUTSIDE_BEGIN();
  if (!valid_blend_eq(mode)) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->color.blend_eq_rgb = ctx->color.blend_eq_a = mode;
}
// GL 2.0 / EXT_blend_equation_separate
void glBlendEquationSeparate(GLenum rgb, GLenum alpha) {
  SGL_DLIST(glBlendEquationSeparate(rgb, alpha));
  SGL_OUTSIDE_BEGIN();
  if (!valid_blend_eq(rgb) || !valid_blend_eq(alpha)) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->color.blend_eq_rgb = rgb;
  ctx->color.blend_eq_a = alpha;
}
void glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  SGL_DLIST(glBlendColor(r, g, b, a));
  SGL_OUTSIDE_BEGIN();
  ctx->color.blend_color = vec4(clamp01(r), clamp01(g), clamp01(b), clamp01(a));
}
void glLogicOp(GLenum op) {
  SGL_DLIST(glLogicOp(op));
  SGL_OUTSIDE_BEGIN();
  if (op < GL_CLEAR || op > GL_SET) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->color.logic_op_mode = op;
}

void glCullFace(GLenum mode) {
  SGL_DLIST(glCullFace(mode));
  SGL_OUTSIDE_BEGIN();
  if (!valid_face(mode)) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->polygon.cull_face = mode;
}
void glFrontFace(GLenum mode) {
  SGL_DLIST(glFrontFace(mode));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_CW && mode != GL_CCW) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->polygon.front_face = mode;
}
void glPolygonMode(GLenum face, GLenum mode) {
  SGL_DLIST(glPolygonMode(face, mode));
  SGL_OUTSIDE_BEGIN();
  if (!valid_face(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) SGL_ERROR(GL_INVALID_ENUM, );
  if (face != GL_BACK) ctx->polygon.mode[0] = mode;
  if (face != GL_FRONT) ctx->polygon.mode[1] = mode;
}
void glPolygonOffset(GLfloat factor, GLfloat units) {
  SGL_DLIST(glPolygonOffset(factor, units));
  SGL_OUTSIDE_BEGIN();
  ctx->polygon.offset_factor = factor;
  ctx->polygon.offset_units = units;
}
void glPolygonStipple(const GLubyte* mask) {
  if (dlist_compile_polygon_stipple(mask)) return;
  SGL_OUTSIDE_BEGIN();
  // 32x32 bitmap unpacked with the unpack state (alignment, row length,
  // skips, LSB first).
  const PixelStore& ps = ctx->pixel_store.unpack;
  int row_len = ps.row_length > 0 ? ps.row_length : 32;
  int row_bytes = (row_len + 7) / 8;
  int a = ps.alignment;
  row_bytes = (row_bytes + a - 1) / a * a;
  for (int y = 0; y < 32; ++y) {
    uint32_t bits = 0;
    for (int x = 0; x < 32; ++x) {
      int bit_index = ps.skip_pixels + x;
      const GLubyte* p = mask + (ps.skip_rows + y) * row_bytes + bit_index / 8;
      int b = ps.lsb_first ? ((*p >> (bit_index % 8)) & 1) : ((*p >> (7 - bit_index % 8)) & 1);
      if (b) bits |= 1u << (31 - x);
    }
    ctx->polygon_stipple.rows[y] = bits;
  }
}
void glGetPolygonStipple(GLubyte* mask) {
  SGL_OUTSIDE_BEGIN();
  const PixelStore& ps = ctx->pixel_store.pack;
  int row_len = ps.row_length > 0 ? ps.row_length : 32;
  int row_bytes = (row_len + 7) / 8;
  int a = ps.alignment;
  row_bytes = (row_bytes + a - 1) / a * a;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      int bit_index = ps.skip_pixels + x;
      GLubyte* p = mask + (ps.skip_rows + y) * row_bytes + bit_index / 8;
      int sh = ps.lsb_first ? (bit_index % 8) : (7 - bit_index % 8);
      bool on = (ctx->polygon_stipple.rows[y] >> (31 - x)) & 1u;
      *p = static_cast<GLubyte>(on ? (*p | (1 << sh)) : (*p & ~(1 << sh)));
    }
}

void glLineWidth(GLfloat w) {
  SGL_DLIST(glLineWidth(w));
  SGL_OUTSIDE_BEGIN();
  if (w <= 0.0f) SGL_ERROR(GL_INVALID_VALUE, );
  ctx->line.width = w;
}
void glLineStipple(GLint factor, GLushort pattern) {
  SGL_DLIST(glLineStipple(factor, pattern));
  SGL_OUTSIDE_BEGIN();
  ctx->line.repeat = std::clamp(factor, 1, 256);
  ctx->line.pattern = pattern;
}
void glPointSize(GLfloat s) {
  SGL_DLIST(glPointSize(s));
  SGL_OUTSIDE_BEGIN();
  if (s <= 0.0f) SGL_ERROR(GL_INVALID_VALUE, );
  ctx->point.size = s;
}
void glPointParameterfv(GLenum pname, const GLfloat* p) {
  SGL_DLIST_COPY(GLfloat, p, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1, glPointParameterfv(pname, dl_data_));
  SGL_OUTSIDE_BEGIN();
  switch (pname) {
    case GL_POINT_SIZE_MIN:
      if (p[0] < 0) SGL_ERROR(GL_INVALID_VALUE, );
      ctx->point.size_min = p[0];
      break;
    case GL_POINT_SIZE_MAX:
      if (p[0] < 0) SGL_ERROR(GL_INVALID_VALUE, );
      ctx->point.size_max = p[0];
      break;
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (p[0] < 0) SGL_ERROR(GL_INVALID_VALUE, );
      ctx->point.fade_threshold = p[0];
      break;
    case GL_POINT_DISTANCE_ATTENUATION:
      for (int i = 0; i < 3; ++i) ctx->point.distance_attenuation[i] = p[i];
      break;
    case GL_POINT_SPRITE_COORD_ORIGIN: {  // GL 2.0
      const GLenum origin = GLenum(GLint(p[0]));
      if (origin != GL_LOWER_LEFT && origin != GL_UPPER_LEFT) SGL_ERROR(GL_INVALID_VALUE, );
      ctx->point.sprite_origin = origin;
      break;
    }
    default: set_error(ctx, GL_INVALID_ENUM);
  }
}
void glPointParameterf(GLenum pname, GLfloat p) {
  SGL_DLIST(glPointParameterf(pname, p));
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    SGL_GET_CTX();
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  glPointParameterfv(pname, &p);
}
void glPointParameteriv(GLenum pname, const GLint* p) {
  SGL_DLIST_COPY(GLint, p, pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1, glPointParameteriv(pname, dl_data_));
  GLfloat f[3] = {GLfloat(p[0]), 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    f[1] = GLfloat(p[1]);
    f[2] = GLfloat(p[2]);
  }
  glPointParameterfv(pname, f);
}
void glPointParameteri(GLenum pname, GLint p) {
  SGL_DLIST(glPointParameteri(pname, p));
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    SGL_GET_CTX();
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  GLfloat f = GLfloat(p);
  glPointParameterfv(pname, &f);
}

void glShadeModel(GLenum mode) {
  SGL_DLIST(glShadeModel(mode));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_FLAT && mode != GL_SMOOTH) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->lighting.shade_model = mode;
}

// ARB/EXT_provoking_vertex (compiled into display lists, as Mesa does).
void glProvokingVertex(GLenum mode) {
  SGL_DLIST(glProvokingVertex(mode));
  SGL_OUTSIDE_BEGIN();
  if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->lighting.provoking_vertex = mode;
}

void glScissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  SGL_DLIST(glScissor(x, y, w, h));
  SGL_OUTSIDE_BEGIN();
  if (w < 0 || h < 0) SGL_ERROR(GL_INVALID_VALUE, );
  ctx->scissor.x = x;
  ctx->scissor.y = y;
  ctx->scissor.w = w;
  ctx->scissor.h = h;
}

// Colour buffers: FRONT_LEFT (internal) and BACK_LEFT (the OSMesa buffer).
static GLenum check_buffer(GLenum buf, bool for_read) {
  switch (buf) {
    case GL_FRONT:
    case GL_BACK:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_LEFT: return GL_NO_ERROR;
    case GL_FRONT_AND_BACK: return for_read ? GL_INVALID_OPERATION : GL_NO_ERROR;
    case GL_NONE: return for_read ? GL_INVALID_ENUM : GL_NO_ERROR;
    case GL_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT: return GL_INVALID_OPERATION;
    default:
      if (buf >= GL_AUX0 && buf <= GL_AUX3) return GL_INVALID_OPERATION;
      // a framebuffer object's buffer names, the window has none of them
      if (buf >= GL_COLOR_ATTACHMENT0_EXT && buf <= GL_COLOR_ATTACHMENT15_EXT) return GL_INVALID_OPERATION;
      return GL_INVALID_ENUM;
  }
}
void glDrawBuffer(GLenum buf) {
  SGL_DLIST(glDrawBuffer(buf));
  SGL_OUTSIDE_BEGIN();
  // a framebuffer object's buffers are its colour attachments (GL 3.0 4.2.1)
  GLenum e = ctx->fbo.framebuffer_binding ? check_framebuffer_object_buffer(ctx, buf, false) : check_buffer(buf, false);
  if (e != GL_NO_ERROR) SGL_ERROR(e, );
  ctx->color.draw_buffer = buf;
  framebuffer_draw_buffer_changed(ctx);
}
void glReadBuffer(GLenum buf) {
  SGL_DLIST(glReadBuffer(buf));
  SGL_OUTSIDE_BEGIN();
  GLenum e;
  if (ctx->fbo.read_framebuffer_binding) {
    e = check_framebuffer_object_buffer(ctx, buf, true);
  } else {
    e = check_buffer(buf, true);
    if (buf == GL_LEFT) e = GL_NO_ERROR;
  }
  if (e != GL_NO_ERROR) SGL_ERROR(e, );
  ctx->pixel_mode.read_buffer = buf;
}

void glPixelStorei(GLenum pname, GLint v) {
  SGL_OUTSIDE_BEGIN();
  PixelStore* ps = nullptr;
  GLenum base = pname;
  if (pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT) {
    ps = &ctx->pixel_store.pack;
    base = pname - (GL_PACK_SWAP_BYTES - GL_UNPACK_SWAP_BYTES);
  } else if (pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT) {
    ps = &ctx->pixel_store.unpack;
  } else if (pname == GL_PACK_IMAGE_HEIGHT || pname == GL_PACK_SKIP_IMAGES) {
    ps = &ctx->pixel_store.pack;
    base = pname == GL_PACK_IMAGE_HEIGHT ? GL_UNPACK_IMAGE_HEIGHT : GL_UNPACK_SKIP_IMAGES;
  } else if (pname == GL_UNPACK_IMAGE_HEIGHT || pname == GL_UNPACK_SKIP_IMAGES) {
    ps = &ctx->pixel_store.unpack;
  } else {
    SGL_ERROR(GL_INVALID_ENUM, );
  }
  switch (base) {
    case GL_UNPACK_SWAP_BYTES: ps->swap_bytes = v != 0; return;
    case GL_UNPACK_LSB_FIRST: ps->lsb_first = v != 0; return;
    case GL_UNPACK_ALIGNMENT:
      if (v != 1 && v != 2 && v != 4 && v != 8) SGL_ERROR(GL_INVALID_VALUE, );
      ps->alignment = v;
      return;
    default: break;
  }
  if (v < 0) SGL_ERROR(GL_INVALID_VALUE, );
  switch (base) {
    case GL_UNPACK_ROW_LENGTH: ps->row_length = v; break;
    case GL_UNPACK_SKIP_ROWS: ps->skip_rows = v; break;
    case GL_UNPACK_SKIP_PIXELS: ps->skip_pixels = v; break;
    case GL_UNPACK_IMAGE_HEIGHT: ps->image_height = v; break;
    case GL_UNPACK_SKIP_IMAGES: ps->skip_images = v; break;
    default: break;
  }
}
void glPixelStoref(GLenum pname, GLfloat v) { glPixelStorei(pname, static_cast<GLint>(std::lround(v))); }

// GL 1.3 multisample coverage: state only (the framebuffer is single sample).
void glSampleCoverage(GLclampf value, GLboolean invert) {
  SGL_DLIST(glSampleCoverage(value, invert));
  SGL_OUTSIDE_BEGIN();
  ctx->multisample.coverage_value = clamp01(value);
  ctx->multisample.coverage_invert = invert != GL_FALSE;
}

}  // extern "C"
