// The GL context: all state of the pipeline, grouped by glPushAttrib group so
// that push/pop copies whole structs. One Context per OSMesa context.
#pragma once
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "framebuffer/framebuffer.h"
#include "main/vecmath.h"
#include "texture/texture_state.h"  // texture units/objects, display lists
#include "raster/pixel_watch.h"
#include "main/state_types.h"  // raster position, pixel transfer, evaluators, select/feedback, buffer objects, queries, FBOs

namespace sgl {

constexpr int kMaxLights = 8;
constexpr int kMaxClipPlanes = 8;  // as Mesa's GL_MAX_CLIP_PLANES
// Fixed-function texture units (environments, enables) and texture coordinate
// sets: GL_MAX_TEXTURE_UNITS and GL_MAX_TEXTURE_COORDS, as Mesa's; fragments
// carry texcoords for all of them.
constexpr int kMaxTextureUnits = 8;
// Texture image units (GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS): what glActiveTexture
// selects for texture and sampler bindings (GL 2.1 3.8.12). As Mesa's
// llvmpipe, so a trace that binds textures on every unit Mesa offered replays.
constexpr int kMaxTextureImageUnits = 192;
constexpr int kModelviewStackDepth = 32;
constexpr int kProjectionStackDepth = 4;
constexpr int kTextureStackDepth = 4;
constexpr int kAttribStackDepth = 16;
constexpr int kClientAttribStackDepth = 16;
constexpr int kMaxViewportDim = 4096;
// Objects of one kind (textures, lists, buffers, queries, renderbuffers,
// framebuffers) a context holds; glGen* beyond it: GL_OUT_OF_MEMORY.
constexpr size_t kMaxObjects = size_t(1) << 20;
inline bool objects_fit(size_t have, long long more) {
  return have <= kMaxObjects && size_t(more) <= kMaxObjects - have;
}
constexpr int kMaxElementsVertices = 1 << 20;
constexpr int kMaxElementsIndices = 1 << 20;
constexpr float kMaxPointSize = 64.0f;
constexpr float kMaxLineWidth = 64.0f;

// ---- attribute groups ------------------------------------------------------

struct CurrentState {  // GL_CURRENT_BIT
  Vec4 color{{1, 1, 1, 1}};
  Vec4 secondary{{0, 0, 0, 1}};
  float index = 1.0f;
  Vec4 normal{{0, 0, 1, 0}};
  Vec4 texcoord[kMaxTextureUnits] = {{{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}},
                                     {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}, {{0, 0, 0, 1}}};
  float fogcoord = 0.0f;
  bool edge_flag = true;
  RasterPos raster;  // raster_pos.cpp
};

struct PointState {  // GL_POINT_BIT
  float size = 1.0f;
  bool smooth = false;
  float size_min = 0.0f, size_max = kMaxPointSize, fade_threshold = 1.0f;
  float distance_attenuation[3] = {1, 0, 0};
  // ARB_point_sprite / GL 2.0: the enable (also GL_ENABLE_BIT), each unit's
  // GL_COORD_REPLACE and GL_POINT_SPRITE_COORD_ORIGIN, all GL_POINT_BIT (as
  // GL 2.1 table 6.12 and Mesa: GL_TEXTURE_BIT keeps no COORD_REPLACE)
  bool sprite = false;
  bool coord_replace[kMaxTextureUnits] = {};
  GLenum sprite_origin = GL_UPPER_LEFT;
};

struct LineState {  // GL_LINE_BIT
  float width = 1.0f;
  bool smooth = false;
  bool stipple = false;
  GLushort pattern = 0xFFFF;
  GLint repeat = 1;
};

struct PolygonState {  // GL_POLYGON_BIT
  bool cull = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum mode[2] = {GL_FILL, GL_FILL};  // front, back
  bool smooth = false;
  bool stipple = false;
  float offset_factor = 0.0f, offset_units = 0.0f;
  bool offset_fill = false, offset_line = false, offset_point = false;
};

struct PolygonStippleState {  // GL_POLYGON_STIPPLE_BIT
  uint32_t rows[32];          // row y, bit x (bit 31 = leftmost pixel, as unpacked MSB first)
  PolygonStippleState() {
    for (auto& r : rows) r = 0xFFFFFFFFu;
  }
};

struct Light {
  Vec4 ambient{{0, 0, 0, 1}};
  Vec4 diffuse{{0, 0, 0, 1}};
  Vec4 specular{{0, 0, 0, 1}};
  Vec4 position{{0, 0, 1, 0}};         // eye coordinates
  Vec4 spot_direction{{0, 0, -1, 0}};  // eye coordinates (w unused)
  float spot_exponent = 0.0f;
  float spot_cutoff = 180.0f;
  float attenuation[3] = {1, 0, 0};
  bool enabled = false;
};

struct Material {
  Vec4 ambient{{0.2f, 0.2f, 0.2f, 1}};
  Vec4 diffuse{{0.8f, 0.8f, 0.8f, 1}};
  Vec4 specular{{0, 0, 0, 1}};
  Vec4 emission{{0, 0, 0, 1}};
  float shininess = 0.0f;
  float color_indexes[3] = {0, 1, 1};
};

struct LightingState {  // GL_LIGHTING_BIT
  bool enabled = false;
  GLenum shade_model = GL_SMOOTH;
  // ARB/EXT_provoking_vertex: whose values flat shading takes (GL_LIGHTING_BIT
  // in the extensions' state tables)
  GLenum provoking_vertex = GL_LAST_VERTEX_CONVENTION;
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  Vec4 model_ambient{{0.2f, 0.2f, 0.2f, 1}};
  bool local_viewer = false;
  bool two_side = false;
  GLenum color_control = GL_SINGLE_COLOR;
  Light light[kMaxLights];
  Material material[2];  // front, back
  LightingState() {
    light[0].diffuse = vec4(1, 1, 1, 1);
    light[0].specular = vec4(1, 1, 1, 1);
  }
};

struct TransformState {  // GL_TRANSFORM_BIT
  GLenum matrix_mode = GL_MODELVIEW;
  Vec4 clip_plane[kMaxClipPlanes] = {};  // eye coordinates
  bool clip_enabled[kMaxClipPlanes] = {};
  bool normalize = false;
  bool rescale_normal = false;
};

struct ViewportState {  // GL_VIEWPORT_BIT
  GLint x = 0, y = 0;
  GLsizei w = 0, h = 0;
  double near_ = 0.0, far_ = 1.0;
};

struct ColorBufferState {  // GL_COLOR_BUFFER_BIT
  bool alpha_test = false;
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0.0f;
  bool blend = false;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO;
  GLenum blend_src_a = GL_ONE, blend_dst_a = GL_ZERO;
  GLenum blend_eq_rgb = GL_FUNC_ADD, blend_eq_a = GL_FUNC_ADD;
  Vec4 blend_color{{0, 0, 0, 0}};
  bool dither = true;
  bool logic_op = false;  // GL_COLOR_LOGIC_OP
  bool index_logic_op = false;
  GLenum logic_op_mode = GL_COPY;
  GLenum draw_buffer = GL_BACK;
  Vec4 clear_color{{0, 0, 0, 0}};
  float clear_index = 0.0f;
  bool color_mask[4] = {true, true, true, true};
  GLuint index_mask = 0xFFFFFFFFu;
};

struct DepthState {  // GL_DEPTH_BUFFER_BIT
  bool test = false;
  GLenum func = GL_LESS;
  bool mask = true;
  double clear = 1.0;
};

struct StencilFace {
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  GLuint value_mask = 0xFFFFFFFFu;
  GLuint write_mask = 0xFFFFFFFFu;
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
};

struct StencilState {  // GL_STENCIL_BUFFER_BIT
  bool test = false;
  // front; back (GL 2.0's separate stencil, ATI_separate_stencil); back of
  // EXT_stencil_two_side, which back-facing fragments use instead while
  // GL_STENCIL_TEST_TWO_SIDE_EXT is enabled (Mesa's three faces).
  StencilFace face[3];
  bool two_side = false;  // GL_STENCIL_TEST_TWO_SIDE_EXT
  int active_face = 0;    // glActiveStencilFaceEXT: 0 (GL_FRONT) or 2 (GL_BACK)
  GLint clear = 0;
  // The face back-facing fragments test and update.
  int back_index() const { return two_side ? 2 : 1; }
};

struct ScissorState {  // GL_SCISSOR_BIT
  bool enabled = false;
  GLint x = 0, y = 0;
  GLsizei w = 0, h = 0;
};

struct HintState {  // GL_HINT_BIT
  GLenum perspective = GL_DONT_CARE, point = GL_DONT_CARE, line = GL_DONT_CARE, polygon = GL_DONT_CARE,
         fog = GL_DONT_CARE, generate_mipmap = GL_DONT_CARE, texture_compression = GL_DONT_CARE;
};

struct FogState {  // GL_FOG_BIT
  bool enabled = false;
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f, index = 0.0f;
  Vec4 color{{0, 0, 0, 0}};
  GLenum coord_src = GL_FRAGMENT_DEPTH;
  bool color_sum = false;  // GL_COLOR_SUM
};

struct PixelModeState {  // GL_PIXEL_MODE_BIT
  GLenum read_buffer = GL_BACK;
  PixelTransferState transfer;  // pixel_transfer.cpp
};

struct MultisampleState {
  bool multisample = true;
  bool sample_alpha_to_coverage = false, sample_alpha_to_one = false, sample_coverage = false;
  float coverage_value = 1.0f;
  bool coverage_invert = false;
};

struct AccumState {
  Vec4 clear{{0, 0, 0, 0}};
};

struct TextureUnitState {  // GL_TEXTURE_BIT / GL_ENABLE_BIT per unit
  bool enabled_1d = false, enabled_2d = false, enabled_3d = false, enabled_cube = false;
  bool enabled_rect = false;  // ARB_texture_rectangle
  bool gen_s = false, gen_t = false, gen_r = false, gen_q = false;
  TexEnvState env;
  TexGenState gen;
};

struct TextureState {
  GLuint active = 0;                        // glActiveTexture: an image unit, < kMaxTextureImageUnits
  TextureUnitState unit[kMaxTextureUnits];  // the fixed-function units
  GLuint binding[kMaxTextureImageUnits][kTexTargetCount] = {};  // bound object names per image unit (0: default)
};

// ---- client state ----------------------------------------------------------

struct ArrayState {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  GLuint buffer = 0;             // GL_*_ARRAY_BUFFER_BINDING
  const void* offset = nullptr;  // the pointer argument when a buffer is bound
  // size GL_BGRA (ARB_vertex_array_bgra): 4 unsigned bytes in B, G, R, A
  // order (size holds 4; the queries answer GL_BGRA)
  bool bgra = false;
};

struct PixelStore {
  GLint row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4, image_height = 0, skip_images = 0;
  bool swap_bytes = false, lsb_first = false;
};

struct ClientState {  // GL_CLIENT_VERTEX_ARRAY_BIT
  ArrayState vertex, normal, color, secondary, index, fogcoord, edgeflag;
  ArrayState texcoord[kMaxTextureUnits];
  int texcoord_arrays = 0;  // 1 + the last unit whose texcoord array is enabled (0: none; arrays.cpp keeps it)
  GLuint client_active = 0;
  ClientState() {
    normal.size = 3;
    secondary.size = 3;
    index.size = 1;
    fogcoord.size = 1;
    edgeflag.size = 1;
    edgeflag.type = GL_UNSIGNED_BYTE;
  }
};

struct PixelStoreState {  // GL_CLIENT_PIXEL_STORE_BIT
  PixelStore pack, unpack;
};

// ---- the vertex after per-vertex operations ---------------------------------

struct Vertex {
  Vec4 obj;
  Vec4 eye;
  Vec4 clip;
  Vec4 color[2];      // primary colour, front/back face (after lighting)
  Vec4 secondary[2];  // secondary colour, front/back
  Vec4 texcoord[kMaxTextureUnits];
  float fogcoord;
  // a vertex shader's gl_ClipDistance (program_flags.clip_distance): the
  // user planes' distances in place of plane . eye
  float clip_distance[kMaxClipPlanes] = {};
  float point_size = 1.0f;  // a vertex shader's gl_PointSize (vertex_program.point_size)
  bool edge;
  bool back_valid;  // color[1]/secondary[1] computed (two-sided lighting)
  // make_vertex (vertex_window): bit i set when outside clip plane i, and
  // for a vertex inside them all, its window position (to_window's)
  uint32_t outcode = 0;
  bool win_valid = false;
  float win_x = 0, win_y = 0, win_q = 0;
  double win_z = 0;
};

// ---- the context -----------------------------------------------------------

struct AttribRecord {
  GLbitfield mask;
  CurrentState current;
  PointState point;
  LineState line;
  PolygonState polygon;
  PolygonStippleState polygon_stipple;
  LightingState lighting;
  TransformState transform;
  ViewportState viewport;
  ColorBufferState color;
  DepthState depth;
  StencilState stencil;
  ScissorState scissor;
  HintState hint;
  FogState fog;
  PixelModeState pixel_mode;
  MultisampleState multisample;
  AccumState accum;
  TextureState texture;
  GLuint list_base = 0;           // GL_LIST_BIT
  EvalGrid eval_grid;             // GL_EVAL_BIT (map enables travel with GL_ENABLE_BIT)
  TexturePushState texture_push;  // bound objects' parameters, all units' enables
  std::vector<std::pair<GLenum, bool>> enables;
};

struct ClientAttribRecord {
  GLbitfield mask;
  ClientState client;
  PixelStoreState pixel_store;
  GLuint pixel_pack_buffer = 0, pixel_unpack_buffer = 0;  // with GL_CLIENT_PIXEL_STORE_BIT
};

struct MatrixStack {
  std::vector<Mat4> stack;
  int max_depth;
  explicit MatrixStack(int depth = 2) : stack{Mat4::identity()}, max_depth(depth) {}
  Mat4& top() { return stack.back(); }
  const Mat4& top() const { return stack.back(); }
};

struct RasterQueue;  // raster_queue.h
struct ShaderState;  // shader_state.h

// Everything of a context a snapshot copies (main/context_snapshot.cpp):
// plain values and object maps that copy deeply (ObjectMap), so a copy of
// a ContextState shares nothing mutable with the original but the display
// lists (immutable once defined), linked shader executables (replaced, never
// changed) and the colour buffer pointers the snapshot code re-points.
struct ContextState {
  // configuration
  int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
  int alpha_bits = 8;  // 0: the window framebuffer has no alpha bits (framebuffer.h)
  Framebuffer fb;
  bool ever_current = false;

