// A table of GL function pointers, so that scene code is written once and
// run on libsoftgl (softgl_get_proc_address) and on Mesa's libOSMesa
// (OSMesaGetProcAddress of a dlopen'ed RTLD_LOCAL|RTLD_DEEPBIND handle).
#pragma once
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

#define SGL_TEST_GL_FUNCTIONS(X) \
  X(glAlphaFunc) X(glBegin) X(glBlendColor) X(glBlendEquation) X(glBlendFunc) X(glBlendFuncSeparate) \
  X(glClear) X(glClearColor) X(glClearDepth) X(glClearStencil) X(glClipPlane) X(glColor3f) \
  X(glColor3fv) X(glColor3ub) X(glColor4f) X(glColor4ub) X(glColorMask) X(glColorMaterial) \
  X(glColorPointer) X(glCullFace) X(glDepthFunc) X(glDepthMask) X(glDepthRange) X(glDisable) \
  X(glDisableClientState) X(glDrawArrays) X(glDrawElements) X(glDrawBuffer) X(glEdgeFlag) X(glEnable) \
  X(glEnableClientState) X(glEnd) X(glFinish) X(glFrontFace) X(glFrustum) X(glGetError) \
  X(glGetIntegerv) X(glGetFloatv) X(glGetString) X(glLightModelfv) X(glLightModeli) X(glLightf) \
  X(glLightfv) X(glLineStipple) X(glLineWidth) X(glLoadIdentity) X(glLogicOp) X(glMaterialf) \
  X(glMaterialfv) X(glMatrixMode) X(glMultMatrixf) X(glNormal3f) X(glNormalPointer) X(glOrtho) \
  X(glPointSize) X(glPolygonMode) X(glPolygonOffset) X(glPolygonStipple) X(glPopMatrix) \
  X(glPushMatrix) X(glReadBuffer) X(glReadPixels) X(glRectf) X(glRotatef) X(glScalef) X(glScissor) \
  X(glShadeModel) X(glStencilFunc) X(glStencilMask) X(glStencilOp) X(glTranslatef) X(glVertex2f) \
  X(glVertex3f) X(glVertex3fv) X(glVertexPointer) X(glViewport) X(glSecondaryColor3f) \
  X(glLightModelf) X(glPushAttrib) X(glPopAttrib) X(glPixelStorei)

struct GLApi {
#define SGL_TEST_MEMBER(name) decltype(&::name) name = nullptr;
  SGL_TEST_GL_FUNCTIONS(SGL_TEST_MEMBER)
#undef SGL_TEST_MEMBER

  // Resolves every member; returns the first missing name ("" if none).
  template <typename Resolver>
  std::string load(Resolver resolve) {
    std::string missing;
#define SGL_TEST_LOAD(name)                                               \
  name = reinterpret_cast<decltype(&::name)>(resolve(#name));             \
  if (!name && missing.empty()) missing = #name;
    SGL_TEST_GL_FUNCTIONS(SGL_TEST_LOAD)
#undef SGL_TEST_LOAD
    return missing;
  }
};
