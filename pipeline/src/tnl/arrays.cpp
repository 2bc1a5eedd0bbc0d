// Client vertex arrays: pointers, client state, glArrayElement and the draw
// calls (each one is glBegin + glArrayElement per index + glEnd), the
// interleaved formats, the client attribute stack, EXT_compiled_vertex_array
// and EXT_vertex_array's pointer functions.
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "main/context.h"
#include "tnl/primitive.h"
#include "tnl/vertex.h"
#include "main/display_list.h"
#include "main/buffer_objects.h"
#include "main/shader_state.h"

using namespace sgl;

namespace {

int type_size(GLenum t) {
  switch (t) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

// Reads component k of element i; normalized integer types map to [0,1]/[-1,1].
float fetch(const ArrayState& a, GLint i, int k, bool normalized) {
  if (a.bgra && k != 1 && k != 3) k = 2 - k;  // B, G, R, A in memory
  int ts = type_size(a.type);
  GLsizei stride = a.stride ? a.stride : a.size * ts;
  const uint8_t* p = static_cast<const uint8_t*>(a.pointer) + static_cast<ptrdiff_t>(i) * stride + k * ts;
  switch (a.type) {
    case GL_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? (2.0f * v + 1.0f) / 255.0f : float(v);
    }
    case GL_UNSIGNED_BYTE: {
      uint8_t v = *p;
      return normalized ? v / 255.0f : float(v);
    }
    case GL_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? (2.0f * v + 1.0f) / 65535.0f : float(v);
    }
    case GL_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : float(v);
    }
    case GL_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float((2.0 * v + 1.0) / 4294967295.0) : float(v);
    }
    case GL_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(v / 4294967295.0) : float(v);
    }
    case GL_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case GL_DOUBLE: {
      double v;
      std::memcpy(&v, p, 8);
      return float(v);
    }
    default: return 0.0f;
  }
}

// ---- readable memory -----------------------------------------------------------
// Arrays in buffer objects must lie inside the buffer's storage. Client memory
// is trusted as in any GL, unless the caller has declared it with
// softgl_client_memory (gltape's replay of untrusted traces): then every
// element read must lie inside a declared region. An element outside is not
// read: the draw skips it and raises GL_INVALID_OPERATION.
std::vector<std::pair<uintptr_t, uintptr_t>> g_client_regions;
bool g_client_checked = false;

bool readable(Context* ctx, const ArrayState& a, GLint i, int comps) {
  if (!a.buffer && !g_client_checked) return true;
  const int ts = a.type == 0 ? 1 : type_size(a.type);
  if (i < 0 || ts == 0) return false;
  const uint64_t stride = a.stride ? uint64_t(a.stride) : uint64_t(a.size) * ts;
  uint64_t off, p, e;
  if (__builtin_mul_overflow(uint64_t(i), stride ? stride : uint64_t(comps) * ts, &off)) return false;
  if (__builtin_add_overflow(uint64_t(reinterpret_cast<uintptr_t>(a.pointer)), off, &p)) return false;
  if (__builtin_add_overflow(p, uint64_t(comps) * ts, &e)) return false;
  if (a.buffer) {
    const BufferObject* b = find_buffer(ctx, a.buffer);
    if (!b || b->data.empty()) return false;
    const uint64_t lo = reinterpret_cast<uintptr_t>(b->data.data());
    return p >= lo && e <= lo + b->data.size();
  }
  for (const auto& r : g_client_regions)
    if (p >= r.first && e <= r.second) return true;
  return false;
}

bool element_readable(Context* ctx, GLint i) {
  const ClientState& c = ctx->client;
  if (c.edgeflag.enabled) {
    ArrayState e = c.edgeflag;
    e.type = GL_UNSIGNED_BYTE;
    e.size = 1;
    if (!readable(ctx, e, i, 1)) return false;
  }
  for (int u = 0; u < c.texcoord_arrays; ++u)
    if (c.texcoord[u].enabled && !readable(ctx, c.texcoord[u], i, c.texcoord[u].size)) return false;
  return (!c.secondary.enabled || readable(ctx, c.secondary, i, 3)) &&
         (!c.fogcoord.enabled || readable(ctx, c.fogcoord, i, 1)) &&
         (!c.color.enabled || readable(ctx, c.color, i, c.color.size)) &&
         (!c.index.enabled || readable(ctx, c.index, i, 1)) && (!c.normal.enabled || readable(ctx, c.normal, i, 3)) &&
         (!c.vertex.enabled || readable(ctx, c.vertex, i, c.vertex.size));
}

