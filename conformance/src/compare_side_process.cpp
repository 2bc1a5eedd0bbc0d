// A side of a comparison in a child process. open() forks a child that makes
// the backend (its env.* options set in the child's environment first, before
// its GL library is loaded) and replays the trace with a LocalSide; the
// parent drives it over a socket pair (one command, one answer) and reads its
// buffers from shared memory (a memfd: a header page with the call the child
// is executing and the frame it is in, then colour RGBA8, float depth and u8
// stencil of the last read). A child that crashes or exits is seen as the
// end of its socket; one that gives no answer within the timeout is killed;
// either way death() says which call it was executing.
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "compare_side.h"

namespace gltape::conformance {

namespace {

constexpr size_t kHeaderBytes = 4096;

// The shared memory's first page.
struct SharedHeader {
  std::atomic<uint64_t> call;   // the call the child is executing (kNoCall before the first)
  std::atomic<uint64_t> frame;  // the frame it is in
};
static_assert(sizeof(SharedHeader) <= kHeaderBytes);

size_t frame_bytes(uint32_t width, uint32_t height) { return size_t(width) * height * (4 + sizeof(float) + 1); }

// Commands (parent to child).
enum : uint8_t { kNextFrame = 'n', kToCall = 'c', kRead = 'r', kState = 's', kUnfaithful = 'u', kQuit = 'q' };

// Messages: a u32 length, then the payload: u8, u64 and length-prefixed strings.
struct Writer {
  std::string b;
  Writer& u64(uint64_t v) {
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  Writer& str(const std::string& s) {
    u64(s.size());
    b += s;
    return *this;
  }
};
struct Reader {
  const std::string& b;
  size_t pos = 0;
  bool ok = true;
  uint64_t u64() {
    uint64_t v = 0;
    if (pos + sizeof v > b.size()) {
      ok = false;
      return 0;
    }
    std::memcpy(&v, b.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  std::string str() {
    uint64_t n = u64();
    if (!ok || n > b.size() - pos) {
      ok = false;
      return "";
    }
    std::string s = b.substr(pos, n);
    pos += n;
    return s;
  }
};

bool send_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}
bool send_message(int fd, const std::string& payload) {
  uint32_t n = static_cast<uint32_t>(payload.size());
  return send_all(fd, reinterpret_cast<const char*>(&n), sizeof n) && send_all(fd, payload.data(), payload.size());
}

enum class Got { Message, End, Timeout };

// Reads one message; deadline_ms < 0: no deadline.
Got receive_message(int fd, std::string* out, int64_t deadline_ms) {
  auto start = std::chrono::steady_clock::now();
  std::string buf;
  size_t want = sizeof(uint32_t);
  bool have_length = false;
  while (true) {
    while (buf.size() < want) {
      int wait = -1;
      if (deadline_ms >= 0) {
        int64_t spent =
            std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start).count();
        if (spent >= deadline_ms) return Got::Timeout;
        wait = static_cast<int>(std::min<int64_t>(deadline_ms - spent, 1 << 30));
      }
      pollfd p{fd, POLLIN, 0};
      int r = ::poll(&p, 1, wait);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) return Got::End;
      if (r == 0) continue;
      char tmp[65536];
      size_t room = std::min(sizeof tmp, want - buf.size());
      ssize_t n = ::recv(fd, tmp, room, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return Got::End;
      buf.append(tmp, static_cast<size_t>(n));
    }
    if (have_length) {
      *out = buf.substr(sizeof(uint32_t));
      return Got::Message;
    }
    uint32_t n = 0;
    std::memcpy(&n, buf.data(), sizeof n);
    want = sizeof(uint32_t) + n;
    have_length = true;
  }
}

// Tests only, as a side's env options: GLTAPE_TEST_HANG_AT=K makes the child stop answering at call K, as a hung
// GL implementation would; GLTAPE_TEST_CRASH_AT_CALL=K makes it fault while executing call K.
uint64_t test_call(const char* var) {
  const char* e = std::getenv(var);
  return e && *e ? std::strtoull(e, nullptr, 10) : kNoCall;
}

// The child: replays with a LocalSide, answers commands, copies buffers into the shared memory.
[[noreturn]] void serve(const SideOptions& options, const std::string& path, int sock, int mem_fd) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() == 1) ::_exit(0);
  auto* header =
      static_cast<SharedHeader*>(::mmap(nullptr, kHeaderBytes, PROT_READ | PROT_WRITE, MAP_SHARED, mem_fd, 0));
  if (header == MAP_FAILED) ::_exit(4);
  uint8_t* frame = nullptr;
  size_t mapped = 0;
  SideOptions local = options;
  local.in_process = true;
  uint64_t hang_at = kNoCall, crash_at = kNoCall;
  std::unique_ptr<CompareSide> side = make_local_side(local, [header, &hang_at, &crash_at](uint64_t call) {
    header->call.store(call, std::memory_order_relaxed);
    if (call == crash_at) ::raise(SIGSEGV);
    if (call == hang_at)
      while (true) ::pause();
  });
  std::string err;
  bool ok = side->open(path, &err);  // applies the spec's env options
  hang_at = test_call("GLTAPE_TEST_HANG_AT");
  crash_at = test_call("GLTAPE_TEST_CRASH_AT_CALL");
  if (!send_message(sock, Writer().u64(ok).str(err).str(side->description()).b) || !ok) ::_exit(0);
  std::string cmd;
  while (receive_message(sock, &cmd, -1) == Got::Message) {
    Reader in{cmd};
    uint8_t op = static_cast<uint8_t>(in.u64());
    Writer out;
    if (op == kNextFrame || op == kToCall) {
      header->frame.store(side->frame_count(), std::memory_order_relaxed);
      ok = op == kNextFrame ? side->next_frame() : side->to_call(in.u64());
      out.u64(ok).u64(side->frame_count()).u64(side->last_call());
      out.str(op == kToCall ? side->last_call_text() : "").str(side->error()).str(side->description());
    } else if (op == kRead) {
      FrameView v;
      err.clear();
      ok = side->read(&v, &err);
      size_t need = ok ? frame_bytes(v.width, v.height) : 0;
      if (ok && need > mapped) {
        if (frame) ::munmap(frame, mapped);
        frame = nullptr;
        mapped = 0;
        void* p = MAP_FAILED;
        if (::ftruncate(mem_fd, static_cast<off_t>(kHeaderBytes + need)) == 0)
          p = ::mmap(nullptr, need, PROT_READ | PROT_WRITE, MAP_SHARED, mem_fd, kHeaderBytes);
        if (p == MAP_FAILED) {
          ok = false;
          err = std::string("cannot grow the shared frame memory: ") + std::strerror(errno);
        } else {
          frame = static_cast<uint8_t*>(p);
          mapped = need;
        }
      }
      if (ok) {
        const size_t n = size_t(v.width) * v.height;
        if (v.color) std::memcpy(frame, v.color, n * 4);
        if (v.depth) std::memcpy(frame + n * 4, v.depth, n * sizeof(float));
        if (v.stencil) std::memcpy(frame + n * (4 + sizeof(float)), v.stencil, n);
      }
      out.u64(ok).str(err).u64(v.width).u64(v.height);
      out.u64(v.color != nullptr).u64(v.depth != nullptr).u64(v.stencil != nullptr);
    } else if (op == kState) {
      StateValues sv;
      ok = side->query_state(&sv);
      out.u64(ok).u64(sv.got.size());
      for (size_t i = 0; i < sv.got.size(); ++i) out.u64(sv.got[i]);
      for (double d : sv.values) {
        uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);
        out.u64(bits);
      }
    } else if (op == kUnfaithful) {
      std::vector<std::string> u = side->unfaithful();
      out.u64(u.size());
      for (const auto& s : u) out.str(s);
    } else {
      break;  // kQuit
    }
    if (!send_message(sock, out.b)) break;
  }
  // No teardown: the GL implementation's state goes with the process.
  ::_exit(0);
}