  GLenum error = GL_NO_ERROR;

  CurrentState current;
  PointState point;
  LineState line;
  PolygonState polygon;
  PolygonStippleState polygon_stipple;
  LightingState lighting;
  TransformState transform;
  ViewportState viewport;
  ColorBufferState color;
  DepthState depth;
  StencilState stencil;
  ScissorState scissor;
  HintState hint;
  FogState fog;
  PixelModeState pixel_mode;
  MultisampleState multisample;
  AccumState accum;
  TextureState texture;
  std::vector<std::pair<GLenum, bool>> misc_enables;  // evaluator caps (state.cpp's kMiscCaps)
  TextureTable textures;                              // texture objects (texture_object.cpp)
  ObjectMap<SamplerObject> samplers;                  // sampler objects (sampler_object.cpp)
  // the sampler bound to each unit (0: none); in no attribute group (GL 3.3
  // table 6.23; Mesa's glPopAttrib(GL_TEXTURE_BIT) leaves them too)
  GLuint sampler_binding[kMaxTextureImageUnits] = {};
  ListState lists;  // display lists (display_list.cpp)
  RenderModeState render_mode;
  EvaluatorState eval;
  BufferObjectState buffer_objects;
  QueryState queries;
  FramebufferObjectState fbo;
  bool arrays_locked = false;            // glLockArraysEXT (tnl/arrays.cpp)
  std::shared_ptr<ShaderState> shaders;  // shader and program objects (shader_objects.cpp), made at first use
  // GL 2.0's GL_VERTEX_PROGRAM_POINT_SIZE and GL_VERTEX_PROGRAM_TWO_SIDE
  // (GL_ENABLE_BIT): a vertex shader's gl_PointSize, and its back colours
  // on back-facing polygons
  struct VertexProgramState {
    bool point_size = false, two_side = false;
  } vertex_program;
  struct ProgramFlags {  // the program in use has a linked vertex / fragment stage (refresh_program_flags)
    bool vertex = false, fragment = false;
    bool clip_distance = false;  // its vertex stage writes gl_ClipDistance
  } program_flags;

