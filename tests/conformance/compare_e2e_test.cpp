// End to end: `gltape compare` on synthetic traces written here, on the
// backends this machine has (each test skips when one is missing).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gltape/backend.h"
#include "gltape/conformance/report.h"
#include "gltape/conformance/report_images.h"
#include "gltape_cli.h"
#include "test_trace.h"

namespace gltape::test {
namespace {

// soft vs osmesa when both exist (the product's comparison), else osmesa with itself.
bool pick_pair(std::string* a, std::string* b) {
  if (have("soft") && have("osmesa")) {
    *a = "soft";
    *b = "osmesa";
    return true;
  }
  if (have("osmesa")) {
    *a = *b = "osmesa";
    return true;
  }
  if (have("soft")) {
    *a = *b = "soft";
    return true;
  }
  return false;
}

#define NEED_PAIR(a, b) \
  std::string a, b;     \
  if (!pick_pair(&a, &b)) GTEST_SKIP() << "no replay backend available"

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

TEST(Compare, SameTraceMatchesOnBothBackends) {
  NEED_PAIR(a, b);
  std::string t = scene("match.gltape");
  CmdResult r = gltape({"compare", "--a", a, "--b", b, t});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

TEST(Compare, SoftAgainstOsmesaWithDefaultPolicy) {
  if (!have("soft") || !have("osmesa")) GTEST_SKIP() << "needs the soft and osmesa backends";
  std::string t = scene("soft-osmesa.gltape");
  CmdResult r = gltape({"compare", t});  // the defaults: soft vs osmesa, default policy
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  // Mesa's other gallium software driver.
  r = gltape({"compare", t}, "GALLIUM_DRIVER=softpipe");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

// Found by this comparison: on a triangle whose z varies, soft's window z was
// up to 3.4e-5 (about 2.2 x 2^-16) from the exact plane at the pixel centres
// (its z plane went through the vertices snapped to 1/256 pixel), while
// llvmpipe and softpipe are within 1e-7. Now the plane goes through the
// unsnapped vertices (pipeline test Raster.SlopedDepthIsTheExactPlane).
TEST(Compare, SlopedDepthSoftAgainstOsmesa) {
  if (!have("soft") || !have("osmesa")) GTEST_SKIP() << "needs the soft and osmesa backends";
  SceneOptions o;
  o.sloped_triangle = true;
  CmdResult r = gltape({"compare", scene("sloped.gltape", o)});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

TEST(Compare, PerturbationIsCaughtAndBisectedToItsCall) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::string t = scene("perturb.gltape", {}, &calls);
  uint64_t k = calls.red_rect[1];
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", t}, "GLTAPE_TEST_PERTURB=" + std::to_string(k));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 1 differed") << r.out;
  EXPECT_NE(r.out.find("frame 1 differs: color: 16 px differ"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("first divergent call: " + std::to_string(k) + " glRectf(-0.5, -0.5, 0.5, 0.5)"),
            std::string::npos)
      << r.out;
  // Without --bisect the difference is found, no call named.
  CmdResult plain = gltape({"compare", "--a", a, "--b", b, t}, "GLTAPE_TEST_PERTURB=" + std::to_string(k));
  EXPECT_EQ(plain.status, 1);
  EXPECT_EQ(plain.out.find("first divergent call"), std::string::npos);
}

// The program's own GL error just before the differing call: bisection's
// readbacks drain it first (on osmesa they failed on it, and gl-117's frames
// bisected to no call).
TEST(Compare, PerturbationAfterTheProgramsOwnErrorIsBisectedToItsCall) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  SceneOptions o;
  o.stray_pop = true;
  std::string t = scene("perturb-stray-pop.gltape", o, &calls);
  uint64_t k = calls.red_rect[1];
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", t}, "GLTAPE_TEST_PERTURB=" + std::to_string(k));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("first divergent call: " + std::to_string(k) + " glRectf(-0.5, -0.5, 0.5, 0.5)"),
            std::string::npos)
      << r.out;
}

// A glBegin/glEnd primitive is drawn by its glEnd: bisection must stop there
// (it used to skip every glEnd and name the next draw).
TEST(Compare, PerturbationAfterAGlEndIsNamedAtThatGlEnd) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::string t = scene("perturb-end.gltape", {}, &calls);
  ASSERT_EQ(calls.triangle_end.size(), 3u);
  uint64_t k = calls.triangle_end[1];
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", t}, "GLTAPE_TEST_PERTURB=" + std::to_string(k));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("first divergent call: " + std::to_string(k) + " glEnd()"), std::string::npos) << r.out;
}

// A backend that faults (GLTAPE_TEST_CRASH_AT, tests only): `gltape replay`
// prints one line naming the call and frame and exits 3; compare, with the
// default --jobs 1, reports the trace as an error (exit 3) and goes on.
TEST(Compare, ABackendCrashIsOneLineAndExit3) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer build reports the fault itself";
#endif
  if (!have("soft")) GTEST_SKIP() << "needs the soft backend";
  SceneCalls calls;
  std::string t = scene("crash.gltape", {}, &calls);
  uint64_t k = calls.red_rect[1];
  std::string env = "GLTAPE_TEST_CRASH_AT=" + std::to_string(k);
  CmdResult r = gltape({"replay", t, "--backend", "soft"}, env);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("gltape replay: the backend crashed (signal 11) at call " + std::to_string(k) + ", frame 1"),
            std::string::npos)
      << r.out;
  r = gltape({"compare", "--a", "soft", "--b", "soft", t, t}, env);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("error: side A (soft) crashed (signal 11) at call "), std::string::npos) << r.out;
}

