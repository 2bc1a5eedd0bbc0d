// Display lists: see display_list.h.
#include "main/display_list.h"

#include <cstring>

namespace sgl {

void dlist_record(Context* ctx, std::function<void()> fn) {
  ListState& L = ctx->lists;
  L.compiling->commands.push_back(fn);
  if (L.mode == GL_COMPILE_AND_EXECUTE) {
    ++L.executing;
    fn();
    --L.executing;
  }
}

void dlist_record_for_execution(Context* ctx, std::function<void()> fn) {
  ctx->lists.compiling->commands.push_back(std::move(fn));
}

void call_list(Context* ctx, GLuint name) {
  ListState& L = ctx->lists;
  if (L.call_depth >= kMaxListNesting) return;  // GL_MAX_LIST_NESTING: deeper calls are ignored
  auto it = L.lists.find(name);
  if (it == L.lists.end()) return;
  std::shared_ptr<DisplayList> list = it->second;  // survives glDeleteLists from inside the list
  ++L.call_depth;
  ++L.executing;
  for (const auto& cmd : list->commands) cmd();
  --L.executing;
  --L.call_depth;
}

bool dlist_compile_polygon_stipple(const GLubyte* mask) {
  Context* ctx = current_context();
  if (!ctx || !dlist_active(ctx)) return false;
  const PixelStore ps = ctx->pixel_store.unpack;
  size_t row_len = ps.row_length > 0 ? size_t(ps.row_length) : 32;
  size_t a = size_t(ps.alignment);
  size_t row_bytes = ((row_len + 7) / 8 + a - 1) / a * a;
  size_t n = (size_t(ps.skip_rows) + 31) * row_bytes + (size_t(ps.skip_pixels) + 32 + 7) / 8;
  std::vector<GLubyte> copy;
  if (mask) copy.assign(mask, mask + n);
  dlist_record(ctx, [ps, copy]() {
    Context* c = current_context();
    if (!c || copy.empty()) return;
    PixelStore saved = c->pixel_store.unpack;
    c->pixel_store.unpack = ps;
    glPolygonStipple(copy.data());
    c->pixel_store.unpack = saved;
  });
  return true;
}

}  // namespace sgl

using namespace sgl;

namespace {

// Offset k of glCallLists' array as an integer (GL 1.5 table 5.2).
bool list_offset(GLenum type, const void* lists, GLsizei k, GLint* out) {
  const uint8_t* b = static_cast<const uint8_t*>(lists);
  switch (type) {
    case GL_BYTE: *out = static_cast<const GLbyte*>(lists)[k]; return true;
    case GL_UNSIGNED_BYTE: *out = b[k]; return true;
    case GL_SHORT: *out = static_cast<const GLshort*>(lists)[k]; return true;
    case GL_UNSIGNED_SHORT: *out = static_cast<const GLushort*>(lists)[k]; return true;
    case GL_INT: *out = static_cast<const GLint*>(lists)[k]; return true;
    case GL_UNSIGNED_INT: *out = GLint(static_cast<const GLuint*>(lists)[k]); return true;
    case GL_FLOAT: *out = GLint(static_cast<const GLfloat*>(lists)[k]); return true;
    case GL_2_BYTES: *out = (b[2 * k] << 8) | b[2 * k + 1]; return true;
    case GL_3_BYTES: *out = (b[3 * k] << 16) | (b[3 * k + 1] << 8) | b[3 * k + 2]; return true;
    case GL_4_BYTES:
      *out = GLint((uint32_t(b[4 * k]) << 24) | (b[4 * k + 1] << 16) | (b[4 * k + 2] << 8) | b[4 * k + 3]);
      return true;
    default: return false;
  }
}

void call_offsets(Context* ctx, const std::vector<GLint>& offsets) {
  for (GLint o : offsets) call_list(ctx, GLuint(GLint(ctx->lists.base) + o));
}

}  // namespace

extern "C" {

void glNewList(GLuint list, GLenum mode) {
  SGL_OUTSIDE_BEGIN();
  if (list == 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) SGL_ERROR(GL_INVALID_ENUM, );
  if (ctx->lists.compiling) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->lists.compiling = std::make_shared<DisplayList>();
  ctx->lists.compiling_name = list;
  ctx->lists.mode = mode;
}

void glEndList(void) {
  SGL_GET_CTX();
  ListState& L = ctx->lists;
  if (!L.compiling || L.executing) SGL_ERROR(GL_INVALID_OPERATION, );
  if (ctx->in_begin && L.mode == GL_COMPILE_AND_EXECUTE) SGL_ERROR(GL_INVALID_OPERATION, );
  L.lists[L.compiling_name] = std::move(L.compiling);  // replaces the old definition only now
  L.compiling = nullptr;
  L.compiling_name = 0;
  L.mode = 0;
}

void glCallList(GLuint list) {
  SGL_DLIST(glCallList(list));
  SGL_GET_CTX();
  call_list(ctx, list);
}

void glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  SGL_GET_CTX();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  std::vector<GLint> offsets(static_cast<size_t>(n));
  for (GLsizei k = 0; k < n; ++k)
    if (!list_offset(type, lists, k, &offsets[k])) SGL_ERROR(GL_INVALID_ENUM, );
  if (n > 0 && !lists) return;
  if (dlist_active(ctx)) {  // the base applies when the list runs
    dlist_record(ctx, [offsets]() {
      if (Context* c = current_context()) call_offsets(c, offsets);
    });
    return;
  }
  call_offsets(ctx, offsets);
}

void glListBase(GLuint base) {
  SGL_DLIST(glListBase(base));
  SGL_OUTSIDE_BEGIN();
  ctx->lists.base = base;
}

GLuint glGenLists(GLsizei range) {
  SGL_OUTSIDE_BEGIN(0);
  if (range < 0) SGL_ERROR(GL_INVALID_VALUE, 0);
  if (range == 0) return 0;
  auto& lists = ctx->lists.lists;
  if (!objects_fit(lists.size(), range)) SGL_ERROR(GL_OUT_OF_MEMORY, 0);
  // The names after the highest one in use, as Mesa gives them (and in
  // constant time: a program making thousands of lists one by one, as
  // xscreensaver's pipes does, made the search from 1 quadratic); only when
  // they would pass 2^32 - 1, the first free block from 1.
  GLuint first = lists.empty() ? 1 : lists.rbegin()->first + 1;
  if (first == 0 || first + GLuint(range - 1) < first) {
    first = 1;
    for (;;) {
      GLuint end = first + GLuint(range);
      if (end < first) return 0;  // no contiguous block left
      auto it = lists.lower_bound(first);
      if (it == lists.end() || it->first >= end) break;
      first = it->first + 1;
    }
  }
  for (GLuint i = 0; i < GLuint(range); ++i) lists[first + i] = std::make_shared<DisplayList>();
  return first;
}

void glDeleteLists(GLuint list, GLsizei range) {
  SGL_OUTSIDE_BEGIN();
  if (range < 0) SGL_ERROR(GL_INVALID_VALUE, );
  auto& lists = ctx->lists.lists;
  for (auto it = lists.lower_bound(list); it != lists.end() && it->first - list < GLuint(range);) it = lists.erase(it);
}

GLboolean glIsList(GLuint list) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return ctx->lists.lists.count(list) ? GL_TRUE : GL_FALSE;
}

}  // extern "C"
