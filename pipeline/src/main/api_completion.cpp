// The entry points of the API model (format/gen/glapi.py) that no stage
// owns: GL 1.3 glSampleCoverage (state only: the framebuffer is single
// sample), EXT_compiled_vertex_array (glLockArraysEXT/glUnlockArraysEXT: a
// hint, nothing is cached) and the EXT_vertex_array pointer functions with
// their extra count argument. Pure aliases of core functions (ARB
// multitexture, EXT_secondary_color, ...) are listed in entry_points_part3.inc.
#include "main/context.h"
#include "main/display_list.h"

using namespace sgl;


extern "C" {

void glSampleCoverage(GLclampf value, GLboolean invert) {
  SGL_DLIST(glSampleCoverage(value, invert));
  SGL_OUTSIDE_BEGIN();
  ctx->multisample.coverage_value = clamp01(value);
  ctx->multisample.coverage_invert = invert != GL_FALSE;
}

// Locked ranges: GL_INVALID_VALUE for a negative first or a count < 1,
// GL_INVALID_OPERATION when already locked / not locked.

void glLockArraysEXT(GLint first, GLsizei count) {
  SGL_OUTSIDE_BEGIN();
  if (first < 0 || count <= 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (ctx->p3.arrays_locked) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->p3.arrays_locked = true;
}

void glUnlockArraysEXT(void) {
  SGL_OUTSIDE_BEGIN();
  if (!ctx->p3.arrays_locked) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->p3.arrays_locked = false;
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