TEST(Compare, PerturbationAfterAStateCallIsNamedAtTheNextDraw) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::string t = scene("perturb-state.gltape", {}, &calls);
  uint64_t k = calls.blue_rect[2] - 1;  // the glColor3f before frame 2's blue rectangle
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", t}, "GLTAPE_TEST_PERTURB=" + std::to_string(k));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 1 differed") << r.out;
  EXPECT_NE(r.out.find("first divergent call: " + std::to_string(calls.blue_rect[2]) + " glRectf("), std::string::npos)
      << r.out;
}

TEST(Compare, FramesRangeLimitsWhatIsCompared) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::string t = scene("range.gltape", {}, &calls);
  std::string env = "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[1]);
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--frames", "2-", t}, env);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 1 matched, 0 differed") << r.out;
  r = gltape({"compare", "--a", a, "--b", b, "--frames", "0-1", t}, env);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 1 matched, 1 differed") << r.out;
}

TEST(Compare, BisectionLooksBeforeTheFrameWhenEarlierFramesWereNotCompared) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  SceneOptions o;
  o.clear_every_frame = false;  // what frame 0 leaves stays
  std::string t = scene("persist.gltape", o, &calls);
  // Frame 0's blue rectangle, perturbed in the top left corner no later draw covers.
  std::string env = "GLTAPE_TEST_PERTURB=" + std::to_string(calls.blue_rect[0]) + "@2,58";
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--frames", "2", "--bisect", t}, env);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 0 matched, 1 differed") << r.out;
  EXPECT_NE(r.out.find("already differ when it begins"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("first divergent call: " + std::to_string(calls.blue_rect[0]) + " glRectf("), std::string::npos)
      << r.out;
  // All frames compared: frame 0 is the first to differ, and so named.
  r = gltape({"compare", "--a", a, "--b", b, "--bisect", t}, env);
  EXPECT_EQ(r.last_line(), "frames: 0 matched, 3 differed") << r.out;
  EXPECT_NE(r.out.find("frame 0: first divergent call: " + std::to_string(calls.blue_rect[0])), std::string::npos)
      << r.out;
}

TEST(Compare, AgainstSnapshots) {
  std::string be = have("soft") ? "soft" : have("osmesa") ? "osmesa" : "";
  if (be.empty()) GTEST_SKIP() << "no replay backend available";
  SceneOptions o;
  o.triangle = false;
  o.snapshots = true;
  std::string good = scene("snap-good.gltape", o);
  CmdResult r = gltape({"compare", "--against-snapshots", "--a", be, good});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  o.wrong_snapshot_frame = 1;  // one stencil value off in frame 1's snapshot
  std::string bad = scene("snap-bad.gltape", o);
  r = gltape({"compare", "--against-snapshots", "--a", be, bad});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 1 differed") << r.out;
  EXPECT_NE(r.out.find("frame 1 differs: stencil: 1 px differ"), std::string::npos) << r.out;
  // A trace without snapshots cannot be compared with them.
  r = gltape({"compare", "--against-snapshots", "--a", be, scene("nosnap.gltape")});
  EXPECT_EQ(r.status, 2) << r.out;
}

TEST(Compare, ExitStatusesForBadInput) {
  NEED_PAIR(a, b);
  std::string t = scene("ok.gltape");
  EXPECT_EQ(gltape({"compare", "--a", a, "--b", b, work_dir() + "/missing.gltape"}).status, 2);
  EXPECT_EQ(gltape({"compare", "--tolerance", "fuzzy", t}).status, 2);
  EXPECT_EQ(gltape({"compare", "--tolerance", "color=999", t}).status, 2);
  EXPECT_EQ(gltape({"compare", "--shard", "0/2", t}).status, 2);
  EXPECT_EQ(gltape({"compare", "--shard", "3/2", t}).status, 2);
  EXPECT_EQ(gltape({"compare", "--a", "nonesuch", t}).status, 2);
  EXPECT_EQ(gltape({"compare"}).status, 2);
  std::string junk = work_dir() + "/junk.gltape";
  std::ofstream(junk) << "this is not a trace";
  CmdResult r = gltape({"compare", "--a", a, "--b", b, junk, t});
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  // A truncated trace: compared up to the damage, then exit 3.
  std::string full = slurp(t);
  std::string cut = work_dir() + "/cut.gltape";
  std::ofstream(cut, std::ios::binary) << full.substr(0, full.size() / 2);
  r = gltape({"compare", "--a", a, "--b", b, cut});
  EXPECT_EQ(r.status, 3) << r.out;
}

