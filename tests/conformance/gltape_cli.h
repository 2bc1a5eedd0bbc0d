// What the end-to-end conformance tests share: running the gltape command
// (GLTAPE_BIN, set by tests/conformance/CMakeLists.txt), a work directory per
// test process, the synthetic scene trace written there, and file reading.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gltape/backend.h"
#include "gltape/conformance/report_images.h"
#include "test_trace.h"

namespace gltape::test {

// What one run of gltape printed (stdout and stderr together) and its exit status.
struct CmdResult {
  int status = -1;
  std::string out;
  std::vector<std::string> lines() const {
    std::vector<std::string> v;
    std::stringstream ss(out);
    for (std::string l; std::getline(ss, l);) v.push_back(l);
    return v;
  }
  std::string last_line() const {
    auto v = lines();
    return v.empty() ? "" : v.back();
  }
  bool has(const std::string& s) const { return out.find(s) != std::string::npos; }
};

// A word for /bin/sh, single-quoted.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs gltape with the arguments (each quoted), `env` ("VAR=VALUE ...") before it.
inline CmdResult gltape(const std::vector<std::string>& args, const std::string& env = "") {
  std::string cmd = env + " " + quote(GLTAPE_BIN);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " 2>&1";
  CmdResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  return r;
}

// $TMPDIR/gltape-conformance-PID: one directory per test process (ctest runs each test in its own).
inline std::string work_dir() {
  static std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    std::string d = std::string(t ? t : "/tmp") + "/gltape-conformance-" + std::to_string(::getpid());
    std::string err;
    conformance::make_dirs(d, &err);
    return d;
  }();
  return dir;
}

// Whether this machine has the backend (its spec makes one).
inline bool have(const std::string& backend) {
  std::string err;
  return replay::make_backend(backend, &err) != nullptr;
}

// The scene trace (test_trace.h) written to work_dir()/name; its path.
inline std::string scene(const std::string& name, SceneOptions opt = {}, SceneCalls* calls = nullptr) {
  std::string path = work_dir() + "/" + name;
  EXPECT_TRUE(write_scene_trace(path, opt, calls)) << path;
  return path;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace gltape::test
