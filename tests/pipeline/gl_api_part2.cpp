#include "gl_api_part2.h"

#include <dlfcn.h>
#include <softgl/osmesa.h>
#include <softgl/softgl.h>

#include <stdexcept>

#include "backend.h"

const GLApi2& gl2_for(const GLApi& gl) {
  static const GLApi2 soft = [] {
    GLApi2 t;
    std::string missing = t.load([](const char* n) { return softgl_get_proc_address(n); });
    if (!missing.empty()) throw std::runtime_error("softgl lacks " + missing);
    return t;
  }();
  if (&gl == &soft_backend().gl) return soft;
  static const GLApi2 mesa = [] {
    GLApi2 t;
    // the same handle backend.cpp opened (dlopen reference-counts it)
#if defined(__SANITIZE_ADDRESS__)
    void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);  // sanitizers refuse RTLD_DEEPBIND (backend.cpp)
#else
    void* h = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
#endif
    if (!h) throw std::runtime_error("libOSMesa.so.8");
    auto gpa = reinterpret_cast<OSMESAproc (*)(const char*)>(dlsym(h, "OSMesaGetProcAddress"));
    std::string missing = t.load([gpa](const char* n) { return reinterpret_cast<void*>(gpa(n)); });
    if (!missing.empty()) throw std::runtime_error("libOSMesa lacks " + missing);
    return t;
  }();
  return mesa;
}
