// The shim's life cycle: settings, the lazily opened trace, the flush timer,
// signals, fork and exit. See capture/README.md for the behaviour.
#include "shim.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <semaphore.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "contexts.h"

namespace gltape::capture {

constinit thread_local ThreadState t_thread GLTAPE_TLS;
std::atomic<bool> g_tracing{true};
State g_state = State::Idle;
SpinLock g_lock;
trace::TraceWriter* g_writer = nullptr;
int32_t g_last_thread = 0;
std::atomic<int> g_pending_signal{0};
Settings g_settings;

namespace {

int32_t g_next_thread = 0;
int g_fd = -1;
std::string g_path;       // the trace being written
std::string g_base;       // GLTAPE_OUTPUT or the default, before suffixes
pid_t g_forked_from = 0;  // set in a fork child until its trace opens
uint64_t g_frames = 0;
std::atomic<bool> g_exit_after_frame{false};  // set under the lock, read by every swapping thread
// A fork child starts no thread: Mesa's exit handlers in the child join the
// parent's (absent) worker threads by pthread_t, and a new thread of ours
// could reuse such a descriptor and be joined forever. Its writer compresses
// on the calling thread and flushes at every frame end instead.
bool g_fork_child = false;
bool g_error_reported = false;  // the one stderr line about a write failure is out

// Timer / closer thread.
sem_t g_sem;
std::atomic<bool> g_timer_running{false};
std::atomic<int> g_close_request{0};
std::atomic<int> g_close_done{0};

// Signals we finish the trace on, and what they did before us.
const int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
constexpr int kNumSignals = sizeof kSignals / sizeof kSignals[0];
struct sigaction g_old_action[kNumSignals];
bool g_installed[kNumSignals];

void say(const char* fmt, const std::string& a, const std::string& b = {}) {
  char line[1024];
  int n = std::snprintf(line, sizeof line, fmt, a.c_str(), b.c_str());
  if (n > 0) {
    ssize_t r = ::write(2, line, std::min(static_cast<size_t>(n), sizeof line - 1));
    (void)r;
  }
}

std::string read_file(const char* path) {
  std::string out;
  int fd = ::open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fd, buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
  ::close(fd);
  return out;
}

std::string command_line() {
  std::string raw = read_file("/proc/self/cmdline");
  while (!raw.empty() && raw.back() == '\0') raw.pop_back();
  for (char& c : raw)
    if (c == '\0') c = ' ';
  return raw;
}

std::string program_name() {
  std::string cmd = read_file("/proc/self/cmdline");
  std::string argv0 = cmd.c_str();
  size_t slash = argv0.rfind('/');
  if (slash != std::string::npos) argv0 = argv0.substr(slash + 1);
  return argv0.empty() ? std::string("program") : argv0;
}

// "a/b.gltape" + 3 -> "a/b.3.gltape"; other names get ".3" appended.
std::string with_suffix(const std::string& path, const std::string& suffix) {
  const std::string ext = ".gltape";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size()) + "." + suffix + ext;
  return path + "." + suffix;
}

// Opens a new file: path, else path with .1, .2 ... inserted. Never overwrites.
int open_unique(const std::string& path, std::string* chosen) {
  for (int i = 0; i < 10000; ++i) {
    std::string p = i == 0 ? path : with_suffix(path, std::to_string(i));
    int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      *chosen = p;
      return fd;
    }
    if (errno != EEXIST) {
      *chosen = p;
      return -1;
    }
  }
  errno = EEXIST;
  return -1;
}

std::string iso_time() {
  time_t now = time(nullptr);
  struct tm tm;
  gmtime_r(&now, &tm);
  char buf[64];
  strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void block_all_signals(sigset_t* old) {
  sigset_t all;
  sigfillset(&all);
  pthread_sigmask(SIG_BLOCK, &all, old);
}

void* timer_main(void*);
void install_signals();

}  // namespace

void SpinLock::lock_slow() {
  for (int spins = 0;; ++spins) {
    if (v_.load(std::memory_order_relaxed) == 0 && !v_.exchange(1, std::memory_order_acquire)) return;
    if (spins < 64) __builtin_ia32_pause();
    else sched_yield();
  }
}

ContextState& no_context() {
  static ContextState state;
  return state;
}

void switch_thread() {
  if (t_thread.index < 0) t_thread.index = g_next_thread++;
  if (t_thread.index != g_last_thread) {
    g_writer->thread(static_cast<uint32_t>(t_thread.index));
    g_last_thread = t_thread.index;
  }
}

