// GL state the recording needs: pixel store (image sizes), buffer bindings
// and client arrays (recorded at draw time, only the index range the draw
// reads), select/feedback buffers (recorded when glRenderMode returns) and
// mapped buffers (their contents recorded at glUnmapBuffer).
#include <algorithm>
#include <cstring>
#include <vector>

#include "hooks.h"
#include "shim.h"
#include "sizes.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

namespace gltape::capture {

namespace {

using api::Fn;

constexpr size_t kMaxArrayBytes = size_t{1} << 30;  // a range this big is a program bug: skip it

// glInterleavedArrays formats (GL 1.5 table 2.5): texcoord size, colour size
// and type, normal?, vertex size, and the byte offsets of colour, normal, vertex.
struct InterleavedFormat {
  int t, c;
  GLenum ctype;
  bool n;
  int v, pc, pn, pv;
};
const InterleavedFormat kInterleaved[] = {
    {0, 0, 0, false, 2, 0, 0, 0},                  // GL_V2F
    {0, 0, 0, false, 3, 0, 0, 0},                  // GL_V3F
    {0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 4},   // GL_C4UB_V2F
    {0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 4},   // GL_C4UB_V3F
    {0, 3, GL_FLOAT, false, 3, 0, 0, 12},          // GL_C3F_V3F
    {0, 0, 0, true, 3, 0, 0, 12},                  // GL_N3F_V3F
    {0, 4, GL_FLOAT, true, 3, 0, 16, 28},          // GL_C4F_N3F_V3F
    {2, 0, 0, false, 3, 0, 0, 8},                  // GL_T2F_V3F
    {4, 0, 0, false, 4, 0, 0, 16},                 // GL_T4F_V4F
    {2, 4, GL_UNSIGNED_BYTE, false, 3, 8, 0, 12},  // GL_T2F_C4UB_V3F
    {2, 3, GL_FLOAT, false, 3, 8, 0, 20},          // GL_T2F_C3F_V3F
    {2, 0, 0, true, 3, 0, 8, 20},                  // GL_T2F_N3F_V3F
    {2, 4, GL_FLOAT, true, 3, 8, 24, 36},          // GL_T2F_C4F_N3F_V3F
    {4, 4, GL_FLOAT, true, 4, 16, 32, 44},         // GL_T4F_C4F_N3F_V4F
};

int slot_of_cap(const ContextState& s, GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return kVertex;
    case GL_NORMAL_ARRAY: return kNormal;
    case GL_COLOR_ARRAY: return kColor;
    case GL_INDEX_ARRAY: return kIndex;
    case GL_EDGE_FLAG_ARRAY: return kEdgeFlag;
    case GL_FOG_COORD_ARRAY: return kFogCoord;
    case GL_SECONDARY_COLOR_ARRAY: return kSecondaryColor;
    case GL_TEXTURE_COORD_ARRAY: return s.client_active_texture < 8 ? kTexCoord0 + s.client_active_texture : -1;
    default: return -1;
  }
}

void set_array(int slot, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  ContextState& s = current();
  s.interleaved.active = false;
  if (slot < 0 || slot >= kSlots) return;
  ClientArray& a = s.arrays[slot];
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
  a.in_buffer = s.array_buffer != 0;
}

int tex_slot(const ContextState& s) { return s.client_active_texture < 8 ? kTexCoord0 + s.client_active_texture : -1; }

bool needs_client_data(const ContextState& s) {
  if (s.interleaved.active && !s.interleaved.in_buffer && s.interleaved.pointer) return true;
  for (const ClientArray& a : s.arrays)
    if (a.enabled && !a.in_buffer && a.pointer) return true;
  return false;
}

size_t element_bytes(int slot, const ClientArray& a) {
  if (slot == kEdgeFlag) return 1;
  // ARB_vertex_array_bgra: colour, secondary colour and generic arrays of size GL_BGRA hold 4 components
  if (a.size == GL_BGRA) return 4 * type_size(a.type);
  return static_cast<size_t>(a.size > 0 ? a.size : 0) * type_size(a.type);
}

// ClientArray records for every enabled client-memory array, elements lo..hi.
void emit_arrays(W& w, int64_t lo, int64_t hi) {
  if (lo < 0 || hi < lo) return;
  ContextState& s = current();
  auto n = static_cast<uint64_t>(hi - lo);
  int covered_tex = -1;
  bool il = s.interleaved.active;
  if (il) {
    const Interleaved& v = s.interleaved;
    covered_tex = kTexCoord0 + v.unit;
    size_t vb = interleaved_bytes(v.format);
    size_t stride = static_cast<size_t>(v.stride);
    if (!v.in_buffer && v.pointer && vb && n * stride + vb <= kMaxArrayBytes)
      w.client_array(trace::ClientArraySlot::Interleaved, v.format, 0, static_cast<uint32_t>(stride),
                     static_cast<uint32_t>(lo),
                     static_cast<const uint8_t*>(v.pointer) + lo * static_cast<int64_t>(stride), n * stride + vb);
  }
  for (int slot = 0; slot < kSlots; ++slot) {
    if (il && (slot == kVertex || slot == kNormal || slot == kColor || slot == covered_tex)) continue;
    const ClientArray& a = s.arrays[slot];
    if (!a.enabled || a.in_buffer || !a.pointer) continue;
    size_t es = element_bytes(slot, a);
    if (!es) continue;
    size_t stride = a.stride > 0 ? static_cast<size_t>(a.stride) : es;
    if (n * stride + es > kMaxArrayBytes) continue;
    // generic attributes: the component count plus 256 when normalized (SPEC.md)
    const uint32_t size = static_cast<uint32_t>(a.size) + (slot >= kGeneric0 && a.normalized ? 256u : 0u);
    w.client_array(static_cast<trace::ClientArraySlot>(slot), size, a.type, static_cast<uint32_t>(stride),
                   static_cast<uint32_t>(lo),
                   static_cast<const uint8_t*>(a.pointer) + lo * static_cast<int64_t>(stride), n * stride + es);
  }
}

// Smallest and largest index of an element draw (read back from the element
// buffer when one is bound).
bool index_range(GLsizei count, GLenum type, const void* indices, int64_t* lo, int64_t* hi) {
  size_t ts = type_size(type);
  if (count <= 0 || !ts) return false;
  static thread_local std::vector<uint8_t> copy;
  const uint8_t* p = static_cast<const uint8_t*>(indices);
  size_t bytes = static_cast<size_t>(count) * ts;
  if (current().element_buffer) {
    auto get = real_fn<PFNGLGETBUFFERSUBDATAPROC>(Fn::glGetBufferSubData);
    if (!get) return false;
    copy.resize(bytes);
    get(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(reinterpret_cast<uintptr_t>(indices)),
        static_cast<GLsizeiptr>(bytes), copy.data());
    p = copy.data();
  }
  if (!p) return false;
  uint32_t mn = UINT32_MAX, mx = 0;
  for (GLsizei i = 0; i < count; ++i) {
    uint32_t v;
    if (ts == 1) v = p[i];
    else if (ts == 2) {
      uint16_t x;
      std::memcpy(&x, p + 2 * i, 2);
      v = x;
    } else std::memcpy(&v, p + 4 * static_cast<size_t>(i), 4);
    mn = std::min(mn, v);
    mx = std::max(mx, v);
  }
  *lo = mn;
  *hi = mx;
  return true;
}

void draw_elements(W& w, GLsizei count, GLenum type, const void* indices) {
  if (!needs_client_data(current())) return;
  int64_t lo, hi;
  if (index_range(count, type, indices, &lo, &hi)) emit_arrays(w, lo, hi);
}

// Every glArrayElement gets the element it reads: a replay keeps the last
// ClientArray record per slot, so an index recorded earlier in the same
// glBegin/glEnd may no longer be there.
void array_element(W& w, GLint i) {
  if (i < 0 || !needs_client_data(current())) return;
  emit_arrays(w, i, i);
}

void multi_draw_arrays(W& w, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  if (!first || !count || drawcount <= 0 || !needs_client_data(current())) return;
  int64_t lo = INT64_MAX, hi = -1;
  for (GLsizei i = 0; i < drawcount; ++i) {
    if (count[i] <= 0) continue;
    lo = std::min<int64_t>(lo, first[i]);
    hi = std::max<int64_t>(hi, static_cast<int64_t>(first[i]) + count[i] - 1);
  }
  if (hi >= 0) emit_arrays(w, lo, hi);
}

void multi_draw_elements(W& w, const GLsizei* count, GLenum type, const void* const* indices, GLsizei drawcount) {
  if (!count || !indices || drawcount <= 0 || !needs_client_data(current())) return;
  int64_t lo = INT64_MAX, hi = -1;
  for (GLsizei i = 0; i < drawcount; ++i) {
    int64_t a, b;
    if (index_range(count[i], type, indices[i], &a, &b)) {
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
  }
  if (hi >= 0) emit_arrays(w, lo, hi);
}

void pixel_store(GLenum pname, int v) {
  ContextState& s = current();
  switch (pname) {
    case GL_UNPACK_ALIGNMENT: s.unpack.alignment = v; break;
    case GL_UNPACK_ROW_LENGTH: s.unpack.row_length = v; break;
    case GL_UNPACK_SKIP_PIXELS: s.unpack.skip_pixels = v; break;
    case GL_UNPACK_SKIP_ROWS: s.unpack.skip_rows = v; break;
    case GL_UNPACK_IMAGE_HEIGHT: s.unpack.image_height = v; break;
    case GL_UNPACK_SKIP_IMAGES: s.unpack.skip_images = v; break;
    case GL_PACK_ALIGNMENT: s.pack.alignment = v; break;
    case GL_PACK_ROW_LENGTH: s.pack.row_length = v; break;
    case GL_PACK_SKIP_PIXELS: s.pack.skip_pixels = v; break;
    case GL_PACK_SKIP_ROWS: s.pack.skip_rows = v; break;
    case GL_PACK_IMAGE_HEIGHT: s.pack.image_height = v; break;
    case GL_PACK_SKIP_IMAGES: s.pack.skip_images = v; break;
    default: break;
  }
}

void bind_buffer(GLenum target, GLuint buffer) {
  ContextState& s = current();
  if (target == GL_ARRAY_BUFFER) s.array_buffer = buffer;
  else if (target == GL_ELEMENT_ARRAY_BUFFER) s.element_buffer = buffer;
  else if (target == GL_PIXEL_UNPACK_BUFFER) s.pixel_unpack_buffer = buffer;
  else if (target == GL_PIXEL_PACK_BUFFER) s.pixel_pack_buffer = buffer;
}

void delete_buffers(GLsizei n, const GLuint* buffers) {
  if (!buffers) return;
  ContextState& s = current();
  for (GLsizei i = 0; i < n; ++i) {
    if (!buffers[i]) continue;
    if (s.array_buffer == buffers[i]) s.array_buffer = 0;
    if (s.element_buffer == buffers[i]) s.element_buffer = 0;
    if (s.pixel_unpack_buffer == buffers[i]) s.pixel_unpack_buffer = 0;
    if (s.pixel_pack_buffer == buffers[i]) s.pixel_pack_buffer = 0;
  }
}

void client_active_texture(GLenum texture) {
  if (texture >= GL_TEXTURE0 && texture < GL_TEXTURE0 + 32)
    current().client_active_texture = static_cast<int>(texture - GL_TEXTURE0);
}

void remember_mapping(const MappedBuffer& mapping) {
  ContextState& s = current();
  for (MappedBuffer& m : s.mapped)
    if (m.target == mapping.target) {
      m = mapping;
      return;
    }
  s.mapped.push_back(mapping);
}

MappedBuffer* find_mapping(GLenum target) {
  for (MappedBuffer& m : current().mapped)
    if (m.target == target) return &m;
  return nullptr;
}

void map_buffer(GLenum target, GLenum access, void* ret) {
  if (!ret || access == GL_READ_ONLY) return;
  auto get = real_fn<PFNGLGETBUFFERPARAMETERIVPROC>(Fn::glGetBufferParameteriv);
  GLint size = 0;
  if (get) get(target, GL_BUFFER_SIZE, &size);
  if (size <= 0) return;
  remember_mapping({target, ret, static_cast<size_t>(size), true, false});
}

// glMapBufferRange returns the range's first byte; the replay knows the
// range's offset from the recorded call. Invalidate and unsynchronized flags
// change nothing here: what is recorded is what the mapping holds when the
// program unmaps (or flushes) it, which is what the buffer then holds.
void map_buffer_range(GLenum target, GLsizeiptr length, GLbitfield access, void* ret) {
  if (!ret || !(access & GL_MAP_WRITE_BIT) || length <= 0) return;
  remember_mapping({target, ret, static_cast<size_t>(length), true, (access & GL_MAP_FLUSH_EXPLICIT_BIT) != 0});
}

// A GL_MAP_FLUSH_EXPLICIT_BIT mapping: the flushed bytes are the Output
// record (index 3, one past the parameters) of glFlushMappedBufferRange,
// taken when the program flushes them (later writes need another flush).
void flush_mapped_range(W& w, GLenum target, GLintptr offset, GLsizeiptr length) {
  const MappedBuffer* m = find_mapping(target);
  if (!m || !m->flush_explicit || offset < 0 || length <= 0) return;
  if (static_cast<size_t>(offset) > m->size || static_cast<size_t>(length) > m->size - static_cast<size_t>(offset))
    return;
  w.output(3, static_cast<const uint8_t*>(m->pointer) + offset, static_cast<size_t>(length));
}

// Before the real glUnmapBuffer: copy what the program wrote into the mapping.
thread_local std::vector<uint8_t> t_unmap_data;

void pre_unmap(GLenum target) {
  if (!tracing()) return;
  Recorder rec;
  if (!rec) return;
  ContextState& s = current();
  for (size_t i = 0; i < s.mapped.size(); ++i) {
    if (s.mapped[i].target != target) continue;
    const MappedBuffer& m = s.mapped[i];
    const auto* p = static_cast<const uint8_t*>(m.pointer);
    // An explicitly flushed mapping's bytes were recorded at each flush; the
    // rest of its range is undefined after the unmap (GL spec).
    if (!m.flush_explicit) {
      t_unmap_data.assign(p, p + m.size);
      t_thread.unmap_pending = true;
    }
    s.mapped.erase(s.mapped.begin() + static_cast<ptrdiff_t>(i));
    return;
  }
}

void unmap(W& w) {
  if (!t_thread.unmap_pending) return;
  t_thread.unmap_pending = false;
  // Output index 1 (one past glUnmapBuffer's parameter): the buffer contents.
  w.output(1, t_unmap_data.data(), t_unmap_data.size());
  t_unmap_data.clear();
  t_unmap_data.shrink_to_fit();
}

}  // namespace

void hook_glPixelStorei(W&, GLenum pname, GLint param) { pixel_store(pname, param); }
void hook_glPixelStoref(W&, GLenum pname, GLfloat param) { pixel_store(pname, static_cast<int>(param)); }

void hook_glPushClientAttrib(W&, GLbitfield mask) {
  ContextState& s = current();
  if (s.client_stack.size() >= 64) return;
  ClientSave save;
  save.mask = mask;
  save.unpack = s.unpack;
  save.pack = s.pack;
  std::copy(std::begin(s.arrays), std::end(s.arrays), std::begin(save.arrays));
  save.interleaved = s.interleaved;
  save.client_active_texture = s.client_active_texture;
  save.array_buffer = s.array_buffer;
  save.pixel_unpack_buffer = s.pixel_unpack_buffer;
  save.pixel_pack_buffer = s.pixel_pack_buffer;
  s.client_stack.push_back(save);
}

void hook_glPopClientAttrib(W&) {
  ContextState& s = current();
  if (s.client_stack.empty()) return;
  const ClientSave& save = s.client_stack.back();
  if (save.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    s.unpack = save.unpack;
    s.pack = save.pack;
    s.pixel_unpack_buffer = save.pixel_unpack_buffer;  // part of the pixel store state (GL 2.1 table 6.40)
    s.pixel_pack_buffer = save.pixel_pack_buffer;
  }
  if (save.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    std::copy(std::begin(save.arrays), std::end(save.arrays), std::begin(s.arrays));
    s.interleaved = save.interleaved;
    s.client_active_texture = save.client_active_texture;
    s.array_buffer = save.array_buffer;
  }
  s.client_stack.pop_back();
}

void hook_glBindBuffer(W&, GLenum target, GLuint buffer) { bind_buffer(target, buffer); }
void hook_glBindBufferARB(W&, GLenum target, GLuint buffer) { bind_buffer(target, buffer); }
void hook_glDeleteBuffers(W&, GLsizei n, const GLuint* buffers) { delete_buffers(n, buffers); }
void hook_glDeleteBuffersARB(W&, GLsizei n, const GLuint* buffers) { delete_buffers(n, buffers); }

void hook_glEnableClientState(W&, GLenum array) {
  ContextState& s = current();
  s.interleaved.active = false;
  int slot = slot_of_cap(s, array);
  if (slot >= 0) s.arrays[slot].enabled = true;
}
void hook_glDisableClientState(W&, GLenum array) {
  ContextState& s = current();
  s.interleaved.active = false;
  int slot = slot_of_cap(s, array);
  if (slot >= 0) s.arrays[slot].enabled = false;
}
// glEnable/glDisable of a client array (GL_VERTEX_ARRAY...): Mesa's
// compatibility profile, as the other desktop drivers, switches the array as
// glEnableClientState does, so the draws after it need the array's data. A
// glEnable compiled into a display list counts when compiled (at worst the
// data of a few draws more is recorded).
void hook_glEnable(W& w, GLenum cap) {
  if (slot_of_cap(current(), cap) >= 0) hook_glEnableClientState(w, cap);
}
void hook_glDisable(W& w, GLenum cap) {
  if (slot_of_cap(current(), cap) >= 0) hook_glDisableClientState(w, cap);
}
void hook_glClientActiveTexture(W&, GLenum texture) { client_active_texture(texture); }
void hook_glClientActiveTextureARB(W&, GLenum texture) { client_active_texture(texture); }

void hook_glVertexPointer(W&, GLint size, GLenum type, GLsizei stride, const void* p) {
  set_array(kVertex, size, type, stride, p);
}
void hook_glNormalPointer(W&, GLenum type, GLsizei stride, const void* p) { set_array(kNormal, 3, type, stride, p); }
void hook_glColorPointer(W&, GLint size, GLenum type, GLsizei stride, const void* p) {
  set_array(kColor, size, type, stride, p);
}
void hook_glIndexPointer(W&, GLenum type, GLsizei stride, const void* p) { set_array(kIndex, 1, type, stride, p); }
void hook_glTexCoordPointer(W&, GLint size, GLenum type, GLsizei stride, const void* p) {
  set_array(tex_slot(current()), size, type, stride, p);
}
void hook_glEdgeFlagPointer(W&, GLsizei stride, const void* p) { set_array(kEdgeFlag, 1, GL_UNSIGNED_BYTE, stride, p); }
void hook_glFogCoordPointer(W&, GLenum type, GLsizei stride, const void* p) {
  set_array(kFogCoord, 1, type, stride, p);
}
void hook_glFogCoordPointerEXT(W&, GLenum type, GLsizei stride, const void* p) {
  set_array(kFogCoord, 1, type, stride, p);
}
void hook_glSecondaryColorPointer(W&, GLint size, GLenum type, GLsizei stride, const void* p) {
  set_array(kSecondaryColor, size, type, stride, p);
}
void hook_glSecondaryColorPointerEXT(W&, GLint size, GLenum type, GLsizei stride, const void* p) {
  set_array(kSecondaryColor, size, type, stride, p);
}
void hook_glVertexPointerEXT(W&, GLint size, GLenum type, GLsizei stride, GLsizei, const void* p) {
  set_array(kVertex, size, type, stride, p);
}
void hook_glNormalPointerEXT(W&, GLenum type, GLsizei stride, GLsizei, const void* p) {
  set_array(kNormal, 3, type, stride, p);
}
void hook_glColorPointerEXT(W&, GLint size, GLenum type, GLsizei stride, GLsizei, const void* p) {
  set_array(kColor, size, type, stride, p);
}
void hook_glIndexPointerEXT(W&, GLenum type, GLsizei stride, GLsizei, const void* p) {
  set_array(kIndex, 1, type, stride, p);
}
void hook_glTexCoordPointerEXT(W&, GLint size, GLenum type, GLsizei stride, GLsizei, const void* p) {
  set_array(tex_slot(current()), size, type, stride, p);
}
void hook_glEdgeFlagPointerEXT(W&, GLsizei stride, GLsizei, const GLboolean* p) {
  set_array(kEdgeFlag, 1, GL_UNSIGNED_BYTE, stride, p);
}

void hook_glVertexAttribPointer(W&, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                const void* pointer) {
  if (index >= kGenericCount) return;
  ContextState& s = current();
  ClientArray& a = s.arrays[kGeneric0 + index];
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
  a.normalized = normalized != GL_FALSE;
  a.in_buffer = s.array_buffer != 0;
}
void hook_glEnableVertexAttribArray(W&, GLuint index) {
  if (index < kGenericCount) current().arrays[kGeneric0 + index].enabled = true;
}
void hook_glDisableVertexAttribArray(W&, GLuint index) {
  if (index < kGenericCount) current().arrays[kGeneric0 + index].enabled = false;
}
// ARB_vertex_program's generic attributes are GL 2.0's (the same state).
void hook_glVertexAttribPointerARB(W& w, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                   const void* pointer) {
  hook_glVertexAttribPointer(w, index, size, type, normalized, stride, pointer);
}
void hook_glEnableVertexAttribArrayARB(W& w, GLuint index) { hook_glEnableVertexAttribArray(w, index); }
void hook_glDisableVertexAttribArrayARB(W& w, GLuint index) { hook_glDisableVertexAttribArray(w, index); }

void hook_glInterleavedArrays(W&, GLenum format, GLsizei stride, const void* pointer) {
  if (format < GL_V2F || format > GL_T4F_C4F_N3F_V4F) return;
  ContextState& s = current();
  const InterleavedFormat& f = kInterleaved[format - GL_V2F];
  int vb = static_cast<int>(interleaved_bytes(format));
  int eff = stride > 0 ? stride : vb;
  const auto* base = static_cast<const uint8_t*>(pointer);
  bool vbo = s.array_buffer != 0;
  // The equivalent separate arrays (the state after a later pointer call).
  auto set = [&](int slot, bool on, int size, GLenum type, int offset) {
    if (slot < 0) return;
    ClientArray& a = s.arrays[slot];
    a.enabled = on;
    if (!on) return;
    a.size = size;
    a.type = type;
    a.stride = eff;
    a.pointer = base + offset;
    a.in_buffer = vbo;
  };
  set(tex_slot(s), f.t != 0, f.t, GL_FLOAT, 0);
  set(kColor, f.c != 0, f.c, f.ctype, f.pc);
  set(kNormal, f.n, 3, GL_FLOAT, f.pn);
  set(kVertex, true, f.v, GL_FLOAT, f.pv);
  s.arrays[kEdgeFlag].enabled = false;
  s.arrays[kIndex].enabled = false;
  s.interleaved = {true, vbo, format, eff, pointer, s.client_active_texture < 8 ? s.client_active_texture : 0};
}

void hook_glBegin(W&, GLenum) {
  ContextState& s = current();
  s.in_begin_end = true;
}
void hook_glEnd(W&) { current().in_begin_end = false; }

void hook_arrays_glDrawArrays(W& w, GLenum, GLint first, GLsizei count) {
  if (count > 0 && needs_client_data(current())) emit_arrays(w, first, static_cast<int64_t>(first) + count - 1);
}
void hook_arrays_glDrawArraysEXT(W& w, GLenum mode, GLint first, GLsizei count) {
  hook_arrays_glDrawArrays(w, mode, first, count);
}
void hook_arrays_glDrawElements(W& w, GLenum, GLsizei count, GLenum type, const void* indices) {
  draw_elements(w, count, type, indices);
}
void hook_arrays_glDrawRangeElements(W& w, GLenum, GLuint, GLuint, GLsizei count, GLenum type, const void* indices) {
  draw_elements(w, count, type, indices);
}
void hook_arrays_glDrawRangeElementsEXT(W& w, GLenum, GLuint, GLuint, GLsizei count, GLenum type, const void* indices) {
  draw_elements(w, count, type, indices);
}
void hook_arrays_glArrayElement(W& w, GLint i) { array_element(w, i); }
void hook_arrays_glArrayElementEXT(W& w, GLint i) { array_element(w, i); }
void hook_arrays_glMultiDrawArrays(W& w, GLenum, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  multi_draw_arrays(w, first, count, drawcount);
}
void hook_arrays_glMultiDrawArraysEXT(W& w, GLenum, const GLint* first, const GLsizei* count, GLsizei drawcount) {
  multi_draw_arrays(w, first, count, drawcount);
}
void hook_arrays_glMultiDrawElements(W& w, GLenum, const GLsizei* count, GLenum type, const void* const* indices,
                                     GLsizei drawcount) {
  multi_draw_elements(w, count, type, indices, drawcount);
}
void hook_arrays_glMultiModeDrawArraysIBM(W& w, const GLenum*, const GLint* first, const GLsizei* count,
                                          GLsizei primcount, GLint) {
  multi_draw_arrays(w, first, count, primcount);
}
void hook_arrays_glMultiModeDrawElementsIBM(W& w, const GLenum*, const GLsizei* count, GLenum type,
                                            const void* const* indices, GLsizei primcount, GLint) {
  multi_draw_elements(w, count, type, indices, primcount);
}
void hook_arrays_glMultiDrawElementsEXT(W& w, GLenum, const GLsizei* count, GLenum type, const void* const* indices,
                                        GLsizei drawcount) {
  multi_draw_elements(w, count, type, indices, drawcount);
}

void hook_glSelectBuffer(W&, GLsizei size, GLuint* buffer) {
  ContextState& s = current();
  s.select_buffer = buffer;
  s.select_size = size > 0 ? size : 0;
}
void hook_glFeedbackBuffer(W&, GLsizei size, GLenum, GLfloat* buffer) {
  ContextState& s = current();
  s.feedback_buffer = buffer;
  s.feedback_size = size > 0 ? size : 0;
}

// Leaving GL_SELECT / GL_FEEDBACK: the buffer's contents as output 1 of the
// glRenderMode call (one past its parameter).
void hook_glRenderMode(W& w, GLenum mode, GLint ret) {
  ContextState& s = current();
  if (s.render_mode == GL_SELECT && s.select_buffer) {
    const auto* buf = static_cast<const GLuint*>(s.select_buffer);
    size_t words = static_cast<size_t>(s.select_size);
    if (ret >= 0) {
      size_t pos = 0;
      for (GLint hit = 0; hit < ret && pos < words; ++hit) pos += 3 + static_cast<size_t>(buf[pos]);
      words = std::min(pos, words);
    }
    w.output(1, buf, words * 4);
  } else if (s.render_mode == GL_FEEDBACK && s.feedback_buffer) {
    size_t values = ret >= 0 ? std::min(static_cast<size_t>(ret), static_cast<size_t>(s.feedback_size))
                             : static_cast<size_t>(s.feedback_size);
    w.output(1, s.feedback_buffer, values * 4);
  }
  if (mode == GL_RENDER || mode == GL_SELECT || mode == GL_FEEDBACK) s.render_mode = mode;
}

void hook_glMapBuffer(W&, GLenum target, GLenum access, void* ret) { map_buffer(target, access, ret); }
void hook_glMapBufferARB(W&, GLenum target, GLenum access, void* ret) { map_buffer(target, access, ret); }
void hook_glMapBufferRange(W&, GLenum target, GLintptr, GLsizeiptr length, GLbitfield access, void* ret) {
  map_buffer_range(target, length, access, ret);
}
void hook_glFlushMappedBufferRange(W& w, GLenum target, GLintptr offset, GLsizeiptr length) {
  flush_mapped_range(w, target, offset, length);
}
void hook_pre_glUnmapBuffer(GLenum target) { pre_unmap(target); }
void hook_pre_glUnmapBufferARB(GLenum target) { pre_unmap(target); }
void hook_glUnmapBuffer(W& w, GLenum, GLboolean) { unmap(w); }
void hook_glUnmapBufferARB(W& w, GLenum, GLboolean) { unmap(w); }

}  // namespace gltape::capture
