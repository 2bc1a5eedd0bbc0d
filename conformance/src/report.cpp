// HTML, JSON and JUnit reports of a compare run (report.h).
#include "gltape/conformance/report.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace gltape::conformance {

std::string sanitize_utf8(std::string_view s) {
  static const char kReplacement[] = "\xEF\xBF\xBD";
  std::string out;
  out.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) out += kReplacement;
      else out += static_cast<char>(c);
      ++i;
      continue;
    }
    size_t len = 0;
    uint32_t cp = 0;
    if ((c & 0xe0) == 0xc0) {
      len = 2;
      cp = c & 0x1f;
    } else if ((c & 0xf0) == 0xe0) {
      len = 3;
      cp = c & 0x0f;
    } else if ((c & 0xf8) == 0xf0) {
      len = 4;
      cp = c & 0x07;
    }
    bool ok = len != 0 && i + len <= s.size();
    for (size_t k = 1; ok && k < len; ++k) {
      unsigned char cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xc0) != 0x80) ok = false;
      else cp = (cp << 6) | (cc & 0x3f);
    }
    // Overlong forms, surrogates, beyond U+10FFFF and the C1 controls are refused.
    if (ok &&
        ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
         (cp >= 0xd800 && cp < 0xe000) || cp > 0x10ffff || (cp >= 0x80 && cp < 0xa0) || cp == 0xfffe || cp == 0xffff))
      ok = false;
    if (!ok) {
      out += kReplacement;
      ++i;
      continue;
    }
    out.append(s.substr(i, len));
    i += len;
  }
  return out;
}

std::string html_escape(std::string_view s) {
  std::string clean = sanitize_utf8(s);
  std::string out;
  out.reserve(clean.size() + 16);
  for (char c : clean) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

static bool write_file(const std::string& path, const std::string& text, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) *error = "cannot write " + path + ": " + std::strerror(errno);
  return ok;
}

static std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A path inside the report, from our own naming (never from a trace), for
// href/src attributes: escaped all the same.
static std::string url(const std::string& rel) { return html_escape(rel); }

