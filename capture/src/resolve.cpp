// Finding the real entry points, and handing our wrappers to programs that
// look GL up themselves: dlsym (GLFW dlopens libGL), glXGetProcAddress(ARB)
// and eglGetProcAddress.
#include <dlfcn.h>

#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gltape/api_model.h"
#include "shim.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

namespace gltape::capture {

void* g_real[static_cast<size_t>(api::Fn::Count)];

namespace {

using DlsymFn = void* (*)(void*, const char*);
using DlopenFn = void* (*)(const char*, int);

// Reached from our dlsym, also while a sanitizer runtime initializes: no
// instrumentation, no guarded static (looking it up twice is harmless).
GLTAPE_NO_SANITIZE DlsymFn real_dlsym() {
  static DlsymFn fn;
  DlsymFn f = __atomic_load_n(&fn, __ATOMIC_ACQUIRE);
  if (!f) {
    void* p = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
    if (!p) p = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.2.5");
    f = reinterpret_cast<DlsymFn>(p);
    __atomic_store_n(&fn, f, __ATOMIC_RELEASE);
  }
  return f;
}

DlopenFn real_dlopen() {
  static DlopenFn fn = [] {
    void* p = dlvsym(RTLD_NEXT, "dlopen", "GLIBC_2.34");
    if (!p) p = dlvsym(RTLD_NEXT, "dlopen", "GLIBC_2.2.5");
    return reinterpret_cast<DlopenFn>(p);
  }();
  return fn;
}

// Handles of GL libraries the program opened itself (RTLD_LOCAL ones are not
// reachable through RTLD_NEXT).
std::mutex g_handles_mu;
std::vector<void*> g_handles;

void remember_handle(void* h) {
  if (!h || h == RTLD_DEFAULT || h == RTLD_NEXT) return;
  std::lock_guard<std::mutex> lock(g_handles_mu);
  for (void* x : g_handles)
    if (x == h) return;
  g_handles.push_back(h);
}

bool is_gl_library(const char* path) {
  const char* base = std::strrchr(path, '/');
  base = base ? base + 1 : path;
  return std::strncmp(base, "libGL", 5) == 0 || std::strncmp(base, "libEGL", 6) == 0 ||
         std::strncmp(base, "libOpenGL", 9) == 0;
}

// glBegin, glXSwapBuffers, eglGetDisplay: "gl"/"egl" and a capital (not glob).
GLTAPE_NO_SANITIZE bool is_gl_name(const char* name) {
  return name[0] == 'g' && name[1] == 'l' && name[2] >= 'A' && name[2] <= 'Z';
}
GLTAPE_NO_SANITIZE bool is_egl_name(const char* name) {
  return name[0] == 'e' && name[1] == 'g' && name[2] == 'l' && name[3] >= 'A' && name[3] <= 'Z';
}

// Calls from the GL implementation itself (libGL, libGLX_mesa, drivers) get
// the real symbols: only the program's own lookups are redirected to us.
bool called_from_gl_implementation(void* return_address) {
  Dl_info info;
  if (!dladdr(return_address, &info) || !info.dli_fname) return false;
  const char* base = std::strrchr(info.dli_fname, '/');
  base = base ? base + 1 : info.dli_fname;
  return std::strncmp(base, "libGL", 5) == 0 || std::strncmp(base, "libEGL", 6) == 0 ||
         std::strncmp(base, "libOpenGL", 9) == 0 || std::strstr(base, "mesa") || std::strstr(base, "_dri") ||
         std::strstr(base, "gallium") || std::strncmp(base, "libgltape-capture", 17) == 0;
}

void* own_index_wrapper(size_t index) { return g_wrapper[index]; }

void* lookup_next(const char* name) {
  DlsymFn ds = real_dlsym();
  if (!ds) return nullptr;
  void* p = ds(RTLD_NEXT, name);
  if (p) return p;
  std::vector<void*> handles;
  {
    std::lock_guard<std::mutex> lock(g_handles_mu);
    handles = g_handles;
  }
  for (void* h : handles)
    if ((p = ds(h, name))) return p;
  return nullptr;
}

std::set<std::string>* g_untraced = nullptr;  // under g_lock

void note_untraced(const char* name) {
  if (!tracing()) return;
  Recorder rec;
  if (!rec) return;
  if (!g_untraced) g_untraced = new std::set<std::string>;
  if (g_untraced->insert(name).second) rec.writer().untraced(name);
}

// A GetProcAddress result: our wrapper for a function of the model (keeping
// the real one), the real pointer otherwise.
void* substitute(const char* name, void* real) {
  if (!name) return real;
  const api::Function* fn = api::find_function(name);
  if (!fn) {
    if (real) note_untraced(name);
    return real;
  }
  size_t index = api::index_of(fn);
  if (!real) return nullptr;
  if (real == own_index_wrapper(index)) return real;
  set_real_if_unset(index, real);
  return own_index_wrapper(index);
}

}  // namespace

void* real_symbol(const char* name) {
  DlsymFn ds = real_dlsym();
  return ds ? ds(RTLD_DEFAULT, name) : nullptr;
}

void* resolve_real(size_t index) {
  if (index >= g_wrapper_count) return nullptr;
  const char* name = api::kFunctionTable[index].name;
  void* p = lookup_next(name);
  if (!p && is_gl_name(name) && std::strncmp(name, "glX", 3) != 0) {
    // Extension functions that no library exports: ask the window system.
    size_t gpa_index = static_cast<size_t>(t_thread.egl ? api::Fn::eglGetProcAddress : api::Fn::glXGetProcAddressARB);
    void* gpa = real_at(gpa_index) ? real_at(gpa_index) : lookup_next(api::kFunctionTable[gpa_index].name);
    if (gpa) p = reinterpret_cast<void* (*)(const char*)>(gpa)(name);
    if (!p) {
      size_t other = static_cast<size_t>(t_thread.egl ? api::Fn::glXGetProcAddressARB : api::Fn::eglGetProcAddress);
      void* gpa2 = real_at(other) ? real_at(other) : lookup_next(api::kFunctionTable[other].name);
      if (gpa2) p = reinterpret_cast<void* (*)(const char*)>(gpa2)(name);
    }
  }
  if (p == g_wrapper[index]) p = nullptr;
  if (p) set_real(index, p);
  return p;
}

void hook_post_glXGetProcAddress(const GLubyte* name, __GLXextFuncPtr& ret) {
  ret = reinterpret_cast<__GLXextFuncPtr>(substitute(reinterpret_cast<const char*>(name), reinterpret_cast<void*>(ret)));
}
void hook_post_glXGetProcAddressARB(const GLubyte* name, __GLXextFuncPtr& ret) {
  hook_post_glXGetProcAddress(name, ret);
}
void hook_post_eglGetProcAddress(const char* name, __eglMustCastToProperFunctionPointerType& ret) {
  ret = reinterpret_cast<__eglMustCastToProperFunctionPointerType>(substitute(name, reinterpret_cast<void*>(ret)));
}

// dlsym of a GL name: our wrapper for the functions we record (the real one
// kept), the real lookup for the others and for the GL implementation itself.
void* dlsym_gl(void* handle, const char* name, void* caller) {
  DlsymFn ds = real_dlsym();
  const api::Function* fn = api::find_function(name);
  if (!fn || called_from_gl_implementation(caller)) {
    if (handle == RTLD_NEXT) handle = RTLD_DEFAULT;  // best effort: we are not the caller
    return ds(handle, name);
  }
  size_t index = api::index_of(fn);
  void* p;
  if (handle == RTLD_DEFAULT || handle == RTLD_NEXT) {
    p = ds(RTLD_NEXT, name);
    if (!p) return own_index_wrapper(index);  // the global scope has ours
  } else {
    p = ds(handle, name);
    if (!p) return nullptr;
    remember_handle(handle);
  }
  if (p != own_index_wrapper(index)) set_real_if_unset(index, p);
  return own_index_wrapper(index);
}

}  // namespace gltape::capture