  ClientState client;
  PixelStoreState pixel_store;

  MatrixStack modelview{kModelviewStackDepth};
  MatrixStack projection{kProjectionStackDepth};
  MatrixStack texture_matrix[kMaxTextureUnits] = {MatrixStack(kTextureStackDepth), MatrixStack(kTextureStackDepth),
                                                  MatrixStack(kTextureStackDepth), MatrixStack(kTextureStackDepth),
                                                  MatrixStack(kTextureStackDepth), MatrixStack(kTextureStackDepth),
                                                  MatrixStack(kTextureStackDepth), MatrixStack(kTextureStackDepth)};

  std::vector<AttribRecord> attrib_stack;
  std::vector<ClientAttribRecord> client_attrib_stack;

  // derived (recomputed lazily when dirty)
  bool derived_dirty = true;
  Mat4 mvp;
  Mat4 normal_matrix;  // inverse transpose of modelview upper 3x3 (stored as 4x4)
  float rescale_factor = 1.0f;

  // primitive assembly (between glBegin and glEnd)
  bool in_begin = false;
  GLenum prim_mode = 0;
  // glBegin ran inside glCallList(s): Mesa draws such quads split along
  // their second diagonal (primitive.cpp, draw_quad)
  bool prim_begun_in_called_list = false;
  // the primitive comes from glDrawElements (or its range and multi forms):
  // Mesa splits indexed quads along their second diagonal too
  bool prim_indexed = false;
  // GL_QUADS: a vertex of the quads held for drawing lies outside the clip
  // volume (primitive.cpp's draw_quad splits them all alike then)
  bool prim_quads_outside = false;
  std::vector<Vertex> prim_verts;  // vertices of the current primitive in assembly
  // glDrawElements' post-transform vertex cache (arrays.cpp): slot i & 127
  // holds the vertex of index `index` processed in draw call `draw`
  struct CachedVertex {
    uint64_t draw = 0;
    GLint index = 0;
    Vertex v;
  };
  std::vector<CachedVertex> vertex_cache;
  uint64_t draw_serial = 0;
  int prim_count = 0;  // vertices seen since glBegin
  // The last lighting result of this glBegin/glEnd (transform.cpp), reused
  // for a vertex with the same normal and materials while no enabled light
  // reads the vertex position (directional lights, no local viewer). Lights,
  // the light model and the matrices cannot change inside glBegin/glEnd;
  // materials can (glMaterial, glColorMaterial), so they are part of the key.
  struct LitCache {
    bool usable = false;  // set by prim_begin
    bool valid = false;
    float normal[3] = {0, 0, 0};
    Material material[2];
    Vec4 color[2], secondary[2];
  } lit_cache;
  uint32_t line_stipple_counter = 0;
  bool strip_parity = false;
};

// The context: its state, and what belongs to the live context only (the
// raster threads' queue, the wrapping OSMesa context, the pixel watch).
struct Context : ContextState {
  // deferred rasterization (raster_queue.h): jobs waiting for a flush
  std::shared_ptr<RasterQueue> queue;
  int queued_jobs = 0;

