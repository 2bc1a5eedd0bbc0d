// gltape capture [-o FILE] [--frames N] [--snapshots] -- PROGRAM [ARGS...]
// Runs PROGRAM with libgltape-capture.so preloaded (capture/README.md) and
// returns its exit status.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli_parse.h"

namespace gltape::cli {

namespace {

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string self_dir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  buf[n] = '\0';
  std::string p(buf);
  size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

// GLTAPE_CAPTURE_LIB, else next to the gltape binary, else the build tree's capture/.
std::string find_shim() {
  if (const char* env = std::getenv("GLTAPE_CAPTURE_LIB"); env && *env) return env;
  std::string dir = self_dir();
  for (const std::string& cand : {dir + "/libgltape-capture.so", dir + "/../capture/libgltape-capture.so",
                                  dir + "/../lib/gltape/libgltape-capture.so"})
    if (exists(cand)) {
      char real[4096];
      return ::realpath(cand.c_str(), real) ? std::string(real) : cand;
    }
  return {};
}

std::string absolute(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char cwd[4096];
  if (!::getcwd(cwd, sizeof cwd)) return path;
  return std::string(cwd) + "/" + path;
}

// NAME.gltape in the current folder, NAME.1.gltape... if taken.
std::string default_output(const std::string& program) {
  std::string name = program.substr(program.rfind('/') == std::string::npos ? 0 : program.rfind('/') + 1);
  if (name.empty()) name = "trace";
  std::string base = absolute(name);
  if (!exists(base + ".gltape")) return base + ".gltape";
  for (int i = 1;; ++i) {
    std::string p = base + "." + std::to_string(i) + ".gltape";
    if (!exists(p)) return p;
  }
}

pid_t g_child = -1;
void forward_signal(int sig) {
  if (g_child > 0) ::kill(g_child, sig);
}

}  // namespace

int cmd_capture(int argc, char** argv) {
  CLI::App app{
      "Run PROGRAM with the capture shim preloaded and record every GL/GLX/EGL call it makes.\n"
      "The trace is NAME.gltape in the current folder (never overwritten: NAME.1.gltape, ...)\n"
      "unless -o is given. The same settings work as environment variables for a manual\n"
      "LD_PRELOAD=libgltape-capture.so: GLTAPE_OUTPUT, GLTAPE_FRAMES, GLTAPE_SNAPSHOTS.\n"
      "Returns PROGRAM's exit status (0 when --frames ended it).",
      argv[0]};
  std::string output;
  uint64_t frames = 0;
  bool snapshots = false;
  std::vector<std::string> command;
  app.add_option("-o,--output", output, "trace file to write (an existing one is replaced)");
  app.add_option("--frames", frames, "finish the trace and end the program after N frames")->check(CLI::PositiveNumber);
  app.add_flag("--snapshots", snapshots, "also record colour, depth and stencil at every frame end");
  app.add_option("command", command, "-- PROGRAM [ARGS...]")->required();
  app.prefix_command(false);
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;

  std::string shim = find_shim();
  if (shim.empty()) {
    std::fprintf(
        stderr,
        "gltape capture: libgltape-capture.so not found (next to gltape, in ../capture/, or set GLTAPE_CAPTURE_LIB)\n");
    return kExitUsage;
  }
  std::string path;
  if (!output.empty()) {
    path = absolute(output);
    if (exists(path) && ::unlink(path.c_str()) != 0) {
      std::fprintf(stderr, "gltape capture: cannot replace %s: %s\n", path.c_str(), std::strerror(errno));
      return kExitUsage;
    }
  } else {
    path = default_output(command[0]);
  }

  std::string preload = shim;
  if (const char* old = std::getenv("LD_PRELOAD"); old && *old) preload += std::string(":") + old;
#ifdef GLTAPE_SANITIZER_RUNTIME
  // a sanitizer build's shim: its runtime must be the first library loaded
  preload = std::string(GLTAPE_SANITIZER_RUNTIME) + ":" + preload;
#endif
  ::setenv("LD_PRELOAD", preload.c_str(), 1);
  ::setenv("GLTAPE_OUTPUT", path.c_str(), 1);
  if (frames) ::setenv("GLTAPE_FRAMES", std::to_string(frames).c_str(), 1);
  else ::unsetenv("GLTAPE_FRAMES");
  if (snapshots) ::setenv("GLTAPE_SNAPSHOTS", "1", 1);
  else ::unsetenv("GLTAPE_SNAPSHOTS");

  std::vector<char*> args;
  for (auto& a : command) args.push_back(a.data());
  args.push_back(nullptr);
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "gltape capture: fork: %s\n", std::strerror(errno));
    return kExitUsage;
  }
  if (pid == 0) {
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "gltape capture: cannot run %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  // Like system(): the terminal's ^C reaches the program; we wait for it.
  // A SIGTERM/SIGHUP sent to gltape is passed on.
  g_child = pid;
  struct sigaction ign {
  }, fwd{}, old_int{}, old_quit{}, old_term{}, old_hup{};
  ign.sa_handler = SIG_IGN;
  fwd.sa_handler = forward_signal;
  ::sigaction(SIGINT, &ign, &old_int);
  ::sigaction(SIGQUIT, &ign, &old_quit);
  ::sigaction(SIGTERM, &fwd, &old_term);
  ::sigaction(SIGHUP, &fwd, &old_hup);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGQUIT, &old_quit, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  ::sigaction(SIGHUP, &old_hup, nullptr);

  if (exists(path)) std::fprintf(stderr, "gltape capture: trace %s\n", path.c_str());
  else
    std::fprintf(stderr, "gltape capture: no trace written at %s (%s made no GL call, or the line above says why)\n",
                 path.c_str(), command[0].c_str());
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) {
    std::fprintf(stderr, "gltape capture: %s ended by signal %d (%s)\n", command[0].c_str(), WTERMSIG(status),
                 strsignal(WTERMSIG(status)));
    return 128 + WTERMSIG(status);
  }
  return 1;
}

}  // namespace gltape::cli