class ProcessSide final : public CompareSide {
 public:
  explicit ProcessSide(const SideOptions& options) : options_(options), description_(options.spec) {}
  ~ProcessSide() override {
    if (pid_ > 0) {
      send_message(sock_, Writer().u64(kQuit).b);
      ::close(sock_);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
    }
    if (frame_) ::munmap(const_cast<uint8_t*>(frame_), mapped_);
    if (header_) ::munmap(header_, kHeaderBytes);
    if (mem_fd_ >= 0) ::close(mem_fd_);
  }

  bool open(const std::string& path, std::string* err) override {
    std::string name = "gltape-side-" + options_.label;
    mem_fd_ = ::memfd_create(name.c_str(), MFD_CLOEXEC);
    // Sized for a 1280x1024 frame at once (pages are only taken when written); the child grows it for larger ones.
    if (mem_fd_ < 0 || ::ftruncate(mem_fd_, static_cast<off_t>(kHeaderBytes + frame_bytes(1280, 1024))) != 0) {
      *err = "side " + options_.label + ": cannot make shared memory: " + std::strerror(errno);
      return false;
    }
    void* h = ::mmap(nullptr, kHeaderBytes, PROT_READ | PROT_WRITE, MAP_SHARED, mem_fd_, 0);
    if (h == MAP_FAILED) {
      *err = "side " + options_.label + ": cannot map shared memory: " + std::strerror(errno);
      return false;
    }
    header_ = new (h) SharedHeader{};
    header_->call.store(kNoCall);
    header_->frame.store(0);
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
      *err = "side " + options_.label + ": cannot make a socket pair: " + std::strerror(errno);
      return false;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t pid = ::fork();
    if (pid < 0) {
      *err = "side " + options_.label + ": cannot fork: " + std::strerror(errno);
      ::close(sv[0]);
      ::close(sv[1]);
      return false;
    }
    if (pid == 0) {
      // Only this side's channel and memory stay open in the child (not the other side's, nor the run's pipes).
      long max_fd = std::min(::sysconf(_SC_OPEN_MAX), 65536L);
      for (int fd = 3; fd < max_fd; ++fd)
        if (fd != sv[1] && fd != mem_fd_) ::close(fd);
      serve(options_, path, sv[1], mem_fd_);
    }
    ::close(sv[1]);
    sock_ = sv[0];
    pid_ = pid;
    std::string answer;
    if (!exchange("", &answer)) {
      *err = death_.text;
      return false;
    }
    Reader in{answer};
    bool ok = in.u64() != 0;
    std::string e = in.str();
    description_ = in.str();
    if (!ok) *err = e;
    return ok;
  }

