// The capture shim's core: the one writer, its lock, the per-thread state and
// the per-context GL state the size rules need.
//
//   if (gltape::capture::tracing()) {
//     gltape::capture::Recorder rec;          // takes the lock, opens the trace lazily
//     if (rec) { auto& w = rec.writer(); w.begin_call(fn); ...; w.end_call(); }
//   }                                          // releases the lock
//
// Everything a Recorder guards (the writer, g_contexts, every ContextState) is
// touched only while holding the lock.
#pragma once

#include "gltape/gl_sizes.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "gltape/trace_writer.h"

#define GLTAPE_EXPORT __attribute__((visibility("default")))
// For code a sanitizer runtime reaches while it initializes (it looks up the
// real libc functions with dlsym, which we interpose): uninstrumented, since
// the shadow memory does not exist yet.
#define GLTAPE_NO_SANITIZE __attribute__((no_sanitize("address", "thread", "undefined")))
#define GLTAPE_TLS __attribute__((tls_model("initial-exec")))

namespace gltape::capture {

// ---- the lock: uncontended cost is one atomic exchange and one store ----
class SpinLock {
 public:
  void lock() {
    if (!v_.exchange(1, std::memory_order_acquire)) return;
    lock_slow();
  }
  bool try_lock() { return !v_.exchange(1, std::memory_order_acquire); }
  void unlock() { v_.store(0, std::memory_order_release); }
  void reset() { v_.store(0, std::memory_order_relaxed); }

 private:
  void lock_slow();
  std::atomic<int> v_{0};
};

// ---- per-context GL state ----
using PixelStore = glsizes::PixelStore;

// Client array slots (format/SPEC.md, ClientArray records): the fixed-function
// arrays, then GL 2.0's generic vertex attributes 0..15 from slot 32 on.
enum Slot : int {
  kVertex = 0,
  kNormal,
  kColor,
  kIndex,
  kEdgeFlag,
  kFogCoord,
  kSecondaryColor,
  kTexCoord0,
  kGeneric0 = 32,
  kGenericCount = 16,
  kSlots = kGeneric0 + kGenericCount
};

struct ClientArray {
  bool enabled = false;
  bool in_buffer = false;  // a buffer object was bound: the pointer is an offset
  int size = 4;
  uint32_t type = 0x1406;  // GL_FLOAT
  int stride = 0;
  const void* pointer = nullptr;
  bool normalized = false;  // generic attributes (glVertexAttribPointer)
};

struct Interleaved {
  bool active = false;  // set by glInterleavedArrays until another pointer call
  bool in_buffer = false;
  uint32_t format = 0;
  int stride = 0;  // effective stride
  const void* pointer = nullptr;
  int unit = 0;  // texture unit of its texture coordinates
};

struct ClientSave {  // glPushClientAttrib
  uint32_t mask;
  PixelStore unpack, pack;
  ClientArray arrays[kSlots];
  Interleaved interleaved;
  int client_active_texture;
  uint32_t array_buffer;
  uint32_t pixel_unpack_buffer, pixel_pack_buffer;
};

// A buffer mapped for writing: `pointer` is what glMapBuffer(Range) returned
// (the first byte of the mapped range), `size` the range's length.
struct MappedBuffer {
  uint32_t target = 0;
  void* pointer = nullptr;
  size_t size = 0;
  bool writes = false;
  bool flush_explicit = false;  // GL_MAP_FLUSH_EXPLICIT_BIT: only flushed ranges are defined
};

struct ContextState {
  uint64_t handle = 0;
  uint64_t share = 0;
  bool egl = false;
  bool announced = false;  // its Context record is in the trace
  int gl_version = -1;     // major*10+minor, -1: not asked yet
  trace::FramebufferConfig config;
  PixelStore unpack, pack;
  ClientArray arrays[kSlots];
  Interleaved interleaved;
  int client_active_texture = 0;
  uint32_t array_buffer = 0, element_buffer = 0;
  uint32_t pixel_unpack_buffer = 0, pixel_pack_buffer = 0;  // saved with GL_CLIENT_PIXEL_STORE_BIT
  bool in_begin_end = false;
  uint32_t render_mode = 0x1C00;  // GL_RENDER
  void* select_buffer = nullptr;
  int select_size = 0;
  void* feedback_buffer = nullptr;
  int feedback_size = 0;
  std::vector<ClientSave> client_stack;
  std::vector<MappedBuffer> mapped;
};

// ---- per-thread state ----
struct ThreadState {
  bool in_record = false;                      // holds the lock (signal handlers look)
  int32_t index = -1;                          // trace thread index, assigned at the first record
  ContextState* ctx = nullptr;                 // current context (nullptr: none)
  uint64_t display = 0;                        // Display* or EGLDisplay of the current context
  uint64_t draw = 0;                           // current drawable / EGLSurface
  bool single_buffered = false;                // frame ends at glFlush/glFinish
  bool egl = false;                            // the current context is an EGL one
  uint32_t frame_width = 0, frame_height = 0;  // current drawable, as last queried
  uint64_t size_drawable = 0;                  // the drawable frame_width/height belong to
  uint64_t size_time_ns = 0;                   // when they were queried (CLOCK_MONOTONIC)
  bool size_dirty = true;                      // query again at the next frame end
  bool unmap_pending = false;                  // glUnmapBuffer pre-hook copied data
};
// Trivially destructible and constant-initialized, so an access is one
// %fs-relative load (no TLS init wrapper, no __tls_get_addr).
static_assert(std::is_trivially_destructible_v<ThreadState>);

extern constinit thread_local ThreadState t_thread GLTAPE_TLS;

// ---- globals ----
enum class State : int { Idle, Active, Closed };
extern std::atomic<bool> g_tracing;  // false: wrappers only pass through
extern State g_state;                // under g_lock
extern SpinLock g_lock;
extern trace::TraceWriter* g_writer;       // under g_lock
extern int32_t g_last_thread;              // under g_lock
extern std::atomic<int> g_pending_signal;  // a signal came while its thread held the lock
extern void* g_real[];                     // real entry points by api index: through real_at/set_real*
// Threads resolve entry points lazily and concurrently: atomic accesses
// (plain moves on x86-64), each thread storing the same value.
inline void* real_at(size_t i) { return __atomic_load_n(&g_real[i], __ATOMIC_ACQUIRE); }
inline void set_real(size_t i, void* p) { __atomic_store_n(&g_real[i], p, __ATOMIC_RELEASE); }
inline void set_real_if_unset(size_t i, void* p) {
  void* none = nullptr;
  __atomic_compare_exchange_n(&g_real[i], &none, p, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE);
}
extern void* const g_wrapper[];  // our wrappers by api index
extern const size_t g_wrapper_count;

struct Settings {
  std::string output;      // GLTAPE_OUTPUT
  uint64_t frames = 0;     // GLTAPE_FRAMES (0: no limit)
  bool snapshots = false;  // GLTAPE_SNAPSHOTS
};
extern Settings g_settings;

inline bool tracing() { return g_tracing.load(std::memory_order_relaxed); }

bool enter_slow();  // under the lock; opens the trace; false: not tracing
void switch_thread();
void handle_pending_signal();
void* resolve_real(size_t index);
ContextState& no_context();  // state for calls made without a current context

class Recorder {
 public:
  // in_record covers every moment this thread holds the lock: a signal
  // landing then is deferred (a handler that waited for the flush thread
  // while we hold its lock would time out and leave the trace unfinished;
  // capture.sigterm caught the old gaps just before the lock and just after
  // the unlock).
  Recorder() {
    t_thread.in_record = true;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    g_lock.lock();
    if (__builtin_expect(g_state != State::Active, 0) && !enter_slow()) {
      release();
      ok_ = false;
      return;
    }
    if (__builtin_expect(t_thread.index != g_last_thread, 0)) switch_thread();
    ok_ = true;
  }
  ~Recorder() {
    if (ok_) release();
  }
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  explicit operator bool() const { return ok_; }
  trace::TraceWriter& writer() { return *g_writer; }

