// Finding the real entry points, and handing our wrappers to programs that
// look GL up themselves: dlsym (GLFW dlopens libGL), glXGetProcAddress(ARB)
// and eglGetProcAddress. Functions outside the model get a trampoline that
// reports them (one Untraced record) at their first call.
#include <dlfcn.h>
#include <errno.h>
#include <link.h>

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "gltape/api_model.h"
#include "shim.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

namespace gltape::capture {

void* g_real[static_cast<size_t>(api::Fn::Count)];

}  // namespace gltape::capture

// ---- trampolines for functions outside the model ----
//
// A lookup of a name outside the model used to write its Untraced record at
// once: a GLEW program that looks up 700 names reported 700 functions it
// never called. Such a name is now handed back as trampoline i of a fixed
// pool in .text (x86-64, 16 bytes each, no code made at run time):
//
//   stub i:  jmp *gltape_tramp_target[i](%rip)
//            movw $i, %r11w           <- where gltape_tramp_target[i] first points
//            jmp gltape_tramp_enter
//
// gltape_tramp_enter saves every argument register (rdi, rsi, rdx, rcx, r8,
// r9, xmm0-7, rax for varargs' vector count, r10), calls
// gltape_tramp_first_call(i), which writes the Untraced record under the
// writer lock and points gltape_tramp_target[i] at the real function,
// restores the registers and the stack as the caller left them and jumps
// there: the real function returns straight to the caller. Later calls take
// only the first jump. r11 is free at a call (neither an argument nor
// preserved). Elsewhere than x86-64, lookups report at once, as before.
namespace gltape::capture {
namespace {
constexpr uint32_t kTrampolines = 8192;
constexpr uintptr_t kStubBytes = 16;
constexpr uintptr_t kStubSecondHalf = 6;  // after the 6-byte indirect jump

struct Trampoline {
  // Written under g_tramp_mu before the trampoline is handed out (real last,
  // with release), read by the first call: accessed atomically.
  void* real;
  const char* name;
  uint32_t group;  // the name's first trampoline: a name is reported once
};
Trampoline g_tramps[kTrampolines];
std::atomic<bool> g_tramp_reported[kTrampolines];
std::mutex g_tramp_mu;
uint32_t g_tramp_count = 0;                                   // under g_tramp_mu
std::map<std::string, std::vector<uint32_t>>* g_tramp_names;  // under g_tramp_mu; never freed
}  // namespace
}  // namespace gltape::capture

extern "C" {
__attribute__((visibility("hidden"))) void* gltape_tramp_target[gltape::capture::kTrampolines];
__attribute__((visibility("hidden"))) extern const unsigned char gltape_tramp_base[];
__attribute__((visibility("hidden"))) extern const unsigned char gltape_tramp_end[];
__attribute__((visibility("hidden"))) void* gltape_tramp_first_call(uint32_t i);
}

