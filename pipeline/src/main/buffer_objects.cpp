// Buffer objects (GL 1.5 section 2.9, ARB_vertex_buffer_object). A buffer is
// a byte vector. A gl*Pointer call made while an array buffer is bound keeps
// the buffer name and the offset in the ArrayState and points `pointer` into
// the buffer's storage; the pointer is re-resolved whenever that storage is
// reallocated (glBufferData) or the buffer is deleted.
#include "main/buffer_objects.h"
#include "main/shader_state.h"

#include <cstring>

using namespace sgl;

namespace sgl {

BufferObject* find_buffer(Context* ctx, GLuint name) {
  auto it = ctx->buffer_objects.objects.find(name);
  return it == ctx->buffer_objects.objects.end() ? nullptr : it->second.get();
}

const void* buffer_address(Context* ctx, GLuint name, const void* offset) {
  BufferObject* b = find_buffer(ctx, name);
  if (!b || b->data.empty()) return nullptr;
  return b->data.data() + reinterpret_cast<uintptr_t>(offset);
}

const void* element_address(Context* ctx, const void* indices) {
  if (!ctx->buffer_objects.element_array_buffer) return indices;
  return buffer_address(ctx, ctx->buffer_objects.element_array_buffer, indices);
}

void bind_array_pointer(Context* ctx, ArrayState* a, const void* p) {
  a->buffer = ctx->buffer_objects.array_buffer;
  a->offset = p;
  if (a->buffer) a->pointer = buffer_address(ctx, a->buffer, p);
}

bool pixel_buffer_address(Context* ctx, GLenum target, const void* pointer, size_t bytes, const void** out) {
  const GLuint name =
      target == GL_PIXEL_PACK_BUFFER ? ctx->buffer_objects.pixel_pack_buffer : ctx->buffer_objects.pixel_unpack_buffer;
  *out = pointer;
  if (!name) return true;
  BufferObject* b = find_buffer(ctx, name);
  const uintptr_t offset = reinterpret_cast<uintptr_t>(pointer);
  if (!b || b->mapped || offset > b->data.size() || bytes > b->data.size() - offset) {
    set_error(ctx, GL_INVALID_OPERATION);
    return false;
  }
  *out = b->data.empty() ? nullptr : b->data.data() + offset;
  return true;
}

static void for_each_array(Context* ctx, void (*fn)(Context*, ArrayState*, GLuint), GLuint name) {
  ClientState& c = ctx->client;
  ArrayState* arrays[] = {&c.vertex, &c.normal, &c.color, &c.secondary, &c.index, &c.fogcoord, &c.edgeflag};
  for (ArrayState* a : arrays) fn(ctx, a, name);
  for (ArrayState& t : c.texcoord) fn(ctx, &t, name);
  if (ctx->shaders)  // generic vertex attribute arrays
    for (GenericAttrib& g : ctx->shaders->attrib) fn(ctx, &g.array, name);
}

static void refresh(Context* ctx, ArrayState* a, GLuint name) {
  if (a->buffer == name) a->pointer = buffer_address(ctx, name, a->offset);
}

static void unbind(Context* ctx, ArrayState* a, GLuint name) {
  if (a->buffer == name) {
    a->buffer = 0;
    a->pointer = nullptr;
  }
  (void)ctx;
}

static GLuint* binding(Context* ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &ctx->buffer_objects.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx->buffer_objects.element_array_buffer;
    case GL_PIXEL_PACK_BUFFER: return &ctx->buffer_objects.pixel_pack_buffer;
    case GL_PIXEL_UNPACK_BUFFER: return &ctx->buffer_objects.pixel_unpack_buffer;
    default: return nullptr;
  }
}

static BufferObject* bound(Context* ctx, GLenum target) {
  GLuint* b = binding(ctx, target);
  if (!b) {
    set_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  BufferObject* o = *b ? find_buffer(ctx, *b) : nullptr;
  if (!o) set_error(ctx, GL_INVALID_OPERATION);
  return o;
}

}  // namespace sgl

