// Backend specs (NAME[:OPTION=VALUE,...]), the factory, and probing a backend
// in a child process.
#include <GL/gl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <cstring>

#include <softgl/softgl.h>

#include "backends.h"

namespace gltape::replay {

bool Backend::read_pixel(uint32_t x, uint32_t y, PixelValue* out, std::string* err) {
  Buffers b;
  if (!read_buffers(&b, err)) return false;
  if (x >= b.width || y >= b.height) {
    *err = "pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " + std::to_string(b.width) + "x" +
           std::to_string(b.height) + " drawable";
    return false;
  }
  const size_t i = size_t(y) * b.width + x;
  std::memcpy(out->color, &b.color[i * 4], 4);
  out->has_depth = !b.depth.empty();
  out->depth = out->has_depth ? b.depth[i] : 0.0f;
  out->has_stencil = !b.stencil.empty();
  out->stencil = out->has_stencil ? b.stencil[i] : 0;
  return true;
}

void Backend::take_fragments(std::vector<softgl_fragment>* out) { out->clear(); }

uint32_t map_to_single_buffer(uint32_t buffer, uint32_t the_buffer) {
  switch (buffer) {
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK: return the_buffer;
    default: return buffer;
  }
}

std::vector<std::string> backend_names() { return {"soft", "osmesa", "egl", "window"}; }

std::string BackendSpec::options_text() const {
  std::string s;
  auto add = [&](const std::string& o) { s += (s.empty() ? "" : ",") + o; };
  for (const auto& [var, value] : env) add("env." + var + "=" + value);
  if (!lib.empty()) add("lib=" + lib);
  if (device >= 0) add("device=" + std::to_string(device));
  if (!platform.empty()) add("platform=" + platform);
  return s;
}

std::string BackendSpec::text() const {
  std::string o = options_text();
  return o.empty() ? name : name + ":" + o;
}

bool parse_backend_spec(const std::string& text, BackendSpec* out, std::string* err) {
  BackendSpec spec;
  size_t colon = text.find(':');
  spec.name = text.substr(0, colon);
  bool known = false;
  for (const std::string& n : backend_names()) known = known || n == spec.name;
  if (!known) {
    *err = "unknown backend '" + spec.name + "' in '" + text + "' (soft, osmesa, egl, window)";
    return false;
  }
  if (colon != std::string::npos) {
    std::string rest = text.substr(colon + 1);
    size_t start = 0;
    while (start <= rest.size()) {
      size_t comma = rest.find(',', start);
      std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      start = comma == std::string::npos ? rest.size() + 1 : comma + 1;
      size_t eq = item.find('=');
      std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
      auto bad = [&](const std::string& why) {
        *err = "backend '" + text + "': option '" + item + "': " + why;
        return false;
      };
      if (eq == std::string::npos || key.empty()) return bad("not OPTION=VALUE");
      if (key.rfind("env.", 0) == 0) {
        std::string var = key.substr(4);
        if (var.empty() || var.find_first_of("= ") != std::string::npos) return bad("not env.VAR=VALUE");
        spec.env.emplace_back(var, value);
      } else if (key == "lib" && (spec.name == "osmesa" || spec.name == "egl")) {
        if (value.empty()) return bad("lib wants a path");
        spec.lib = value;
      } else if (key == "device" && spec.name == "egl") {
        char* end = nullptr;
        long d = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end || d < 0 || d > 1023) return bad("device wants a number from 0");
        spec.device = static_cast<int>(d);
      } else if (key == "platform" && spec.name == "egl") {
        if (value != "surfaceless" && value != "device") return bad("platform is surfaceless or device");
        spec.platform = value;
      } else {
        std::string takes = spec.name == "egl"      ? "env.VAR, lib, device, platform"
                            : spec.name == "osmesa" ? "env.VAR, lib"
                                                    : "env.VAR";
        return bad("unknown option '" + key + "' (" + spec.name + " takes " + takes + ")");
      }
    }
  }
  *out = std::move(spec);
  return true;
}

void apply_backend_environment(const BackendSpec& spec) {
  for (const auto& [var, value] : spec.env) ::setenv(var.c_str(), value.c_str(), 1);
}