// The attributes of element i but its vertex: into the current values, as
// glArrayElement sets them. False (and GL_INVALID_OPERATION) when the
// element is not readable.
bool generic_readable(Context* ctx, GLint i) {
  if (!ctx->shaders) return true;
  for (const GenericAttrib& g : ctx->shaders->attrib)
    if (g.array.enabled && !readable(ctx, g.array, i, g.array.size)) return false;
  return true;
}

// Whether some enabled array in client memory (no buffer object) cannot be
// read at element i.
bool client_array_unreadable(Context* ctx, GLint i) {
  const ClientState& c = ctx->client;
  auto bad = [&](const ArrayState& a, int comps) { return a.enabled && !a.buffer && !readable(ctx, a, i, comps); };
  for (int u = 0; u < c.texcoord_arrays; ++u)
    if (bad(c.texcoord[u], c.texcoord[u].size)) return true;
  if (bad(c.secondary, 3) || bad(c.fogcoord, 1) || bad(c.color, c.color.size) || bad(c.index, 1) || bad(c.normal, 3) ||
      bad(c.vertex, c.vertex.size))
    return true;
  if (c.edgeflag.enabled && !c.edgeflag.buffer) {
    ArrayState e = c.edgeflag;
    e.type = GL_UNSIGNED_BYTE;
    e.size = 1;
    if (!readable(ctx, e, i, 1)) return true;
  }
  if (ctx->shaders)
    for (const GenericAttrib& g : ctx->shaders->attrib)
      if (bad(g.array, g.array.size)) return true;
  return false;
}

// An element not readable is skipped. Past the end of a buffer object that
// raises no error: GL 2.1 leaves such reads undefined and Mesa, with robust
// buffer access, raises none; client memory outside the regions the replay
// declared raises GL_INVALID_OPERATION (the trace lacks those bytes).
bool element_attributes(Context* ctx, GLint i) {
  ClientState& c = ctx->client;
  if (!element_readable(ctx, i) || !generic_readable(ctx, i)) {
    if (client_array_unreadable(ctx, i)) set_error(ctx, GL_INVALID_OPERATION);
    return false;
  }
  if (c.edgeflag.enabled) {
    const uint8_t* p =
        static_cast<const uint8_t*>(c.edgeflag.pointer) + i * (c.edgeflag.stride ? c.edgeflag.stride : 1);
    api_edge_flag(*p != 0);
  }
  for (int u = 0; u < c.texcoord_arrays; ++u) {
    const ArrayState& t = c.texcoord[u];
    if (!t.enabled) continue;
    float v[4] = {0, 0, 0, 1};
    for (int k = 0; k < t.size; ++k) v[k] = fetch(t, i, k, false);
    api_texcoord(GL_TEXTURE0 + u, v[0], v[1], v[2], v[3]);
  }
  if (c.secondary.enabled)
    api_secondary_color(fetch(c.secondary, i, 0, true), fetch(c.secondary, i, 1, true), fetch(c.secondary, i, 2, true));
  if (c.fogcoord.enabled) api_fogcoord(fetch(c.fogcoord, i, 0, false));
  if (c.color.enabled) {
    float a = c.color.size == 4 ? fetch(c.color, i, 3, true) : 1.0f;
    api_color(fetch(c.color, i, 0, true), fetch(c.color, i, 1, true), fetch(c.color, i, 2, true), a);
  }
  if (c.index.enabled) api_index(fetch(c.index, i, 0, false));
  if (c.normal.enabled)
    api_normal(fetch(c.normal, i, 0, true), fetch(c.normal, i, 1, true), fetch(c.normal, i, 2, true));
  if (ctx->shaders) generic_element_attributes(ctx, i);
  return true;
}

void element_position(const ClientState& c, GLint i, float v[4]) {
  v[0] = v[1] = v[2] = 0.0f;
  v[3] = 1.0f;
  for (int k = 0; k < c.vertex.size; ++k) v[k] = fetch(c.vertex, i, k, false);
}

