// gltape view's HTTP server: the page, and the JSON/binary answers it asks
// for. Every request needs ?token=T (the random token printed with the URL);
// nothing on the file system is served (the page is compiled in); the
// Content-Security-Policy lets the page reach this server only.
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <thread>

#include "gl_state.h"
#include "gl_worker.h"
#include "gltape/conformance/compare.h"
#include "gltape/conformance/pixel_history.h"
#include "gltape/trace_reader.h"
#include "gltape/viewer.h"
#include "replay_session.h"
#include "trace_index.h"
#include "web_assets.h"

namespace gltape::viewer {
namespace {

using nlohmann::json;

constexpr uint32_t kThumbnailSize = 160;  // longest side, in pixels
constexpr uint64_t kMaxCallsPerRequest = 5000;

std::string random_token() {
  std::random_device rd;  // /dev/urandom on Linux
  std::string hex;
  char buf[9];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(rd()));
    hex += buf;
  }
  return hex;
}

bool equal_constant_time(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

// JSON text; strings from the trace that are not UTF-8 get U+FFFD instead of an exception.
std::string json_text(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> bytes;  // rows top-down
};

template <typename T>
std::vector<uint8_t> rows_top_down(const T* bottom_up, uint32_t width, uint32_t height, size_t per_pixel) {
  size_t row = size_t(width) * per_pixel * sizeof(T);
  std::vector<uint8_t> out(row * height);
  const auto* src = reinterpret_cast<const uint8_t*>(bottom_up);
  for (uint32_t y = 0; y < height; ++y) std::memcpy(&out[row * (height - 1 - y)], src + row * y, row);
  return out;
}

Image thumbnail(const replay::Buffers& b) {
  Image t;
  if (!b.width || !b.height) return t;
  double scale = std::min(1.0, double(kThumbnailSize) / double(std::max(b.width, b.height)));
  t.width = std::max(1u, static_cast<uint32_t>(b.width * scale));
  t.height = std::max(1u, static_cast<uint32_t>(b.height * scale));
  t.bytes.resize(size_t(t.width) * t.height * 4);
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      uint32_t sx = std::min(b.width - 1, static_cast<uint32_t>(x / scale));
      uint32_t sy = std::min(b.height - 1, static_cast<uint32_t>((t.height - 1 - y) / scale));
      std::memcpy(&t.bytes[(size_t(y) * t.width + x) * 4], &b.color[(size_t(sy) * b.width + sx) * 4], 4);
    }
  return t;
}

// What the page shows for one call, on one side.
struct SideView {
  replay::Buffers buffers;
  std::vector<BoundTexture> textures;
  std::string error;
};

struct CallView {
  uint64_t call = 0;
  uint64_t state_call = 0, prev_state_call = 0;
  bool has_prev = false;
  std::vector<StateItem> state, prev_state;
  SideView a, b;
  double seconds = 0;
};

