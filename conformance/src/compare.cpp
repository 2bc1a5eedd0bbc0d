// gltape compare, one trace: lockstep replay on two sides (each a backend in
// its own child process, or both in this process with
// GLTAPE_COMPARE_IN_PROCESS=1), or one side against the trace's snapshots;
// bisection of the first differing frame.
#include "gltape/conformance/compare.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sys/stat.h>

#include "compare_side.h"
#include "gltape/api_model.h"
#include "gltape/backend.h"
#include "gltape/conformance/frame_operations.h"
#include "gltape/conformance/pixel_history.h"
#include "gltape/conformance/report_images.h"
#include "gltape/trace_format.h"
#include "gltape/trace_reader.h"

namespace gltape::conformance {

namespace {

// GLTAPE_COMPARE_IN_PROCESS=1: both sides (and each trace) in this process, for a debugger.
bool sides_in_process() {
  const char* e = std::getenv("GLTAPE_COMPARE_IN_PROCESS");
  return e && std::strcmp(e, "1") == 0;
}

// The options' side timeout, or GLTAPE_COMPARE_TIMEOUT (seconds) when set.
double side_timeout(const CompareOptions& opt) {
  const char* e = std::getenv("GLTAPE_COMPARE_TIMEOUT");
  if (e && *e) {
    char* end = nullptr;
    double s = std::strtod(e, &end);
    if (end && !*end && s > 0) return s;
  }
  return opt.side_timeout_seconds;
}

// Side A or B of the comparison, not opened yet. B (A against snapshots) gets the tests' perturbation.
std::unique_ptr<CompareSide> make_side(const CompareOptions& opt, char which) {
  SideOptions so;
  so.label = std::string(1, which);
  so.spec = which == 'A' ? opt.backend_a : opt.backend_b;
  if ((which == 'B') != opt.against_snapshots) {
    so.perturb_call = opt.perturb_call;
    so.perturb_x = opt.perturb_x;
    so.perturb_y = opt.perturb_y;
  }
  so.in_process = sides_in_process();
  so.timeout_seconds = side_timeout(opt);
  return make_compare_side(so);
}

// The one line for a side that could not go on: its death, its replay error, or `otherwise`.
std::string side_failure(const CompareSide& s, const std::string& otherwise) {
  if (s.death().died) return s.death().text;
  std::string e = s.error();
  return e.empty() ? otherwise : e;
}

std::string image_subdir(uint64_t index, const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::string clean;
  for (char c : base)
    clean += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  if (clean.size() > 48) clean.resize(48);
  char buf[32];
  std::snprintf(buf, sizeof buf, "img/t%04llu-", static_cast<unsigned long long>(index));
  return buf + clean;
}

// Calls whose effect reaches the framebuffer, outside glBegin/glEnd: where
// bisection reads the buffers.
bool writes_framebuffer(const std::string& name) {
  static const char* const kNames[] = {"glEnd",
                                       "glClear",
                                       "glDrawArrays",
                                       "glDrawArraysEXT",
                                       "glDrawElements",
                                       "glDrawRangeElements",
                                       "glDrawRangeElementsEXT",
                                       "glMultiDrawArrays",
                                       "glMultiDrawArraysEXT",
                                       "glMultiDrawElements",
                                       "glMultiDrawElementsEXT",
                                       "glBitmap",
                                       "glDrawPixels",
                                       "glCopyPixels",
                                       "glCallList",
                                       "glCallLists",
                                       "glAccum",
                                       "glEvalMesh1",
                                       "glEvalMesh2"};
  if (name.rfind("glRect", 0) == 0) return true;
  for (const char* n : kNames)
    if (name == n) return true;
  return false;
}

// Framebuffer-writing calls numbered first..last (outside glBegin/glEnd and
// display-list compilation), then last itself.
bool candidate_calls(const std::string& path, uint64_t first, uint64_t last, std::vector<uint64_t>* out,
                     std::string* err) {
  trace::TraceReader reader;
  if (!reader.open(path)) {
    *err = reader.error();
    return false;
  }
  trace::Record rec;
  bool in_begin = false, compiling = false;
  while (reader.next(rec)) {
    if (rec.type != trace::RecordType::Call) continue;
    const trace::Call& c = rec.call;
    if (c.number > last) break;
    const std::string& name = c.fn->name;
    // glEnd itself is where a glBegin/glEnd primitive is drawn: a candidate
    bool inside = (in_begin && name != "glEnd") || compiling;
    if (name == "glBegin") in_begin = true;
    else if (name == "glEnd") in_begin = false;
    else if (name == "glNewList") compiling = true;
    else if (name == "glEndList") compiling = false;
    if (c.number >= first && !inside && !compiling && writes_framebuffer(name)) out->push_back(c.number);
  }
  if (!reader.ok()) {
    *err = reader.error();
    return false;
  }
  if (out->empty() || out->back() != last) out->push_back(last);
  return true;
}

std::string state_value(const StateQuery& q, const double* v) {
  std::string s;
  if (q.count > 1) s += "{";
  for (int i = 0; i < q.count; ++i) {
    if (i) s += ", ";
    if (q.kind == 'e') {
      s += v[i] != 0 ? "GL_TRUE" : "GL_FALSE";
    } else if (q.kind == 'i' && q.count == 1 && v[i] > 1) {
      const char* n = api::enum_name(static_cast<uint32_t>(v[i]));
      s += n ? n : std::to_string(static_cast<long long>(v[i]));
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", v[i]);
      s += buf;
    }
  }
  if (q.count > 1) s += "}";
  return s;
}

std::vector<std::string> state_differences(CompareSide& a, CompareSide& b, const std::string& name_a,
                                           const std::string& name_b) {
  std::vector<std::string> out;
  StateValues va, vb;
  if (!a.query_state(&va) || !b.query_state(&vb)) return out;
  const auto& qs = state_queries();
  for (size_t k = 0; k < qs.size() && k < va.got.size() && k < vb.got.size(); ++k) {
    const StateQuery& q = qs[k];
    if (!va.got[k] || !vb.got[k]) continue;
    const double* x = &va.values[k * 16];
    const double* y = &vb.values[k * 16];
    bool same = true;
    for (int i = 0; i < q.count && same; ++i) {
      double tol = q.kind == 'f' ? 1e-5 * std::max({1.0, std::fabs(x[i]), std::fabs(y[i])}) : 0;
      if (!(std::fabs(x[i] - y[i]) <= tol)) same = false;
    }
    if (!same)
      out.push_back(std::string(q.name) + ": " + name_a + " " + state_value(q, x) + ", " + name_b + " " +
                    state_value(q, y));
  }
  return out;
}

// Replays A and B afresh to the start of frame `frame` (calls first..last)
// and compares after each framebuffer-writing call.
void bisect(const std::string& path, const CompareOptions& opt, FrameOperations ops, uint64_t frame, uint64_t first,
            uint64_t last, TraceResult* t, std::string* log) {
  Bisection& bis = t->bisection;
  bis.frame = frame;
  std::vector<uint64_t> calls;
  std::string err;
  if (!candidate_calls(path, first, last, &calls, &err)) {
    bis.note = "could not scan the trace: " + err;
    return;
  }
  std::unique_ptr<CompareSide> a = make_side(opt, 'A'), b = make_side(opt, 'B');
  if (!a->can_bisect() || !b->can_bisect()) {
    bis.note = "bisection needs two sides that replay; side " + std::string(a->can_bisect() ? "B" : "A") +
               " delivers frame ends only";
    *log += "  frame " + std::to_string(frame) + ": bisection: " + bis.note + "\n";
    return;
  }
  if (!a->open(path, &err) || !b->open(path, &err)) {
    bis.note = "could not replay again: " + err;
    return;
  }
  FrameView va, vb;
  if (first > 0) {
    // Both must agree when the frame begins, else the frame's calls are not where it went wrong.
    if (!a->to_call(first - 1) || !b->to_call(first - 1)) {
      bis.note = "replay ended before frame " + std::to_string(frame);
      for (CompareSide* s : {a.get(), b.get()})
        if (s->death().died) bis.note += " (" + s->death().text + ")";
      return;
    }
    if (a->read(&va, &err) && b->read(&vb, &err)) {
      FrameCompare c = compare_frame(va, vb, opt.policy, false, ops);
      if (!c.matched) {
        // An earlier frame, not compared (--frames), already differed: search from the first call.
        *log += "  frame " + std::to_string(frame) + ": the buffers already differ when it begins (after call " +
                std::to_string(first - 1) + "); bisecting from the start of the trace\n";
        a.reset();
        b.reset();
        bisect(path, opt, ops, frame, 0, last, t, log);
        return;
      }
    }
  }
  uint64_t checked = 0;
  for (uint64_t c : calls) {
    if (!a->to_call(c) || !b->to_call(c)) {
      bis.note = "replay stopped before call " + std::to_string(c);
      for (CompareSide* s : {a.get(), b.get()})
        if (s->death().died) bis.note += " (" + s->death().text + ")";
      return;
    }
    ++checked;
    if (!a->read(&va, &err) || !b->read(&vb, &err)) {
      bis.note = "cannot read buffers after call " + std::to_string(c) + ": " + err;
      return;
    }
    FrameCompare cmp = compare_frame(va, vb, opt.policy, false, ops);
    if (cmp.matched) continue;
    bis.done = true;
    bis.call = c;
    bis.call_text = a->last_call_text();
    bis.summary = cmp.summary();
    bis.state = state_differences(*a, *b, opt.backend_a, opt.backend_b);
    bis.note = "buffers compared after " + std::to_string(checked) + " of the frame's " + std::to_string(calls.size()) +
               " framebuffer-writing calls (lockstep, fresh replays)";
    *log += "  frame " + std::to_string(frame) + ": first divergent call: " + bis.call_text + "\n";
    for (const auto& s : bis.state) *log += "    state differs: " + s + "\n";
    return;
  }
  bis.note = "no call of frame " + std::to_string(frame) + " left the buffers different when replayed again";
  *log += "  frame " + std::to_string(frame) + ": bisection: " + bis.note + "\n";
}

void record_frame(const CompareOptions& opt, const std::vector<FrameOperations>& ops, TraceResult* t, uint64_t frame,
                  uint64_t last_call, const FrameView& a, const FrameView& b, std::string* log) {
  bool images = !opt.report_dir.empty();
  const FrameOperations frame_ops = frame_operations_at(ops, frame);
  FrameCompare cmp = compare_frame(a, b, opt.policy, images, frame_ops);
  FrameResult f;
  f.frame = frame;
  f.last_call = last_call;
  f.width = a.width;
  f.height = a.height;
  f.matched = cmp.matched;
  f.size_differs = cmp.size_differs;
  f.summary = cmp.summary();
  // The colour tolerance this frame had, where its operations raised it (POLICIES.md).
  if (!cmp.matched && !cmp.size_differs && frame_ops.rounding_steps() > 0 && opt.policy.rounding > 0)
    f.summary += "; colour tolerance " + std::to_string(cmp.color_tolerance) + " (" + frame_ops.describe() + ")";
  if (cmp.size_differs)
    f.summary = "size differs: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
                std::to_string(b.width) + "x" + std::to_string(b.height);
  for (int k = 0; k < 3; ++k) f.buffers[k] = BufferStats::from(cmp.buffers[k]);
  const size_t n = size_t(a.width) * a.height;
  const void* data[3] = {a.color, a.depth, a.stencil};
  const size_t bytes[3] = {n * 4, n * sizeof(float), n};
  for (int k = 0; k < 3; ++k) {
    if (!data[k]) continue;
    char hex[24];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(trace::hash64(data[k], bytes[k])));
    f.hash_a[k] = hex;
  }
  if (images) {
    std::string err;
    if (!write_frame_images(opt.report_dir, image_subdir(t->index, t->path), a, b, cmp, !cmp.matched, &f, &err))
      *log += "  warning: " + err + "\n";
  }
  if (cmp.matched) ++t->frames_matched;
  else ++t->frames_differed;
  if (!cmp.matched || opt.verbose)
    *log += "  frame " + std::to_string(frame) + (cmp.matched ? " matches" : " differs") + ": " + f.summary + "\n";
  t->frames.push_back(std::move(f));
}

void fail(TraceResult* t, int status, const std::string& text, std::string* log) {
  t->error = true;
  t->exit_status = std::max(t->exit_status, status);
  if (t->error_text.empty()) t->error_text = text;
  *log += "  error: " + text + "\n";
}

// The rounding steps of each frame (frame_operations.h). Frames the scan does
// not reach (a damaged trace) get all of them (frame_operations_at); the
// replay reports the damage itself.
std::vector<FrameOperations> scan_operations(const std::string& path) {
  std::vector<FrameOperations> ops;
  std::string err;
  scan_frame_operations(path, &ops, &err);
  return ops;
}

// The report's pixel histories: for each differing frame (the first
// kMaxHistories of a trace), the history of its largest differing pixel on
// both sides (pixel_history.h), each side replayed again in its own process,
// written beside the frame's images as history-fF.txt.
constexpr int kMaxHistories = 16;

void write_histories(const std::string& path, const CompareOptions& opt, TraceResult* t, std::string* log) {
  int done = 0;
  for (FrameResult& f : t->frames) {
    if (f.matched || f.size_differs || done >= kMaxHistories) continue;
    const BufferStats* worst = nullptr;
    for (const BufferStats& b : f.buffers)
      if (!worst && b.worst_x >= 0 && !b.matched) worst = &b;
    for (const BufferStats& b : f.buffers)
      if (!worst && b.worst_x >= 0) worst = &b;
    if (!worst) continue;
    ++done;
    HistoryOptions ho;
    ho.trace = path;
    ho.frame = f.frame;
    ho.x = worst->worst_x;
    ho.y = worst->worst_y;
    ho.every_write = true;
    PixelHistory h[2];
    std::string text;
    for (int k = 0; k < 2; ++k) {
      ho.spec = k == 0 ? opt.backend_a : opt.backend_b;
      std::string err;
      if (!pixel_history_in_child(ho, &h[k], &err)) {
        h[k].backend = ho.spec;
        h[k].error = err;
      }
    }
    text = format_histories(h[0], h[1], opt.policy.color);
    const std::string rel = image_subdir(t->index, t->path) + "/history-f" + std::to_string(f.frame) + ".txt";
    std::string err;
    if (!make_dirs(opt.report_dir + "/" + image_subdir(t->index, t->path), &err)) {
      *log += "  warning: " + err + "\n";
      continue;
    }
    FILE* out = std::fopen((opt.report_dir + "/" + rel).c_str(), "w");
    const bool written = out && std::fwrite(text.data(), 1, text.size(), out) == text.size();
    if (out && std::fclose(out) != 0) out = nullptr;
    if (!out || !written) {
      *log += "  warning: cannot write " + opt.report_dir + "/" + rel + "\n";
      continue;
    }
    f.images["history"] = rel;
    f.history_pixel = std::to_string(ho.x) + "," + std::to_string(ho.y);
  }
}

void compare_lockstep(const std::string& path, const CompareOptions& opt, TraceResult* t, std::string* log) {
  std::unique_ptr<CompareSide> a = make_side(opt, 'A'), b = make_side(opt, 'B');
  const std::vector<FrameOperations> ops = scan_operations(path);
  std::string err;
  if (!a->open(path, &err) || !b->open(path, &err)) {
    fail(t, 3, err, log);
    t->description_a = a->description();
    t->description_b = b->description();
    return;
  }
  uint64_t frame_first_call = 0;  // first call of the frame being replayed
  bool bisected = false;
  FrameView va, vb;
  while (true) {
    bool more_a = a->next_frame();
    bool more_b = b->next_frame();
    if (!more_a || !more_b) {
      // A side that died: one line naming it and the call; the other side's end says nothing more.
      CompareSide* dead = a->death().died ? a.get() : b->death().died ? b.get() : nullptr;
      if (dead) fail(t, 3, dead->death().text, log);
      else if (more_a != more_b)
        fail(t, 1,
             std::string("backend ") + (more_a ? opt.backend_b : opt.backend_a) + " stopped at frame " +
                 std::to_string((more_a ? *b : *a).frame_count()) + " while the other went on",
             log);
      break;
    }
    uint64_t frame = a->frame_count() - 1;
    uint64_t last_call = a->last_call() == kNoCall ? 0 : a->last_call();
    if (frame >= opt.first_frame && frame <= opt.last_frame) {
      bool ok_a = a->read(&va, &err), ok_b = ok_a && b->read(&vb, &err);
      if (!ok_a || !ok_b) {
        CompareSide& s = ok_a ? *b : *a;
        fail(t, 3,
             s.death().died ? s.death().text
                            : "frame " + std::to_string(frame) + ": cannot read the buffers of " +
                                  (ok_a ? opt.backend_b : opt.backend_a) + ": " + err,
             log);
        break;
      }
      size_t before = t->frames_differed;
      record_frame(opt, ops, t, frame, last_call, va, vb, log);
      if (opt.bisect && !bisected && t->frames_differed > before) {
        bisected = true;
        bisect(path, opt, frame_operations_at(ops, frame), frame, frame_first_call, last_call, t, log);
      }
    }
    frame_first_call = last_call + 1;
    if (frame >= opt.last_frame) break;
  }
  for (CompareSide* s : {a.get(), b.get()}) {
    std::string e = s->error();
    if (!e.empty() && !s->death().died) fail(t, 3, e, log);
  }
  t->unfaithful_a = a->unfaithful();
  t->unfaithful_b = b->unfaithful();
  t->description_a = a->description();  // known once a context exists
  t->description_b = b->description();
  a.reset();  // both sides' processes end before the histories' start
  b.reset();
  if (!opt.report_dir.empty()) write_histories(path, opt, t, log);
}

void compare_snapshots(const std::string& path, const CompareOptions& opt, TraceResult* t, std::string* log) {
  std::unique_ptr<CompareSide> a = make_side(opt, 'A');
  std::string err;
  if (!a->can_bisect()) {
    fail(t, 2, "--against-snapshots needs a side that replays, not " + opt.backend_a, log);
    return;
  }
  if (!a->open(path, &err)) {
    fail(t, 3, err, log);
    return;
  }
  t->description_b = "capture-time snapshots stored in the trace";
  const std::vector<FrameOperations> ops = scan_operations(path);
  trace::TraceReader reader;
  if (!reader.open(path)) {
    fail(t, 3, reader.error(), log);
    return;
  }
  trace::Record rec;
  uint64_t snapshots = 0;
  FrameView va;
  FrameImage snap;
  while (reader.next(rec)) {
    if (rec.type == trace::RecordType::FrameEnd) {
      if (reader.frames_read() > opt.last_frame) break;
      continue;
    }
    if (rec.type != trace::RecordType::Snapshot) continue;
    uint64_t frame = reader.frames_read();
    if (frame < opt.first_frame || frame > opt.last_frame || reader.calls_read() == 0) continue;
    ++snapshots;
    uint64_t call = reader.calls_read() - 1;
    size_t n = size_t(rec.width) * rec.height;
    snap.width = rec.width;
    snap.height = rec.height;
    auto take = [&](const trace::Value& v, size_t bytes, auto& dst) {
      dst.clear();
      if (v.tag == trace::Value::Tag::Data && v.data && v.size == bytes) {
        dst.resize(bytes / sizeof(dst[0]));
        std::memcpy(dst.data(), v.data, bytes);
      }
    };
    take(rec.data, n * 4, snap.color);
    take(rec.depth, n * sizeof(float), snap.depth);
    take(rec.stencil, n, snap.stencil);
    if (!a->to_call(call)) {
      fail(t, 3, side_failure(*a, "replay on " + opt.backend_a + " stopped before call " + std::to_string(call)), log);
      break;
    }
    if (!a->read(&va, &err)) {
      fail(t, 3,
           side_failure(
               *a, "frame " + std::to_string(frame) + ": cannot read the buffers of " + opt.backend_a + ": " + err),
           log);
      break;
    }
    record_frame(opt, ops, t, frame, call, va, snap.view(), log);
  }
  if (!reader.ok()) fail(t, 3, reader.error(), log);
  if (!t->error && !a->error().empty()) fail(t, 3, a->error(), log);
  if (snapshots == 0 && !t->error) fail(t, 2, "the trace has no snapshots in the frames asked for", log);
  if (opt.bisect) t->bisection.note = "bisection needs two backends; not done with --against-snapshots";
  t->unfaithful_a = a->unfaithful();
  t->description_a = a->description();
}

std::string golden_path(const CompareOptions& opt, const std::string& trace_path) {
  std::string name = trace_path.substr(trace_path.find_last_of('/') + 1);
  if (name.size() > 7 && name.compare(name.size() - 7, 7, ".gltape") == 0) name.resize(name.size() - 7);
  return opt.golden_dir + "/" + name + ".hashes";
}

// Golden hashes of backend A: checked, or rewritten with --update-golden.
void check_golden(const CompareOptions& opt, TraceResult* t, std::string* log) {
  static const char* const kNames[3] = {"color", "depth", "stencil"};
  const std::string path = golden_path(opt, t->path);
  std::map<uint64_t, std::array<std::string, 3>> old;
  if (FILE* f = std::fopen(path.c_str(), "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      unsigned long long frame;
      char c[32] = "", d[32] = "", s[32] = "";
      if (std::sscanf(line, "frame %llu color %31s depth %31s stencil %31s", &frame, c, d, s) == 4)
        old[frame] = {c, d, s};
    }
    std::fclose(f);
  } else if (!opt.update_golden) {
    *log += "  golden: " + path + " is missing (make it with --update-golden)\n";
    if (!t->error) t->exit_status = std::max(t->exit_status, 1);
    ++t->frames_differed;
    return;
  }
  std::string text = "# gltape golden hashes of backend " + opt.backend_a + " (colour, depth, stencil per frame)\n";
  size_t changed = 0;
  for (FrameResult& f : t->frames) {
    std::array<std::string, 3> now;
    for (int k = 0; k < 3; ++k) now[k] = f.hash_a[k].empty() ? "-" : f.hash_a[k];
    text += "frame " + std::to_string(f.frame) + " color " + now[0] + " depth " + now[1] + " stencil " + now[2] + "\n";
    auto it = old.find(f.frame);
    std::string what;
    for (int k = 0; k < 3; ++k)
      if (it == old.end() || it->second[k] != now[k]) what += std::string(what.empty() ? "" : ", ") + kNames[k];
    if (what.empty()) continue;
    ++changed;
    *log += "  golden: frame " + std::to_string(f.frame) + ": " + opt.backend_a + " " + what +
            (it == old.end() ? " has no golden hash" : " changed since the golden hashes") + "\n";
    if (!opt.update_golden && f.matched) {
      f.matched = false;
      f.summary = opt.backend_a + " output changed since the golden hashes (" + what + ")";
      --t->frames_matched;
      ++t->frames_differed;
    }
  }
  if (opt.update_golden) {
    if (FILE* f = std::fopen(path.c_str(), "w")) {
      std::fputs(text.c_str(), f);
      std::fclose(f);
      *log += "  golden: wrote " + path + " (" + std::to_string(changed) + " frame" + (changed == 1 ? "" : "s") +
              " changed)\n";
    } else {
      fail(t, 2, path + ": cannot write the golden hashes", log);
    }
  }
}

}  // namespace