void array_element(Context* ctx, GLint i) {
  if (!element_attributes(ctx, i)) return;
  if (generic_position_array(ctx)) {  // generic attribute 0 is the position (GL 2.1 2.8)
    float v[4];
    generic_element_position(ctx, i, v);
    emit_vertex(ctx, v[0], v[1], v[2], v[3]);
  } else if (ctx->client.vertex.enabled) {
    float v[4];
    element_position(ctx->client, i, v);
    emit_vertex(ctx, v[0], v[1], v[2], v[3]);
  }
}

uint32_t index_at(GLenum type, const void* indices, GLsizei k);

// glDrawElements' elements with a post-transform vertex cache: an index met
// again in the same call reuses its processed vertex. A vertex is a function
// of its index alone within one call (its attributes come from the arrays or
// from current values no element changes; with GL_COLOR_MATERIAL the
// material comes from its own colour), so the primitives get exactly the
// vertices they would without the cache. Afterwards the current values are
// those the last element leaves, as without it.
void cached_elements(Context* ctx, GLsizei count, GLenum type, const void* indices) {
  constexpr size_t kSlots = 128;
  if (ctx->vertex_cache.size() != kSlots) ctx->vertex_cache.assign(kSlots, {});
  const uint64_t draw = ++ctx->draw_serial;
  bool last_hit = false;
  for (GLsizei k = 0; k < count; ++k) {
    const GLint i = static_cast<GLint>(index_at(type, indices, k));
    Context::CachedVertex& e = ctx->vertex_cache[static_cast<uint32_t>(i) & (kSlots - 1)];
    if (e.draw == draw && e.index == i) {
      prim_vertex(ctx, e.v);
      last_hit = true;
      continue;
    }
    last_hit = false;
    if (!element_attributes(ctx, i)) continue;
    float p[4];
    if (generic_position_array(ctx)) generic_element_position(ctx, i, p);
    else element_position(ctx->client, i, p);
    make_vertex(ctx, p[0], p[1], p[2], p[3], &e.v, VertexUse::kShared);
    e.draw = draw;
    e.index = i;
    prim_vertex(ctx, e.v);
  }
  if (last_hit && count > 0) element_attributes(ctx, static_cast<GLint>(index_at(type, indices, count - 1)));
}

bool valid_mode(GLenum m) { return m <= GL_POLYGON; }

uint32_t index_at(GLenum type, const void* indices, GLsizei k) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return static_cast<const GLubyte*>(indices)[k];
    case GL_UNSIGNED_SHORT: return static_cast<const GLushort*>(indices)[k];
    default: return static_cast<const GLuint*>(indices)[k];
  }
}

// The current colour, normal, texture coordinates... that glDrawArrays and
// glDrawElements leave as they were, though their elements pass through
// array_element as glArrayElement's do: GL 2.1 section 2.8 leaves the current
// values of the enabled arrays undefined after a draw, and Mesa keeps them,
// which a program's later immediate-mode vertices then use.
class KeepCurrentAttributes {
 public:
  explicit KeepCurrentAttributes(Context* ctx) : ctx_(ctx), saved_(ctx->current) {}
  ~KeepCurrentAttributes() {
    RasterPos raster = ctx_->current.raster;
    ctx_->current = saved_;
    ctx_->current.raster = raster;
  }
  KeepCurrentAttributes(const KeepCurrentAttributes&) = delete;
  KeepCurrentAttributes& operator=(const KeepCurrentAttributes&) = delete;

 private:
  Context* ctx_;
  CurrentState saved_;
};

// A glDrawArrays/glDrawElements compiled into a display list: its elements
// are recorded as glArrayElement's vertices, bracketed by commands that keep
// the current values from before them when the list runs, as the draw itself
// does (Mesa likewise; in COMPILE_AND_EXECUTE the draw executed at compile
// time sets them, as Mesa's does).
class ListedDraw {
 public:
  explicit ListedDraw(Context* ctx) : ctx_(ctx), saved_(std::make_shared<CurrentState>()) {
    dlist_record_for_execution(ctx_, [saved = saved_] { *saved = current_context()->current; });
  }
  ~ListedDraw() {
    dlist_record_for_execution(ctx_, [saved = saved_] {
      Context* c = current_context();
      const RasterPos raster = c->current.raster;
      c->current = *saved;
      c->current.raster = raster;
    });
  }
  ListedDraw(const ListedDraw&) = delete;
  ListedDraw& operator=(const ListedDraw&) = delete;