// The save points' budget, shared by the two sides of a side-by-side view.
SavePointOptions save_point_options(const ViewerOptions& o) {
  SavePointOptions s;
  s.budget_bytes = (o.snapshot_mb << 20) / (o.backend_b.empty() ? 1 : 2);
  return s;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options)
      : options_(options), token_(random_token()), a_(options.trace, options.backend_a, save_point_options(options)) {
    if (!options.backend_b.empty())
      b_ = std::make_unique<ReplaySession>(options.trace, options.backend_b, save_point_options(options));
  }

  int serve();

 private:
  void index_trace();
  void set_phase(const char* phase, double fraction);
  std::shared_ptr<const CallView> view_call(uint64_t call, std::string* err);
  // Copies the sessions' save point counts for /api/status (on the GL thread).
  void note_save_points() {
    save_points_ = a_.save_points();
    save_point_bytes_ = a_.save_point_bytes() + (b_ ? b_->save_point_bytes() : 0);
    save_interval_ = a_.interval();
  }
  uint64_t state_call_for(uint64_t call) const;

  void route(httplib::Server& server);
  bool ready() const { return ready_.load(); }
  // Parses ?NAME=N; false (and a 400 in res) when absent or not a number.
  static bool number_param(const httplib::Request& req, httplib::Response& res, const char* name, uint64_t* out);
  bool call_in_range(uint64_t call, httplib::Response& res) const;
  // with_tail: the calls after the last frame end count as one more frame.
  bool frame_in_range(uint64_t frame, httplib::Response& res, bool with_tail = true) const;

  ViewerOptions options_;
  std::string token_;
  std::string url_;
  TraceIndex index_;
  std::atomic<bool> ready_{false};
  std::string index_error_;

  mutable std::mutex progress_mutex_;
  std::string phase_ = "starting";
  double fraction_ = 0;
  std::vector<std::optional<Image>> thumbnails_;
  bool has_bisection_ = false;
  conformance::Bisection bisection_;
  std::string compare_summary_;

  GlWorker gl_;
  ReplaySession a_;
  std::unique_ptr<ReplaySession> b_;
  std::mutex view_mutex_;
  std::atomic<size_t> save_points_{0}, save_point_bytes_{0};
  std::atomic<uint64_t> save_interval_{0};
  std::shared_ptr<const CallView> last_view_;
  std::thread indexer_;
};

void Viewer::set_phase(const char* phase, double fraction) {
  static std::atomic<int> last_percent{-1};
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    phase_ = phase;
    fraction_ = fraction;
  }
  int percent = static_cast<int>(fraction * 100);
  if (percent != last_percent.exchange(percent)) {
    std::fprintf(stderr, "\rgltape view: %s %3d%%\033[K", phase, percent);
    std::fflush(stderr);
  }
}

void Viewer::index_trace() {
  std::string err;
  if (!index_.build(
          options_.trace, [&](double f) { set_phase("reading calls", f); }, &err)) {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    index_error_ = err;
    phase_ = "failed";
    return;
  }
  if (!err.empty()) std::fprintf(stderr, "\ngltape view: %s\n", err.c_str());
  {
    std::lock_guard<std::mutex> lock(progress_mutex_);
    thumbnails_.assign(index_.frames().size(), std::nullopt);
  }
  ready_ = true;  // calls can be listed and viewed from now on

  // Thumbnails: one replay of the whole trace on backend A, by the session
  // that answers the page, so that its save points cover the trace.
  gl_.run([&] {
    std::vector<uint64_t> starts;
    for (const auto& f : index_.frames()) starts.push_back(f.first_call);
    a_.set_frame_starts(starts);
    if (b_) b_->set_frame_starts(starts);
    ReplaySession& pass = a_;
    std::string e;
    const auto& frames = index_.frames();
    for (size_t f = 0; f < frames.size(); ++f) {
      if (!frames[f].ended || frames[f].end_call == frames[f].first_call) continue;
      if (!pass.seek(frames[f].end_call - 1, &e)) break;
      replay::Buffers b;
      if (!pass.replayer().read_buffers(&b, &e)) break;
      std::lock_guard<std::mutex> lock(progress_mutex_);
      thumbnails_[f] = thumbnail(b);
      phase_ = "rendering thumbnails";
      fraction_ = pass.replayer().progress();
      std::fprintf(stderr, "\rgltape view: rendering thumbnails %3d%%\033[K", static_cast<int>(fraction_ * 100));
    }
    note_save_points();
  });

  if (b_) {
    // The first divergent call, found by compare's own bisection.
    set_phase("bisecting (compare --bisect)", 0);
    conformance::CompareOptions copt;
    copt.backend_a = options_.backend_a;
    copt.backend_b = options_.backend_b;
    copt.bisect = true;
    std::string log;
    conformance::TraceResult r = conformance::compare_trace(options_.trace, 0, copt, &log);
    std::lock_guard<std::mutex> lock(progress_mutex_);
    has_bisection_ = true;
    bisection_ = r.bisection;
    compare_summary_ =
        r.error ? r.error_text
                : std::to_string(r.frames_differed) + " of " + std::to_string(r.frames_total) + " frames differ";
  }
  set_phase("ready", 1.0);
  std::fprintf(stderr, "\n");
}