namespace {

const char kStyle[] = R"(
body{font-family:sans-serif;margin:1.5em;color:#222;background:#fafafa}
h1{font-size:1.4em}h2{font-size:1.15em;margin-top:2em;border-bottom:1px solid #ccc}
h3{font-size:1em;margin-bottom:.3em}
table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left;vertical-align:top}
th{background:#eee}
.ok{color:#17702a;font-weight:bold}.exp{color:#6a4a9c;font-weight:bold}.bad{color:#b00020;font-weight:bold}.err{color:#8a5a00;font-weight:bold}
code,.call{font-family:monospace;white-space:pre-wrap;word-break:break-all}
.imgs{display:flex;flex-wrap:wrap;gap:.6em}
figure{margin:0;padding:.3em;background:#fff;border:1px solid #ddd}
figure img{display:block;width:256px;height:auto;image-rendering:pixelated}
figcaption{font-size:.8em;color:#555}
.thumbs{display:flex;flex-wrap:wrap;gap:.4em}
.thumb{background:#fff;border:2px solid #ccc;padding:2px;font-size:.75em;text-align:center}
.thumb.differ{border-color:#b00020}.thumb.expected{border-color:#6a4a9c}
.thumb img{display:inline-block;width:128px;height:auto;image-rendering:pixelated}
.legend span{display:inline-block;width:.9em;height:.9em;vertical-align:middle;margin:0 .2em 0 .8em}
)";

void image_figure(std::ostringstream& h, const FrameResult& f, const std::string& role, const std::string& caption) {
  auto it = f.images.find(role);
  if (it == f.images.end()) return;
  h << "<figure><a href=\"" << url(it->second) << "\"><img src=\"" << url(it->second) << "\" alt=\""
    << html_escape(caption) << "\"></a><figcaption>" << html_escape(caption) << "</figcaption></figure>";
}

void frame_detail(std::ostringstream& h, const TraceResult& t, const FrameResult& f) {
  h << "<div class=\"frame\" id=\"t" << t.index << "-f" << f.frame << "\"><h3>frame " << f.frame << " "
    << (f.expected ? "<span class=\"exp\">expected</span>" : "<span class=\"bad\">differs</span>") << " (" << f.width
    << "x" << f.height << ", read after call " << f.last_call << ")</h3>";
  if (f.expected)
    h << "<p>Expected difference: <span class=\"exp\">" << html_escape(f.expected_reason) << "</span> ("
      << html_escape(f.expected_where) << ")</p>";
  h << "<p>" << html_escape(f.summary) << "</p>";
  h << "<table><tr><th>buffer</th><th>verdict</th><th>pixels outside tolerance</th><th>accepted as moved</th>"
       "<th>failing</th><th>max difference</th><th>bounding box (x0,y0-x1,y1, y up)</th></tr>";
  for (int k = 0; k < 3; ++k) {
    const BufferStats& b = f.buffers[k];
    h << "<tr><td>" << buffer_name(static_cast<BufferKind>(k)) << "</td>";
    if (!b.compared) {
      h << "<td colspan=\"6\">not compared (missing on a side)</td></tr>";
      continue;
    }
    h << "<td class=\"" << (b.matched ? "ok\">match" : "bad\">differs") << "</td><td>" << b.mismatched << "</td><td>"
      << b.deviating << " (cap " << b.deviating_cap << ")"
      << (b.isolated ? " + " + std::to_string(b.isolated) + " isolated" : "") << "</td><td>" << b.failing << "</td><td>"
      << num(b.max_diff) << "</td><td>";
    if (b.bbox.empty()) h << "-";
    else h << b.bbox.x0 << "," << b.bbox.y0 << "-" << b.bbox.x1 << "," << b.bbox.y1;
    h << "</td></tr>";
  }
  h << "</table>";
  h << "<div class=\"imgs\">";
  image_figure(h, f, "a", "colour " + t.backend_a);
  image_figure(h, f, "b", "colour " + t.backend_b);
  image_figure(h, f, "diff", "colour difference");
  h << "</div><div class=\"imgs\">";
  image_figure(h, f, "depth_a", "depth " + t.backend_a);
  image_figure(h, f, "depth_b", "depth " + t.backend_b);
  image_figure(h, f, "depth_diff", "depth difference");
  h << "</div><div class=\"imgs\">";
  image_figure(h, f, "stencil_a", "stencil " + t.backend_a);
  image_figure(h, f, "stencil_b", "stencil " + t.backend_b);
  image_figure(h, f, "stencil_diff", "stencil difference");
  h << "</div>";
  if (auto hist = f.images.find("history"); hist != f.images.end())
    h << "<p>Pixel history of the largest differing pixel, " << html_escape(f.history_pixel)
      << ", on both sides: <a href=\"" << url(hist->second) << "\">" << html_escape(hist->second)
      << "</a> (<code>gltape history TRACE --frame " << f.frame << " --pixel " << html_escape(f.history_pixel)
      << " --a A --b B</code>)</p>";
  if (t.bisection.done && t.bisection.frame == f.frame) {
    h << "<p>First divergent call: <code class=\"call\">" << html_escape(t.bisection.call_text) << "</code></p>";
    if (!t.bisection.summary.empty()) h << "<p>Right after it: " << html_escape(t.bisection.summary) << "</p>";
    if (!t.bisection.state.empty()) {
      h << "<p>State that differs:</p><ul>";
      for (const auto& s : t.bisection.state) h << "<li><code>" << html_escape(s) << "</code></li>";
      h << "</ul>";
    }
  }
  h << "</div>";
}

}  // namespace

bool write_html_report(const std::string& dir, const RunResults& r, std::string* error) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src 'self' file: data:; "
       "style-src 'unsafe-inline'\">"
       "<title>gltape compare report</title><style>"
    << kStyle << "</style></head><body>\n";
  h << "<h1>gltape compare</h1>\n<p>frames: <span class=\"ok\">" << r.frames_matched()
    << " matched</span>, <span class=\"" << (r.frames_differed() ? "bad" : "ok") << "\">" << r.frames_differed()
    << " differed</span>";
  if (r.frames_expected() || r.frames_fixed())
    h << ", <span class=\"exp\">" << r.frames_expected() << " expected</span>, " << r.frames_fixed()
      << " fixed (listed as expected but now matching: remove their lines)";
  h << " in " << r.traces.size() << " trace" << (r.traces.size() == 1 ? "" : "s") << ". Policy: <code>"
    << html_escape(r.policy) << "</code> (conformance/POLICIES.md)</p>\n";
  h << "<p class=\"legend\">Difference pictures:<span style=\"background:#ff0\"></span>small"
       "<span style=\"background:#f00\"></span>largest difference"
       "<span style=\"background:#006eff\"></span>accepted as an edge moved by a pixel"
       "<span style=\"background:#333\"></span>within tolerance</p>\n";
  h << "<table class=\"summary\"><tr><th>#</th><th>trace</th><th>program</th><th>A</th><th>B</th><th>frames</th>"
       "<th>matched</th><th>differed</th><th>expected</th><th>status</th><th>first divergent call</th></tr>\n";
  for (const TraceResult& t : r.traces) {
    h << "<tr><td>" << t.index << "</td><td><a href=\"#t" << t.index << "\">" << html_escape(t.path) << "</a></td><td>"
      << html_escape(t.program()) << "</td><td>" << html_escape(t.backend_a) << "</td><td>" << html_escape(t.backend_b)
      << "</td><td>" << t.frames.size() << "</td><td>" << t.frames_matched << "</td><td>" << t.frames_differed
      << "</td><td>";
    for (const FrameResult& f : t.frames)
      if (f.expected)
        h << "<div><a href=\"#t" << t.index << "-f" << f.frame << "\">frame " << f.frame << "</a>: <span class=\"exp\">"
          << html_escape(f.expected_reason) << "</span></div>";
    for (const FrameResult& f : t.frames)
      if (f.fixed)
        h << "<div>frame " << f.frame << ": fixed (remove the line " << html_escape(f.expected_where) << ")</div>";
    h << "</td><td>";
    if (t.error) h << "<span class=\"err\">error</span>";
    else if (t.frames_differed) h << "<span class=\"bad\">differs</span>";
    else if (t.frames_expected) h << "<span class=\"exp\">expected</span>";
    else h << "<span class=\"ok\">match</span>";
    h << "</td><td><code class=\"call\">" << (t.bisection.done ? html_escape(t.bisection.call_text) : "")
      << "</code></td></tr>\n";
  }
  h << "</table>\n";
  for (const TraceResult& t : r.traces) {
    h << "<section id=\"t" << t.index << "\"><h2>" << html_escape(t.path) << "</h2>\n";
    h << "<table><tr><th>A</th><td>" << html_escape(t.backend_a) << ": " << html_escape(t.description_a)
      << "</td></tr><tr><th>B</th><td>" << html_escape(t.backend_b) << ": " << html_escape(t.description_b)
      << "</td></tr>";
    for (const auto& [k, v] : t.header)
      h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>";
    h << "<tr><th>time</th><td>" << num(t.seconds) << " s</td></tr></table>\n";
    if (t.error) h << "<p class=\"err\">" << html_escape(t.error_text) << "</p>\n";
    for (const auto* list : {&t.unfaithful_a, &t.unfaithful_b}) {
      if (list->empty()) continue;
      h << "<p>" << html_escape(list == &t.unfaithful_a ? t.backend_a : t.backend_b) << " could not reproduce:</p><ul>";
      for (const auto& u : *list) h << "<li><code>" << html_escape(u) << "</code></li>";
      h << "</ul>\n";
    }
    if (!t.bisection.note.empty()) h << "<p>Bisection: " << html_escape(t.bisection.note) << "</p>\n";
    for (const FrameResult& f : t.frames)
      if (!f.matched) frame_detail(h, t, f);
    if (!t.frames.empty()) {
      h << "<h3>All frames</h3><div class=\"thumbs\">";
      for (const FrameResult& f : t.frames) {
        h << "<div class=\"thumb" << (f.matched ? "" : f.expected ? " expected" : " differ") << "\">";
        for (const char* side : {"a", "b"}) {
          auto full = f.images.find(side);
          auto thumb = f.images.find(std::string("thumb_") + side);
          if (full == f.images.end() || thumb == f.images.end()) continue;
          h << "<a href=\"" << url(full->second) << "\"><img src=\"" << url(thumb->second) << "\" alt=\"frame "
            << f.frame << " " << html_escape(side[0] == 'a' ? t.backend_a : t.backend_b) << "\"></a>";
        }
        h << "<br>";
        if (f.matched) h << "frame " << f.frame << " <span class=\"ok\">match</span>" << (f.fixed ? " (fixed)" : "");
        else if (f.expected)
          h << "<a href=\"#t" << t.index << "-f" << f.frame << "\">frame " << f.frame
            << "</a> <span class=\"exp\">expected</span>";
        else
          h << "<a href=\"#t" << t.index << "-f" << f.frame << "\">frame " << f.frame
            << "</a> <span class=\"bad\">differs</span>";
        h << "</div>";
      }
      h << "</div>\n";
    }
    h << "</section>\n";
  }
  h << "</body></html>\n";
  return write_file(dir + "/index.html", h.str(), error);
}

bool write_results_json(const std::string& dir, const RunResults& r, std::string* error) {
  return write_file(dir + "/results.json", results_json_text(r) + "\n", error);
}

bool read_results_json(const std::string& path, RunResults* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot read";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  std::string err;
  if (!parse_results_json(ss.str(), out, &err)) {
    *error = path + ": " + sanitize_utf8(err);  // the parser quotes the bytes it last read
    return false;
  }
  return true;
}

bool write_junit(const std::string& path, const RunResults& r, std::string* error) {
  uint64_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double seconds = 0;
  for (const TraceResult& t : r.traces) {
    tests += 1 + t.frames_differed + t.frames_expected;
    skipped += t.frames_expected;
    failures += t.frames_differed + (t.frames_differed && !t.error ? 1 : 0);
    errors += t.error ? 1 : 0;
    seconds += t.seconds;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuites name=\"gltape compare\" tests=\"" << tests << "\" failures=\"" << failures << "\" errors=\""
    << errors << "\" skipped=\"" << skipped << "\" time=\"" << num(seconds) << "\">\n";
  x << "  <testsuite name=\"gltape compare\" tests=\"" << tests << "\" failures=\"" << failures << "\" errors=\""
    << errors << "\" skipped=\"" << skipped << "\" time=\"" << num(seconds) << "\">\n";
  x << "    <properties><property name=\"policy\" value=\"" << html_escape(r.policy) << "\"/></properties>\n";
  for (const TraceResult& t : r.traces) {
    const std::string name = html_escape(t.path);
    const std::string cls = "gltape.compare." + html_escape(t.backend_a) + "-vs-" + html_escape(t.backend_b);
    x << "    <testcase classname=\"" << cls << "\" name=\"" << name << "\" time=\"" << num(t.seconds) << "\">";
    if (t.error) {
      x << "\n      <error message=\"" << html_escape(t.error_text) << "\" type=\"error\"/>\n    ";
    } else if (t.frames_differed) {
      std::string msg = std::to_string(t.frames_differed) + " of " + std::to_string(t.frames.size()) + " frames differ";
      x << "\n      <failure message=\"" << msg << "\" type=\"frames-differ\">";
      for (const FrameResult& f : t.frames)
        if (!f.matched && !f.expected) x << html_escape("frame " + std::to_string(f.frame) + ": " + f.summary) << "\n";
      if (t.bisection.done) x << html_escape("first divergent call: " + t.bisection.call_text) << "\n";
      x << "</failure>\n    ";
    }
    x << "</testcase>\n";
    for (const FrameResult& f : t.frames) {
      if (f.matched) continue;
      x << "    <testcase classname=\"" << cls << "\" name=\"" << name << " frame " << f.frame << "\" time=\"0\">\n";
      if (f.expected) {
        x << "      <skipped message=\"" << html_escape(f.expected_reason) << "\"/>\n    </testcase>\n";
        continue;
      }
      x << "      <failure message=\"" << html_escape(f.summary) << "\" type=\"frame-differs\">";
      if (t.bisection.done && t.bisection.frame == f.frame)
        x << html_escape("first divergent call: " + t.bisection.call_text);
      x << "</failure>\n    </testcase>\n";
    }
  }
  x << "  </testsuite>\n</testsuites>\n";
  return write_file(path, x.str(), error);
}

}  // namespace gltape::conformance