 private:
  Context* ctx_;
  std::shared_ptr<CurrentState> saved_;
};

// Compiles what body() records as one command of the list: when the list
// runs inside glBegin/glEnd it raises GL_INVALID_OPERATION and draws
// nothing, as the draw command itself would there (Mesa likewise), instead
// of adding its vertices to the open primitive.
template <class Body>
void record_listed_draw(Context* c, Body body) {
  std::vector<std::function<void()>>& commands = c->lists.compiling->commands;
  std::vector<std::function<void()>> outer;
  outer.swap(commands);
  body();
  auto draw = std::make_shared<std::vector<std::function<void()>>>();
  draw->swap(commands);
  commands.swap(outer);
  dlist_record_for_execution(c, [draw] {
    Context* x = current_context();
    if (x->in_begin) {
      set_error(x, GL_INVALID_OPERATION);
      return;
    }
    for (const auto& cmd : *draw) cmd();
  });
}

void draw_arrays(Context* ctx, GLenum mode, GLint first, GLsizei count) {
  KeepCurrentAttributes keep(ctx);
  prim_begin(ctx, mode);
  for (GLsizei k = 0; k < count; ++k) array_element(ctx, first + k);
  prim_end(ctx);
}

void draw_elements(Context* ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
  KeepCurrentAttributes keep(ctx);
  if (ctx->buffer_objects.element_array_buffer) {  // the indices must lie inside the buffer
    const BufferObject* b = find_buffer(ctx, ctx->buffer_objects.element_array_buffer);
    const uint64_t off = reinterpret_cast<uintptr_t>(indices);
    const uint64_t isz = type == GL_UNSIGNED_BYTE ? 1 : (type == GL_UNSIGNED_SHORT ? 2 : 4);
    // indices past the buffer's end: the draw is skipped, no error (as Mesa)
    if (!b || off > b->data.size() || uint64_t(count) * isz > b->data.size() - off) return;
  }
  indices = element_address(ctx, indices);  // GL_ELEMENT_ARRAY_BUFFER offset
  if (!indices) return;
  prim_begin(ctx, mode);
  ctx->prim_indexed = true;
  if (ctx->client.vertex.enabled || generic_position_array(ctx)) cached_elements(ctx, count, type, indices);
  else
    for (GLsizei k = 0; k < count; ++k) array_element(ctx, static_cast<GLint>(index_at(type, indices, k)));
  prim_end(ctx);
}

bool valid_index_type(GLenum t) { return t == GL_UNSIGNED_BYTE || t == GL_UNSIGNED_SHORT || t == GL_UNSIGNED_INT; }

void set_pointer(Context* ctx, ArrayState* a, GLint size, GLenum type, GLsizei stride, const void* p) {
  if (stride < 0) SGL_ERROR(GL_INVALID_VALUE, );
  a->bgra = size == GL_BGRA;
  a->size = a->bgra ? 4 : size;
  a->type = type;
  a->stride = stride;
  a->pointer = p;
  bind_array_pointer(ctx, a, p);  // offset into the bound GL_ARRAY_BUFFER
}

ArrayState* client_array(Context* ctx, GLenum cap) {
  ClientState& c = ctx->client;
  switch (cap) {
    case GL_VERTEX_ARRAY: return &c.vertex;
    case GL_NORMAL_ARRAY: return &c.normal;
    case GL_COLOR_ARRAY: return &c.color;
    case GL_SECONDARY_COLOR_ARRAY: return &c.secondary;
    case GL_INDEX_ARRAY: return &c.index;
    case GL_FOG_COORD_ARRAY: return &c.fogcoord;
    case GL_EDGE_FLAG_ARRAY: return &c.edgeflag;
    case GL_TEXTURE_COORD_ARRAY: return &c.texcoord[c.client_active];
    default: return nullptr;
  }
}

}  // namespace

namespace sgl {

void generic_element_attributes(Context* ctx, GLint i) {
  ShaderState& st = *ctx->shaders;
  for (int a = 1; a < glsl::kMaxVertexAttribs; ++a) {
    GenericAttrib& g = st.attrib[a];
    if (!g.array.enabled) continue;
    float v[4] = {0, 0, 0, 1};
    for (int k = 0; k < g.array.size; ++k) v[k] = fetch(g.array, i, k, g.normalized);
    g.current = vec4(v[0], v[1], v[2], v[3]);
  }
}

void generic_element_position(Context* ctx, GLint i, float v[4]) {
  const GenericAttrib& g = ctx->shaders->attrib[0];
  v[0] = v[1] = v[2] = 0.0f;
  v[3] = 1.0f;
  for (int k = 0; k < g.array.size; ++k) v[k] = fetch(g.array, i, k, g.normalized);
}

}  // namespace sgl

