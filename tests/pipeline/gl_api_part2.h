// Part 2's GL functions (textures, texture environment, texgen, fog, display
// lists, multitexture) as a second table beside gl_api.h's GLApi, resolved
// for libsoftgl and for Mesa's libOSMesa the same way.
//
//   const GLApi2& g2 = gl2_for(gl);  // inside a SceneFn
#pragma once
#include "gl_api.h"

#define SGL_TEST_GL2_FUNCTIONS(X)                                                                           \
  X(glGenTextures) X(glDeleteTextures) X(glBindTexture) X(glIsTexture) X(glTexImage1D) X(glTexImage2D)    \
  X(glTexImage3D) X(glTexSubImage2D) X(glCopyTexImage2D) X(glCopyTexSubImage2D) X(glTexParameteri)        \
  X(glTexParameterf) X(glTexParameterfv) X(glGetTexImage) X(glGetTexParameteriv)                          \
  X(glGetTexLevelParameteriv) X(glTexEnvi) X(glTexEnvf) X(glTexEnvfv) X(glGetTexEnviv) X(glTexGeni)       \
  X(glTexGenfv) X(glFogi) X(glFogf) X(glFogfv) X(glNewList) X(glEndList) X(glCallList) X(glCallLists)     \
  X(glGenLists) X(glDeleteLists) X(glIsList) X(glListBase) X(glActiveTexture) X(glMultiTexCoord2f)        \
  X(glTexCoord1f) X(glTexCoord2f) X(glTexCoord3f) X(glTexCoord4f) X(glFogCoordf) X(glNormal3fv) X(glColor4fv) X(glMaterialf)

struct GLApi2 {
#define SGL_TEST_MEMBER(name) decltype(&::name) name = nullptr;
  SGL_TEST_GL2_FUNCTIONS(SGL_TEST_MEMBER)
#undef SGL_TEST_MEMBER
  template <typename Resolver>
  std::string load(Resolver resolve) {
    std::string missing;
#define SGL_TEST_LOAD(name)                                   \
  name = reinterpret_cast<decltype(&::name)>(resolve(#name)); \
  if (!name && missing.empty()) missing = #name;
    SGL_TEST_GL2_FUNCTIONS(SGL_TEST_LOAD)
#undef SGL_TEST_LOAD
    return missing;
  }
};

// The part 2 table of the implementation whose GLApi is gl.
const GLApi2& gl2_for(const GLApi& gl);
