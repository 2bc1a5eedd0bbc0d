// Pixel history (pixel_history.h): the frame replayed call by call, the
// pixel read back after each call that can write the framebuffer, soft's
// fragment records taken after every call; a child process for each side of
// a side-by-side history, its steps streamed back over a pipe.
#include "gltape/conformance/pixel_history.h"

#include <GL/gl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <string_view>

#include "gltape/api_model.h"
#include "gltape/replayer.h"

namespace gltape::conformance {

namespace {

using replay::PixelValue;
using replay::Replayer;
using replay::StopAt;

// The function name of a call as `gltape dump` prints it ("12 glEnd()").
std::string_view function_of(std::string_view text) {
  size_t a = text.find(' ');
  a = a == std::string_view::npos ? 0 : a + 1;
  size_t b = text.find('(', a);
  return text.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a);
}

// Whether a call can write the framebuffer's pixels.
bool writes_framebuffer(std::string_view fn) {
  static const std::set<std::string_view> kCalls = {"glEnd",        "glCallList", "glCallLists", "glDrawPixels",
                                                    "glCopyPixels", "glBitmap",   "glAccum",     "glClear",
                                                    "glEvalMesh1",  "glEvalMesh2"};
  if (kCalls.count(fn)) return true;
  auto starts = [&](std::string_view p) { return fn.substr(0, p.size()) == p; };
  if (starts("glDrawBuffer")) return false;
  return starts("glDraw") || starts("glMultiDraw") || starts("glRect") || starts("glBlitFramebuffer") ||
         starts("glClearBuffer");
}

bool same_value(const PixelValue& a, const PixelValue& b) {
  return std::memcmp(a.color, b.color, 4) == 0 && a.has_depth == b.has_depth && a.depth == b.depth &&
         a.has_stencil == b.has_stencil && a.stencil == b.stencil;
}

// What run_history tells its sink: the header is known, a step was added, the history is complete.
enum class Event { Header, Step, End };
using Sink = std::function<void(Event, const PixelHistory&)>;

bool run_history(const HistoryOptions& o, PixelHistory* out, std::string* err, const Sink& sink) {
  *out = PixelHistory{};
  out->frame = o.frame;
  out->x = o.x;
  out->y = o.y;
  std::unique_ptr<replay::Backend> be = replay::make_backend(o.spec, err);
  if (!be) return false;
  Replayer r(*be);
  if (!r.open(o.trace, err)) return false;
  for (uint64_t f = 0; f < o.frame; ++f) {
    if (!r.run_until(StopAt::FrameEnd)) {
      *err = r.status() == replay::Status::End
                 ? o.trace + ": frame " + std::to_string(o.frame) + " is past the trace's " +
                       std::to_string(r.frame_count()) + " frames"
                 : r.error();
      return false;
    }
  }
  out->fragments_reported = be->watch_pixel(o.x, o.y);
  out->backend = be->description();
  auto check_inside = [&]() {
    if (uint32_t(o.x) < r.width() && uint32_t(o.y) < r.height()) return true;
    *err = "pixel " + std::to_string(o.x) + "," + std::to_string(o.y) + " is outside frame " + std::to_string(o.frame) +
           "'s " + std::to_string(r.width()) + "x" + std::to_string(r.height()) + " drawable";
    return false;
  };
  if (r.current_context() != 0) {
    if (!check_inside()) return false;
    std::string e;
    out->have_start = r.read_pixel(uint32_t(o.x), uint32_t(o.y), &out->start, &e);
  }
  if (sink) sink(Event::Header, *out);
  PixelValue last = out->start;
  bool have_last = out->have_start, in_begin = false, checked = out->have_start;
  std::vector<softgl_fragment> fragments;
  for (;;) {
    const uint64_t before = r.last_call_number();
    uint64_t next = before == replay::kNoLimit ? 0 : before + 1;
    bool ran = r.run_until(StopAt::Call, next);
    while (ran && r.last_call_number() == before) ran = r.run_until(StopAt::Call, ++next);  // numbers skipped
    if (!ran) {
      if (r.status() != replay::Status::End) out->error = r.error();
      out->frame_ended = r.frame_count() > o.frame;  // the trace's last frame
      break;
    }
    if (r.current_frame() > o.frame) {  // that call is the next frame's
      out->frame_ended = true;
      break;
    }
    out->last_call = r.last_call_number();
    if (!checked && r.current_context() != 0) {
      if (!check_inside()) return false;
      checked = true;
    }
    HistoryStep step;
    step.call = r.last_call_number();
    step.text = r.last_call_text();
    const std::string_view fn = function_of(step.text);
    if (fn == "glBegin") in_begin = true;
    if (fn == "glEnd") in_begin = false;
    if (!in_begin) {  // a glBegin/glEnd's fragments all go with its glEnd
      be->take_fragments(&fragments);
      step.fragments = fragments;
    }
    bool changed = false;
    if (writes_framebuffer(fn) && !in_begin && r.current_context() != 0) {
      std::string e;
      step.read = r.read_pixel(uint32_t(o.x), uint32_t(o.y), &step.after, &e);
      if (step.read) {
        changed = !have_last || !same_value(step.after, last);
        last = step.after;
        have_last = true;
      }
    }
    if (changed || !step.fragments.empty() || (o.every_write && step.read)) {
      out->steps.push_back(std::move(step));
      if (sink) sink(Event::Step, *out);
    }
  }
  out->have_end = have_last;
  out->end = last;
  out->backend = be->description();  // with the renderer, once a context exists
  if (sink) sink(Event::End, *out);
  return true;
}

// The child's stream: records of a tag byte and fields, native layout (the
// same binary on both ends of the pipe).
void put(std::string* s, const void* p, size_t n) {
  if (n) s->append(static_cast<const char*>(p), n);  // p may be null when n is 0 (an empty vector's data())
}
template <typename T>
void put(std::string* s, const T& v) {
  put(s, &v, sizeof v);
}
void put_text(std::string* s, const std::string& t) {
  const uint32_t n = uint32_t(t.size());
  put(s, n);
  put(s, t.data(), n);
}

struct Reader {
  const std::string& s;
  size_t at = 0;
  bool ok = true;
  template <typename T>
  T get() {
    T v{};
    if (at + sizeof v > s.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, s.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string text() {
    const uint32_t n = get<uint32_t>();
    if (!ok || at + n > s.size()) {
      ok = false;
      return {};
    }
    std::string t = s.substr(at, n);
    at += n;
    return t;
  }
};

bool write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

}  // namespace

bool pixel_history(const HistoryOptions& options, PixelHistory* out, std::string* err) {
  return run_history(options, out, err, {});
}

bool pixel_history_in_child(const HistoryOptions& options, PixelHistory* out, std::string* err) {
  int fds[2];
  if (::pipe(fds) != 0) {
    *err = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    *err = std::string("fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    const int fd = fds[1];
    PixelHistory h;
    std::string e;
    const bool ok = run_history(options, &h, &e, [fd](Event ev, const PixelHistory& ph) {
      std::string s;
      if (ev == Event::Header) {
        put(&s, 'H');
        put_text(&s, ph.backend);
        put(&s, ph.fragments_reported);
        put(&s, ph.have_start);
        put(&s, ph.start);
      } else if (ev == Event::Step) {
        const HistoryStep& st = ph.steps.back();
        put(&s, 'S');
        put(&s, st.call);
        put_text(&s, st.text);
        put(&s, st.read);
        put(&s, st.after);
        put(&s, uint32_t(st.fragments.size()));
        put(&s, st.fragments.data(), st.fragments.size() * sizeof(softgl_fragment));
      } else {
        put(&s, 'E');
        put_text(&s, ph.backend);
        put(&s, ph.frame_ended);
        put(&s, ph.last_call);
        put(&s, ph.have_end);
        put(&s, ph.end);
        put_text(&s, ph.error);
      }
      write_all(fd, s);
    });
    if (!ok) {
      std::string s;
      put(&s, 'F');
      put_text(&s, e);
      write_all(fd, s);
    }
    ::close(fd);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string data;
  char buf[65536];
  for (;;) {
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data.append(buf, size_t(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  *out = PixelHistory{};
  out->frame = options.frame;
  out->x = options.x;
  out->y = options.y;
  Reader rd{data};
  bool ended = false;
  while (rd.ok && rd.at < data.size()) {
    const char tag = rd.get<char>();
    if (tag == 'H') {
      out->backend = rd.text();
      out->fragments_reported = rd.get<bool>();
      out->have_start = rd.get<bool>();
      out->start = rd.get<PixelValue>();
    } else if (tag == 'S') {
      HistoryStep st;
      st.call = rd.get<uint64_t>();
      st.text = rd.text();
      st.read = rd.get<bool>();
      st.after = rd.get<PixelValue>();
      const uint32_t n = rd.get<uint32_t>();
      if (!rd.ok || rd.at + size_t(n) * sizeof(softgl_fragment) > data.size()) break;
      st.fragments.resize(n);
      if (n) std::memcpy(st.fragments.data(), data.data() + rd.at, size_t(n) * sizeof(softgl_fragment));
      rd.at += size_t(n) * sizeof(softgl_fragment);
      out->steps.push_back(std::move(st));
    } else if (tag == 'E') {
      out->backend = rd.text();
      out->frame_ended = rd.get<bool>();
      out->last_call = rd.get<uint64_t>();
      out->have_end = rd.get<bool>();
      out->end = rd.get<PixelValue>();
      out->error = rd.text();
      ended = rd.ok;
    } else if (tag == 'F') {
      *err = rd.text();
      return false;
    } else {
      break;
    }
  }
  if (!ended) {
    const std::string after =
        out->steps.empty() ? "before its first listed call" : "after call " + std::to_string(out->steps.back().call);
    out->error = std::string("the ") + options.spec + " side's process " +
                 (WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                      : "exited (status " + std::to_string(WEXITSTATUS(status)) + ")") +
                 " in frame " + std::to_string(options.frame) + ", " + after;
    if (!out->steps.empty()) {
      out->have_end = out->steps.back().read;
      out->end = out->steps.back().after;
    }
  }
  return true;
}

namespace {

std::string value_text(const PixelValue& v) {
  char b[128];
  int n = std::snprintf(b, sizeof b, "colour %d,%d,%d,%d", v.color[0], v.color[1], v.color[2], v.color[3]);
  if (v.has_depth) n += std::snprintf(b + n, sizeof b - size_t(n), "  depth %.6f", double(v.depth));
  if (v.has_stencil) std::snprintf(b + n, sizeof b - size_t(n), "  stencil %d", v.stencil);
  return b;
}

const char* kind_name(GLenum k) {
  switch (k) {
    case SOFTGL_FRAGMENT_TRIANGLE: return "triangle";
    case SOFTGL_FRAGMENT_LINE: return "line";
    case SOFTGL_FRAGMENT_POINT: return "point";
    case SOFTGL_FRAGMENT_BITMAP: return "bitmap";
    case SOFTGL_FRAGMENT_PIXELS: return "pixel rectangle";
    default: return "fragment";
  }
}

std::string floats(const float* v, int n) {
  std::string s;
  char b[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%s%.4g", i ? " " : "", double(v[i]));
    s += b;
  }
  return s;
}

std::string bytes(const uint8_t* v) {
  return std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]) + "," + std::to_string(v[3]);
}

std::string func(GLenum f) { return api::enum_name(f, "DepthFunction"); }

std::string stage(GLint s) {
  switch (s) {
    case SOFTGL_STAGE_OFF: return "off";
    case SOFTGL_STAGE_PASSED: return "passed";
    case SOFTGL_STAGE_FAILED: return "FAILED";
    default: return "not reached";
  }
}

// One fragment, indented: what it was, then each operation in spec order.
std::string fragment_text(const softgl_fragment& f, const std::string& indent) {
  std::string s = indent + kind_name(f.kind) + " " + std::to_string(f.primitive);
  if (f.kind == SOFTGL_FRAGMENT_TRIANGLE) s += f.back_facing ? " (back facing)" : " (front facing)";
  char b[96];
  s += std::string(": colour ") + floats(f.color, 4);
  if (f.depth_test == SOFTGL_STAGE_OFF || f.depth_test == SOFTGL_STAGE_NOT_REACHED)
    std::snprintf(b, sizeof b, ", z %.6f", f.z);
  else std::snprintf(b, sizeof b, ", z %.6f (0x%06x)", f.z, f.depth_fragment);
  s += b;
  for (int u = 0; u < 4; ++u)
    if (f.textured_units & (1u << u)) s += ", texcoord" + std::to_string(u) + " " + floats(f.texcoord[u], 4);
  if (f.coverage != 1.0f) s += ", coverage " + floats(&f.coverage, 1);
  s += "\n" + indent + "  ";
  if (f.discarded) return s + "discarded by the fragment shader\n";
  s += "shaded " + floats(f.shaded, 4) + "; pixel ownership passed; scissor " + stage(f.scissor);
  s += "; alpha test " + stage(f.alpha_test);
  if (f.alpha_test == SOFTGL_STAGE_PASSED || f.alpha_test == SOFTGL_STAGE_FAILED)
    s += " (" + floats(&f.shaded[3], 1) + " " + func(f.alpha_func) + " " + floats(&f.alpha_ref, 1) + ")";
  s += "; stencil test " + stage(f.stencil_test);
  if (f.stencil_test == SOFTGL_STAGE_PASSED || f.stencil_test == SOFTGL_STAGE_FAILED)
    s += " (ref " + std::to_string(f.stencil_ref) + " " + func(f.stencil_func) + " stored " +
         std::to_string(f.stencil_stored) + ")";
  s += "; depth test " + stage(f.depth_test);
  if (f.depth_test == SOFTGL_STAGE_PASSED || f.depth_test == SOFTGL_STAGE_FAILED) {
    std::snprintf(b, sizeof b, " (0x%06x %s stored 0x%06x)", f.depth_fragment, func(f.depth_func).c_str(),
                  f.depth_stored);
    s += b;
  }
  s += "\n" + indent + "  ";
  const bool written = f.blend != SOFTGL_STAGE_NOT_REACHED;
  if (written) {
    if (f.logic_op == SOFTGL_STAGE_PASSED) s += "logic op on destination " + bytes(f.color_before);
    else if (f.blend == SOFTGL_STAGE_PASSED)
      s += "blended: source " + floats(f.shaded, 4) + ", destination " + bytes(f.color_before);
    else s += "no blending";
    s += "; colour " + bytes(f.color_before) + " -> " + bytes(f.color_after);
  } else {
    s += "killed: colour stays " + bytes(f.color_before);
  }
  if (f.depth_test != SOFTGL_STAGE_OFF && f.depth_test != SOFTGL_STAGE_NOT_REACHED) {
    std::snprintf(b, sizeof b, "; depth 0x%06x -> 0x%06x", f.depth_stored, f.depth_after);
    s += b;
  }
  if (f.stencil_test != SOFTGL_STAGE_OFF && f.stencil_test != SOFTGL_STAGE_NOT_REACHED)
    s += "; stencil " + std::to_string(f.stencil_before) + " -> " + std::to_string(f.stencil_after);
  return s + "\n";
}

bool values_disagree(const PixelValue& a, const PixelValue& b, int tol) {
  for (int k = 0; k < 4; ++k)
    if (std::abs(int(a.color[k]) - int(b.color[k])) > tol) return true;
  if (a.has_depth && b.has_depth && std::fabs(double(a.depth) - double(b.depth)) > 1.0 / 65536.0) return true;
  if (a.has_stencil && b.has_stencil && a.stencil != b.stencil) return true;
  return false;
}

// Each side's value after every call either lists, in call order.
struct Row {
  uint64_t call;
  std::string text;
  const HistoryStep* step[2] = {nullptr, nullptr};
  bool have[2] = {false, false};
  PixelValue value[2];
};

std::vector<Row> merge(const PixelHistory& a, const PixelHistory& b) {
  std::map<uint64_t, Row> rows;
  const PixelHistory* h[2] = {&a, &b};
  for (int s = 0; s < 2; ++s)
    for (const HistoryStep& st : h[s]->steps) {
      Row& r = rows[st.call];
      r.call = st.call;
      if (r.text.empty()) r.text = st.text;
      r.step[s] = &st;
    }
  std::vector<Row> out;
  bool have[2] = {a.have_start, b.have_start};
  PixelValue value[2] = {a.start, b.start};
  for (auto& [call, r] : rows) {
    for (int s = 0; s < 2; ++s)
      if (r.step[s] && r.step[s]->read) {
        have[s] = true;
        value[s] = r.step[s]->after;
      }
    for (int s = 0; s < 2; ++s) {
      r.have[s] = have[s];
      r.value[s] = value[s];
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

std::string format_history(const PixelHistory& h) {
  std::string s = "pixel " + std::to_string(h.x) + "," + std::to_string(h.y) + " of frame " + std::to_string(h.frame) +
                  " on " + h.backend + "\n";
  if (!h.fragments_reported) s += "(this backend reports no fragments: the values read back after each call)\n";
  s += h.have_start ? "at the frame's start: " + value_text(h.start) + "\n" : "at the frame's start: no drawable yet\n";
  for (const HistoryStep& st : h.steps) {
    s += "call " + st.text + "\n";
    for (const softgl_fragment& f : st.fragments) s += fragment_text(f, "  ");
    if (st.read) s += "  after: " + value_text(st.after) + "\n";
  }
  if (h.steps.empty()) s += "no call of the frame touched the pixel\n";
  if (!h.error.empty()) s += "stopped: " + h.error + "\n";
  else if (!h.frame_ended) s += "the trace ended before the frame did\n";
  if (h.have_end) s += "at the frame's end (call " + std::to_string(h.last_call) + "): " + value_text(h.end) + "\n";
  return s;
}

bool first_disagreement(const PixelHistory& a, const PixelHistory& b, int color_tolerance, uint64_t* call) {
  for (const Row& r : merge(a, b))
    if (r.have[0] && r.have[1] && values_disagree(r.value[0], r.value[1], color_tolerance)) {
      *call = r.call;
      return true;
    }
  return false;
}

std::string format_histories(const PixelHistory& a, const PixelHistory& b, int color_tolerance) {
  std::string s = "pixel " + std::to_string(a.x) + "," + std::to_string(a.y) + " of frame " + std::to_string(a.frame) +
                  "\n  A: " + a.backend + "\n  B: " + b.backend + "\n";
  auto side = [](bool have, const PixelValue& v) { return have ? value_text(v) : std::string("-"); };
  s += "at the frame's start:\n  A " + side(a.have_start, a.start) + "\n  B " + side(b.have_start, b.start) + "\n";
  uint64_t first = 0;
  const bool differ = first_disagreement(a, b, color_tolerance, &first);
  const std::vector<Row> rows = merge(a, b);
  for (size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const bool mark = differ && r.call == first;
    // a row where neither side's value changed and neither reports a fragment says nothing
    bool news = mark || (r.step[0] && !r.step[0]->fragments.empty()) || (r.step[1] && !r.step[1]->fragments.empty());
    for (int k = 0; k < 2 && !news; ++k) {
      const bool had = i == 0 ? (k == 0 ? a.have_start : b.have_start) : rows[i - 1].have[k];
      const PixelValue& before = i == 0 ? (k == 0 ? a.start : b.start) : rows[i - 1].value[k];
      news = r.have[k] && (!had || !same_value(before, r.value[k]));
    }
    if (!news) continue;
    s += "call " + r.text + (mark ? "    <- the first call after which A and B disagree" : "") + "\n";
    s += "  A " + side(r.have[0], r.value[0]) + "\n  B " + side(r.have[1], r.value[1]) + "\n";
    if (mark)
      for (int k = 0; k < 2; ++k)
        if (r.step[k])
          for (const softgl_fragment& f : r.step[k]->fragments)
            s += fragment_text(f, std::string("    ") + (k == 0 ? "A " : "B "));
  }
  for (int k = 0; k < 2; ++k) {
    const PixelHistory& h = k == 0 ? a : b;
    if (!h.error.empty()) s += std::string(k == 0 ? "A" : "B") + " stopped: " + h.error + "\n";
  }
  s += differ ? "first disagreement after call " + std::to_string(first) + "\n"
              : "A and B agree after every call listed (colour within " + std::to_string(color_tolerance) +
                    "/255, depth within 2^-16, stencil exact)\n";
  return s;
}

}  // namespace gltape::conformance