#if defined(__x86_64__)
__asm__(
    ".pushsection .text\n"
    ".balign 16\n"
    ".globl gltape_tramp_base\n"
    ".hidden gltape_tramp_base\n"
    "gltape_tramp_base:\n"
    ".set gltape_tramp_i, 0\n"
    ".rept 8192\n"  // kTrampolines
    "  jmp *gltape_tramp_target+8*gltape_tramp_i(%rip)\n"
    "  movw $gltape_tramp_i, %r11w\n"
    "  jmp gltape_tramp_enter\n"
    "  .balign 16, 0xcc\n"
    "  .set gltape_tramp_i, gltape_tramp_i+1\n"
    ".endr\n"
    ".globl gltape_tramp_end\n"
    ".hidden gltape_tramp_end\n"
    "gltape_tramp_end:\n"
    ".type gltape_tramp_enter, @function\n"
    "gltape_tramp_enter:\n"
    "  .cfi_startproc\n"
    "  pushq %rbp\n"
    "  .cfi_adjust_cfa_offset 8\n"
    "  .cfi_rel_offset %rbp, 0\n"
    "  movq %rsp, %rbp\n"
    "  .cfi_def_cfa_register %rbp\n"
    "  andq $-16, %rsp\n"
    "  subq $192, %rsp\n"
    "  movq %rdi, 0(%rsp)\n"
    "  movq %rsi, 8(%rsp)\n"
    "  movq %rdx, 16(%rsp)\n"
    "  movq %rcx, 24(%rsp)\n"
    "  movq %r8, 32(%rsp)\n"
    "  movq %r9, 40(%rsp)\n"
    "  movq %rax, 48(%rsp)\n"
    "  movq %r10, 56(%rsp)\n"
    "  movaps %xmm0, 64(%rsp)\n"
    "  movaps %xmm1, 80(%rsp)\n"
    "  movaps %xmm2, 96(%rsp)\n"
    "  movaps %xmm3, 112(%rsp)\n"
    "  movaps %xmm4, 128(%rsp)\n"
    "  movaps %xmm5, 144(%rsp)\n"
    "  movaps %xmm6, 160(%rsp)\n"
    "  movaps %xmm7, 176(%rsp)\n"
    "  movzwl %r11w, %edi\n"
    "  call gltape_tramp_first_call\n"
    "  movq %rax, %r11\n"
    "  movq 0(%rsp), %rdi\n"
    "  movq 8(%rsp), %rsi\n"
    "  movq 16(%rsp), %rdx\n"
    "  movq 24(%rsp), %rcx\n"
    "  movq 32(%rsp), %r8\n"
    "  movq 40(%rsp), %r9\n"
    "  movq 48(%rsp), %rax\n"
    "  movq 56(%rsp), %r10\n"
    "  movaps 64(%rsp), %xmm0\n"
    "  movaps 80(%rsp), %xmm1\n"
    "  movaps 96(%rsp), %xmm2\n"
    "  movaps 112(%rsp), %xmm3\n"
    "  movaps 128(%rsp), %xmm4\n"
    "  movaps 144(%rsp), %xmm5\n"
    "  movaps 160(%rsp), %xmm6\n"
    "  movaps 176(%rsp), %xmm7\n"
    "  movq %rbp, %rsp\n"
    "  popq %rbp\n"
    "  .cfi_def_cfa %rsp, 8\n"
    "  .cfi_restore %rbp\n"
    "  jmp *%r11\n"
    "  .cfi_endproc\n"
    ".size gltape_tramp_enter, .-gltape_tramp_enter\n"
    ".popsection\n");
#endif

