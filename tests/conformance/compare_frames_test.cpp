// End to end: stored reference frames (`gltape replay --save-frames`,
// `compare --a/--b frames:FILE`) and expected differences (`compare
// --expect`), on synthetic traces and the committed corpus.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "gltape/backend.h"
#include "gltape/conformance/report_images.h"
#include "gltape/frames_file.h"
#include "gltape_cli.h"
#include "test_trace.h"

namespace gltape::test {
namespace {

#define NEED(backend) \
  if (!have(backend)) GTEST_SKIP() << "needs the " backend " backend"

void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// Saves the trace's frames from a backend; the path of the frames file.
std::string save(const std::string& trace, const std::string& backend, const std::string& name) {
  std::string frames = work_dir() + "/" + name;
  CmdResult r = gltape({"replay", trace, "--backend", backend, "--save-frames", frames});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("frames saved to " + frames)) << r.out;
  return frames;
}

// The "  frame N ..." lines of a compare output, in order.
std::vector<std::string> frame_lines(const std::string& out) {
  std::vector<std::string> lines;
  std::stringstream ss(out);
  std::string line;
  while (std::getline(ss, line))
    if (line.rfind("  frame ", 0) == 0) lines.push_back(line);
  return lines;
}

TEST(CompareFrames, SavedFromSoftMatchesSoftExactly) {
  NEED("soft");
  std::string t = scene("stored.gltape");
  std::string f = save(t, "soft", "stored-soft.frames");
  // The file says what it holds.
  frames::FramesReader reader;
  std::string err;
  ASSERT_TRUE(reader.open(f, &err)) << err;
  EXPECT_EQ(reader.field("backend"), "soft");
  EXPECT_EQ(reader.field("trace.file"), "stored.gltape");
  EXPECT_EQ(reader.field("trace.header.program"), "conformance-scene");
  EXPECT_FALSE(reader.field("renderer").empty());
  EXPECT_EQ(reader.field("trace.crc32c").size(), 8u);
  std::vector<frames::IndexEntry> index;
  ASSERT_TRUE(reader.read_index(&index, &err)) << err;
  ASSERT_EQ(index.size(), 3u);
  EXPECT_EQ(index[0].width, kSceneSize);
  EXPECT_EQ(index[0].planes, frames::kPlaneColor | frames::kPlaneDepth | frames::kPlaneStencil);

  CmdResult r = gltape({"compare", t, "--a", "soft", "--b", "frames:" + f, "--tolerance", "exact"});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  // Either side may be the stored one.
  r = gltape({"compare", t, "--a", "frames:" + f, "--b", "soft", "--tolerance", "exact"});
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

TEST(CompareFrames, AgainstStoredFramesAPerturbationIsFoundAndBisectIsSkippedInOneLine) {
  NEED("soft");
  SceneCalls calls;
  std::string t = scene("stored-perturb.gltape", {}, &calls);
  std::string f = save(t, "soft", "stored-perturb.frames");
  // The live side B gets the test's magenta square in frame 1.
  CmdResult r = gltape({"compare", t, "--a", "frames:" + f, "--b", "soft", "--bisect"},
                       "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[1]));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 1 differed") << r.out;
  EXPECT_TRUE(r.has("frame 1 differs: color: 16 px differ")) << r.out;
  EXPECT_TRUE(r.has("gltape compare: warning: --bisect needs two live sides (frames:" + f +
                    " is stored frames); comparing without it"))
      << r.out;
  EXPECT_FALSE(r.has("first divergent call")) << r.out;
}

// Frames saved from osmesa stand for osmesa: the same verdict, frame by
// frame, as the direct comparison, on corpus traces that differ today.
TEST(CompareFrames, SavedFromOsmesaGivesTheDirectComparisonsVerdicts) {
  NEED("soft");
  NEED("osmesa");
  for (const char* name : {"texturing", "transparency", "gears"}) {
    std::string t = std::string(GLTAPE_TRACES) + "/" + name + ".gltape";
    std::string f = save(t, "osmesa", std::string(name) + "-osmesa.frames");
    CmdResult direct = gltape({"compare", t, "--a", "soft", "--b", "osmesa", "-v"});
    CmdResult stored = gltape({"compare", t, "--a", "soft", "--b", "frames:" + f, "-v"});
    EXPECT_EQ(stored.status, direct.status) << direct.out << stored.out;
    EXPECT_EQ(stored.last_line(), direct.last_line()) << direct.out << stored.out;
    std::vector<std::string> a = frame_lines(direct.out), b = frame_lines(stored.out);
    EXPECT_FALSE(a.empty()) << direct.out;
    EXPECT_EQ(a, b) << direct.out << stored.out;
  }
}

// Two stored sets, no GL: GLTAPE_TEST_NO_GL=1 makes replay::make_backend
// abort if anything asks for a backend (tests only).
TEST(CompareFrames, FramesAgainstFramesMakesNoBackend) {
  NEED("soft");
  std::string t = scene("nogl.gltape");
  std::string x = save(t, "soft", "nogl-x.frames");
  std::string y = save(t, "soft", "nogl-y.frames");
  CmdResult r = gltape({"compare", "--a", "frames:" + x, "--b", "frames:" + y, t}, "GLTAPE_TEST_NO_GL=1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  // The same in one process.
  r = gltape({"compare", "--a", "frames:" + x, "--b", "frames:" + y, t},
             "GLTAPE_TEST_NO_GL=1 GLTAPE_COMPARE_IN_PROCESS=1");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
  // The hook is live: a live side under it fails loudly.
  r = gltape({"compare", "--a", "soft", "--b", "frames:" + y, t}, "GLTAPE_TEST_NO_GL=1");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("GLTAPE_TEST_NO_GL")) << r.out;
}

TEST(CompareFrames, FramesOfAnotherTraceAreRefused) {
  NEED("soft");
  std::string t = scene("mine.gltape");
  SceneOptions o;
  o.frames = 2;
  std::string other = scene("other.gltape", o);
  std::string f = save(other, "soft", "other.frames");
  CmdResult r = gltape({"compare", t, "--a", "soft", "--b", "frames:" + f});
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has(f + ": saved from other.gltape (")) << r.out;
}

TEST(CompareFrames, TruncatedFramesFileComparesTheFramesBeforeTheDamage) {
  NEED("soft");
  SceneOptions o;
  o.frames = 5;
  std::string t = scene("cut.gltape", o);
  std::string f = save(t, "soft", "full.frames");
  frames::FramesReader reader;
  std::string err;
  ASSERT_TRUE(reader.open(f, &err)) << err;
  std::vector<frames::IndexEntry> index;
  ASSERT_TRUE(reader.read_index(&index, &err)) << err;
  ASSERT_EQ(index.size(), 5u);
  std::string bytes = slurp(f);
  std::string cut = work_dir() + "/cut.frames";
  spit(cut, bytes.substr(0, index[3].offset + index[3].stored_size / 2));
  CmdResult r = gltape({"compare", t, "--a", "soft", "--b", "frames:" + cut});
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_TRUE(r.has("3 matched, 0 differed (incomplete)")) << r.out;
  EXPECT_TRUE(r.has(cut + ": frame 3 at byte offset " + std::to_string(index[3].offset) + ": truncated")) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 3 matched, 0 differed") << r.out;
}

// --expect: a listed difference is expected, a listed frame that matches is
// fixed, an unlisted difference fails, a malformed line is exit 2.
TEST(CompareFrames, ExpectedDifferences) {
  NEED("soft");
  SceneCalls calls;
  std::string t = scene("expect.gltape", {}, &calls);
  const std::string perturb = "GLTAPE_TEST_PERTURB=" + std::to_string(calls.red_rect[1]);  // frame 1 differs
  std::string ex = work_dir() + "/expect.txt";
  spit(ex,
       "# expected differences\n"
       "\n"
       "expect.gltape 1 magenta square of the test  # a comment\n"
       "expect 2 was different once\n"
       "other.gltape * not this trace\n");
  std::string junit = work_dir() + "/expect-junit.xml";
  std::string report = work_dir() + "/expect-report";
  CmdResult r = gltape(
      {"compare", "--a", "soft", "--b", "soft", "--expect", ex, "--junit", junit, "--report", report, t}, perturb);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(r.has("  frame 1 expected (magenta square of the test): color: 16 px differ")) << r.out;
  EXPECT_TRUE(r.has("  frame 2 fixed (remove the line " + ex + ":4)")) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 0 differed, 1 expected, 1 fixed") << r.out;
  std::string x = slurp(junit);
  EXPECT_NE(x.find("<skipped message=\"magenta square of the test\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("failures=\"0\""), std::string::npos) << x;
  std::string html = slurp(report + "/index.html");
  EXPECT_NE(html.find("magenta square of the test"), std::string::npos);
  EXPECT_NE(html.find("fixed (remove the line"), std::string::npos);
  std::string json = slurp(report + "/results.json");
  EXPECT_NE(json.find("\"expected_reason\":\"magenta square of the test\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"frames_expected\":1"), std::string::npos) << json;

  // A range that covers it, and a difference not listed.
  spit(ex, "expect.gltape 0-1 first two\n");
  r = gltape({"compare", "--a", "soft", "--b", "soft", "--expect", ex, t}, perturb);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 0 differed, 1 expected, 1 fixed") << r.out;
  spit(ex, "expect.gltape 2 not the frame that differs\n");
  r = gltape({"compare", "--a", "soft", "--b", "soft", "--expect", ex, t}, perturb);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(r.has("  frame 1 differs: color: 16 px differ")) << r.out;
  EXPECT_EQ(r.last_line(), "frames: 2 matched, 1 differed, 0 expected, 1 fixed") << r.out;

  // Malformed lines: one line naming FILE:LINE, exit 2.
  for (const char* bad : {"expect.gltape 1\n", "expect.gltape x-y reason\n", "# ok\nexpect.gltape 3-1 reason\n"}) {
    spit(ex, bad);
    r = gltape({"compare", "--a", "soft", "--b", "soft", "--expect", ex, t});
    EXPECT_EQ(r.status, 2) << bad << r.out;
    std::string line = bad[0] == '#' ? ":2: malformed line" : ":1: malformed line";
    EXPECT_TRUE(r.has("gltape compare: " + ex + line)) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
  r = gltape({"compare", "--a", "soft", "--b", "soft", "--expect", work_dir() + "/missing.txt", t});
  EXPECT_EQ(r.status, 2) << r.out;
}

}  // namespace
}  // namespace gltape::test
