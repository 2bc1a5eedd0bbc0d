// Results to and from JSON (results.json, the pipe from compare's workers),
// with nlohmann-json.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "results_json.h"

namespace gltape::conformance {

BufferStats BufferStats::from(const BufferCompare& b) {
  BufferStats s;
  s.compared = b.compared;
  s.matched = b.matched;
  s.mismatched = b.mismatched;
  s.deviating = b.deviating;
  s.isolated = b.isolated;
  s.failing = b.failing;
  s.deviating_cap = b.deviating_cap;
  s.max_diff = b.max_diff;
  s.worst_x = b.worst_x;
  s.worst_y = b.worst_y;
  s.bbox = b.bbox;
  return s;
}

std::string TraceResult::program() const {
  for (const auto& [k, v] : header)
    if (k == "program") return v;
  return "";
}

uint64_t RunResults::frames_matched() const {
  uint64_t n = 0;
  for (const auto& t : traces) n += t.frames_matched;
  return n;
}

uint64_t RunResults::frames_differed() const {
  uint64_t n = 0;
  for (const auto& t : traces) n += t.frames_differed;
  return n;
}

uint64_t RunResults::frames_expected() const {
  uint64_t n = 0;
  for (const auto& t : traces) n += t.frames_expected;
  return n;
}

uint64_t RunResults::frames_fixed() const {
  uint64_t n = 0;
  for (const auto& t : traces) n += t.frames_fixed;
  return n;
}

namespace {

std::string file_name(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool parse_frame_number(const std::string& s, uint64_t* out) {
  if (s.empty() || s.size() > 19 || s.find_first_not_of("0123456789") != std::string::npos) return false;
  *out = std::stoull(s);
  return true;
}

}  // namespace

const Expectation* Expectations::find(const std::string& trace_path, uint64_t frame) const {
  std::string name = file_name(trace_path);
  std::string stem = name;
  if (stem.size() > 7 && stem.compare(stem.size() - 7, 7, ".gltape") == 0) stem.resize(stem.size() - 7);
  for (const Expectation& e : lines)
    if ((e.trace == name || e.trace == stem) && frame >= e.first && frame <= e.last) return &e;
  return nullptr;
}

bool parse_expectations(const std::string& text, const std::string& name, Expectations* out, std::string* error) {
  Expectations ex;
  size_t start = 0, line_no = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    const std::string where = name + ":" + std::to_string(line_no);
    auto field_end = [&](size_t from) { return std::min(line.find_first_of(" \t\r", from), line.size()); };
    auto skip_space = [&](size_t from) { return std::min(line.find_first_not_of(" \t\r", from), line.size()); };
    size_t a = skip_space(0);
    if (a == line.size()) continue;
    size_t a_end = field_end(a), b = skip_space(a_end), b_end = field_end(b), c = skip_space(b_end);
    Expectation e;
    e.trace = line.substr(a, a_end - a);
    std::string frames = line.substr(b, b_end - b);
    e.reason = line.substr(c);
    while (!e.reason.empty() && (e.reason.back() == ' ' || e.reason.back() == '\t' || e.reason.back() == '\r'))
      e.reason.pop_back();
    e.where = where;
    if (frames.empty() || e.reason.empty()) {
      *error = where + ": malformed line: want TRACE FRAMES REASON (FRAMES: N, A-B or *), got '" + line.substr(a) + "'";
      return false;
    }
    bool ok = true;
    if (frames == "*") {
      e.first = 0;
      e.last = std::numeric_limits<uint64_t>::max();
    } else if (size_t dash = frames.find('-'); dash != std::string::npos) {
      ok = parse_frame_number(frames.substr(0, dash), &e.first) &&
           parse_frame_number(frames.substr(dash + 1), &e.last) && e.first <= e.last;
    } else {
      ok = parse_frame_number(frames, &e.first);
      e.last = e.first;
    }
    if (!ok) {
      *error =
          where + ": malformed line: FRAMES must be a frame number, a range A-B (A <= B) or *, not '" + frames + "'";
      return false;
    }
    ex.lines.push_back(std::move(e));
  }
  *out = std::move(ex);
  return true;
}

bool read_expectations(const std::string& path, Expectations* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot read the expectations file";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_expectations(ss.str(), path, out, error);
}

void apply_expectations(const Expectations& ex, TraceResult* t) {
  for (FrameResult& f : t->frames) {
    const Expectation* e = ex.find(t->path, f.frame);
    if (!e || f.expected || f.fixed) continue;
    f.expected_reason = e->reason;
    f.expected_where = e->where;
    if (f.matched) {
      f.fixed = true;
      ++t->frames_fixed;
    } else {
      f.expected = true;
      ++t->frames_expected;
      if (t->frames_differed) --t->frames_differed;
    }
  }
  if (!t->error && t->frames_differed == 0 && t->exit_status == 1) t->exit_status = 0;
}

namespace {

const Json kNull;

// A whole number is written as an integer ("3", not "3.0"); a fraction in the
// shortest form that reads back as the same double.
Json number(double d) {
  if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) return Json(static_cast<int64_t>(d));
  return Json(d);
}

const Json& element(const Json& j, size_t i) { return j.is_array() && i < j.size() ? j[i] : kNull; }

bool boolean(const Json& j, bool fallback = false) { return j.is_boolean() ? j.get<bool>() : fallback; }

double number_from(const Json& j) { return j.is_number() ? j.get<double>() : 0; }

uint64_t u64(const Json& j) {
  if (j.is_number_unsigned()) return j.get<uint64_t>();
  if (j.is_number_integer()) return j.get<int64_t>() >= 0 ? static_cast<uint64_t>(j.get<int64_t>()) : 0;
  double d = number_from(j);
  return d >= 0 && d <= 1.8e19 ? static_cast<uint64_t>(d) : 0;
}

int32_t i32(const Json& j) { return static_cast<int32_t>(number_from(j)); }

Json strings(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const auto& s : v) a.push_back(s);
  return a;
}