// A client-state command (array pointers and enables, the client attribute
// stack) between glBegin and glEnd: "an error may or may not be generated"
// (GL 2.1 2.8). It is GL_INVALID_OPERATION, as in Mesa, except while a
// display list compiles (GL_COMPILE_AND_EXECUTE), where Mesa raises none.
static bool client_command_in_begin(const Context* ctx) { return ctx->in_begin && !dlist_active(ctx); }

extern "C" {

void softgl_client_memory(const void* base, size_t bytes) {
  if (!base) {
    g_client_regions.clear();
    g_client_checked = bytes != 0;
    return;
  }
  g_client_checked = true;
  const uintptr_t lo = reinterpret_cast<uintptr_t>(base);
  g_client_regions.emplace_back(lo, lo + bytes);
}

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size < 2 || size > 4) SGL_ERROR(GL_INVALID_VALUE, );
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) SGL_ERROR(GL_INVALID_ENUM, );
  set_pointer(ctx, &ctx->client.vertex, size, type, stride, p);
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (type != GL_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    SGL_ERROR(GL_INVALID_ENUM, );
  set_pointer(ctx, &ctx->client.normal, 3, type, stride, p);
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size != 3 && size != 4 && size != GL_BGRA) SGL_ERROR(GL_INVALID_VALUE, );
  if (type_size(type) == 0) SGL_ERROR(GL_INVALID_ENUM, );
  if (size == GL_BGRA && type != GL_UNSIGNED_BYTE) SGL_ERROR(GL_INVALID_OPERATION, );  // ARB_vertex_array_bgra
  set_pointer(ctx, &ctx->client.color, size, type, stride, p);
}
void glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size != 3 && size != GL_BGRA) SGL_ERROR(GL_INVALID_VALUE, );
  if (type_size(type) == 0) SGL_ERROR(GL_INVALID_ENUM, );
  if (size == GL_BGRA && type != GL_UNSIGNED_BYTE) SGL_ERROR(GL_INVALID_OPERATION, );  // ARB_vertex_array_bgra
  set_pointer(ctx, &ctx->client.secondary, size, type, stride, p);
}
void glIndexPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (type != GL_UNSIGNED_BYTE && type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE)
    SGL_ERROR(GL_INVALID_ENUM, );
  set_pointer(ctx, &ctx->client.index, 1, type, stride, p);
}
void glFogCoordPointer(GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (type != GL_FLOAT && type != GL_DOUBLE) SGL_ERROR(GL_INVALID_ENUM, );
  set_pointer(ctx, &ctx->client.fogcoord, 1, type, stride, p);
}
void glEdgeFlagPointer(GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  set_pointer(ctx, &ctx->client.edgeflag, 1, GL_UNSIGNED_BYTE, stride, p);
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* p) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size < 1 || size > 4) SGL_ERROR(GL_INVALID_VALUE, );
  if (type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_DOUBLE) SGL_ERROR(GL_INVALID_ENUM, );
  set_pointer(ctx, &ctx->client.texcoord[ctx->client.client_active], size, type, stride, p);
}

// ClientState::texcoord_arrays after a texture coordinate array's enable changed.
static void count_texcoord_arrays(ClientState* c) {
  c->texcoord_arrays = 0;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (c->texcoord[u].enabled) c->texcoord_arrays = u + 1;
}

void glEnableClientState(GLenum cap) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  ArrayState* a = client_array(ctx, cap);
  if (!a) SGL_ERROR(GL_INVALID_ENUM, );
  a->enabled = true;
  count_texcoord_arrays(&ctx->client);
}
void glDisableClientState(GLenum cap) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  ArrayState* a = client_array(ctx, cap);
  if (!a) SGL_ERROR(GL_INVALID_ENUM, );
  a->enabled = false;
  count_texcoord_arrays(&ctx->client);
}
void glClientActiveTexture(GLenum unit) {
  SGL_GET_CTX();
  if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + kMaxTextureUnits) SGL_ERROR(GL_INVALID_ENUM, );
  ctx->client.client_active = unit - GL_TEXTURE0;
}