namespace {
bool g_settings_loaded = false;

void load_settings() {
  if (g_settings_loaded) return;
  g_settings_loaded = true;
  const char* out = getenv("GLTAPE_OUTPUT");
  if (out && *out) {
    g_base = out;
  } else {
    char cwd[4096];
    std::string dir = getcwd(cwd, sizeof cwd) ? std::string(cwd) : std::string(".");
    g_base = dir + "/" + program_name() + ".gltape";
  }
  g_settings.output = g_base;
  if (const char* f = getenv("GLTAPE_FRAMES")) g_settings.frames = std::strtoull(f, nullptr, 10);
  if (const char* s = getenv("GLTAPE_SNAPSHOTS")) g_settings.snapshots = *s && std::strcmp(s, "0") != 0;
}
}  // namespace

bool enter_slow() {
  if (g_state != State::Idle) return false;
  load_settings();
  std::string path = g_base;
  if (g_forked_from) path = with_suffix(g_base, std::to_string(getpid()));
  int fd = open_unique(path, &g_path);
  if (fd < 0) {
    say("gltape: cannot create the trace %s: %s; not tracing, the program runs on\n", g_path, std::strerror(errno));
    g_state = State::Closed;
    g_tracing.store(false, std::memory_order_relaxed);
    return false;
  }
  trace::Header header;
  header.set("creator", "gltape-capture " GLTAPE_VERSION);
  header.set("program", program_name());
  header.set("command_line", command_line());
  header.set("time", iso_time());
  header.set("pid", std::to_string(getpid()));
  if (g_forked_from) header.set("forked_from", std::to_string(g_forked_from));
  auto* w = new trace::TraceWriter;
  std::string err;
  sigset_t old;
  block_all_signals(&old);  // the writer's compressor thread must not take our signals
  trace::WriterOptions options;
  options.background = !g_fork_child;
  bool ok = w->open_fd(fd, header, options, &err);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (!ok) {
    say("gltape: cannot write the trace %s: %s; not tracing, the program runs on\n", g_path, err);
    g_state = State::Closed;
    g_tracing.store(false, std::memory_order_relaxed);
    return false;  // w and fd are given up: open_fd closed fd
  }
  g_fd = fd;
  g_writer = w;
  g_state = State::Active;
  g_frames = 0;
  g_last_thread = 0;
  if (g_forked_from) {
    w->note("forked from process " + std::to_string(g_forked_from) + ": the contexts created before the fork follow");
    replay_contexts_after_fork(*w);
    g_forked_from = 0;
  }
  if (!g_fork_child && !g_timer_running.exchange(true)) {
    pthread_t tid;
    block_all_signals(&old);
    if (pthread_create(&tid, nullptr, timer_main, nullptr) == 0) pthread_detach(tid);
    else g_timer_running.store(false);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
  }
  install_signals();
  return true;
}

void close_locked() {
  if (g_state != State::Active) {
    if (g_state == State::Idle) g_state = State::Closed;
    g_tracing.store(false, std::memory_order_relaxed);
    return;
  }
  g_state = State::Closed;
  g_tracing.store(false, std::memory_order_relaxed);
  std::string err;
  if (!g_writer->close(&err) && !g_error_reported)
    say("gltape: cannot write the trace %s: %s; the trace is cut short\n", g_path, err);
  g_fd = -1;
}

void end_frame(trace::TraceWriter& w) {
  const ThreadState& t = t_thread;
  w.frame_end(t.ctx ? t.ctx->handle : 0, t.frame_width, t.frame_height);
  ++g_frames;
  if (g_fork_child) w.flush();
  if (g_settings.frames && g_frames >= g_settings.frames) {
    close_locked();
    g_exit_after_frame.store(true, std::memory_order_release);
  }
}

void after_frame() {
  if (!g_exit_after_frame.load(std::memory_order_acquire)) return;
  // GLTAPE_FRAMES reached and the trace is closed. End the program without
  // its teardown: exit() would run the host's atexit handlers and static
  // destructors here, inside a swap, while its other threads (audio,
  // loaders) still run and use what they free (an SFML game aborted with
  // "malloc(): unaligned tcache chunk detected"). Only stdio's buffers are
  // written out; status 0 as for a program that ended by itself.
  std::fflush(nullptr);
  _exit(0);
}