TEST(Compare, JunitFileIsWellFormedWithOneCasePerTraceAndDifferingFrame) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  SceneOptions o;
  o.program = "prog <b>&amp; \"x\"";
  std::string t1 = scene("junit-1.gltape", o, &calls);
  std::string t2 = scene("junit-2.gltape", o);
  std::string xml = work_dir() + "/junit.xml";
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--junit", xml, t1, t2},
                       "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[0]));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 4 matched, 2 differed") << r.out;
  std::string cmd =
      "python3 -c \"import sys, xml.etree.ElementTree as E; t = E.parse(sys.argv[1]).getroot(); "
      "print(len(t.findall('.//testcase')), len(t.findall('.//failure')))\" " +
      quote(xml);
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[64] = {};
  size_t n = std::fread(buf, 1, sizeof buf - 1, p);
  ASSERT_EQ(::pclose(p), 0) << slurp(xml);
  // Two traces (both failing: the perturbation hits frame 0 of each) + two differing frames.
  EXPECT_EQ(std::string(buf, n), "4 4\n") << slurp(xml);
}

TEST(Compare, ReportEscapesTraceTextAndHasTheImages) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  SceneOptions o;
  o.program = "<script>alert(\"pwned\")</script><img src=x onerror=alert(1)>";
  // The file name carries markup too.
  std::string t = scene("evil<i>&'name'.gltape", o, &calls);
  std::string dir = work_dir() + "/report-escape";
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", "--report", dir, t},
                       "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[1]));
  EXPECT_EQ(r.status, 1) << r.out;
  std::string html = slurp(dir + "/index.html");
  ASSERT_FALSE(html.empty());
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("<i>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&quot;pwned&quot;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("evil&lt;i&gt;&amp;&#39;name&#39;.gltape"), std::string::npos);
  EXPECT_NE(html.find("glRectf(-0.5, -0.5, 0.5, 0.5)"), std::string::npos);
  conformance::RunResults res;
  std::string err;
  ASSERT_TRUE(conformance::read_results_json(dir + "/results.json", &res, &err)) << err;
  ASSERT_EQ(res.traces.size(), 1u);
  EXPECT_EQ(res.traces[0].program(), o.program);
  ASSERT_EQ(res.traces[0].frames.size(), 3u);
  for (const auto& f : res.traces[0].frames) {
    EXPECT_TRUE(f.images.count("thumb_a") && f.images.count("thumb_b")) << f.frame;
    for (const auto& [role, rel] : f.images) EXPECT_TRUE(exists(dir + "/" + rel)) << rel;
  }
  const auto& f1 = res.traces[0].frames[1];
  for (const char* role : {"diff", "depth_a", "depth_b", "depth_diff", "stencil_a", "stencil_b", "stencil_diff"})
    EXPECT_TRUE(f1.images.count(role)) << role;
  conformance::Rgba diff;
  ASSERT_TRUE(conformance::read_png(dir + "/" + f1.images.at("diff"), &diff, &err)) << err;
  EXPECT_EQ(diff.width, kSceneSize);
  EXPECT_EQ(diff.pixels[(size_t(31) * kSceneSize + 31) * 4], 255);  // the perturbed centre in red
}