// dlsym itself. Names we do not record go to the real dlsym as a tail call
// with the caller's return address intact: glibc resolves RTLD_NEXT relative
// to the code dlsym returns to, so a call from here would mean "after the
// shim", and a library preloaded after us that looks up its own next write()
// (a sanitizer runtime, a fault injector) would get itself back. On x86-64 a
// few instructions of assembly guarantee the jump; elsewhere we rely on the
// compiler's sibling-call optimisation of the C version.
// Reached while a sanitizer runtime initializes: no instrumentation.
extern "C" GLTAPE_NO_SANITIZE __attribute__((visibility("hidden"))) void* gltape_dlsym_route(void* handle,
                                                                                              const char* name,
                                                                                              void* caller,
                                                                                              long* pass) {
  if (gltape::capture::is_gl_name(name) || gltape::capture::is_egl_name(name)) {
    *pass = 0;
    return gltape::capture::dlsym_gl(handle, name, caller);
  }
  *pass = 1;
  return reinterpret_cast<void*>(gltape::capture::real_dlsym());
}

#if defined(__x86_64__)
// dlsym(rdi = handle, rsi = name): route(handle, name, return address, &pass),
// then either return its result or jump to the real dlsym it returned.
__asm__(
    ".text\n"
    ".globl dlsym\n"
    ".type dlsym, @function\n"
    "dlsym:\n"
    "  .cfi_startproc\n"
    "  pushq %rdi\n"
    "  .cfi_adjust_cfa_offset 8\n"
    "  pushq %rsi\n"
    "  .cfi_adjust_cfa_offset 8\n"
    "  subq $8, %rsp\n"
    "  .cfi_adjust_cfa_offset 8\n"
    "  movq 24(%rsp), %rdx\n"
    "  movq %rsp, %rcx\n"
    "  call gltape_dlsym_route\n"
    "  movq (%rsp), %rcx\n"
    "  addq $8, %rsp\n"
    "  .cfi_adjust_cfa_offset -8\n"
    "  popq %rsi\n"
    "  .cfi_adjust_cfa_offset -8\n"
    "  popq %rdi\n"
    "  .cfi_adjust_cfa_offset -8\n"
    "  testq %rcx, %rcx\n"
    "  jz 1f\n"
    "  testq %rax, %rax\n"
    "  jz 1f\n"
    "  jmp *%rax\n"
    "1:\n"
    "  ret\n"
    "  .cfi_endproc\n"
    ".size dlsym, .-dlsym\n");
#else
extern "C" GLTAPE_EXPORT GLTAPE_NO_SANITIZE void* dlsym(void* handle, const char* name) {
  long pass;
  void* p = gltape_dlsym_route(handle, name, __builtin_return_address(0), &pass);
  if (!pass) return p;
  return p ? reinterpret_cast<gltape::capture::DlsymFn>(p)(handle, name) : nullptr;
}
#endif

extern "C" GLTAPE_EXPORT void* dlopen(const char* file, int flags) {
  if (file && gltape::capture::is_gl_library(file)) {
    void* h = gltape::capture::real_dlopen()(file, flags);
    gltape::capture::remember_handle(h);
    return h;
  }
  return gltape::capture::real_dlopen()(file, flags);
}
