// End to end: backend specs (NAME[:OPTION=VALUE,...]) and each compare side
// in its own child process: two builds/drivers of one library in one
// compare, a side that crashes or hangs named with its call while the next
// trace is still compared, bad specs, and `replay --list-backends`.
#include <gtest/gtest.h>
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
#include "gltape_cli.h"
#include "test_trace.h"

namespace gltape::test {
namespace {

bool available(const std::string& spec) { return replay::probe_backend(spec).available; }

// A trace that calls what a backend lacks: replay and compare say so, one
// line a feature, before the first frame (and compare lists it with what
// that side could not reproduce).
TEST(CompareSides, WhatASideLacksIsSaidBeforeTheFirstFrame) {
  if (!have("soft")) GTEST_SKIP() << "needs the soft backend";
  SceneOptions opt;
  opt.sample_mask = true;  // soft lacks ARB_texture_multisample
  const std::string t = scene("lacks.gltape", opt);
  const std::string line = "soft lacks GL_ARB_texture_multisample: glSampleMaski first at call ";
  CmdResult r = gltape({"replay", t, "--backend", "soft"});
  ASSERT_TRUE(r.has("gltape replay: " + line)) << r.out;
  EXPECT_TRUE(r.has("(used 3 times)")) << r.out;
  EXPECT_EQ(r.lines().front().rfind("gltape replay: soft lacks", 0), 0u) << r.out;  // before anything else
  const std::string other = have("osmesa") ? "osmesa" : "soft";
  if (other == "osmesa") {
    CmdResult o = gltape({"replay", t, "--backend", "osmesa"});
    EXPECT_FALSE(o.has("lacks")) << o.out;  // Mesa has it
  }
  const std::string report = work_dir() + "/lacks-report";
  CmdResult c = gltape({"compare", t, "--a", "soft", "--b", other, "--report", report});
  EXPECT_TRUE(c.has(": side A: " + line)) << c.out;
  EXPECT_NE(slurp(report + "/results.json").find(line), std::string::npos);
}

TEST(BackendSpec, ParsesOptionsIntoACanonicalText) {
  replay::BackendSpec s;
  std::string err;
  ASSERT_TRUE(replay::parse_backend_spec("egl:platform=device,env.A=1,device=2,lib=/x/libEGL.so,env.B=x=y", &s, &err))
      << err;
  EXPECT_EQ(s.name, "egl");
  ASSERT_EQ(s.env.size(), 2u);
  EXPECT_EQ(s.env[1].first, "B");
  EXPECT_EQ(s.env[1].second, "x=y");
  EXPECT_EQ(s.device, 2);
  EXPECT_EQ(s.text(), "egl:env.A=1,env.B=x=y,lib=/x/libEGL.so,device=2,platform=device");
  ASSERT_TRUE(replay::parse_backend_spec("soft", &s, &err));
  EXPECT_EQ(s.text(), "soft");
  EXPECT_FALSE(replay::parse_backend_spec("soft:lib=/x.so", &s, &err));  // lib is osmesa's and egl's
  EXPECT_NE(err.find("unknown option 'lib'"), std::string::npos) << err;
  EXPECT_FALSE(replay::parse_backend_spec("osmesa:", &s, &err));
  EXPECT_FALSE(replay::parse_backend_spec("egl:platform=x11", &s, &err));
  EXPECT_FALSE(replay::parse_backend_spec("egl:device=-1", &s, &err));
  EXPECT_FALSE(replay::parse_backend_spec("osmesa:env.=1", &s, &err));
}

// A bad spec: one line naming it, exit 2, for compare (either side) and replay.
TEST(BackendSpec, ABadSpecIsOneLineAndExit2) {
  std::string t = scene("bad-spec.gltape");
  for (const auto& args : std::vector<std::vector<std::string>>{{"compare", "--a", "osmesa:bogus=1", "--b", "soft", t},
                                                                {"compare", "--a", "soft", "--b", "nosuch", t},
                                                                {"replay", t, "--backend", "osmesa:bogus=1"},
                                                                {"replay", t, "--backend", "nosuch:env.X=1"}}) {
    CmdResult r = gltape(args);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_EQ(r.lines().size(), 1u) << r.out;
    EXPECT_TRUE(r.has("'bogus'") || r.has("'nosuch'")) << r.out;
  }
}

// osmesa twice in one compare, once with Mesa's softpipe driver: each side's
// env reaches its own process (the descriptions name llvmpipe and softpipe),
// and the two agree under the default policy.
TEST(CompareSides, TwoOsmesaDriversInOneCompareAgree) {
  const std::string soft_pipe = "osmesa:env.GALLIUM_DRIVER=softpipe";
  replay::BackendProbe a = replay::probe_backend("osmesa"), b = replay::probe_backend(soft_pipe);
  if (!a.available || !b.available) GTEST_SKIP() << "needs osmesa: " << a.why << b.why;
  if (a.renderer.find("llvmpipe") == std::string::npos || b.renderer.find("softpipe") == std::string::npos)
    GTEST_SKIP() << "osmesa here is " << a.renderer << " / " << b.renderer;
  SceneOptions o;
  o.sloped_triangle = true;
  std::string t = scene("two-drivers.gltape", o);
  std::string report = work_dir() + "/two-drivers-report";
  CmdResult r = gltape({"compare", "--a", "osmesa", "--b", soft_pipe, "--report", report, t});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  std::string json = slurp(report + "/results.json");
  size_t da = json.find("\"description_a\""), db = json.find("\"description_b\"");
  ASSERT_NE(da, std::string::npos) << json;
  ASSERT_NE(db, std::string::npos) << json;
  std::string desc_a = json.substr(da, json.find('\n', da) - da), desc_b = json.substr(db, json.find('\n', db) - db);
  EXPECT_NE(desc_a.find("llvmpipe"), std::string::npos) << desc_a;
  EXPECT_NE(desc_b.find("softpipe"), std::string::npos) << desc_b;
  EXPECT_NE(desc_b.find("[env.GALLIUM_DRIVER=softpipe]"), std::string::npos) << desc_b;
  // The same in one process (GLTAPE_COMPARE_IN_PROCESS=1): both sides share one libOSMesa there, so only the
  // comparison is checked.
  r = gltape({"compare", "--a", "osmesa", "--b", "osmesa", t}, "GLTAPE_COMPARE_IN_PROCESS=1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

// lib=PATH: a side loads that file as its libOSMesa (here a copy of the
// system's under another name, as a second build of Mesa would be), in its
// own process; the description names the option; a library that cannot be
// loaded is one line naming it, exit 2.
TEST(CompareSides, AnotherBuildsLibraryThroughLib) {
  replay::BackendProbe sys = replay::probe_backend("osmesa");
  if (!sys.available) GTEST_SKIP() << "needs osmesa: " << sys.why;
  const char* const kSystemLibs[] = {"/usr/lib/x86_64-linux-gnu/libOSMesa.so.8", "/usr/lib/libOSMesa.so.8"};
  std::string system_lib;
  for (const char* l : kSystemLibs)
    if (access(l, R_OK) == 0) system_lib = l;
  if (system_lib.empty()) GTEST_SKIP() << "no libOSMesa.so.8 at a known path";
  const std::string copy = work_dir() + "/libOSMesa-other-build.so";
  {
    std::ifstream in(system_lib, std::ios::binary);
    std::ofstream out(copy, std::ios::binary);
    out << in.rdbuf();
  }
  const std::string other = "osmesa:lib=" + copy;
  std::string t = scene("other-build.gltape");
  std::string report = work_dir() + "/other-build-report";
  CmdResult r = gltape({"compare", "--a", "osmesa", "--b", other, "--report", report, t});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  std::string json = slurp(report + "/results.json");
  EXPECT_NE(json.find("[lib=" + copy + "]"), std::string::npos) << json;
  const std::string missing = work_dir() + "/no-such-libOSMesa.so";
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"compare", "--a", "soft", "--b", "osmesa:lib=" + missing, t},
                                             {"replay", t, "--backend", "osmesa:lib=" + missing}}) {
    r = gltape(args);
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_TRUE(r.has(missing)) << r.out;
    EXPECT_FALSE(r.has("frames: 3 matched")) << r.out;
  }
}

// A side that crashes (GLTAPE_TEST_CRASH_AT_CALL=K, given as that side's env
// option: the side's child faults while executing call K): one line naming the side, its spec and the call,
// exit 3, and the next trace of the same command is still compared.
TEST(CompareSides, ACrashingSideIsNamedAndTheNextTraceIsCompared) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer build reports the fault itself";
#endif
  if (!available("soft")) GTEST_SKIP() << "needs the soft backend";
  SceneCalls calls, short_calls;
  std::string t = scene("crash-long.gltape", {}, &calls);
  SceneOptions one;
  one.frames = 1;
  std::string next = scene("crash-short.gltape", one, &short_calls);
  uint64_t k = calls.red_rect[1];
  ASSERT_GT(k, short_calls.calls);  // the second trace ends before the crash's call
  const std::string crashing = "soft:env.GLTAPE_TEST_CRASH_AT_CALL=" + std::to_string(k);
  for (const std::string jobs : {"1", "2"}) {
    CmdResult r = gltape({"compare", "--jobs", jobs, "--a", "soft", "--b", crashing, t, next});
    EXPECT_EQ(r.status, 3) << r.out;
    EXPECT_TRUE(
        r.has("error: side B (" + crashing + ") crashed (signal 11) at call " + std::to_string(k) + ", frame 1\n"))
        << r.out;
    EXPECT_TRUE(r.has(next + ": soft vs " + crashing + ": 1 frame, 1 matched, 0 differed\n")) << r.out;
    EXPECT_EQ(r.last_line(), "frames: 2 matched, 0 differed") << r.out;  // frame 0 of the first, and the second
  }
  // Side A, with bisection: the same line, A named.
  CmdResult r = gltape({"compare", "--a", crashing, "--b", "soft", "--bisect", t});
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("error: side A (" + crashing + ") crashed (signal 11) at call " + std::to_string(k))) << r.out;
}

