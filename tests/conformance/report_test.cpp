// Reports: escaping of untrusted text, results.json (its text, round trip and
// errors), JUnit well-formedness, the pictures written for a differing frame.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "gltape/conformance/report.h"
#include "gltape/conformance/report_images.h"

namespace gltape::conformance {
namespace {

std::string temp_dir(const std::string& name) {
  const char* t = std::getenv("TMPDIR");
  std::string d = std::string(t ? t : "/tmp") + "/gltape-conf-" + std::to_string(::getpid()) + "-" + name;
  std::string err;
  EXPECT_TRUE(make_dirs(d, &err)) << err;
  return d;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char kHostile[] = "<script>alert('x')</script><img src=x onerror=alert(1)>&amp;\"quoted\"\x01\xff";

TEST(Escape, HtmlEscapesMarkupAndQuotes) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  std::string e = html_escape(kHostile);
  EXPECT_EQ(e.find('<'), std::string::npos);
  EXPECT_EQ(e.find('>'), std::string::npos);
  EXPECT_EQ(e.find('"'), std::string::npos);
  EXPECT_EQ(e.find('\''), std::string::npos);
  EXPECT_NE(e.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(e.find("&amp;amp;"), std::string::npos);
}

TEST(Escape, InvalidUtf8AndControlsBecomeReplacementCharacters) {
  EXPECT_EQ(sanitize_utf8("ok \xc3\xa9 \xe2\x82\xac"), "ok \xc3\xa9 \xe2\x82\xac");  // é €
  EXPECT_EQ(sanitize_utf8("\xff"), "\xEF\xBF\xBD");
  EXPECT_EQ(sanitize_utf8("\xc0\xaf"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(sanitize_utf8("\xed\xa0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(sanitize_utf8(std::string("a\0b", 3)),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(sanitize_utf8("tab\tnl\n"), "tab\tnl\n");
}

TEST(ResultsJson, KeepsFieldOrderAndWritesWholeNumbersAsIntegers) {
  RunResults r;
  r.policy = "exact";
  TraceResult t;
  t.index = 1234567890123;
  t.path = "a.gltape";
  t.header = {{"program", "p"}, {"creator", "c"}};
  t.seconds = 2;
  FrameResult f;
  f.buffers[0].max_diff = 0.1;
  f.buffers[1].max_diff = 3;
  t.frames = {f};
  r.traces = {t};
  std::string text = results_json_text(r);
  EXPECT_EQ(text.rfind("{\"format\":\"gltape-compare-results\",\"version\":1,\"policy\":\"exact\",", 0), 0u) << text;
  EXPECT_NE(text.find("\"index\":1234567890123,\"path\":\"a.gltape\",\"header\":{\"program\":\"p\",\"creator\":\"c\"}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"seconds\":2,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"max_diff\":0.1,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"max_diff\":3,"), std::string::npos) << text;
  RunResults back;
  std::string err;
  ASSERT_TRUE(parse_results_json(text, &back, &err)) << err;
  EXPECT_EQ(back.traces.at(0).index, 1234567890123u);
  EXPECT_EQ(back.traces.at(0).frames.at(0).buffers[0].max_diff, 0.1);
  EXPECT_EQ(results_json_text(back), text);
}

TEST(ResultsJson, MalformedTextFailsWithWhereOnOneLine) {
  RunResults back;
  std::string err;
  EXPECT_FALSE(parse_results_json("{\"format\":", &back, &err));
  EXPECT_NE(err.find("line 1, column 11"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  EXPECT_EQ(err.find("json.exception"), std::string::npos) << err;
  EXPECT_FALSE(parse_results_json("{}\n[1] x", &back, &err));
  EXPECT_NE(err.find("line 2"), std::string::npos) << err;
  EXPECT_FALSE(parse_results_json("{\"format\":1e999}", &back, &err));  // a number no double holds
  EXPECT_FALSE(parse_results_json("[1]", &back, &err));
  EXPECT_EQ(err, "not a gltape compare results file");
  // Nested deeper than any stack would hold a recursive parse: an error, not a crash.
  EXPECT_FALSE(parse_results_json(std::string(100000, '[') + std::string(100000, ']'), &back, &err));
  EXPECT_FALSE(parse_results_json(std::string(100000, '['), &back, &err));
}

TEST(ResultsJson, FieldsOfAnotherTypeTakeTheirDefaults) {
  RunResults back;
  std::string err;
  ASSERT_TRUE(
      parse_results_json("{\"format\":\"gltape-compare-results\",\"traces\":[{\"path\":3,\"index\":-4,"
                         "\"header\":[1],\"frames\":[{\"width\":\"x\",\"buffers\":{\"color\":{\"bbox\":[5]}}}]}]}",
                         &back, &err))
      << err;
  ASSERT_EQ(back.traces.size(), 1u);
  EXPECT_EQ(back.traces[0].path, "");
  EXPECT_EQ(back.traces[0].index, 0u);
  EXPECT_TRUE(back.traces[0].header.empty());
  ASSERT_EQ(back.traces[0].frames.size(), 1u);
  EXPECT_EQ(back.traces[0].frames[0].width, 0u);
  EXPECT_TRUE(back.traces[0].frames[0].matched);
  EXPECT_EQ(back.traces[0].frames[0].buffers[0].bbox.x0, 5);
  EXPECT_EQ(back.traces[0].frames[0].buffers[0].bbox.x1, -1);
}

RunResults hostile_results() {
  RunResults r;
  r.policy = Policy().describe();
  TraceResult t;
  t.index = 0;
  t.path = std::string("/traces/") + kHostile + ".gltape";
  t.header = {{"program", kHostile}, {kHostile, "value"}};
  t.backend_a = "soft";
  t.backend_b = "osmesa";
  t.frames_matched = 1;
  t.frames_differed = 1;
  FrameResult f0, f1;
  f0.frame = 0;
  f1.frame = 1;
  f1.matched = false;
  f1.summary = std::string("color: 3 px differ ") + kHostile;
  t.frames = {f0, f1};
  t.bisection.done = true;
  t.bisection.frame = 1;
  t.bisection.call = 42;
  t.bisection.call_text = std::string("42 glCallLists(5, GL_UNSIGNED_BYTE, \"") + kHostile + "\")";
  t.bisection.state = {std::string("GL_CURRENT_COLOR: ") + kHostile};
  t.unfaithful_a = {kHostile};
  r.traces.push_back(t);
  TraceResult e;
  e.index = 1;
  e.path = "broken.gltape";
  e.error = true;
  e.exit_status = 3;
  e.error_text = std::string("damaged at call 7 ") + kHostile;
  r.traces.push_back(e);
  return r;
}

TEST(Report, HtmlContainsNoUnescapedTraceText) {
  std::string dir = temp_dir("html");
  RunResults r = hostile_results();
  std::string err;
  ASSERT_TRUE(write_html_report(dir, r, &err)) << err;
  std::string html = slurp(dir + "/index.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("onerror=alert(1)>"), std::string::npos);
  EXPECT_EQ(html.find('\x01'), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("Content-Security-Policy"), std::string::npos);
  // No fetches from anywhere but the report's folder.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(Report, ResultsJsonRoundTrips) {
  std::string dir = temp_dir("json");
  RunResults r = hostile_results();
  std::string err;
  ASSERT_TRUE(write_results_json(dir, r, &err)) << err;
  // The file is UTF-8 throughout: kHostile's stray byte \xff is written as U+FFFD.
  std::string file = slurp(dir + "/results.json");
  EXPECT_EQ(sanitize_utf8(file), file);
  auto as_written = [](std::string s) {
    size_t at = s.find('\xff');
    return at == std::string::npos ? s : s.replace(at, 1, "\xEF\xBF\xBD");
  };
  RunResults back;
  ASSERT_TRUE(read_results_json(dir + "/results.json", &back, &err)) << err;
  ASSERT_EQ(back.traces.size(), 2u);
  EXPECT_EQ(back.traces[0].path, as_written(r.traces[0].path));
  EXPECT_EQ(back.traces[0].program(), as_written(kHostile));
  EXPECT_EQ(back.traces[0].bisection.call, 42u);
  EXPECT_EQ(back.traces[0].frames[1].summary, as_written(r.traces[0].frames[1].summary));
  EXPECT_FALSE(back.traces[0].frames[1].matched);
  EXPECT_TRUE(back.traces[1].error);
  EXPECT_EQ(back.frames_differed(), 1u);
  EXPECT_EQ(results_json_text(back), results_json_text(r));
  EXPECT_EQ(results_json_text(back) + "\n", file);
}

TEST(Report, UnreadableResultsJsonFailsWithThePath) {
  std::string dir = temp_dir("badjson");
  RunResults back;
  std::string err;
  EXPECT_FALSE(read_results_json(dir + "/nonesuch.json", &back, &err));
  EXPECT_EQ(err, dir + "/nonesuch.json: cannot read");
  { std::ofstream(dir + "/cut.json") << "{\"format\":\"gltape-compare-results\",\"traces\":["; }
  EXPECT_FALSE(read_results_json(dir + "/cut.json", &back, &err));
  EXPECT_EQ(err.rfind(dir + "/cut.json: parse error at line 1, column 46: ", 0), 0u) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

TEST(Report, JunitIsWellFormedXml) {
  std::string dir = temp_dir("junit");
  RunResults r = hostile_results();
  std::string err;
  std::string path = dir + "/junit.xml";
  ASSERT_TRUE(write_junit(path, r, &err)) << err;
  // An independent XML parser; testcases: one per trace and one per differing frame.
  std::string cmd =
      "python3 -c \"import sys, xml.etree.ElementTree as E; t = E.parse(sys.argv[1]).getroot(); "
      "cases = t.findall('.//testcase'); "
      "print(len(cases), len(t.findall('.//failure')), len(t.findall('.//error')))\" " +
      path;
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[256] = {};
  size_t n = std::fread(buf, 1, sizeof buf - 1, p);
  int rc = ::pclose(p);
  ASSERT_EQ(rc, 0) << "python3 could not parse " << path;
  EXPECT_EQ(std::string(buf, n), "3 2 1\n");
  std::string xml = slurp(path);
  EXPECT_EQ(xml.find("<script"), std::string::npos);
}

TEST(Images, DifferenceAndDepthPictures) {
  const uint32_t w = 16, h = 8;
  FrameImage a, b;
  for (FrameImage* f : {&a, &b}) {
    f->width = w;
    f->height = h;
    f->color.assign(w * h * 4, 10);
    f->depth.assign(w * h, 1.0f);
    f->stencil.assign(w * h, 0);
  }
  b.color[(3 * w + 5) * 4] = 200;  // one failing colour pixel at (5, 3)
  a.depth[0] = 0.25f;
  b.depth[0] = 0.25f;
  Policy policy;
  policy.isolated = 0;  // the lone pixel fails
  FrameCompare cmp = compare_frame(a.view(), b.view(), policy, true);
  ASSERT_FALSE(cmp.matched);
  Rgba d = difference_image(a.view(), b.view(), cmp, BufferKind::Color);
  ASSERT_EQ(d.width, w);
  const uint8_t* p = &d.pixels[(3 * w + 5) * 4];
  EXPECT_EQ(p[0], 255);  // red: the largest difference
  EXPECT_EQ(p[1], 0);
  Rgba z = depth_image(a.view(), 0.25f, 0.25f);
  EXPECT_EQ(z.pixels[0], 255);  // nearest is brightest
  EXPECT_EQ(z.pixels[4], 0);    // the clear value 1.0 is black

  std::string dir = temp_dir("images");
  FrameResult fr;
  fr.frame = 7;
  std::string err;
  ASSERT_TRUE(write_frame_images(dir, "img/t0000-x", a.view(), b.view(), cmp, true, &fr, &err)) << err;
  for (const char* role : {"a", "b", "thumb_a", "thumb_b", "diff", "depth_a", "depth_b", "depth_diff", "stencil_a",
                           "stencil_b", "stencil_diff"})
    EXPECT_TRUE(fr.images.count(role)) << role;
  Rgba back;
  ASSERT_TRUE(read_png(dir + "/" + fr.images["b"], &back, &err)) << err;
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  // Bottom-up rows survive the round trip through a top-down PNG.
  EXPECT_EQ(back.pixels[(3 * w + 5) * 4], 200);
}

TEST(Images, ThumbnailKeepsAspect) {
  Rgba big;
  big.width = 640;
  big.height = 320;
  big.pixels.assign(640 * 320 * 4, 128);
  Rgba t = thumbnail(big, 160);
  EXPECT_EQ(t.width, 160u);
  EXPECT_EQ(t.height, 80u);
  EXPECT_EQ(t.pixels[0], 128);
}

}  // namespace
}  // namespace gltape::conformance