std::vector<std::string> strings_from(const Json& j) {
  std::vector<std::string> v;
  if (j.is_array())
    for (const Json& e : j) v.push_back(text(e));
  return v;
}

}  // namespace

const Json& member(const Json& j, const char* key) {
  if (!j.is_object()) return kNull;
  auto it = j.find(key);
  return it == j.end() ? kNull : *it;
}

std::string text(const Json& j) { return j.is_string() ? j.get<std::string>() : std::string(); }

Json to_json(const TraceResult& t) {
  Json j = Json::object();
  j["index"] = t.index;
  j["path"] = t.path;
  Json h = Json::object();
  for (const auto& [k, v] : t.header) h[k] = v;
  j["header"] = h;
  j["backend_a"] = t.backend_a;
  j["backend_b"] = t.backend_b;
  j["description_a"] = t.description_a;
  j["description_b"] = t.description_b;
  j["policy"] = t.policy;
  j["error"] = t.error;
  j["exit_status"] = t.exit_status;
  j["error_text"] = t.error_text;
  j["frames_matched"] = t.frames_matched;
  j["frames_differed"] = t.frames_differed;
  j["frames_expected"] = t.frames_expected;
  j["frames_fixed"] = t.frames_fixed;
  j["frames_total"] = t.frames_total;
  j["seconds"] = number(t.seconds);
  Json frames = Json::array();
  for (const FrameResult& f : t.frames) {
    Json fj = Json::object();
    fj["frame"] = f.frame;
    fj["last_call"] = f.last_call;
    fj["width"] = f.width;
    fj["height"] = f.height;
    fj["matched"] = f.matched;
    fj["size_differs"] = f.size_differs;
    fj["summary"] = f.summary;
    fj["hash_color"] = f.hash_a[0];
    fj["hash_depth"] = f.hash_a[1];
    fj["hash_stencil"] = f.hash_a[2];
    if (f.expected || f.fixed) {
      fj["expected"] = f.expected;
      fj["fixed"] = f.fixed;
      fj["expected_reason"] = f.expected_reason;
      fj["expected_where"] = f.expected_where;
    }
    Json bufs = Json::object();
    for (int k = 0; k < 3; ++k) {
      const BufferStats& b = f.buffers[k];
      Json bj = Json::object();
      bj["compared"] = b.compared;
      bj["matched"] = b.matched;
      bj["mismatched"] = b.mismatched;
      bj["deviating"] = b.deviating;
      bj["isolated"] = b.isolated;
      bj["failing"] = b.failing;
      bj["deviating_cap"] = b.deviating_cap;
      bj["max_diff"] = number(b.max_diff);
      Json box = Json::array();
      box.push_back(b.bbox.x0);
      box.push_back(b.bbox.y0);
      box.push_back(b.bbox.x1);
      box.push_back(b.bbox.y1);
      bj["bbox"] = box;
      if (b.worst_x >= 0) {
        Json worst = Json::array();
        worst.push_back(b.worst_x);
        worst.push_back(b.worst_y);
        bj["worst"] = worst;
      }
      bufs[buffer_name(static_cast<BufferKind>(k))] = std::move(bj);
    }
    fj["buffers"] = bufs;
    Json imgs = Json::object();
    for (const auto& [role, file] : f.images) imgs[role] = file;
    fj["images"] = imgs;
    if (!f.history_pixel.empty()) fj["history_pixel"] = f.history_pixel;
    frames.push_back(std::move(fj));
  }
  j["frames"] = std::move(frames);
  j["unfaithful_a"] = strings(t.unfaithful_a);
  j["unfaithful_b"] = strings(t.unfaithful_b);
  Json b = Json::object();
  b["done"] = t.bisection.done;
  b["frame"] = t.bisection.frame;
  b["call"] = t.bisection.call;
  b["call_text"] = t.bisection.call_text;
  b["summary"] = t.bisection.summary;
  b["state"] = strings(t.bisection.state);
  b["note"] = t.bisection.note;
  j["bisection"] = b;
  return j;
}