void glGetPointerv(GLenum pname, GLvoid** out) {
  SGL_OUTSIDE_BEGIN();
  ClientState& c = ctx->client;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: *out = const_cast<void*>(c.vertex.pointer); break;
    case GL_NORMAL_ARRAY_POINTER: *out = const_cast<void*>(c.normal.pointer); break;
    case GL_COLOR_ARRAY_POINTER: *out = const_cast<void*>(c.color.pointer); break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: *out = const_cast<void*>(c.secondary.pointer); break;
    case GL_INDEX_ARRAY_POINTER: *out = const_cast<void*>(c.index.pointer); break;
    case GL_FOG_COORD_ARRAY_POINTER: *out = const_cast<void*>(c.fogcoord.pointer); break;
    case GL_EDGE_FLAG_ARRAY_POINTER: *out = const_cast<void*>(c.edgeflag.pointer); break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: *out = const_cast<void*>(c.texcoord[c.client_active].pointer); break;
    default: set_error(ctx, GL_INVALID_ENUM);
  }
}

void glArrayElement(GLint i) {
  if (Context* c = current_context(); c && dlist_active(c)) {  // compiled as its attributes
    array_element(c, i);
    return;
  }
  SGL_GET_CTX();
  if (i < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!ctx->in_begin) return;  // like a vertex outside Begin/End: ignored
  array_element(ctx, i);
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  if (Context* c = current_context(); c && dlist_active(c) && valid_mode(mode) && count >= 0) {
    record_listed_draw(c, [&] {
      ListedDraw keep(c);
      glBegin(mode);  // the arrays are dereferenced at compile time
      for (GLsizei k = 0; k < count; ++k) array_element(c, first + k);
      glEnd();
    });
    return;
  }
  SGL_DLIST(glDrawArrays(mode, first, count));
  SGL_OUTSIDE_BEGIN();
  if (!valid_mode(mode)) SGL_ERROR(GL_INVALID_ENUM, );
  if (count < 0) SGL_ERROR(GL_INVALID_VALUE, );
  draw_arrays(ctx, mode, first, count);
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  if (Context* c = current_context();
      c && dlist_active(c) && valid_mode(mode) && valid_index_type(type) && count >= 0) {
    record_listed_draw(c, [&] {
      ListedDraw keep(c);
      glBegin(mode);  // the arrays are dereferenced at compile time
      for (GLsizei k = 0; k < count; ++k) array_element(c, static_cast<GLint>(index_at(type, indices, k)));
      glEnd();
    });
    return;
  }
  SGL_DLIST(glDrawElements(mode, count, type, nullptr));
  SGL_OUTSIDE_BEGIN();
  if (!valid_mode(mode) || !valid_index_type(type)) SGL_ERROR(GL_INVALID_ENUM, );
  if (count < 0) SGL_ERROR(GL_INVALID_VALUE, );
  draw_elements(ctx, mode, count, type, indices);
}

void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const GLvoid* indices) {
  if (Context* c = current_context(); c && dlist_active(c) && end >= start) {
    glDrawElements(mode, count, type, indices);  // compiled like glDrawElements
    return;
  }
  SGL_OUTSIDE_BEGIN();
  if (!valid_mode(mode) || !valid_index_type(type)) SGL_ERROR(GL_INVALID_ENUM, );
  if (count < 0 || end < start) SGL_ERROR(GL_INVALID_VALUE, );
  draw_elements(ctx, mode, count, type, indices);
}

void glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  if (Context* c = current_context(); c && dlist_active(c) && primcount >= 0) {
    for (GLsizei p = 0; p < primcount; ++p) glDrawArrays(mode, first[p], count[p]);
    return;
  }
  SGL_OUTSIDE_BEGIN();
  if (!valid_mode(mode)) SGL_ERROR(GL_INVALID_ENUM, );
  if (primcount < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei p = 0; p < primcount; ++p)
    if (count[p] < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei p = 0; p < primcount; ++p) draw_arrays(ctx, mode, first[p], count[p]);
}

void glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const GLvoid* const* indices,
                         GLsizei primcount) {
  if (Context* c = current_context(); c && dlist_active(c) && primcount >= 0) {
    for (GLsizei p = 0; p < primcount; ++p) glDrawElements(mode, count[p], type, indices[p]);
    return;
  }
  SGL_OUTSIDE_BEGIN();
  if (!valid_mode(mode) || !valid_index_type(type)) SGL_ERROR(GL_INVALID_ENUM, );
  if (primcount < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei p = 0; p < primcount; ++p)
    if (count[p] < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei p = 0; p < primcount; ++p) draw_elements(ctx, mode, count[p], type, indices[p]);
}

// IBM_multimode_draw_arrays: glDrawArrays/glDrawElements per draw whose
// count is positive, with the mode `modestride` bytes after the previous
// one; each raises its own errors and compiles into a display list as
// itself (as Mesa's loop through its dispatch does).
void glMultiModeDrawArraysIBM(const GLenum* mode, const GLint* first, const GLsizei* count, GLsizei primcount,
                              GLint modestride) {
  for (GLsizei p = 0; p < primcount; ++p)
    if (count[p] > 0) {
      GLenum m;
      std::memcpy(&m, reinterpret_cast<const uint8_t*>(mode) + ptrdiff_t(p) * modestride, sizeof m);
      glDrawArrays(m, first[p], count[p]);
    }
}
void glMultiModeDrawElementsIBM(const GLenum* mode, const GLsizei* count, GLenum type, const GLvoid* const* indices,
                                GLsizei primcount, GLint modestride) {
  for (GLsizei p = 0; p < primcount; ++p)
    if (count[p] > 0) {
      GLenum m;
      std::memcpy(&m, reinterpret_cast<const uint8_t*>(mode) + ptrdiff_t(p) * modestride, sizeof m);
      glDrawElements(m, count[p], type, indices[p]);
    }
}

void glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  SGL_OUTSIDE_BEGIN();
  if (stride < 0) SGL_ERROR(GL_INVALID_VALUE, );
  // GL 1.5 table 2.5: et (texcoords), ec (colour), en (normal), st, sc, sv, tc, pc, pn, pv, s
  bool et = false, ec = false, en = false;
  int st = 0, sc = 0, sv = 0, pc = 0, pn = 0, pv = 0, s = 0;
  GLenum tc = GL_FLOAT;
  const int f = static_cast<int>(sizeof(GLfloat));
  const int c4ub = 4;  // size of 4 unsigned bytes rounded to a float multiple
  switch (format) {
    case GL_V2F:
      sv = 2;
      pv = 0;
      s = 2 * f;
      break;
    case GL_V3F:
      sv = 3;
      pv = 0;
      s = 3 * f;
      break;
    case GL_C4UB_V2F:
      ec = true;
      sc = 4;
      tc = GL_UNSIGNED_BYTE;
      sv = 2;
      pv = c4ub;
      s = c4ub + 2 * f;
      break;
    case GL_C4UB_V3F:
      ec = true;
      sc = 4;
      tc = GL_UNSIGNED_BYTE;
      sv = 3;
      pv = c4ub;
      s = c4ub + 3 * f;
      break;
    case GL_C3F_V3F:
      ec = true;
      sc = 3;
      sv = 3;
      pv = 3 * f;
      s = 6 * f;
      break;
    case GL_N3F_V3F:
      en = true;
      sv = 3;
      pn = 0;
      pv = 3 * f;
      s = 6 * f;
      break;
    case GL_C4F_N3F_V3F:
      ec = true;
      sc = 4;
      en = true;
      pn = 4 * f;
      sv = 3;
      pv = 7 * f;
      s = 10 * f;
      break;
    case GL_T2F_V3F:
      et = true;
      st = 2;
      sv = 3;
      pv = 2 * f;
      s = 5 * f;
      break;
    case GL_T4F_V4F:
      et = true;
      st = 4;
      sv = 4;
      pv = 4 * f;
      s = 8 * f;
      break;
    case GL_T2F_C4UB_V3F:
      et = true;
      st = 2;
      ec = true;
      sc = 4;
      tc = GL_UNSIGNED_BYTE;
      pc = 2 * f;
      sv = 3;
      pv = c4ub + 2 * f;
      s = c4ub + 5 * f;
      break;
    case GL_T2F_C3F_V3F:
      et = true;
      st = 2;
      ec = true;
      sc = 3;
      pc = 2 * f;
      sv = 3;
      pv = 5 * f;
      s = 8 * f;
      break;
    case GL_T2F_N3F_V3F:
      et = true;
      st = 2;
      en = true;
      pn = 2 * f;
      sv = 3;
      pv = 5 * f;
      s = 8 * f;
      break;
    case GL_T2F_C4F_N3F_V3F:
      et = true;
      st = 2;
      ec = true;
      sc = 4;
      pc = 2 * f;
      en = true;
      pn = 6 * f;
      sv = 3;
      pv = 9 * f;
      s = 12 * f;
      break;
    case GL_T4F_C4F_N3F_V4F:
      et = true;
      st = 4;
      ec = true;
      sc = 4;
      pc = 4 * f;
      en = true;
      pn = 8 * f;
      sv = 4;
      pv = 11 * f;
      s = 15 * f;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  if (stride == 0) stride = s;
  const uint8_t* base = static_cast<const uint8_t*>(pointer);
  ClientState& c = ctx->client;
  c.edgeflag.enabled = c.index.enabled = c.secondary.enabled = c.fogcoord.enabled = false;
  ArrayState& t = c.texcoord[c.client_active];
  t.enabled = et;
  count_texcoord_arrays(&c);
  if (et) set_pointer(ctx, &t, st, GL_FLOAT, stride, base);
  c.color.enabled = ec;
  if (ec) set_pointer(ctx, &c.color, sc, tc, stride, base + pc);
  c.normal.enabled = en;
  if (en) set_pointer(ctx, &c.normal, 3, GL_FLOAT, stride, base + pn);
  c.vertex.enabled = true;
  set_pointer(ctx, &c.vertex, sv, GL_FLOAT, stride, base + pv);
}