std::unique_ptr<Backend> make_backend(const BackendSpec& spec, std::string* err) {
  // Tests only: a run that must not touch GL (compare of two stored-frames sides) dies loudly if it makes a backend.
  if (const char* no_gl = std::getenv("GLTAPE_TEST_NO_GL"); no_gl && std::strcmp(no_gl, "1") == 0) {
    std::fprintf(stderr, "gltape: GLTAPE_TEST_NO_GL=1, yet backend %s was asked for\n", spec.name.c_str());
    std::abort();
  }
  apply_backend_environment(spec);
  std::string e;
  std::unique_ptr<Backend> b;
  if (spec.name == "soft") b = make_soft_backend(&e);
  else if (spec.name == "osmesa") b = make_osmesa_backend(spec, &e);
  else if (spec.name == "egl") b = make_egl_backend(spec, &e);
  else if (spec.name == "window") b = make_window_backend(&e);
  else e = "unknown backend '" + spec.name + "' (soft, osmesa, egl, window)";
  if (!b) {
    if (err) *err = e;
    return nullptr;
  }
  b->set_options_text(spec.options_text());
  return b;
}

std::unique_ptr<Backend> make_backend(const std::string& text, std::string* err) {
  BackendSpec spec;
  std::string e;
  if (!parse_backend_spec(text, &spec, &e)) {
    if (err) *err = e;
    return nullptr;
  }
  return make_backend(spec, err);
}

namespace {

// In the probing child: make the backend, a small context, ask glGetString.
// The answer: "1\nRENDERER\nVERSION" or "0\nWHY".
std::string probe_here(const std::string& text) {
  std::string err;
  std::unique_ptr<Backend> b = make_backend(text, &err);
  if (!b) return "0\n" + err;
  trace::FramebufferConfig config;
  if (!b->create_context(1, 0, config, &err) || !b->make_current(1, 16, 16, &err)) return "0\n" + err;
  auto get_string = reinterpret_cast<const GLubyte* (*)(GLenum)>(b->get_proc_address("glGetString"));
  if (!get_string) return "0\nno glGetString";
  auto str = [&](GLenum e) {
    const char* s = reinterpret_cast<const char*>(get_string(e));
    return std::string(s ? s : "?");
  };
  std::string answer = "1\n" + str(GL_RENDERER) + "\n" + str(GL_VERSION);
  b->make_current(0, 0, 0, &err);
  return answer;
}

}  // namespace

BackendProbe probe_backend(const std::string& text, double timeout_seconds) {
  BackendProbe p;
  p.spec = text;
  BackendSpec spec;
  if (!parse_backend_spec(text, &spec, &p.why)) return p;
  int fds[2];
  if (::pipe(fds) != 0) {
    p.why = std::string("cannot make a pipe: ") + std::strerror(errno);
    return p;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    p.why = std::string("cannot fork: ") + std::strerror(errno);
    return p;
  }
  if (pid == 0) {
    ::close(fds[0]);
    std::string answer = probe_here(text);
    size_t done = 0;
    while (done < answer.size()) {
      ssize_t n = ::write(fds[1], answer.data() + done, answer.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += static_cast<size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string answer;
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  bool hung = false;
  while (true) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      hung = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    int r = ::poll(&pfd, 1, static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    char buf[4096];
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    answer.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  if (hung) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (hung) {
    p.why = "no answer within " + std::to_string(static_cast<int>(timeout_seconds)) + " s";
  } else if (answer.rfind("1\n", 0) == 0) {
    size_t nl = answer.find('\n', 2);
    p.available = true;
    p.renderer = answer.substr(2, nl == std::string::npos ? std::string::npos : nl - 2);
    p.version = nl == std::string::npos ? "" : answer.substr(nl + 1);
  } else if (answer.rfind("0\n", 0) == 0) {
    p.why = answer.substr(2);
  } else if (WIFSIGNALED(status)) {
    p.why = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  } else {
    p.why = "exited with status " + std::to_string(WEXITSTATUS(status)) + " without an answer";
  }
  return p;
}

}  // namespace gltape::replay