  bool next_frame() override { return run(Writer().u64(kNextFrame).b); }
  bool can_bisect() const override { return true; }
  bool to_call(uint64_t c) override { return run(Writer().u64(kToCall).u64(c).b); }
  uint64_t frame_count() const override { return frame_count_; }
  uint64_t last_call() const override { return last_call_; }
  std::string last_call_text() const override { return last_call_text_; }

  bool read(FrameView* out, std::string* err) override {
    std::string answer;
    if (!exchange(Writer().u64(kRead).b, &answer)) {
      *err = death_.text;
      return false;
    }
    Reader in{answer};
    bool ok = in.u64() != 0;
    std::string e = in.str();
    uint32_t w = static_cast<uint32_t>(in.u64()), h = static_cast<uint32_t>(in.u64());
    bool color = in.u64() != 0, depth = in.u64() != 0, stencil = in.u64() != 0;
    if (!in.ok) {
      *err = "side " + options_.label + ": a malformed answer";
      return false;
    }
    if (!ok) {
      *err = e;
      return false;
    }
    size_t need = frame_bytes(w, h);
    if (need > mapped_) {
      if (frame_) ::munmap(const_cast<uint8_t*>(frame_), mapped_);
      frame_ = nullptr;
      mapped_ = 0;
      void* p = ::mmap(nullptr, need, PROT_READ, MAP_SHARED, mem_fd_, kHeaderBytes);
      if (p == MAP_FAILED) {
        *err = "side " + options_.label + ": cannot map the shared frame memory: " + std::strerror(errno);
        return false;
      }
      frame_ = static_cast<const uint8_t*>(p);
      mapped_ = need;
    }
    const size_t n = size_t(w) * h;
    out->width = w;
    out->height = h;
    out->color = color ? frame_ : nullptr;
    out->depth = depth ? reinterpret_cast<const float*>(frame_ + n * 4) : nullptr;
    out->stencil = stencil ? frame_ + n * (4 + sizeof(float)) : nullptr;
    return true;
  }