TEST(Compare, ShardsMergeIntoTheWholeRunsResult) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::vector<std::string> files;
  for (int i = 0; i < 3; ++i) files.push_back(scene("shard-" + std::to_string(i) + ".gltape", {}, &calls));
  std::string env = "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[2]);
  auto args = [&](std::vector<std::string> head) {
    for (const auto& f : files) head.push_back(f);
    return head;
  };
  CmdResult whole = gltape(args({"compare", "--a", a, "--b", b}), env);
  EXPECT_EQ(whole.last_line(), "frames: 6 matched, 3 differed") << whole.out;
  std::string d1 = work_dir() + "/shard1", d2 = work_dir() + "/shard2", merged = work_dir() + "/merged";
  CmdResult s1 = gltape(args({"compare", "--a", a, "--b", b, "--shard", "1/2", "--report", d1}), env);
  CmdResult s2 = gltape(args({"compare", "--a", a, "--b", b, "--shard", "2/2", "--report", d2}), env);
  EXPECT_EQ(s1.last_line(), "frames: 2 matched, 1 differed") << s1.out;  // 1 of 3 files
  EXPECT_EQ(s2.last_line(), "frames: 4 matched, 2 differed") << s2.out;  // 2 of 3 files
  CmdResult m =
      gltape({"report", "merge", merged, d2 + "/results.json", d1 + "/results.json", "--junit", merged + "/junit.xml"});
  EXPECT_EQ(m.status, 1) << m.out;
  EXPECT_EQ(m.last_line(), whole.last_line()) << m.out;
  conformance::RunResults res;
  std::string err;
  ASSERT_TRUE(conformance::read_results_json(merged + "/results.json", &res, &err)) << err;
  ASSERT_EQ(res.traces.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(res.traces[i].index, i);  // file order restored
    EXPECT_EQ(res.traces[i].path, files[i]);
    for (const auto& f : res.traces[i].frames)
      for (const auto& [role, rel] : f.images) EXPECT_TRUE(exists(merged + "/" + rel)) << rel;
  }
  EXPECT_TRUE(exists(merged + "/index.html"));
  EXPECT_TRUE(exists(merged + "/junit.xml"));
  EXPECT_EQ(gltape({"report", "merge", merged, work_dir() + "/nonesuch.json"}).status, 3);
  EXPECT_EQ(gltape({"report"}).status, 2);
}

TEST(Compare, JobsGiveTheSameResultInFileOrder) {
  NEED_PAIR(a, b);
  SceneCalls calls;
  std::vector<std::string> files;
  for (int i = 0; i < 4; ++i) files.push_back(scene("jobs-" + std::to_string(i) + ".gltape", {}, &calls));
  std::string env = "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[0]);
  std::vector<std::string> serial = {"compare", "--a", a, "--b", b}, parallel = serial;
  parallel.push_back("--jobs");
  parallel.push_back("3");
  for (const auto& f : files) {
    serial.push_back(f);
    parallel.push_back(f);
  }
  CmdResult one = gltape(serial, env), three = gltape(parallel, env);
  EXPECT_EQ(one.status, 1);
  EXPECT_EQ(three.status, 1);
  EXPECT_EQ(three.last_line(), "frames: 8 matched, 4 differed") << three.out;
  EXPECT_EQ(three.out, one.out);  // same lines, same order
}

// The report in a real browser: it loads and shows the frames' images.
TEST(Compare, ReportRendersInHeadlessChromium) {
  NEED_PAIR(a, b);
  std::string chromium;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (::access(c, X_OK) == 0) chromium = c;
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (apt-get install chromium)";
  SceneCalls calls;
  std::string t = scene("browser.gltape", {}, &calls);
  std::string dir = work_dir() + "/report-browser";
  CmdResult r = gltape({"compare", "--a", a, "--b", b, "--bisect", "--report", dir, t},
                       "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[1]));
  ASSERT_EQ(r.status, 1) << r.out;
  std::string shot = work_dir() + "/report.png";
  std::string cmd = "timeout 120 " + chromium + " --headless --no-sandbox --disable-gpu --hide-scrollbars " +
                    "--user-data-dir=" + quote(work_dir() + "/chromium-profile") +
                    " --window-size=1000,1400 --screenshot=" + quote(shot) + " " +
                    quote("file://" + dir + "/index.html") + " > " + quote(work_dir() + "/chromium.log") + " 2>&1";
  int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << slurp(work_dir() + "/chromium.log");
  conformance::Rgba img;
  std::string err;
  ASSERT_TRUE(conformance::read_png(shot, &img, &err)) << err;
  EXPECT_EQ(img.width, 1000u);
  EXPECT_EQ(img.height, 1400u);
  // Not blank, and the frames' pictures are there: the scene's red rectangle
  // and clear colour only appear if the PNGs loaded.
  size_t red = 0, clear_colour = 0, non_background = 0;
  for (size_t i = 0; i < size_t(img.width) * img.height; ++i) {
    const uint8_t* p = &img.pixels[i * 4];
    if (p[0] > 240 && p[1] < 16 && p[2] < 16) ++red;
    if (std::abs(p[0] - 51) < 6 && std::abs(p[1] - 102) < 6 && std::abs(p[2] - 153) < 6) ++clear_colour;
    if (!(p[0] == 0xfa && p[1] == 0xfa && p[2] == 0xfa)) ++non_background;
  }
  EXPECT_GT(red, 2000u);
  EXPECT_GT(clear_colour, 2000u);
  EXPECT_GT(non_background, 20000u);
}

}  // namespace
}  // namespace gltape::test
