// Display lists (GL 1.5 section 5.4): glNewList/glEndList, glCallList(s),
// glGenLists/glDeleteLists/glIsList/glListBase.
//
// A list is a vector of closures, each holding copies of one command's
// arguments (pointer arguments copied, images unpacked, client arrays
// dereferenced at compile time). Every listable entry point starts with one
// of the hooks below; while a list is being compiled (and no list is
// executing) the hook records the call and returns, executing it first in
// GL_COMPILE_AND_EXECUTE mode. Commands the spec executes immediately
// (glGen*, glIsList, glGet*, glFlush, client state, glReadPixels, ...) have
// no hook.
//
//   void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
//     SGL_DLIST(glTranslatef(x, y, z));
//     SGL_OUTSIDE_BEGIN();
//     ...
//   void glLightfv(GLenum l, GLenum p, const GLfloat* v) {
//     SGL_DLIST_COPY(GLfloat, v, light_param_count(p), glLightfv(l, p, dl_data_));
#pragma once
#include <functional>
#include <vector>

#include "main/context.h"

namespace sgl {

inline bool dlist_active(const Context* ctx) { return ctx->lists.compiling && ctx->lists.executing == 0; }

// Appends fn to the list being compiled; runs it too in COMPILE_AND_EXECUTE.
void dlist_record(Context* ctx, std::function<void()> fn);

// Appends fn to the list being compiled, for when the list runs only (not now
// in COMPILE_AND_EXECUTE).
void dlist_record_for_execution(Context* ctx, std::function<void()> fn);

// Runs list `name` (no-op if undefined), honouring the nesting limit.
void call_list(Context* ctx, GLuint name);

// glPolygonStipple while compiling: copies the mask with the unpack state of
// compile time. Returns true when the call was recorded.
bool dlist_compile_polygon_stipple(const GLubyte* mask);

}  // namespace sgl

#define SGL_DLIST(call)                                 \
  do {                                                  \
    ::sgl::Context* dl_ctx_ = ::sgl::current_context(); \
    if (dl_ctx_ && ::sgl::dlist_active(dl_ctx_)) {      \
      ::sgl::dlist_record(dl_ctx_, [=]() { call; });    \
      return;                                           \
    }                                                   \
  } while (0)

// Like SGL_DLIST, but copies `count` elements of type T from ptr; the
// recorded call sees them as `dl_data_` (null when ptr was null).
#define SGL_DLIST_COPY(T, ptr, count, call)                       \
  do {                                                            \
    ::sgl::Context* dl_ctx_ = ::sgl::current_context();           \
    if (dl_ctx_ && ::sgl::dlist_active(dl_ctx_)) {                \
      std::vector<T> dl_copy_;                                    \
      if (ptr) dl_copy_.assign((ptr), (ptr) + (count));           \
      const bool dl_null_ = !(ptr);                               \
      ::sgl::dlist_record(dl_ctx_, [=]() {                        \
        const T* dl_data_ = dl_null_ ? nullptr : dl_copy_.data(); \
        call;                                                     \
      });                                                         \
      return;                                                     \
    }                                                             \
  } while (0)