 private:
  static void release() {
    g_lock.unlock();
    std::atomic_signal_fence(std::memory_order_seq_cst);
    t_thread.in_record = false;
    std::atomic_signal_fence(std::memory_order_seq_cst);
    if (__builtin_expect(g_pending_signal.load(std::memory_order_relaxed) != 0, 0)) handle_pending_signal();
  }
  bool ok_ = false;
};

// The real entry point of a function of the model (nullptr if none).
template <class F>
inline F real_fn(api::Fn f) {
  size_t i = static_cast<size_t>(f);
  void* p = real_at(i);
  if (!p) p = resolve_real(i);
  return reinterpret_cast<F>(p);
}

inline ContextState& current() { return t_thread.ctx ? *t_thread.ctx : no_context(); }
inline const PixelStore& unpack_state() { return current().unpack; }
inline const PixelStore& pack_state() { return current().pack; }

template <class T>
inline uint64_t to_u64(T v) {
  if constexpr (std::is_pointer_v<T>) return static_cast<uint64_t>(reinterpret_cast<uintptr_t>(v));
  else return static_cast<uint64_t>(v);
}

template <class T>
struct Zero {
  static T v() { return T{}; }
};

inline void put_address(trace::TraceWriter& w, const volatile void* p) {
  if (p) w.arg_address(reinterpret_cast<uintptr_t>(p));
  else w.arg_null();
}

// Frame end bookkeeping shared by swaps and single-buffered flushes (under the lock).
void end_frame(trace::TraceWriter& w);
// Called unlocked after a frame end: ends the program after GLTAPE_FRAMES frames.
void after_frame();
// Close the trace (under the lock). Idempotent.
void close_locked();

}  // namespace gltape::capture
