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

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

struct GLApi {
#define GLTAPE_FN(name, ret, params, args) ret(*name) params = nullptr;
#include "gltape/gl_functions.inc"
#undef GLTAPE_FN

  // Resolves every member; returns the names the implementation lacks.
  // (A table of names and member offsets, so the thousands of members make
  // a loop, not thousands of inlined statements.)
  template <typename Resolver>
  std::vector<std::string> load(Resolver resolve) {
    std::vector<std::string> missing;
    for (const Member& m : members()) {
      void* p = reinterpret_cast<void*>(resolve(m.name));
      std::memcpy(reinterpret_cast<char*>(this) + m.offset, &p, sizeof p);
      if (!p) missing.emplace_back(m.name);
    }
    return missing;
  }

 private:
  struct Member {
    const char* name;
    size_t offset;
  };
  static const std::vector<Member>& members() {
    static const std::vector<Member> table = {
#define GLTAPE_FN(name, ret, params, args) {#name, offsetof(GLApi, name)},
#include "gltape/gl_functions.inc"
#undef GLTAPE_FN
    };
    return table;
  }
};