namespace gltape::capture {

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

// True when the 16-byte stubs assembled as laid out above.
bool trampolines_usable() {
#if defined(__x86_64__)
  return reinterpret_cast<uintptr_t>(gltape_tramp_end) - reinterpret_cast<uintptr_t>(gltape_tramp_base) ==
         kTrampolines * kStubBytes;
#else
  return false;
#endif
}

// The pointer to hand back for `real`, a function outside the model named
// `name`: its trampoline (the same one for the same name and function), or,
// with the pool used up, `real` itself and the name reported now.
void* trampoline_for(const char* name, void* real) {
  if (!real) return nullptr;
  if (!tracing()) return real;  // nothing is recorded (GLTAPE_DISABLE, or the trace is closed)
  bool report_now = true;
  if (trampolines_usable()) {
    std::lock_guard<std::mutex> lock(g_tramp_mu);
    if (!g_tramp_names) g_tramp_names = new std::map<std::string, std::vector<uint32_t>>;
    auto [it, fresh] = g_tramp_names->try_emplace(name);
    for (uint32_t i : it->second)
      if (__atomic_load_n(&g_tramps[i].real, __ATOMIC_RELAXED) == real)
        return const_cast<unsigned char*>(gltape_tramp_base) + i * kStubBytes;
    if (g_tramp_count < kTrampolines) {
      uint32_t i = g_tramp_count++;
      Trampoline& t = g_tramps[i];
      __atomic_store_n(&t.name, it->first.c_str(), __ATOMIC_RELAXED);
      __atomic_store_n(&t.group, it->second.empty() ? i : it->second.front(), __ATOMIC_RELAXED);
      it->second.push_back(i);
      unsigned char* stub = const_cast<unsigned char*>(gltape_tramp_base) + i * kStubBytes;
      __atomic_store_n(&gltape_tramp_target[i], static_cast<void*>(stub + kStubSecondHalf), __ATOMIC_RELEASE);
      __atomic_store_n(&t.real, real, __ATOMIC_RELEASE);
      return stub;
    }
    // Pool used up: report at the lookup, unless one of the name's
    // trampolines already did (or will: it is marked reported now).
    if (fresh) g_tramp_names->erase(it);
    else report_now = !g_tramp_reported[g_tramps[it->second.front()].group].exchange(true);
  }
  if (report_now) note_untraced(name);
  return real;
}

// A GetProcAddress result: our wrapper for a function of the model (keeping
// the real one), for another function its trampoline, null for none.
void* substitute(const char* name, void* real) {
  if (!name) return real;
  const api::Function* fn = api::find_function(name);
  if (!fn) return trampoline_for(name, real);
  size_t index = api::index_of(fn);
  if (!real) return nullptr;
  if (real == own_index_wrapper(index)) return real;
  set_real_if_unset(index, real);
  return own_index_wrapper(index);
}

// dlsym hands out trampolines only for what is surely a function: a
// dynamic symbol of type FUNC at exactly that address (a data symbol with a
// GL-like name must be given back as it is).
bool is_function_symbol(void* p) {
  Dl_info info;
  void* extra = nullptr;
  if (!dladdr1(p, &info, &extra, RTLD_DL_SYMENT) || !extra || info.dli_saddr != p) return false;
  return ELF64_ST_TYPE(static_cast<const ElfW(Sym)*>(extra)->st_info) == STT_FUNC;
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
  ret =
      reinterpret_cast<__GLXextFuncPtr>(substitute(reinterpret_cast<const char*>(name), reinterpret_cast<void*>(ret)));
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
  bool from_gl = called_from_gl_implementation(caller);
  if (!fn || from_gl) {
    if (handle == RTLD_NEXT) handle = RTLD_DEFAULT;  // best effort: we are not the caller
    void* p = ds(handle, name);
    // The program's own lookup of a function outside the model: reported
    // when called, like GetProcAddress results.
    if (!fn && !from_gl && p && is_function_symbol(p)) return trampoline_for(name, p);
    return p;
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
                                                                                             void* caller, long* pass) {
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
    ".pushsection .text\n"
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
    ".size dlsym, .-dlsym\n"
    ".popsection\n");
#else
extern "C" GLTAPE_EXPORT GLTAPE_NO_SANITIZE void* dlsym(void* handle, const char* name) {
  long pass;
  void* p = gltape_dlsym_route(handle, name, __builtin_return_address(0), &pass);
  if (!pass) return p;
  return p ? reinterpret_cast<gltape::capture::DlsymFn>(p)(handle, name) : nullptr;
}
#endif

// The first call of trampoline i (from gltape_tramp_enter, with the
// caller's arguments saved): report the function, then let every later call
// jump straight to it. Returns the real function.
extern "C" void* gltape_tramp_first_call(uint32_t i) {
  using namespace gltape::capture;
  Trampoline& t = g_tramps[i];
  void* real = __atomic_load_n(&t.real, __ATOMIC_ACQUIRE);
  // This thread holds the writer lock (a signal handler that interrupted one
  // of its records calls the function): leave the record to a later call.
  if (t_thread.in_record) return real;
  int saved_errno = errno;
  if (tracing()) {
    std::atomic<bool>& reported = g_tramp_reported[__atomic_load_n(&t.group, __ATOMIC_RELAXED)];
    if (!reported.load(std::memory_order_acquire)) {
      Recorder rec;
      if (rec && !reported.exchange(true)) rec.writer().untraced(__atomic_load_n(&t.name, __ATOMIC_RELAXED));
    }
  }
  __atomic_store_n(&gltape_tramp_target[i], real, __ATOMIC_RELEASE);
  errno = saved_errno;
  return real;
}

extern "C" GLTAPE_EXPORT void* dlopen(const char* file, int flags) {
  if (file && gltape::capture::is_gl_library(file)) {
    void* h = gltape::capture::real_dlopen()(file, flags);
    gltape::capture::remember_handle(h);
    return h;
  }
  return gltape::capture::real_dlopen()(file, flags);
}