  bool query_state(StateValues* out) override {
    std::string answer;
    if (!exchange(Writer().u64(kState).b, &answer)) return false;
    Reader in{answer};
    bool ok = in.u64() != 0;
    uint64_t n = in.u64();
    if (!ok || !in.ok || n != state_queries().size()) return false;
    out->got.assign(n, false);
    out->values.assign(n * 16, 0.0);
    for (uint64_t i = 0; i < n; ++i) out->got[i] = in.u64() != 0;
    for (double& d : out->values) {
      uint64_t bits = in.u64();
      std::memcpy(&d, &bits, sizeof d);
    }
    return in.ok;
  }

  std::string error() const override { return error_; }
  std::vector<std::string> unfaithful() const override {
    std::vector<std::string> out;
    std::string answer;
    if (!const_cast<ProcessSide*>(this)->exchange(Writer().u64(kUnfaithful).b, &answer)) return out;
    Reader in{answer};
    uint64_t n = in.u64();
    for (uint64_t i = 0; i < n && in.ok; ++i) out.push_back(in.str());
    return out;
  }
  std::string description() const override { return description_; }
  const SideDeath& death() const override { return death_; }

 private:
  // Sends a command (none: only waits for the first answer) and waits for the answer; false when the child died.
  bool exchange(const std::string& command, std::string* answer) {
    if (death_.died || pid_ <= 0) return false;
    if (!command.empty() && !send_message(sock_, command)) {
      end(false);
      return false;
    }
    Got got = receive_message(sock_, answer, static_cast<int64_t>(options_.timeout_seconds * 1000));
    if (got == Got::Message) return true;
    end(got == Got::Timeout);
    return false;
  }

  bool run(const std::string& command) {
    std::string answer;
    if (!exchange(command, &answer)) return false;
    Reader in{answer};
    bool ok = in.u64() != 0;
    frame_count_ = in.u64();
    last_call_ = in.u64();
    last_call_text_ = in.str();
    error_ = in.str();
    description_ = in.str();
    return ok && in.ok;
  }

  // The child is gone (or is killed now, hung): waits for it and says how it ended.
  void end(bool hung) {
    if (hung) ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
    ::close(sock_);
    pid_ = -1;
    death_.died = true;
    death_.hung = hung;
    death_.call = header_->call.load(std::memory_order_relaxed);
    death_.frame = header_->frame.load(std::memory_order_relaxed);
    std::string how;
    if (hung) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "hung (no answer within %g s; killed)", options_.timeout_seconds);
      how = buf;
    } else if (WIFSIGNALED(status)) {
      death_.signal = WTERMSIG(status);
      how = "crashed (signal " + std::to_string(death_.signal) + ")";
    } else {
      death_.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      how = "exited with status " + std::to_string(death_.exit_status);
    }
    std::string where = death_.call == kNoCall
                            ? " before its first call"
                            : " at call " + std::to_string(death_.call) + ", frame " + std::to_string(death_.frame);
    death_.text = "side " + options_.label + " (" + options_.spec + ") " + how + where;
  }

  SideOptions options_;
  pid_t pid_ = -1;
  int sock_ = -1, mem_fd_ = -1;
  SharedHeader* header_ = nullptr;
  const uint8_t* frame_ = nullptr;
  size_t mapped_ = 0;
  uint64_t frame_count_ = 0, last_call_ = kNoCall;
  std::string last_call_text_, error_, description_;
  SideDeath death_;
};

}  // namespace

std::unique_ptr<CompareSide> make_process_side(const SideOptions& options) {
  return std::make_unique<ProcessSide>(options);
}

}  // namespace gltape::conformance