uint64_t Viewer::state_call_for(uint64_t call) const {
  // Between glBegin and glEnd neither the state nor the buffers can be read:
  // those shown are the ones before the glBegin.
  while (call > 0 && index_.inside_begin_end(call)) --call;
  return call;
}

std::shared_ptr<const CallView> Viewer::view_call(uint64_t call, std::string* err) {
  std::lock_guard<std::mutex> lock(view_mutex_);
  if (last_view_ && last_view_->call == call) return last_view_;
  auto v = std::make_shared<CallView>();
  v->call = call;
  v->state_call = state_call_for(call);
  v->has_prev = call > 0;
  v->prev_state_call = call > 0 ? state_call_for(call - 1) : 0;
  auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  // Seeks only forward: the state after the previous call, then the state
  // and buffers after this one (or, inside glBegin/glEnd, after the call
  // before the glBegin: neither can be read there).
  gl_.run([&] {
    bool queryable = !index_.inside_begin_end(v->state_call);
    if (v->has_prev && !index_.inside_begin_end(v->prev_state_call)) {
      if (!a_.seek(v->prev_state_call, err)) return void(ok = false);
      if (a_.replayer().current_context()) v->prev_state = read_gl_state(a_.backend());
    }
    if (!a_.seek(v->state_call, err)) return void(ok = false);
    if (!queryable) return;  // glBegin is the trace's first call
    if (!a_.replayer().current_context()) {
      v->a.error = "no GL context is current after this call";
    } else {
      v->state = read_gl_state(a_.backend());
      if (!a_.replayer().read_buffers(&v->a.buffers, &v->a.error)) v->a.buffers = {};
      v->a.textures = read_bound_textures(a_.backend());
    }
    if (b_) {
      if (!b_->seek(v->state_call, &v->b.error)) return;
      if (!b_->replayer().current_context()) v->b.error = "no GL context is current after this call";
      else if (!b_->replayer().read_buffers(&v->b.buffers, &v->b.error)) v->b.buffers = {};
    }
  });
  gl_.run([&] { note_save_points(); });
  if (!ok) return nullptr;
  v->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  last_view_ = v;
  return v;
}

bool Viewer::number_param(const httplib::Request& req, httplib::Response& res, const char* name, uint64_t* out) {
  std::string text = req.get_param_value(name);
  char* end = nullptr;
  errno = 0;
  unsigned long long v = text.empty() ? 0 : std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end || errno || text[0] == '-') {
    res.status = 400;
    res.set_content(std::string("parameter ") + name + " must be a number", "text/plain");
    return false;
  }
  *out = v;
  return true;
}

bool Viewer::call_in_range(uint64_t call, httplib::Response& res) const {
  if (call < index_.call_count()) return true;
  res.status = 404;
  res.set_content("call " + std::to_string(call) + " is out of range: the trace has " +
                      std::to_string(index_.call_count()) + " calls",
                  "text/plain");
  return false;
}

bool Viewer::frame_in_range(uint64_t frame, httplib::Response& res, bool with_tail) const {
  uint64_t frames = index_.ended_frame_count();
  bool tail = frames < index_.frames().size();
  if (frame < frames || (with_tail && tail && frame == frames)) return true;
  res.status = 404;
  res.set_content(
      "frame " + std::to_string(frame) + " is out of range: the trace has " + std::to_string(frames) + " frames" +
          (with_tail && tail ? " (and calls after the last, listed as " + std::to_string(frames) + ")" : ""),
      "text/plain");
  return false;
}

json state_json(const std::vector<StateItem>& items) {
  json a = json::array();
  for (const auto& s : items) a.push_back({s.group, s.name, s.value});
  return a;
}