extern "C" {

void glGenBuffers(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->buffer_objects.objects.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->buffer_objects.objects.count(ctx->buffer_objects.next_name)) ++ctx->buffer_objects.next_name;
    names[i] = ctx->buffer_objects.next_name;
    ctx->buffer_objects.objects[names[i]] = nullptr;  // reserved, created on first bind
    ++ctx->buffer_objects.next_name;
  }
}

void glDeleteBuffers(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (name == 0 || !ctx->buffer_objects.objects.count(name)) continue;
    if (ctx->buffer_objects.array_buffer == name) ctx->buffer_objects.array_buffer = 0;
    if (ctx->buffer_objects.element_array_buffer == name) ctx->buffer_objects.element_array_buffer = 0;
    if (ctx->buffer_objects.pixel_pack_buffer == name) ctx->buffer_objects.pixel_pack_buffer = 0;
    if (ctx->buffer_objects.pixel_unpack_buffer == name) ctx->buffer_objects.pixel_unpack_buffer = 0;
    for_each_array(ctx, unbind, name);
    ctx->buffer_objects.objects.erase(name);
  }
}

GLboolean glIsBuffer(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  auto it = ctx->buffer_objects.objects.find(name);
  return (it != ctx->buffer_objects.objects.end() && it->second) ? GL_TRUE : GL_FALSE;
}

void glBindBuffer(GLenum target, GLuint name) {
  SGL_OUTSIDE_BEGIN();
  GLuint* b = binding(ctx, target);
  if (!b) SGL_ERROR(GL_INVALID_ENUM, );
  if (name) {
    auto& slot = ctx->buffer_objects.objects[name];
    if (!slot) slot = std::make_unique<BufferObject>();
  }
  *b = name;
}

void glBufferData(GLenum target, GLsizeiptr size, const GLvoid* data, GLenum usage) {
  SGL_OUTSIDE_BEGIN();
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, );
  switch (usage) {
    case GL_STREAM_DRAW:
    case GL_STREAM_READ:
    case GL_STREAM_COPY:
    case GL_STATIC_DRAW:
    case GL_STATIC_READ:
    case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW:
    case GL_DYNAMIC_READ:
    case GL_DYNAMIC_COPY: break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  if (size < 0) SGL_ERROR(GL_INVALID_VALUE, );
  BufferObject* o = bound(ctx, target);
  if (!o) return;
  o->data.assign(static_cast<size_t>(size), 0);
  if (data && size) std::memcpy(o->data.data(), data, static_cast<size_t>(size));
  o->usage = usage;
  o->mapped = false;
  o->access = GL_READ_WRITE;
  for_each_array(ctx, refresh, *binding(ctx, target));
}

void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const GLvoid* data) {
  SGL_OUTSIDE_BEGIN();
  BufferObject* o = bound(ctx, target);
  if (!o) return;
  if (offset < 0 || size < 0 || size_t(offset) + size_t(size) > o->data.size()) SGL_ERROR(GL_INVALID_VALUE, );
  if (o->mapped) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size) std::memcpy(o->data.data() + offset, data, static_cast<size_t>(size));
}

void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, GLvoid* data) {
  SGL_OUTSIDE_BEGIN();
  BufferObject* o = bound(ctx, target);
  if (!o) return;
  if (offset < 0 || size < 0 || size_t(offset) + size_t(size) > o->data.size()) SGL_ERROR(GL_INVALID_VALUE, );
  if (o->mapped) SGL_ERROR(GL_INVALID_OPERATION, );
  if (size) std::memcpy(data, o->data.data() + offset, static_cast<size_t>(size));
}

GLvoid* glMapBuffer(GLenum target, GLenum access) {
  SGL_OUTSIDE_BEGIN(nullptr);
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, nullptr);
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) SGL_ERROR(GL_INVALID_ENUM, nullptr);
  BufferObject* o = bound(ctx, target);
  if (!o) return nullptr;
  if (o->mapped) SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  o->mapped = true;
  o->access = access;
  o->map_offset = 0;
  o->map_length = static_cast<GLsizeiptr>(o->data.size());
  o->access_flags = access == GL_READ_ONLY    ? GL_MAP_READ_BIT
                    : access == GL_WRITE_ONLY ? GL_MAP_WRITE_BIT
                                              : GL_MAP_READ_BIT | GL_MAP_WRITE_BIT;
  return o->data.empty() ? nullptr : o->data.data();
}