namespace {

// The flush timer: every 0.5 s the encoded records go to the compressor, so
// a SIGKILL loses at most about a second. It also reports write failures and
// closes the trace when a signal handler asks.
void* timer_main(void*) {
  for (;;) {
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    ts.tv_nsec += 500 * 1000 * 1000;
    if (ts.tv_nsec >= 1000000000) {
      ts.tv_sec += 1;
      ts.tv_nsec -= 1000000000;
    }
    while (sem_timedwait(&g_sem, &ts) != 0 && errno == EINTR) {}
    if (g_close_request.load()) {
      // A signal handler waits (bounded) for this; the lock may be held by
      // the interrupted thread, so only try for a while.
      bool locked = false;
      for (int i = 0; i < 1000 && !(locked = g_lock.try_lock()); ++i) usleep(1000);
      if (locked) {
        close_locked();
        g_lock.unlock();
      }
      g_close_request.store(0);
      g_close_done.store(1);
      continue;
    }
    g_lock.lock();
    if (g_state != State::Active) {
      g_lock.unlock();
      continue;
    }
    if (g_writer->failed()) {
      std::string path = g_path, err = g_writer->error();
      g_error_reported = true;
      close_locked();
      g_lock.unlock();
      say("gltape: cannot write the trace %s: %s; tracing stopped, the program runs on\n", path, err);
      continue;
    }
    g_writer->flush();
    g_lock.unlock();
  }
  return nullptr;
}

int signal_slot(int sig) {
  for (int i = 0; i < kNumSignals; ++i)
    if (kSignals[i] == sig) return i;
  return -1;
}

// Ask the timer thread to finish the trace and wait for it, at most 10 s of
// wall time (compressing the last half second of a busy program on a loaded
// machine, under a sanitizer, took more than the 2.5 s this used to allow).
void finish_for_signal(int sig) {
  if (g_timer_running.load() && tracing()) {
    g_close_done.store(0);
    g_close_request.store(1);
    sem_post(&g_sem);
    struct timespec now, ms = {0, 1000 * 1000};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const time_t deadline = now.tv_sec + 10;
    while (!g_close_done.load()) {
      nanosleep(&ms, nullptr);
      clock_gettime(CLOCK_MONOTONIC, &now);
      if (now.tv_sec >= deadline) break;
    }
  }
  int slot = signal_slot(sig);
  if (slot >= 0) sigaction(sig, &g_old_action[slot], nullptr);
  raise(sig);  // blocked while the handler runs: delivered when it returns
}

void on_signal(int sig, siginfo_t*, void*) {
  int saved = errno;
  bool synchronous = sig == SIGSEGV || sig == SIGBUS || sig == SIGFPE || sig == SIGILL;
  if (t_thread.in_record && !synchronous) {
    // This thread holds the lock in the middle of a record: finish it
    // first; the wrapper calls handle_pending_signal() after unlocking.
    g_pending_signal.store(sig);
    errno = saved;
    return;
  }
  finish_for_signal(sig);
  errno = saved;
}

// Only where the program left the default action: a program's own handler
// (or an ignored signal) is never replaced.
void install_signals() {
  static bool done = false;
  if (done) return;
  done = true;
  for (int i = 0; i < kNumSignals; ++i) {
    struct sigaction old;
    if (sigaction(kSignals[i], nullptr, &old) != 0) continue;
    if ((old.sa_flags & SA_SIGINFO) || old.sa_handler != SIG_DFL) continue;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_signal;
    sa.sa_flags = SA_SIGINFO | SA_RESTART | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    g_old_action[i] = old;
    g_installed[i] = sigaction(kSignals[i], &sa, nullptr) == 0;
  }
}

void at_exit() {
  g_lock.lock();
  close_locked();
  g_lock.unlock();
}

void fork_prepare() { g_lock.lock(); }
void fork_parent() { g_lock.unlock(); }
void fork_child() {
  g_lock.reset();
  g_fork_child = true;
  t_thread.in_record = false;
  sem_init(&g_sem, 0, 0);
  g_timer_running.store(false);
  g_close_request.store(0);
  if (g_state == State::Active) {
    // The parent's writer (and its threads) stay with the parent: drop our
    // copy without touching it, and write our own trace NAME.PID.gltape from
    // the first call the child makes.
    if (g_fd >= 0) ::close(g_fd);
    g_fd = -1;
    g_writer = nullptr;
    g_state = State::Idle;
    g_forked_from = getppid();
    g_base = g_path;
  }
}

__attribute__((constructor)) void shim_init() {
  sem_init(&g_sem, 0, 0);
  if (const char* d = getenv("GLTAPE_DISABLE"); d && *d && std::strcmp(d, "0") != 0) g_tracing.store(false);
  pthread_atfork(fork_prepare, fork_parent, fork_child);
  std::atexit(at_exit);
}

__attribute__((destructor)) void shim_fini() { at_exit(); }

}  // namespace

void handle_pending_signal() {
  int sig = g_pending_signal.exchange(0);
  if (sig) finish_for_signal(sig);
}

}  // namespace gltape::capture
