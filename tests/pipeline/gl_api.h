// A table of every GL function of the API model (gltape/gl_functions.inc,
// generated from gl.xml), so that scene code is written once and run on
// libsoftgl (softgl_get_proc_address) and on Mesa's libOSMesa
// (OSMesaGetProcAddress of a dlopen'ed RTLD_LOCAL|RTLD_DEEPBIND handle).
// A function the implementation lacks stays null.
#pragma once
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>
#include <vector>

struct GLApi {
#define GLTAPE_FN(name, ret, params, args) ret(*name) params = nullptr;
#include "gltape/gl_functions.inc"
#undef GLTAPE_FN

  // Resolves every member; returns the names the implementation lacks.
  template <typename Resolver>
  std::vector<std::string> load(Resolver resolve) {
    std::vector<std::string> missing;
#define GLTAPE_FN(name, ret, params, args)                \
  name = reinterpret_cast<ret(*) params>(resolve(#name)); \
  if (!name) missing.push_back(#name);
#include "gltape/gl_functions.inc"
#undef GLTAPE_FN
    return missing;
  }
};
