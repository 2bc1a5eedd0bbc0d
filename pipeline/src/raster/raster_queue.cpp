#include "raster/raster_queue.h"

#include "framebuffer/pixel_alloc.h"

#include <algorithm>
#include <atomic>
#include <chrono>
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
#if defined(__x86_64__)
#include "raster/simd512.h"
#endif

namespace sgl {

namespace {

constexpr int kRingJobs = 512;  // a power of two; 512 jobs of ~2 KiB fill one huge page
constexpr int kBandRows = 8;
constexpr int kMaxThreads = 16;
// A waiting thread polls for up to kSpinNs before it sleeps: a sleep and a
// wake-up cost tens of microseconds here (system calls, a context switch),
// and the next batch usually comes sooner than that.
constexpr int64_t kSpinNs = 50000;

#if defined(__x86_64__)
// fill32 with 64-byte stores (a 1024x768 replay's clears: -10%)
SGL_AVX512 void fill32_avx512(uint8_t* b, int n, uint32_t word) {
  const __m512i v = _mm512_set1_epi32(static_cast<int>(word));
  int i = 0;
  for (; i + 16 <= n; i += 16) _mm512_storeu_si512(reinterpret_cast<__m512i*>(b + 4 * size_t(i)), v);
  if (i < n) _mm512_mask_storeu_epi32(b + 4 * size_t(i), __mmask16((1u << (n - i)) - 1), v);
}
#endif

// n copies of a 32-bit word from p (any alignment), 16 bytes per store.
inline void fill32(void* p, int n, uint32_t word) {
  uint8_t* b = static_cast<uint8_t*>(p);
  int i = 0;
#if defined(__x86_64__)
  if (cpu_has_avx512()) {
    fill32_avx512(b, n, word);
    return;
  }
#endif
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

// Rows [y0, y1) of one job.
inline void run_rows(const RasterJob& j, int y0, int y1) {
  switch (j.kind) {
    case RasterJob::kFast: j.fn(j.tri, j.x0, y0, j.x1, y1); break;
    case RasterJob::kGeneral: rasterize_general_rows(j.gen, j.x0, y0, j.x1, y1); break;
    case RasterJob::kClear: run_clear(j.clear, j.x0, y0, j.x1, y1); break;
    case RasterJob::kAccum: run_accum(j.accum, j.x0, y0, j.x1, y1); break;
  }
}

// Part `part` of `parts` of one job: its bands, top to bottom (all its rows
// at once when it is the only part).
void run_part(const RasterJob& j, int part, int parts) {
  if (parts == 1) {
    if (j.y0 < j.y1) run_rows(j, j.y0, j.y1);
    return;
  }
  const int b0 = j.y0 / kBandRows, b1 = (j.y1 - 1) / kBandRows;
  for (int b = b0 + ((part - b0 % parts) % parts + parts) % parts; b <= b1; b += parts)
    run_rows(j, std::max(j.y0, b * kBandRows), std::min(j.y1, (b + 1) * kBandRows));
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
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 1;; ++i) {
    if (a.load(std::memory_order_acquire) != old) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if (i % 64 == 0 && std::chrono::steady_clock::now() - t0 > std::chrono::nanoseconds(kSpinNs)) break;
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

// The lead worker runs every job, all its bands, in job order, while the
// calling thread queues the next ones. When the ring is full, and at a
// flush, the calling thread takes over: it stops the lead's full claims at
// some job S (the first the lead has not started), and jobs [S, E) (E: all
// written) are split by bands among all threads: part p of T runs the 8-row
// bands b with b % T == p, in job order, after the lead has finished job
// S - 1. Every band thus sees every job once, in job order, one thread at a
// time: the buffers are bit-identical whatever the thread count and the
// timing. Then the lead goes on from E. (A thread's claim of the next job
// and the takeover meet in one compare-and-swap on `cut`.)
constexpr int64_t kHalf = int64_t(1) << 62;  // in `cut`: jobs from its value on are split

struct RasterQueue {
  const int threads;       // threads, the calling one included; 0: jobs run inline
  const size_t ring_jobs;  // kRingJobs, or one when jobs run inline
  RasterJob* ring;         // in pixel memory (huge pages)
  // each slot's rows [y0, y1), together: what a split scans per band
  struct JobRows {
    int y0, y1;
  };
  JobRows rows[kRingJobs];
  // producer side
  int64_t written = 0;     // jobs filled
  int64_t known_done = 0;  // a lower bound of lead_done (reading it each job would move its line)
  // shared, each on its own cache line
  alignas(64) std::atomic<int64_t> published{0};  // jobs the lead may run
  alignas(64) std::atomic<int64_t> cut{0};        // the lead's next job, | kHalf once split
  alignas(64) std::atomic<int64_t> lead_done{0};  // jobs the lead has finished (all bands, or its part)
  alignas(64) std::atomic<int64_t> split_end{0};  // E of the split
  std::atomic<int64_t> resets{0};                 // splits ended (the lead waits on it)
  std::atomic<int64_t> split_start{0};            // S of the split (helpers)
  alignas(64) std::atomic<int64_t> splits{0};     // splits started (helpers wait on it)
  struct alignas(64) Done {
    std::atomic<int64_t> v{0};
  };
  Done part_done[kMaxThreads];  // parts 1..: the split's jobs they have finished
  alignas(64) std::atomic<bool> stop{false};
  std::atomic<int> lead_sleeping{0};
  std::atomic<int> helper_sleepers{0};
  alignas(64) std::atomic<int> producer_sleeping{0};
  std::vector<std::thread> workers;

  explicit RasterQueue(int n)
      : threads(n),
        ring_jobs(n ? kRingJobs : 1),
        ring(static_cast<RasterJob*>(alloc_pixels(ring_jobs * sizeof(RasterJob)))) {
    std::uninitialized_default_construct_n(ring, ring_jobs);
    for (int p = 1; p < threads; ++p)
      workers.emplace_back([this, p] {
        pthread_setname_np(pthread_self(), "softgl-raster");  // for profilers and debuggers
        if (p == 1) lead();
        else helper(p);
      });
  }
  ~RasterQueue() {
    take_over();  // what was queued still runs: it points into live buffers
    stop.store(true, std::memory_order_release);
    // wake sleepers: they re-check stop after any change of what they sleep on
    published.store(published.load() + 1);
    futex_wake_all(published);
    splits.store(splits.load() + 1);
    futex_wake_all(splits);
    resets.fetch_add(1);
    futex_wake_all(resets);
    for (auto& w : workers) w.join();
    std::destroy_n(ring, ring_jobs);
    free_pixels(ring, ring_jobs * sizeof(RasterJob));
  }

  const RasterJob& job(int64_t j) const { return ring[j & (kRingJobs - 1)]; }

  // Runs part p of the split's jobs [from, to): its bands (b % threads ==
  // p) one at a time, each through every job in job order, so that a
  // band's pixels stay in this core's cache from one job to the next (a
  // frame's clear and triangles, band by band, instead of sweeping the
  // whole buffers once per job).
  void run_split(int p, int64_t from, int64_t to) {
    int ymin = INT32_MAX, ymax = 0;
    for (int64_t j = from; j < to; ++j) {
      const JobRows& r = rows[j & (kRingJobs - 1)];
      if (r.y0 >= r.y1) continue;
      ymin = std::min(ymin, r.y0);
      ymax = std::max(ymax, r.y1);
    }
    if (ymin >= ymax) return;
    const int b0 = ymin / kBandRows, b1 = (ymax - 1) / kBandRows;
    for (int b = b0 + ((p - b0 % threads) % threads + threads) % threads; b <= b1; b += threads) {
      const int lo = b * kBandRows, hi = lo + kBandRows;
      for (int64_t j = from; j < to; ++j) {
        const JobRows& r = rows[j & (kRingJobs - 1)];
        if (r.y0 < hi && r.y1 > lo && r.y0 < r.y1) run_rows(job(j), std::max(r.y0, lo), std::min(r.y1, hi));
      }
    }
  }

  void lead() {
    for (;;) {
      const int64_t r = resets.load(std::memory_order_acquire);  // before cut: see below
      const int64_t c = cut.load(std::memory_order_acquire);
      if (stop.load(std::memory_order_acquire)) return;
      if (c & kHalf) {  // split: run the first half of [S, E), then wait for the end of the split
        const int64_t S = c & ~kHalf, E = split_end.load(std::memory_order_acquire);
        if (part_done[1].v.load(std::memory_order_relaxed) < E) {
          run_split(1, S, E);
          part_done[1].v.store(E);
          if (producer_sleeping.load()) futex_wake_all(part_done[1].v);
        }
        // `resets` read before `cut`: this split's end increments it after r
        wait_while_equal(resets, r, lead_sleeping);
        continue;
      }
      const int64_t pub = published.load(std::memory_order_acquire);
      if (c >= pub) {
        wait_while_equal(published, pub, lead_sleeping);
        continue;
      }
      int64_t expect = c;
      if (!cut.compare_exchange_strong(expect, c + 1)) continue;  // split meanwhile
      // The next job's lines were written by the calling thread's core:
      // ask for them now, so that they come over while this one runs.
      if (c + 1 < pub) {
        const char* next = reinterpret_cast<const char*>(&job(c + 1));
        for (int line = 0; line < 10; ++line) __builtin_prefetch(next + 64 * line, 0, 3);
      }
      run_part(job(c), 0, 1);  // every band
      lead_done.store(c + 1);
      if (producer_sleeping.load()) futex_wake_all(lead_done);
    }
  }

  void helper(int p) {
    int64_t seen = 0;
    for (;;) {
      const int64_t n = splits.load(std::memory_order_acquire);
      if (stop.load(std::memory_order_acquire)) return;
      if (n == seen) {
        wait_while_equal(splits, n, helper_sleepers);
        continue;
      }
      seen = n;
      const int64_t S = split_start.load(std::memory_order_acquire), E = split_end.load(std::memory_order_acquire);
      wait_for(lead_done, S);
      run_split(p, S, E);
      part_done[p].v.store(E);
      if (producer_sleeping.load()) futex_wake_all(part_done[p].v);
    }
  }

  // Blocks until a >= v.
  void wait_for(const std::atomic<int64_t>& a, int64_t v) {
    for (;;) {
      const int64_t d = a.load(std::memory_order_acquire);
      if (d >= v) return;
      wait_while_equal(a, d, producer_sleeping);
    }
  }

  // Producer: hands over the written jobs (in batches: the lead is woken
  // once 8 wait).
  void submitted() {
    ++written;
    if ((written & 7) == 0) publish();
  }
  void publish() {
    if (published.load(std::memory_order_relaxed) != written) published.store(written);
    if (lead_sleeping.load()) futex_wake_all(published);
  }

  // Producer: runs every written job, sharing the lead has not started with
  // all threads; returns when all are done.
  void take_over() {
    const int64_t E = written;
    publish();
    split_end.store(E);
    int64_t c = cut.load();
    while (!cut.compare_exchange_weak(c, c | kHalf)) {}
    const int64_t S = c;  // the lead has started every job before S, and no other
    if (S < E) {
      if (threads > 2) {
        split_start.store(S);
        splits.fetch_add(1);
        if (helper_sleepers.load()) futex_wake_all(splits);
      }
      wait_for(lead_done, S);
      run_split(0, S, E);
      for (int p = 1; p < threads; ++p) wait_for(part_done[p].v, E);
    } else {
      wait_for(lead_done, E);
      for (int p = 1; p < threads; ++p) part_done[p].v.store(E);  // nothing to split
    }
    lead_done.store(E);
    known_done = E;
    cut.store(E);  // the lead goes on from E
    resets.fetch_add(1);
    if (lead_sleeping.load()) futex_wake_all(resets);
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
    q.known_done = q.lead_done.load(std::memory_order_acquire);
    // the ring is full: run what is queued with the workers
    if (q.written - q.known_done >= kRingJobs) q.take_over();
  }
  return &q.ring[q.written & (kRingJobs - 1)];
}

// A job of at most this many pixels (its bounding box) runs at once on the
// calling thread when the lead worker has run everything and gone to sleep:
// waking it (a system call, a context switch) costs more than drawing a
// small triangle. A lead that is awake (polling) gets every job, so that
// the calling thread keeps to the vertices when they are the bottleneck.
constexpr int64_t kInlinePixels = 2048;

// The next slot's head (what a fast-path job fills) was last read by a
// worker, so each of its cache lines must come over from that core before
// the calling thread's stores to it complete; too many such stores waiting
// stall the thread. Asking for the lines for writing (PREFETCHW) as soon as
// a job is handed over overlaps the transfers with the next triangle's
// vertex work.
inline void prefetch_slot(const RasterJob& j) {
#if defined(__x86_64__)
  const char* p = reinterpret_cast<const char*>(&j);
  for (int line = 0; line < 10; ++line) __asm__ volatile("prefetchw %0" : : "m"(p[64 * line]));
#else
  (void)j;
#endif
}

void queue_submit(Context* ctx) {
  const RasterJob& j = ctx->queue->ring[ctx->queue->written & (kRingJobs - 1)];
  queue_submit(ctx, j.x0, j.y0, j.x1, j.y1);
}

void queue_submit(Context* ctx, int x0, int y0, int x1, int y1) {
  RasterQueue& q = *ctx->queue;
  if (q.threads == 0 || run_inline()) {
    run_part(q.ring[0], 0, 1);
    return;
  }
  RasterJob& j = q.ring[q.written & (kRingJobs - 1)];
  if (int64_t(x1 - x0) * (y1 - y0) <= kInlinePixels && q.lead_sleeping.load(std::memory_order_relaxed) &&
      q.written - q.known_done <= 32) {
    if (q.known_done != q.written) q.known_done = q.lead_done.load(std::memory_order_acquire);
    if (q.known_done == q.written) {  // nothing queued runs: this job is next for every pixel
      run_part(j, 0, 1);
      return;
    }
  }
  q.rows[q.written & (kRingJobs - 1)] = {y0, y1};
  ctx->queued_jobs = 1;
  q.submitted();
  prefetch_slot(q.ring[q.written & (kRingJobs - 1)]);
}

void queue_flush(Context* ctx) {
  ctx->queued_jobs = 0;
  RasterQueue* q = ctx->queue.get();
  if (!q || !same_process() || q->threads == 0) return;
  q->take_over();
}

}  // namespace sgl