void Viewer::route(httplib::Server& server) {
  server.set_default_headers({
      {"Content-Security-Policy",
       "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; "
       "base-uri 'none'; form-action 'none'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      {"Referrer-Policy", "no-referrer"},
      {"Cache-Control", "no-store"},
  });
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (!equal_constant_time(req.get_param_value("token"), token_)) {
      res.status = 403;
      res.set_content("a valid token is required (use the URL gltape view printed)", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.path.rfind("/api/", 0) == 0 && req.path != "/api/status" && !ready()) {
      res.status = 503;
      res.set_content("the trace is still being indexed", "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  for (const WebAsset& asset : web_assets()) {
    std::string path = std::string("/") + (std::strcmp(asset.name, "index.html") == 0 ? "" : asset.name);
    std::string body(reinterpret_cast<const char*>(asset.data), asset.size);
    // The page's own links carry the token (the assets need it too).
    for (size_t at; (at = body.find("@TOKEN@")) != std::string::npos;) body.replace(at, 7, token_);
    std::string mime = asset.mime;
    server.Get(path, [body, mime](const httplib::Request&, httplib::Response& res) { res.set_content(body, mime); });
  }

  server.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) {
    json j;
    std::lock_guard<std::mutex> lock(progress_mutex_);
    j["phase"] = phase_;
    j["progress"] = fraction_;
    j["ready"] = ready();
    j["error"] = index_error_;
    j["trace"] = options_.trace;
    j["backend_a"] = options_.backend_a;
    j["backend_b"] = options_.backend_b;
    j["save_points"] = save_points_.load();
    j["save_point_bytes"] = save_point_bytes_.load();
    j["save_interval"] = save_interval_.load();
    if (ready()) {
      j["calls"] = index_.call_count();
      j["frames"] = index_.ended_frame_count();
      json header = json::array();
      for (const auto& [k, v] : index_.header()) header.push_back({k, v});
      j["header"] = header;
      size_t thumbs = 0;
      for (const auto& t : thumbnails_) thumbs += t.has_value();
      j["thumbnails"] = thumbs;
    }
    if (has_bisection_) {
      j["compare"] = compare_summary_;
      j["divergent"] = bisection_.done ? json{{"call", bisection_.call},
                                              {"frame", bisection_.frame},
                                              {"text", bisection_.call_text},
                                              {"summary", bisection_.summary}}
                                       : json(nullptr);
      j["bisection_note"] = bisection_.note;
    }
    res.set_content(json_text(j), "application/json");
  });

  server.Get("/api/frames", [this](const httplib::Request&, httplib::Response& res) {
    json a = json::array();
    for (const FrameSpan& f : index_.frames())
      a.push_back(
          {{"first", f.first_call}, {"end", f.end_call}, {"width", f.width}, {"height", f.height}, {"ended", f.ended}});
    res.set_content(json_text(a), "application/json");
  });

  server.Get("/api/thumb", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t frame = 0;
    if (!number_param(req, res, "frame", &frame) || !frame_in_range(frame, res, false)) return;
    std::lock_guard<std::mutex> lock(progress_mutex_);
    if (!thumbnails_[frame]) {
      res.status = 503;
      res.set_content("frame " + std::to_string(frame) + " has no thumbnail yet", "text/plain");
      return;
    }
    const Image& t = *thumbnails_[frame];
    res.set_header("X-Width", std::to_string(t.width));
    res.set_header("X-Height", std::to_string(t.height));
    res.set_content(std::string(t.bytes.begin(), t.bytes.end()), "application/octet-stream");
  });

  server.Get("/api/calls", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t frame = 0, start = 0, count = 0;
    if (!number_param(req, res, "frame", &frame) || !frame_in_range(frame, res) ||
        !number_param(req, res, "start", &start) || !number_param(req, res, "count", &count))
      return;
    const FrameSpan& f = index_.frames()[frame];
    uint64_t n = f.end_call - f.first_call;
    count = std::min({count, kMaxCallsPerRequest, start < n ? n - start : 0});
    json lines = json::array();
    for (uint64_t i = 0; i < count; ++i) lines.push_back(index_.call_text(f.first_call + start + i));
    res.set_content(json_text({{"frame", frame}, {"start", start}, {"lines", lines}}), "application/json");
  });

  server.Get("/api/find", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t frame = 0;
    if (!number_param(req, res, "frame", &frame) || !frame_in_range(frame, res)) return;
    json calls = index_.find(frame, req.get_param_value("name"));
    res.set_content(json_text({{"frame", frame}, {"calls", calls}}), "application/json");
  });

  server.Get("/api/view", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t call = 0;
    if (!number_param(req, res, "call", &call) || !call_in_range(call, res)) return;
    std::string err;
    auto v = view_call(call, &err);
    if (!v) {
      res.status = 500;
      res.set_content("call " + std::to_string(call) + ": " + err, "text/plain");
      return;
    }
    auto side = [](const SideView& s) {
      json t = json::array();
      for (const auto& tex : s.textures)
        t.push_back({{"unit", tex.unit}, {"name", tex.name}, {"width", tex.width}, {"height", tex.height}});
      return json{{"width", s.buffers.width},
                  {"height", s.buffers.height},
                  {"depth", !s.buffers.depth.empty()},
                  {"stencil", !s.buffers.stencil.empty()},
                  {"textures", t},
                  {"error", s.error}};
    };
    json j = {{"call", call},
              {"text", index_.call_text(call)},
              {"frame", index_.frame_of(call)},
              {"state_call", v->state_call},
              {"state", state_json(v->state)},
              {"prev_state_call", v->prev_state_call},
              {"prev_state", v->has_prev ? state_json(v->prev_state) : json(nullptr)},
              {"inside_begin_end", index_.inside_begin_end(call)},
              {"seconds", v->seconds},
              {"a", side(v->a)}};
    if (b_) j["b"] = side(v->b);
    res.set_content(json_text(j), "application/json");
  });

  // Buffers after a call: colour RGBA8, depth float32 (little-endian window
  // z), stencil u8, rows top-down; X-Width/X-Height give the size.
  server.Get("/api/buffer", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t call = 0;
    if (!number_param(req, res, "call", &call) || !call_in_range(call, res)) return;
    std::string kind = req.get_param_value("kind"), side_name = req.get_param_value("side");
    if (side_name.empty()) side_name = "a";
    if ((kind != "color" && kind != "depth" && kind != "stencil") || (side_name != "a" && side_name != "b") ||
        (side_name == "b" && !b_)) {
      res.status = 400;
      res.set_content("kind must be color, depth or stencil; side a (or b with --b)", "text/plain");
      return;
    }
    std::string err;
    auto v = view_call(call, &err);
    if (!v) {
      res.status = 500;
      res.set_content("call " + std::to_string(call) + ": " + err, "text/plain");
      return;
    }
    const replay::Buffers& b = side_name == "a" ? v->a.buffers : v->b.buffers;
    std::vector<uint8_t> bytes;
    if (kind == "color") bytes = rows_top_down(b.color.data(), b.width, b.height, 4);
    if (kind == "depth" && !b.depth.empty()) bytes = rows_top_down(b.depth.data(), b.width, b.height, 1);
    if (kind == "stencil" && !b.stencil.empty()) bytes = rows_top_down(b.stencil.data(), b.width, b.height, 1);
    if (bytes.empty()) {
      const std::string& why = side_name == "a" ? v->a.error : v->b.error;
      res.status = 404;
      res.set_content(why.empty() ? "the drawable has no " + kind + " buffer" : why, "text/plain");
      return;
    }
    res.set_header("X-Width", std::to_string(b.width));
    res.set_header("X-Height", std::to_string(b.height));
    res.set_content(std::string(bytes.begin(), bytes.end()), "application/octet-stream");
  });

  // Pixel history (gltape history, conformance/pixel_history.h) of one pixel
  // in one frame, as its text; with --b both sides side by side. Each side
  // replays in a child process, away from the viewer's own contexts.
  server.Get("/api/history", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t frame = 0, x = 0, y = 0;
    if (!number_param(req, res, "frame", &frame) || !frame_in_range(frame, res, false) ||
        !number_param(req, res, "x", &x) || !number_param(req, res, "y", &y))
      return;
    const FrameSpan& f = index_.frames()[frame];
    if (x >= f.width || y >= f.height) {
      res.status = 404;
      res.set_content("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside frame " +
                          std::to_string(frame) + " (" + std::to_string(f.width) + "x" + std::to_string(f.height) + ")",
                      "text/plain");
      return;
    }
    conformance::PixelHistory h[2];
    std::vector<std::string> specs = {options_.backend_a};
    if (b_) specs.push_back(options_.backend_b);
    for (size_t k = 0; k < specs.size(); ++k) {
      conformance::HistoryOptions o;
      o.trace = options_.trace;
      o.spec = specs[k];
      o.frame = frame;
      o.x = static_cast<int>(x);
      o.y = static_cast<int>(y);
      std::string err;
      if (!conformance::pixel_history_in_child(o, &h[k], &err)) {
        res.status = 500;
        res.set_content("history on " + specs[k] + ": " + err, "text/plain");
        return;
      }
    }
    std::string text = b_ ? conformance::format_histories(h[0], h[1]) : conformance::format_history(h[0]);
    res.set_content(text, "text/plain; charset=utf-8");
  });

  server.Get("/api/texture", [this](const httplib::Request& req, httplib::Response& res) {
    uint64_t call = 0, unit = 0;
    if (!number_param(req, res, "call", &call) || !call_in_range(call, res) || !number_param(req, res, "unit", &unit))
      return;
    std::string err;
    auto v = view_call(call, &err);
    if (!v) {
      res.status = 500;
      res.set_content("call " + std::to_string(call) + ": " + err, "text/plain");
      return;
    }
    for (const auto& t : v->a.textures) {
      if (t.unit != unit) continue;
      std::vector<uint8_t> bytes = rows_top_down(t.rgba.data(), t.width, t.height, 4);
      res.set_header("X-Width", std::to_string(t.width));
      res.set_header("X-Height", std::to_string(t.height));
      res.set_content(std::string(bytes.begin(), bytes.end()), "application/octet-stream");
      return;
    }
    res.status = 404;
    res.set_content("texture unit " + std::to_string(unit) + " has no 2D texture bound at call " + std::to_string(call),
                    "text/plain");
  });
}

int Viewer::serve() {
  if (!std::ifstream(options_.trace)) {
    std::fprintf(stderr, "gltape view: cannot open %s\n", options_.trace.c_str());
    return 2;
  }
  {
    trace::TraceReader reader;
    if (!reader.open(options_.trace)) {
      std::fprintf(stderr, "gltape view: %s\n", reader.error().c_str());
      return 3;
    }
  }
  httplib::Server server;
  route(server);
  int port = options_.port;
  if (port == 0) {
    port = server.bind_to_any_port("127.0.0.1");
    if (port < 0) port = 0;
  } else if (!server.bind_to_port("127.0.0.1", port)) {
    port = 0;
  }
  if (port <= 0) {
    std::fprintf(stderr, "gltape view: cannot listen on 127.0.0.1:%d\n", options_.port);
    return 2;
  }
  url_ = "http://127.0.0.1:" + std::to_string(port) + "/?token=" + token_;
  std::printf("gltape view: %s\n", url_.c_str());
  std::fflush(stdout);
  indexer_ = std::thread([this] { index_trace(); });
  bool listened = server.listen_after_bind();
  indexer_.join();
  return listened ? 0 : 2;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.serve();
}

}  // namespace gltape::viewer
