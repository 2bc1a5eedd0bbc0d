#include "raster_queue.h"

#include "pixel_alloc.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include <pthread.h>

#if defined(__linux__)
#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sgl {

namespace {

constexpr int kRingJobs = 512;  // a power of two; 512 jobs of ~2 KiB fill one huge page
constexpr int kBandRows = 8;
constexpr int kMaxThreads = 16;
constexpr int kSpins = 64;  // polls before a thread sleeps (more only steals the core from the producer)

// n copies of a 32-bit word from p (any alignment), 16 bytes per store.
inline void fill32(void* p, int n, uint32_t word) {
  uint8_t* b = static_cast<uint8_t*>(p);
  int i = 0;
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi32(static_cast<int>(word));
  for (; i + 4 <= n; i += 4) _mm_storeu_si128(reinterpret_cast<__m128i*>(b + 4 * size_t(i)), v);
#endif
  for (; i < n; ++i) std::memcpy(b + 4 * size_t(i), &word, 4);
}

void run_clear(const ClearJob& c, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y) {
    if (c.do_color) {
      for (int b = 0; b < c.nbuf; ++b) {
        uint8_t* p = c.buf[b].pixel(x0, y);
        if (c.all_channels) {
          uint32_t word;
          std::memcpy(&word, c.color, 4);
          fill32(p, x1 - x0, word);
        } else {
          for (int x = x0; x < x1; ++x, p += 4)
            for (int k = 0; k < 4; ++k)
              if (c.mask[k]) p[k] = c.color[k];
        }
      }
    }
    if (c.do_depth) {
      fill32(c.depth + static_cast<size_t>(y) * c.width + x0, x1 - x0, c.z);
    }
    if (c.do_stencil) {
      uint8_t* p = c.stencil + static_cast<size_t>(y) * c.width;
      for (int x = x0; x < x1; ++x) p[x] = static_cast<uint8_t>((p[x] & ~c.smask) | c.sval);
    }
  }
}

// Part `part` of `parts` of one job: its bands, top to bottom.
void run_part(const RasterJob& j, int part, int parts) {
  const int b0 = j.y0 / kBandRows, b1 = (j.y1 - 1) / kBandRows;
  for (int b = b0 + ((part - b0 % parts) % parts + parts) % parts; b <= b1; b += parts) {
    const int y0 = std::max(j.y0, b * kBandRows), y1 = std::min(j.y1, (b + 1) * kBandRows);
    switch (j.kind) {
      case RasterJob::kFast: j.fn(j.tri, j.x0, y0, j.x1, y1); break;
      case RasterJob::kGeneral: rasterize_general_rows(j.gen, j.x0, y0, j.x1, y1); break;
      case RasterJob::kClear: run_clear(j.clear, j.x0, y0, j.x1, y1); break;
      case RasterJob::kAccum: run_accum(j.accum, j.x0, y0, j.x1, y1); break;
    }
  }
}

// Sleeping and waking on a 64-bit counter: a futex on its low 32 bits (the
// counters only grow, so the low word changes with every change of the value
// between a check and the sleep). libstdc++'s atomic wait would spin with
// sched_yield first and hash every counter to one shared futex, which on two
// cores cost thousands of context switches a frame.
#if defined(__linux__)
inline const uint32_t* low_word(const std::atomic<int64_t>& a) {
  static_assert(sizeof(std::atomic<int64_t>) == 8 && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__);
  return reinterpret_cast<const uint32_t*>(&a);
}
inline void futex_sleep(const std::atomic<int64_t>& a, int64_t old) {
  ::syscall(SYS_futex, low_word(a), FUTEX_WAIT_PRIVATE, static_cast<uint32_t>(old), nullptr, nullptr, 0);
}
inline void futex_wake_all(const std::atomic<int64_t>& a) {
  ::syscall(SYS_futex, low_word(a), FUTEX_WAKE_PRIVATE, INT32_MAX, nullptr, nullptr, 0);
}
#else
inline void futex_sleep(const std::atomic<int64_t>& a, int64_t old) { a.wait(old); }
inline void futex_wake_all(std::atomic<int64_t>& a) { a.notify_all(); }
#endif