bool backend_available(const std::string& spec, std::string* error) {
  replay::BackendSpec parsed;
  if (!replay::parse_backend_spec(spec, &parsed, error)) return false;
  if (sides_in_process()) return replay::make_backend(parsed, error) != nullptr;
  // In a child: this process loads no GL library, so each side's child loads its own after its env options.
  replay::BackendProbe p = replay::probe_backend(spec);
  if (!p.available) *error = p.why;
  return p.available;
}

TraceResult compare_trace(const std::string& path, uint64_t index, const CompareOptions& opt, std::string* log) {
  auto start = std::chrono::steady_clock::now();
  TraceResult t;
  t.index = index;
  t.path = path;
  t.backend_a = opt.backend_a;
  t.backend_b = opt.against_snapshots ? "snapshots" : opt.backend_b;
  t.policy = opt.policy.describe();
  std::string body;
  struct stat st;
  trace::TraceReader header;
  if (::stat(path.c_str(), &st) != 0) {
    fail(&t, 2, path + ": no such file", &body);
  } else if (!header.open(path)) {
    fail(&t, 3, header.error(), &body);
  } else {
    t.header = header.header().fields;
    if (opt.against_snapshots) compare_snapshots(path, opt, &t, &body);
    else compare_lockstep(path, opt, &t, &body);
    if (!opt.golden_dir.empty() && !t.error) check_golden(opt, &t, &body);
  }
  t.frames_total = t.frames.size();
  if (!t.error && t.frames_differed) t.exit_status = 1;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  *log += path + ": " + t.backend_a + " vs " + t.backend_b + ": " + std::to_string(t.frames.size()) + " frame" +
          (t.frames.size() == 1 ? "" : "s") + ", " + std::to_string(t.frames_matched) + " matched, " +
          std::to_string(t.frames_differed) + " differed" + (t.error ? " (incomplete)" : "") + "\n";
  *log += body;
  for (const auto& u : t.unfaithful_a) *log += "  " + t.backend_a + " could not reproduce: " + u + "\n";
  for (const auto& u : t.unfaithful_b) *log += "  " + t.backend_b + " could not reproduce: " + u + "\n";
  return t;
}

}  // namespace gltape::conformance