void glPushClientAttrib(GLbitfield mask) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (static_cast<int>(ctx->client_attrib_stack.size()) >= kClientAttribStackDepth) SGL_ERROR(GL_STACK_OVERFLOW, );
  ClientAttribRecord r;
  r.mask = mask;
  r.client = ctx->client;
  r.pixel_store = ctx->pixel_store;
  r.pixel_pack_buffer = ctx->buffer_objects.pixel_pack_buffer;
  r.pixel_unpack_buffer = ctx->buffer_objects.pixel_unpack_buffer;
  ctx->client_attrib_stack.push_back(r);
}

void glPopClientAttrib(void) {
  SGL_GET_CTX();
  if (client_command_in_begin(ctx)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (ctx->client_attrib_stack.empty()) SGL_ERROR(GL_STACK_UNDERFLOW, );
  ClientAttribRecord& r = ctx->client_attrib_stack.back();
  if (r.mask & GL_CLIENT_VERTEX_ARRAY_BIT) ctx->client = r.client;
  if (r.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    ctx->pixel_store = r.pixel_store;
    ctx->buffer_objects.pixel_pack_buffer = r.pixel_pack_buffer;
    ctx->buffer_objects.pixel_unpack_buffer = r.pixel_unpack_buffer;
  }
  ctx->client_attrib_stack.pop_back();
}

// EXT_compiled_vertex_array: a hint, nothing is cached.
// Locked ranges: GL_INVALID_VALUE for a negative first or a count < 1,
// GL_INVALID_OPERATION when already locked / not locked.

void glLockArraysEXT(GLint first, GLsizei count) {
  SGL_OUTSIDE_BEGIN();
  if (first < 0 || count <= 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (ctx->arrays_locked) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->arrays_locked = true;
}

void glUnlockArraysEXT(void) {
  SGL_OUTSIDE_BEGIN();
  if (!ctx->arrays_locked) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->arrays_locked = false;
}

// EXT_vertex_array: count is how many elements the application promises; the
// core functions read what a draw asks for, as in GL 1.1.
void glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* p) {
  (void)count;
  glVertexPointer(size, type, stride, p);
}
void glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void* p) {
  (void)count;
  glNormalPointer(type, stride, p);
}
void glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* p) {
  (void)count;
  glColorPointer(size, type, stride, p);
}
void glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void* p) {
  (void)count;
  glIndexPointer(type, stride, p);
}
void glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void* p) {
  (void)count;
  glTexCoordPointer(size, type, stride, p);
}
void glEdgeFlagPointerEXT(GLsizei stride, GLsizei count, const GLboolean* p) {
  (void)count;
  glEdgeFlagPointer(stride, p);
}

}  // extern "C"
