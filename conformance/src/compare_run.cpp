// Running compare over a list of traces: one forked process per trace, up to
// `jobs` at a time. Inside it each side (A, B) runs in a child process of its
// own (compare_side_process.cpp), so a GL implementation's crash or hang is
// reported as that side's, at its call; the trace's process itself only
// crashes on a defect of ours, and then fails one trace with a one-line
// error, not the run. A worker sends its TraceResult and its log back through
// a pipe as CBOR (binary JSON: every byte of a string and every bit of a
// double arrive as they left). GLTAPE_COMPARE_IN_PROCESS=1 compares in this
// process instead, sides included (for a debugger).
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "gltape/conformance/compare.h"
#include "results_json.h"

namespace gltape::conformance {

namespace {

void write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  size_t slot = 0;
  std::string payload;
};

TraceResult crashed(const std::string& path, uint64_t index, const CompareOptions& opt, const std::string& why) {
  TraceResult t;
  t.index = index;
  t.path = path;
  t.backend_a = opt.backend_a;
  t.backend_b = opt.against_snapshots ? "snapshots" : opt.backend_b;
  t.policy = opt.policy.describe();
  t.error = true;
  t.exit_status = 3;
  t.error_text = why;
  return t;
}

}  // namespace

RunResults run_compare(const std::vector<std::string>& files, const std::vector<uint64_t>& indices,
                       const CompareOptions& opt, const RunOptions& run) {
  const size_t n = files.size();
  RunResults rr;
  rr.policy = opt.policy.describe();
  rr.traces.resize(n);
  std::vector<std::string> logs(n);
  std::vector<bool> done(n, false);
  size_t emitted = 0, finished = 0;
  uint64_t differed = 0;
  auto progress = [&] {
    if (!run.progress) return;
    std::fprintf(stderr, "\r\033[Kcompare: %zu/%zu traces done, %llu frames differed", finished, n,
                 static_cast<unsigned long long>(differed));
    std::fflush(stderr);
  };
  auto complete = [&](size_t slot) {
    done[slot] = true;
    ++finished;
    differed += rr.traces[slot].frames_differed;
    while (emitted < n && done[emitted]) {
      if (run.progress) std::fputs("\r\033[K", stderr);
      if (run.on_trace) run.on_trace(rr.traces[emitted], logs[emitted]);
      ++emitted;
    }
    progress();
  };
  progress();
  const char* in_process = std::getenv("GLTAPE_COMPARE_IN_PROCESS");
  const int jobs = std::max(1, run.jobs);
  if (in_process && std::strcmp(in_process, "1") == 0) {
    for (size_t i = 0; i < n; ++i) {
      rr.traces[i] = compare_trace(files[i], indices[i], opt, &logs[i]);
      complete(i);
    }
  } else {
    std::vector<Worker> workers;
    size_t next = 0;
    while (next < n || !workers.empty()) {
      while (workers.size() < static_cast<size_t>(jobs) && next < n) {
        size_t slot = next++;
        int fds[2];
        std::fflush(stdout);
        std::fflush(stderr);
        pid_t pid = -1;
        if (::pipe(fds) == 0) {
          pid = ::fork();
          if (pid < 0) {
            ::close(fds[0]);
            ::close(fds[1]);
          }
        }
        if (pid == 0) {
          ::close(fds[0]);
          std::string log;
          TraceResult t = compare_trace(files[slot], indices[slot], opt, &log);
          Json j = Json::object();
          j["result"] = to_json(t);
          j["log"] = log;
          std::vector<uint8_t> cbor = Json::to_cbor(j);
          write_all(fds[1], std::string(cbor.begin(), cbor.end()));
          ::close(fds[1]);
          ::_exit(0);
        }
        if (pid < 0) {
          // No process to spare: compare it here.
          rr.traces[slot] = compare_trace(files[slot], indices[slot], opt, &logs[slot]);
          complete(slot);
          continue;
        }
        ::close(fds[1]);
        workers.push_back(Worker{pid, fds[0], slot, {}});
      }
      if (workers.empty()) continue;
      std::vector<pollfd> pfds;
      for (const Worker& w : workers) pfds.push_back(pollfd{w.fd, POLLIN, 0});
      if (::poll(pfds.data(), pfds.size(), -1) < 0 && errno != EINTR) break;
      for (size_t k = workers.size(); k-- > 0;) {
        if (!(pfds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Worker& w = workers[k];
        char buf[65536];
        ssize_t got = ::read(w.fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
          w.payload.append(buf, static_cast<size_t>(got));
          continue;
        }
        ::close(w.fd);
        int status = 0;
        while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {}
        Json j = Json::from_cbor(w.payload, /*strict=*/true, /*allow_exceptions=*/false);
        std::string err;
        TraceResult t;
        if (!j.is_discarded() && from_json(member(j, "result"), &t, &err)) {
          rr.traces[w.slot] = std::move(t);
          logs[w.slot] = text(member(j, "log"));
        } else {
          std::string why = WIFSIGNALED(status)
                                ? "the compare process crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                : "the compare process exited with status " + std::to_string(WEXITSTATUS(status)) +
                                      " without a result";
          rr.traces[w.slot] = crashed(files[w.slot], indices[w.slot], opt, why);
          logs[w.slot] = files[w.slot] + ": error: " + why + "\n";
        }
        size_t slot = w.slot;
        workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(k));
        complete(slot);
      }
    }
  }
  if (run.progress) std::fputs("\r\033[K", stderr);
  return rr;
}

}  // namespace gltape::conformance