  void* owner = nullptr;  // the OSMesa context wrapping this one
  // Pixel history (raster/pixel_watch.h): null unless a pixel is watched.
  std::unique_ptr<PixelWatch> pixel_watch;
  MatrixStack* current_stack();  // null: GL_TEXTURE on an image unit with no texture matrix
};

// Whether the active texture unit (an image unit) is also a fixed-function
// unit with texture coordinates, a matrix, texgen, an environment and
// enables: GL 2.1 makes that state of the units beyond them
// GL_INVALID_OPERATION (2.11.2, 3.8.13, 6.1.2).
inline bool active_unit_has_coordinates(const Context* ctx) { return ctx->texture.active < GLuint(kMaxTextureUnits); }

// Current context of this thread (nullptr if none).
Context* current_context();
void set_current_context(Context* ctx);

// Records err unless an error is already pending (GL keeps the first).
inline void set_error(Context* ctx, GLenum err) {
  if (ctx->error == GL_NO_ERROR) ctx->error = err;
}

// Recompute derived matrices if the state changed.
void update_derived(Context* ctx);

// state helpers shared across stages
bool get_enable(Context* ctx, GLenum cap, bool* value);  // false: not a cap
bool set_enable(Context* ctx, GLenum cap, bool value);   // false: not a cap
bool is_texture_unit_cap(GLenum cap);                    // a per-unit enable (GL_TEXTURE_2D, GL_TEXTURE_GEN_S, ...)
const std::vector<GLenum>& all_enable_caps();
void init_context_state(Context* ctx);

// Whether unit tu has a texture target enabled (so that its coordinates may
// be read past the vertex stage).
inline bool unit_target_enabled(const TextureUnitState& tu) {
  static_assert(offsetof(TextureUnitState, enabled_cube) == offsetof(TextureUnitState, enabled_1d) + 3);
  uint32_t any;  // the four flags in one load
  std::memcpy(&any, &tu.enabled_1d, sizeof any);
  return any != 0 || tu.enabled_rect;
}
// How many units' texture coordinates the vertices carry to clipping and
// rasterization: all with a fragment program, else up to the last unit with
// a target enabled, at least unit 0 (which feedback reports). A Vertex's or
// RasterVertex's coordinates of the other units, and of units whose target
// is off, are left unset: nothing past the vertex stage reads them, so the
// vertex path's work grows with the units a program uses, not with 8.
inline int texcoord_units(const Context* ctx) {
  if (ctx->program_flags.fragment) return kMaxTextureUnits;
  for (int u = kMaxTextureUnits - 1; u > 0; --u)
    if (unit_target_enabled(ctx->texture.unit[u])) return u + 1;
  return 1;
}

}  // namespace sgl

// Entry-point prologues. GET_CTX returns if there is no current context.
#define SGL_GET_CTX(ret)                          \
  ::sgl::Context* ctx = ::sgl::current_context(); \
  if (!ctx) return ret
#define SGL_OUTSIDE_BEGIN(ret)                   \
  SGL_GET_CTX(ret);                              \
  if (ctx->in_begin) {                           \
    ::sgl::set_error(ctx, GL_INVALID_OPERATION); \
    return ret;                                  \
  }
#define SGL_ERROR(e, ret)     \
  do {                        \
    ::sgl::set_error(ctx, e); \
    return ret;               \
  } while (0)