// ARB_map_buffer_range (GL 3.0 section 2.9.3). The store is the buffer's own
// memory, so invalidation and unsynchronized access change nothing, and
// every write is visible at once, flushed or not.
GLvoid* glMapBufferRange(GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access) {
  SGL_OUTSIDE_BEGIN(nullptr);
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, nullptr);
  constexpr GLbitfield kAll = GL_MAP_READ_BIT | GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT |
                              GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_FLUSH_EXPLICIT_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
  if (offset < 0 || length < 0 || (access & ~kAll)) SGL_ERROR(GL_INVALID_VALUE, nullptr);
  BufferObject* o = bound(ctx, target);
  if (!o) SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  if (size_t(offset) + size_t(length) > o->data.size()) SGL_ERROR(GL_INVALID_VALUE, nullptr);
  if (!(access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT))) SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  if ((access & GL_MAP_READ_BIT) &&
      (access & (GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT)))
    SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  if ((access & GL_MAP_FLUSH_EXPLICIT_BIT) && !(access & GL_MAP_WRITE_BIT)) SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  if (o->mapped) SGL_ERROR(GL_INVALID_OPERATION, nullptr);
  o->mapped = true;
  o->access = (access & GL_MAP_READ_BIT) && (access & GL_MAP_WRITE_BIT) ? GL_READ_WRITE
              : (access & GL_MAP_READ_BIT)                              ? GL_READ_ONLY
                                                                        : GL_WRITE_ONLY;
  o->map_offset = offset;
  o->map_length = length;
  o->access_flags = access;
  return o->data.empty() ? nullptr : o->data.data() + offset;
}

void glFlushMappedBufferRange(GLenum target, GLintptr offset, GLsizeiptr length) {
  SGL_OUTSIDE_BEGIN();
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, );
  if (offset < 0 || length < 0) SGL_ERROR(GL_INVALID_VALUE, );
  BufferObject* o = bound(ctx, target);
  if (!o || !o->mapped || !(o->access_flags & GL_MAP_FLUSH_EXPLICIT_BIT)) SGL_ERROR(GL_INVALID_OPERATION, );
  if (offset + length > o->map_length) SGL_ERROR(GL_INVALID_VALUE, );
}

GLboolean glUnmapBuffer(GLenum target) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, GL_FALSE);
  BufferObject* o = bound(ctx, target);
  if (!o) return GL_FALSE;
  if (!o->mapped) SGL_ERROR(GL_INVALID_OPERATION, GL_FALSE);
  o->mapped = false;
  o->map_offset = 0;
  o->map_length = 0;
  o->access_flags = 0;
  return GL_TRUE;
}

void glGetBufferParameteriv(GLenum target, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, );
  BufferObject* o = bound(ctx, target);
  if (!o) return;
  switch (pname) {
    case GL_BUFFER_SIZE: *v = static_cast<GLint>(o->data.size()); break;
    case GL_BUFFER_USAGE: *v = static_cast<GLint>(o->usage); break;
    case GL_BUFFER_ACCESS: *v = static_cast<GLint>(o->access); break;
    case GL_BUFFER_MAPPED: *v = o->mapped ? GL_TRUE : GL_FALSE; break;
    case GL_BUFFER_ACCESS_FLAGS: *v = static_cast<GLint>(o->access_flags); break;
    case GL_BUFFER_MAP_OFFSET: *v = static_cast<GLint>(o->map_offset); break;
    case GL_BUFFER_MAP_LENGTH: *v = static_cast<GLint>(o->map_length); break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGetBufferPointerv(GLenum target, GLenum pname, GLvoid** v) {
  SGL_OUTSIDE_BEGIN();
  if (!binding(ctx, target)) SGL_ERROR(GL_INVALID_ENUM, );
  if (pname != GL_BUFFER_MAP_POINTER) SGL_ERROR(GL_INVALID_ENUM, );
  BufferObject* o = bound(ctx, target);
  if (!o) return;
  *v = (o->mapped && !o->data.empty()) ? o->data.data() + o->map_offset : nullptr;
}

}  // extern "C"