// A side that stops answering (GLTAPE_TEST_HANG_AT=K) is killed after the
// timeout (GLTAPE_COMPARE_TIMEOUT seconds) and reported as hung at its call.
TEST(CompareSides, AHungSideIsKilledAndNamed) {
  if (!available("soft")) GTEST_SKIP() << "needs the soft backend";
  SceneCalls calls;
  std::string t = scene("hang.gltape", {}, &calls);
  uint64_t k = calls.blue_rect[2];
  const std::string hanging = "soft:env.GLTAPE_TEST_HANG_AT=" + std::to_string(k);
  CmdResult r = gltape({"compare", "--a", "soft", "--b", hanging, t}, "GLTAPE_COMPARE_TIMEOUT=2");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("error: side B (" + hanging + ") hung (no answer within 2 s; killed) at call " + std::to_string(k) +
                    ", frame 2\n"))
      << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 0 differed") << r.out;
}

// `replay --list-backends`: one line per backend; soft with its GL_RENDERER and GL_VERSION.
TEST(ReplayListBackends, ListsSoftWithItsRenderer) {
  if (!available("soft")) GTEST_SKIP() << "soft is not in this build";
  CmdResult r = gltape({"replay", "--list-backends"});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.lines().size(), replay::backend_names().size()) << r.out;
  ASSERT_FALSE(r.lines().empty()) << r.out;
  EXPECT_EQ(r.lines()[0].rfind("soft: gltape soft, ", 0), 0u) << r.out;
  for (const std::string& l : r.lines()) {
    std::string name = l.substr(0, l.find(':'));
    bool known = false;
    for (const std::string& n : replay::backend_names()) known = known || n == name;
    EXPECT_TRUE(known) << l;
  }
}

}  // namespace
}  // namespace gltape::test
