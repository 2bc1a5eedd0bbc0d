// Results to and from JSON (results.json, the pipe from --jobs workers).
#include "gltape/conformance/results.h"

namespace gltape::conformance {

BufferStats BufferStats::from(const BufferCompare& b) {
  BufferStats s;
  s.compared = b.compared;
  s.matched = b.matched;
  s.mismatched = b.mismatched;
  s.deviating = b.deviating;
  s.failing = b.failing;
  s.deviating_cap = b.deviating_cap;
  s.max_diff = b.max_diff;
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

static Json strings(const std::vector<std::string>& v) {
  Json a = Json::array();
  for (const auto& s : v) a.push(Json(s));
  return a;
}

static std::vector<std::string> strings_from(const Json& j) {
  std::vector<std::string> v;
  for (size_t i = 0; i < j.size(); ++i) v.push_back(j.at(i).str());
  return v;
}

Json to_json(const TraceResult& t) {
  Json j = Json::object();
  j.set("index", Json(t.index));
  j.set("path", Json(t.path));
  Json h = Json::object();
  for (const auto& [k, v] : t.header) h.set(k, Json(v));
  j.set("header", h);
  j.set("backend_a", Json(t.backend_a));
  j.set("backend_b", Json(t.backend_b));
  j.set("description_a", Json(t.description_a));
  j.set("description_b", Json(t.description_b));
  j.set("policy", Json(t.policy));
  j.set("error", Json(t.error));
  j.set("exit_status", Json(t.exit_status));
  j.set("error_text", Json(t.error_text));
  j.set("frames_matched", Json(t.frames_matched));
  j.set("frames_differed", Json(t.frames_differed));
  j.set("frames_total", Json(t.frames_total));
  j.set("seconds", Json(t.seconds));
  Json frames = Json::array();
  for (const FrameResult& f : t.frames) {
    Json fj = Json::object();
    fj.set("frame", Json(f.frame));
    fj.set("last_call", Json(f.last_call));
    fj.set("width", Json(f.width));
    fj.set("height", Json(f.height));
    fj.set("matched", Json(f.matched));
    fj.set("size_differs", Json(f.size_differs));
    fj.set("summary", Json(f.summary));
    fj.set("hash_color", Json(f.hash_a[0]));
    fj.set("hash_depth", Json(f.hash_a[1]));
    fj.set("hash_stencil", Json(f.hash_a[2]));
    Json bufs = Json::object();
    for (int k = 0; k < 3; ++k) {
      const BufferStats& b = f.buffers[k];
      Json bj = Json::object();
      bj.set("compared", Json(b.compared));
      bj.set("matched", Json(b.matched));
      bj.set("mismatched", Json(b.mismatched));
      bj.set("deviating", Json(b.deviating));
      bj.set("failing", Json(b.failing));
      bj.set("deviating_cap", Json(b.deviating_cap));
      bj.set("max_diff", Json(b.max_diff));
      Json box = Json::array();
      box.push(Json(b.bbox.x0));
      box.push(Json(b.bbox.y0));
      box.push(Json(b.bbox.x1));
      box.push(Json(b.bbox.y1));
      bj.set("bbox", box);
      bufs.set(buffer_name(static_cast<BufferKind>(k)), bj);
    }
    fj.set("buffers", bufs);
    Json imgs = Json::object();
    for (const auto& [role, file] : f.images) imgs.set(role, Json(file));
    fj.set("images", imgs);
    frames.push(fj);
  }
  j.set("frames", frames);
  j.set("unfaithful_a", strings(t.unfaithful_a));
  j.set("unfaithful_b", strings(t.unfaithful_b));
  Json b = Json::object();
  b.set("done", Json(t.bisection.done));
  b.set("frame", Json(t.bisection.frame));
  b.set("call", Json(t.bisection.call));
  b.set("call_text", Json(t.bisection.call_text));
  b.set("summary", Json(t.bisection.summary));
  b.set("state", strings(t.bisection.state));
  b.set("note", Json(t.bisection.note));
  j.set("bisection", b);
  return j;
}

Json to_json(const RunResults& r) {
  Json j = Json::object();
  j.set("format", Json("gltape-compare-results"));
  j.set("version", Json(1));
  j.set("policy", Json(r.policy));
  j.set("frames_matched", Json(r.frames_matched()));
  j.set("frames_differed", Json(r.frames_differed()));
  Json traces = Json::array();
  for (const auto& t : r.traces) traces.push(to_json(t));
  j.set("traces", traces);
  return j;
}

static int32_t i32(const Json& j) { return static_cast<int32_t>(j.number()); }

bool from_json(const Json& j, TraceResult* out, std::string* error) {
  if (j.type() != Json::Type::Object || !j.has("path")) {
    *error = "not a trace result";
    return false;
  }
  TraceResult t;
  t.index = j.get("index").u64();
  t.path = j.get("path").str();
  for (const auto& [k, v] : j.get("header").members()) t.header.emplace_back(k, v.str());
  t.backend_a = j.get("backend_a").str();
  t.backend_b = j.get("backend_b").str();
  t.description_a = j.get("description_a").str();
  t.description_b = j.get("description_b").str();
  t.policy = j.get("policy").str();
  t.error = j.get("error").boolean();
  t.exit_status = static_cast<int>(j.get("exit_status").number());
  t.error_text = j.get("error_text").str();
  t.frames_matched = j.get("frames_matched").u64();
  t.frames_differed = j.get("frames_differed").u64();
  t.frames_total = j.get("frames_total").u64();
  t.seconds = j.get("seconds").number();
  const Json& frames = j.get("frames");
  for (size_t i = 0; i < frames.size(); ++i) {
    const Json& fj = frames.at(i);
    FrameResult f;
    f.frame = fj.get("frame").u64();
    f.last_call = fj.get("last_call").u64();
    f.width = static_cast<uint32_t>(fj.get("width").u64());
    f.height = static_cast<uint32_t>(fj.get("height").u64());
    f.matched = fj.get("matched").boolean(true);
    f.size_differs = fj.get("size_differs").boolean();
    f.summary = fj.get("summary").str();
    f.hash_a[0] = fj.get("hash_color").str();
    f.hash_a[1] = fj.get("hash_depth").str();
    f.hash_a[2] = fj.get("hash_stencil").str();
    for (int k = 0; k < 3; ++k) {
      const Json& bj = fj.get("buffers").get(buffer_name(static_cast<BufferKind>(k)));
      BufferStats& b = f.buffers[k];
      b.compared = bj.get("compared").boolean();
      b.matched = bj.get("matched").boolean(true);
      b.mismatched = bj.get("mismatched").u64();
      b.deviating = bj.get("deviating").u64();
      b.failing = bj.get("failing").u64();
      b.deviating_cap = bj.get("deviating_cap").u64();
      b.max_diff = bj.get("max_diff").number();
      const Json& box = bj.get("bbox");
      b.bbox.x0 = i32(box.at(0));
      b.bbox.y0 = i32(box.at(1));
      b.bbox.x1 = box.size() > 2 ? i32(box.at(2)) : -1;
      b.bbox.y1 = box.size() > 3 ? i32(box.at(3)) : -1;
    }
    for (const auto& [role, file] : fj.get("images").members()) f.images[role] = file.str();
    t.frames.push_back(std::move(f));
  }
  t.unfaithful_a = strings_from(j.get("unfaithful_a"));
  t.unfaithful_b = strings_from(j.get("unfaithful_b"));
  const Json& b = j.get("bisection");
  t.bisection.done = b.get("done").boolean();
  t.bisection.frame = b.get("frame").u64();
  t.bisection.call = b.get("call").u64();
  t.bisection.call_text = b.get("call_text").str();
  t.bisection.summary = b.get("summary").str();
  t.bisection.state = strings_from(b.get("state"));
  t.bisection.note = b.get("note").str();
  *out = std::move(t);
  return true;
}

bool from_json(const Json& j, RunResults* out, std::string* error) {
  if (j.get("format").str() != "gltape-compare-results") {
    *error = "not a gltape compare results file";
    return false;
  }
  RunResults r;
  r.policy = j.get("policy").str();
  const Json& traces = j.get("traces");
  for (size_t i = 0; i < traces.size(); ++i) {
    TraceResult t;
    if (!from_json(traces.at(i), &t, error)) return false;
    r.traces.push_back(std::move(t));
  }
  *out = std::move(r);
  return true;
}

}  // namespace gltape::conformance
