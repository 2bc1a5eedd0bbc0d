// Part 3's GL functions (raster position, bitmaps, pixel path, accumulation,
// selection/feedback, evaluators, buffer objects, queries) as a third table
// beside GLApi, resolved for libsoftgl and for Mesa's libOSMesa alike.
//
//   const GLApi3& g3 = gl3_for(gl);  // inside a SceneFn
#pragma once
#include "gl_api.h"

#define SGL_TEST_GL3_FUNCTIONS(X)                                                                       \
  X(glRasterPos2f) X(glRasterPos2i) X(glRasterPos3f) X(glWindowPos2i) X(glBitmap) X(glDrawPixels)     \
  X(glCopyPixels) X(glPixelZoom) X(glPixelTransferf) X(glPixelMapfv) X(glAccum) X(glClearAccum)       \
  X(glRenderMode) X(glSelectBuffer) X(glFeedbackBuffer) X(glPassThrough) X(glInitNames) X(glPushName) \
  X(glPopName) X(glLoadName) X(glMap1f) X(glMap2f) X(glMapGrid1f) X(glMapGrid2f) X(glEvalMesh1)       \
  X(glEvalMesh2) X(glEvalCoord1f) X(glEvalCoord2f) X(glGenBuffers) X(glBindBuffer) X(glBufferData)    \
  X(glDeleteBuffers) X(glGenQueries) X(glBeginQuery) X(glEndQuery) X(glGetQueryObjectuiv)             \
  X(glNormal3f) X(glGetFloatv) X(glGetBooleanv) X(glGenFramebuffersEXT) X(glBindFramebufferEXT)          \
  X(glFramebufferTexture2DEXT) X(glCheckFramebufferStatusEXT) X(glGenRenderbuffersEXT)                \
  X(glBindRenderbufferEXT) X(glRenderbufferStorageEXT) X(glFramebufferRenderbufferEXT)                \
  X(glDeleteFramebuffersEXT) X(glGenTextures) X(glBindTexture) X(glTexImage2D) X(glTexParameteri)     \
  X(glTexCoord2f)

struct GLApi3 {
#define SGL_TEST_MEMBER(name) decltype(&::name) name = nullptr;
  SGL_TEST_GL3_FUNCTIONS(SGL_TEST_MEMBER)
#undef SGL_TEST_MEMBER
  template <typename Resolver>
  std::string load(Resolver resolve) {
    std::string missing;
#define SGL_TEST_LOAD(name)                                   \
  name = reinterpret_cast<decltype(&::name)>(resolve(#name)); \
  if (!name && missing.empty()) missing = #name;
    SGL_TEST_GL3_FUNCTIONS(SGL_TEST_LOAD)
#undef SGL_TEST_LOAD
    return missing;
  }
};

// The part 3 table of the implementation whose GLApi is gl.
const GLApi3& gl3_for(const GLApi& gl);
