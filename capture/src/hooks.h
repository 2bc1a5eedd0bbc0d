// Hand-written hooks that the generated wrappers call (see the HOOKS table in
// capture/gen/gen_wrappers.py for which function calls which hook, and when).
// Hooks named hook_NAME run under the writer lock after the call record;
// hook_arrays_NAME under the lock before it; hook_pre_/hook_post_/hook_after_
// unlocked before the real call, after it, and after the record.
#pragma once

#include "gltape/trace_writer.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

namespace gltape::capture {

using W = trace::TraceWriter;

// ---- GLX (hooks_wsi.cpp) ----
void hook_glXCreateContext(W& w, Display* dpy, XVisualInfo* vis, GLXContext share, Bool direct, GLXContext ret);
void hook_glXCreateNewContext(W& w, Display* dpy, GLXFBConfig config, int render_type, GLXContext share, Bool direct,
                              GLXContext ret);
void hook_glXCreateContextAttribsARB(W& w, Display* dpy, GLXFBConfig config, GLXContext share, Bool direct,
                                     const int* attribs, GLXContext ret);
void hook_glXDestroyContext(W& w, Display* dpy, GLXContext ctx);
void hook_glXMakeCurrent(W& w, Display* dpy, GLXDrawable drawable, GLXContext ctx, Bool ret);
void hook_glXMakeContextCurrent(W& w, Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx, Bool ret);
void hook_pre_glXSwapBuffers(Display* dpy, GLXDrawable drawable);
void hook_glXSwapBuffers(W& w, Display* dpy, GLXDrawable drawable);
void hook_after_glXSwapBuffers(Display* dpy, GLXDrawable drawable);
void hook_glXCreateWindow(W& w, Display* dpy, GLXFBConfig config, Window win, const int* attribs, GLXWindow ret);
void hook_glXCreatePbuffer(W& w, Display* dpy, GLXFBConfig config, const int* attribs, GLXPbuffer ret);
void hook_glXCreatePixmap(W& w, Display* dpy, GLXFBConfig config, Pixmap pixmap, const int* attribs, GLXPixmap ret);
void hook_glXCreateGLXPixmap(W& w, Display* dpy, XVisualInfo* vis, Pixmap pixmap, GLXPixmap ret);

// ---- EGL (hooks_wsi.cpp) ----
void hook_eglCreateContext(W& w, EGLDisplay dpy, EGLConfig config, EGLContext share, const EGLint* attribs,
                           EGLContext ret);
void hook_eglDestroyContext(W& w, EGLDisplay dpy, EGLContext ctx, EGLBoolean ret);
void hook_eglMakeCurrent(W& w, EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx, EGLBoolean ret);
void hook_pre_eglSwapBuffers(EGLDisplay dpy, EGLSurface surface);
void hook_eglSwapBuffers(W& w, EGLDisplay dpy, EGLSurface surface, EGLBoolean ret);
void hook_after_eglSwapBuffers(EGLDisplay dpy, EGLSurface surface, EGLBoolean ret);

// ---- single-buffered frame ends (hooks_wsi.cpp) ----
void hook_pre_glFinish();
void hook_glFinish(W& w);
void hook_after_glFinish();
void hook_pre_glFlush();
void hook_glFlush(W& w);
void hook_after_glFlush();

void hook_glViewport(W& w, GLint x, GLint y, GLsizei width, GLsizei height);

// ---- entry points (resolve.cpp) ----
void hook_post_glXGetProcAddress(const GLubyte* name, __GLXextFuncPtr& ret);
void hook_post_glXGetProcAddressARB(const GLubyte* name, __GLXextFuncPtr& ret);
void hook_post_eglGetProcAddress(const char* name, __eglMustCastToProperFunctionPointerType& ret);

// ---- GL state (hooks_gl.cpp) ----
void hook_glPixelStorei(W& w, GLenum pname, GLint param);
void hook_glPixelStoref(W& w, GLenum pname, GLfloat param);
void hook_glPushClientAttrib(W& w, GLbitfield mask);
void hook_glPopClientAttrib(W& w);
void hook_glBindBuffer(W& w, GLenum target, GLuint buffer);
void hook_glBindBufferARB(W& w, GLenum target, GLuint buffer);
void hook_glDeleteBuffers(W& w, GLsizei n, const GLuint* buffers);
void hook_glDeleteBuffersARB(W& w, GLsizei n, const GLuint* buffers);
void hook_glEnableClientState(W& w, GLenum array);
void hook_glDisableClientState(W& w, GLenum array);
void hook_glEnable(W& w, GLenum cap);
void hook_glDisable(W& w, GLenum cap);
void hook_glClientActiveTexture(W& w, GLenum texture);
void hook_glClientActiveTextureARB(W& w, GLenum texture);
void hook_glVertexPointer(W& w, GLint size, GLenum type, GLsizei stride, const void* pointer);
void hook_glNormalPointer(W& w, GLenum type, GLsizei stride, const void* pointer);
void hook_glColorPointer(W& w, GLint size, GLenum type, GLsizei stride, const void* pointer);
void hook_glIndexPointer(W& w, GLenum type, GLsizei stride, const void* pointer);
void hook_glTexCoordPointer(W& w, GLint size, GLenum type, GLsizei stride, const void* pointer);
void hook_glEdgeFlagPointer(W& w, GLsizei stride, const void* pointer);
void hook_glFogCoordPointer(W& w, GLenum type, GLsizei stride, const void* pointer);
void hook_glFogCoordPointerEXT(W& w, GLenum type, GLsizei stride, const void* pointer);
void hook_glSecondaryColorPointer(W& w, GLint size, GLenum type, GLsizei stride, const void* pointer);
void hook_glSecondaryColorPointerEXT(W& w, GLint size, GLenum type, GLsizei stride, const void* pointer);
void hook_glVertexPointerEXT(W& w, GLint size, GLenum type, GLsizei stride, GLsizei count, const void* pointer);
void hook_glNormalPointerEXT(W& w, GLenum type, GLsizei stride, GLsizei count, const void* pointer);
void hook_glVertexAttribPointer(W& w, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                const void* pointer);
void hook_glEnableVertexAttribArray(W& w, GLuint index);
void hook_glDisableVertexAttribArray(W& w, GLuint index);
void hook_glVertexAttribPointerARB(W& w, GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride,
                                   const void* pointer);
void hook_glEnableVertexAttribArrayARB(W& w, GLuint index);
void hook_glDisableVertexAttribArrayARB(W& w, GLuint index);
void hook_glColorPointerEXT(W& w, GLint size, GLenum type, GLsizei stride, GLsizei count, const void* pointer);
void hook_glIndexPointerEXT(W& w, GLenum type, GLsizei stride, GLsizei count, const void* pointer);
void hook_glTexCoordPointerEXT(W& w, GLint size, GLenum type, GLsizei stride, GLsizei count, const void* pointer);
void hook_glEdgeFlagPointerEXT(W& w, GLsizei stride, GLsizei count, const GLboolean* pointer);
void hook_glInterleavedArrays(W& w, GLenum format, GLsizei stride, const void* pointer);
void hook_glBegin(W& w, GLenum mode);
void hook_glEnd(W& w);

// ---- client arrays read by draws (hooks_gl.cpp) ----
void hook_arrays_glDrawArrays(W& w, GLenum mode, GLint first, GLsizei count);
void hook_arrays_glDrawArraysEXT(W& w, GLenum mode, GLint first, GLsizei count);
void hook_arrays_glDrawElements(W& w, GLenum mode, GLsizei count, GLenum type, const void* indices);
void hook_arrays_glDrawRangeElements(W& w, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                     const void* indices);
void hook_arrays_glDrawRangeElementsEXT(W& w, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                        const void* indices);
void hook_arrays_glArrayElement(W& w, GLint i);
void hook_arrays_glArrayElementEXT(W& w, GLint i);
void hook_arrays_glMultiDrawArrays(W& w, GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount);
void hook_arrays_glMultiDrawArraysEXT(W& w, GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount);
void hook_arrays_glMultiDrawElements(W& w, GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                     GLsizei drawcount);
void hook_arrays_glMultiDrawElementsEXT(W& w, GLenum mode, const GLsizei* count, GLenum type,
                                        const void* const* indices, GLsizei drawcount);
void hook_arrays_glMultiModeDrawArraysIBM(W& w, const GLenum* mode, const GLint* first, const GLsizei* count,
                                          GLsizei primcount, GLint modestride);
void hook_arrays_glMultiModeDrawElementsIBM(W& w, const GLenum* mode, const GLsizei* count, GLenum type,
                                            const void* const* indices, GLsizei primcount, GLint modestride);

// ---- select / feedback, mapped buffers (hooks_gl.cpp) ----
void hook_glSelectBuffer(W& w, GLsizei size, GLuint* buffer);
void hook_glFeedbackBuffer(W& w, GLsizei size, GLenum type, GLfloat* buffer);
void hook_glRenderMode(W& w, GLenum mode, GLint ret);
void hook_glMapBuffer(W& w, GLenum target, GLenum access, void* ret);
void hook_glMapBufferARB(W& w, GLenum target, GLenum access, void* ret);
void hook_glMapBufferRange(W& w, GLenum target, GLintptr offset, GLsizeiptr length, GLbitfield access, void* ret);
void hook_glFlushMappedBufferRange(W& w, GLenum target, GLintptr offset, GLsizeiptr length);
void hook_pre_glUnmapBuffer(GLenum target);
void hook_pre_glUnmapBufferARB(GLenum target);
void hook_glUnmapBuffer(W& w, GLenum target, GLboolean ret);
void hook_glUnmapBufferARB(W& w, GLenum target, GLboolean ret);

}  // namespace gltape::capture