// Polls `a` while it equals `old`, then sleeps on it; `sleepers` counts the
// threads asleep so that wakers make a system call only when one is.
void wait_while_equal(const std::atomic<int64_t>& a, int64_t old, std::atomic<int>& sleepers) {
  for (int i = 0; i < kSpins; ++i) {
    if (a.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  sleepers.fetch_add(1);  // seq_cst: pairs with the waker's store then load
  while (a.load() == old) futex_sleep(a, old);
  sleepers.fetch_sub(1);
}

// A forked child has no worker threads: from then on jobs run inline.
std::atomic<bool> g_forked{false};
void on_fork_child() { g_forked.store(true, std::memory_order_relaxed); }
bool same_process() {
  static const bool registered = [] {
    pthread_atfork(nullptr, nullptr, on_fork_child);
    return true;
  }();
  (void)registered;
  return !g_forked.load(std::memory_order_relaxed);
}

}  // namespace

// `threads` parts: part 0 is the calling thread's (it runs its bands of the
// queued jobs when the ring is full and at a flush), parts 1.. are worker
// threads, which run theirs as the jobs come. On two cores this keeps two
// threads busy, not three.
struct RasterQueue {
  const int threads;       // parts, the calling thread's included; 0: jobs run inline
  const size_t ring_jobs;  // kRingJobs, or one when jobs run inline
  RasterJob* ring;         // in pixel memory (huge pages)
  // producer side
  int64_t written = 0;     // jobs filled by the producer
  int64_t own_done = 0;    // jobs whose part 0 the producer has run
  int64_t known_done = 0;  // a lower bound of every part's done
  int64_t woken_at = 0;    // `written` when workers were last woken
  // shared, each on its own cache line
  alignas(64) std::atomic<int64_t> published{0};  // jobs the workers may run
  struct alignas(64) Done {
    std::atomic<int64_t> v{0};
  };
  Done done[kMaxThreads];  // per worker part: jobs it has finished
  alignas(64) std::atomic<bool> stop{false};
  std::atomic<int> worker_sleepers{0};    // workers asleep on `published`
  alignas(64) std::atomic<int> producer_sleeping{0};  // the producer asleep on a `done`
  std::vector<std::thread> workers;

  explicit RasterQueue(int n)
      : threads(n), ring_jobs(n ? kRingJobs : 1),
        ring(static_cast<RasterJob*>(alloc_pixels(ring_jobs * sizeof(RasterJob)))) {
    std::uninitialized_default_construct_n(ring, ring_jobs);
    for (int p = 1; p < threads; ++p) workers.emplace_back([this, p] { work(p); });
  }
  ~RasterQueue() {
    // what was queued still runs: it points into live buffers
    publish();
    wait_done(written, written);
    stop.store(true, std::memory_order_release);
    // wake sleepers: they re-check stop after any change of `published`
    published.store(published.load() + 1);
    futex_wake_all(published);
    for (auto& w : workers) w.join();
    std::destroy_n(ring, ring_jobs);
    free_pixels(ring, ring_jobs * sizeof(RasterJob));
  }

  int64_t min_done() const {
    int64_t m = own_done;
    for (int p = 1; p < threads; ++p) m = std::min(m, done[p].v.load(std::memory_order_acquire));
    return m;
  }

  void work(int part) {
    int64_t mine = 0;
    for (;;) {
      int64_t pub = published.load(std::memory_order_acquire);
      if (stop.load(std::memory_order_acquire)) return;
      if (pub == mine) {
        wait_while_equal(published, pub, worker_sleepers);
        continue;
      }
      for (; mine < pub; ++mine) run_part(ring[mine & (kRingJobs - 1)], part, threads);
      done[part].v.store(mine);
      if (producer_sleeping.load()) futex_wake_all(done[part].v);
    }
  }

  // Hands every written job to the workers, waking them if they sleep.
  void publish() {
    if (published.load(std::memory_order_relaxed) != written) published.store(written);
    if (worker_sleepers.load()) {
      woken_at = written;
      futex_wake_all(published);
    }
  }

  // Runs part 0 of the jobs up to `own` - 1, then blocks until the workers
  // have finished job `upto` - 1.
  void wait_done(int64_t own, int64_t upto) {
    for (; own_done < own; ++own_done) run_part(ring[own_done & (kRingJobs - 1)], 0, threads);
    for (int p = 1; p < threads; ++p) {
      for (;;) {
        int64_t d = done[p].v.load(std::memory_order_acquire);
        if (d >= upto) break;
        wait_while_equal(done[p].v, d, producer_sleeping);
      }
    }
  }
};

int raster_threads() {
  static const int n = [] {
    if (const char* e = std::getenv("SOFTGL_THREADS")) {
      int v = std::atoi(e);
      if (v >= 1) return std::min(v, kMaxThreads);
    }
    unsigned hc = std::thread::hardware_concurrency();
    return std::clamp(static_cast<int>(hc ? hc : 1), 1, kMaxThreads);
  }();
  return n;
}

namespace {
// One thread, or a forked child (which has no workers): jobs run at once,
// from the queue's first slot.
bool run_inline() { return raster_threads() == 1 || !same_process(); }
}  // namespace

RasterJob* queue_job(Context* ctx) {
  if (!ctx->queue) ctx->queue = std::make_shared<RasterQueue>(run_inline() ? 0 : raster_threads());
  RasterQueue& q = *ctx->queue;
  if (q.threads == 0 || run_inline()) return &q.ring[0];
  if (q.written - q.known_done >= kRingJobs) {
    q.known_done = q.min_done();
    if (q.written - q.known_done >= kRingJobs) {
      // the ring is full: run part 0 of all of it, then wait until the
      // workers have freed half of it (not one slot: that would go in
      // lockstep with them)
      q.publish();
      q.wait_done(q.written, q.written - kRingJobs / 2);
      q.known_done = q.min_done();
    }
  }
  return &q.ring[q.written & (kRingJobs - 1)];
}

void queue_submit(Context* ctx) {
  RasterQueue& q = *ctx->queue;
  if (q.threads == 0 || run_inline()) {
    run_part(q.ring[0], 0, 1);
    return;
  }
  ++q.written;
  ctx->queued_jobs = 1;
  // hand over in batches of 8; wake sleeping workers once 64 jobs wait
  if ((q.written & 7) == 0) {
    q.published.store(q.written);
    if (q.worker_sleepers.load() && q.written - q.woken_at >= 64) {
      q.woken_at = q.written;
      futex_wake_all(q.published);
    }
  }
}

void queue_flush(Context* ctx) {
  ctx->queued_jobs = 0;
  RasterQueue* q = ctx->queue.get();
  if (!q || !same_process()) return;
  q->publish();
  q->wait_done(q->written, q->written);
}

}  // namespace sgl