Json to_json(const RunResults& r) {
  Json j = Json::object();
  j["format"] = "gltape-compare-results";
  j["version"] = 1;
  j["policy"] = r.policy;
  j["frames_matched"] = r.frames_matched();
  j["frames_differed"] = r.frames_differed();
  j["frames_expected"] = r.frames_expected();
  j["frames_fixed"] = r.frames_fixed();
  Json traces = Json::array();
  for (const auto& t : r.traces) traces.push_back(to_json(t));
  j["traces"] = std::move(traces);
  return j;
}

bool from_json(const Json& j, TraceResult* out, std::string* error) {
  if (!j.is_object() || !j.contains("path")) {
    *error = "not a trace result";
    return false;
  }
  auto get = [&j](const char* key) -> const Json& { return member(j, key); };
  TraceResult t;
  t.index = u64(get("index"));
  t.path = text(get("path"));
  const Json& header = get("header");
  if (header.is_object())
    for (const auto& [k, v] : header.items()) t.header.emplace_back(k, text(v));
  t.backend_a = text(get("backend_a"));
  t.backend_b = text(get("backend_b"));
  t.description_a = text(get("description_a"));
  t.description_b = text(get("description_b"));
  t.policy = text(get("policy"));
  t.error = boolean(get("error"));
  t.exit_status = static_cast<int>(number_from(get("exit_status")));
  t.error_text = text(get("error_text"));
  t.frames_matched = u64(get("frames_matched"));
  t.frames_differed = u64(get("frames_differed"));
  t.frames_expected = u64(get("frames_expected"));
  t.frames_fixed = u64(get("frames_fixed"));
  t.frames_total = u64(get("frames_total"));
  t.seconds = number_from(get("seconds"));
  const Json& frames = get("frames");
  if (frames.is_array())
    for (const Json& fj : frames) {
      FrameResult f;
      f.frame = u64(member(fj, "frame"));
      f.last_call = u64(member(fj, "last_call"));
      f.width = static_cast<uint32_t>(u64(member(fj, "width")));
      f.height = static_cast<uint32_t>(u64(member(fj, "height")));
      f.matched = boolean(member(fj, "matched"), true);
      f.size_differs = boolean(member(fj, "size_differs"));
      f.summary = text(member(fj, "summary"));
      f.hash_a[0] = text(member(fj, "hash_color"));
      f.hash_a[1] = text(member(fj, "hash_depth"));
      f.hash_a[2] = text(member(fj, "hash_stencil"));
      f.expected = boolean(member(fj, "expected"));
      f.fixed = boolean(member(fj, "fixed"));
      f.expected_reason = text(member(fj, "expected_reason"));
      f.expected_where = text(member(fj, "expected_where"));
      for (int k = 0; k < 3; ++k) {
        const Json& bj = member(member(fj, "buffers"), buffer_name(static_cast<BufferKind>(k)));
        BufferStats& b = f.buffers[k];
        b.compared = boolean(member(bj, "compared"));
        b.matched = boolean(member(bj, "matched"), true);
        b.mismatched = u64(member(bj, "mismatched"));
        b.deviating = u64(member(bj, "deviating"));
        b.isolated = u64(member(bj, "isolated"));
        b.failing = u64(member(bj, "failing"));
        b.deviating_cap = u64(member(bj, "deviating_cap"));
        b.max_diff = number_from(member(bj, "max_diff"));
        const Json& box = member(bj, "bbox");
        size_t n = box.is_array() ? box.size() : 0;
        b.bbox.x0 = i32(element(box, 0));
        b.bbox.y0 = i32(element(box, 1));
        b.bbox.x1 = n > 2 ? i32(element(box, 2)) : -1;
        b.bbox.y1 = n > 3 ? i32(element(box, 3)) : -1;
        const Json& worst = member(bj, "worst");
        if (worst.is_array() && worst.size() == 2) {
          b.worst_x = i32(element(worst, 0));
          b.worst_y = i32(element(worst, 1));
        }
      }
      f.history_pixel = text(member(fj, "history_pixel"));
      const Json& images = member(fj, "images");
      if (images.is_object())
        for (const auto& [role, file] : images.items()) f.images[role] = text(file);
      t.frames.push_back(std::move(f));
    }
  t.unfaithful_a = strings_from(get("unfaithful_a"));
  t.unfaithful_b = strings_from(get("unfaithful_b"));
  const Json& b = get("bisection");
  t.bisection.done = boolean(member(b, "done"));
  t.bisection.frame = u64(member(b, "frame"));
  t.bisection.call = u64(member(b, "call"));
  t.bisection.call_text = text(member(b, "call_text"));
  t.bisection.summary = text(member(b, "summary"));
  t.bisection.state = strings_from(member(b, "state"));
  t.bisection.note = text(member(b, "note"));
  *out = std::move(t);
  return true;
}

bool from_json(const Json& j, RunResults* out, std::string* error) {
  if (text(member(j, "format")) != "gltape-compare-results") {
    *error = "not a gltape compare results file";
    return false;
  }
  RunResults r;
  r.policy = text(member(j, "policy"));
  const Json& traces = member(j, "traces");
  if (traces.is_array())
    for (const Json& tj : traces) {
      TraceResult t;
      if (!from_json(tj, &t, error)) return false;
      r.traces.push_back(std::move(t));
    }
  *out = std::move(r);
  return true;
}

std::string results_json_text(const RunResults& r) {
  // Bytes that are not UTF-8 (a trace's strings are anyone's) become U+FFFD,
  // so that the file is JSON that any reader accepts.
  return to_json(r).dump(-1, ' ', false, Json::error_handler_t::replace);
}

bool parse_results_json(const std::string& text, RunResults* out, std::string* error) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 5: ...", without the tag.
    std::string what = e.what();
    size_t tag_end = what.find("] ");
    *error = tag_end == std::string::npos ? what : what.substr(tag_end + 2);
    return false;
  }
  return from_json(j, out, error);
}

}  // namespace gltape::conformance
