// gltape compare, one trace: lockstep replay on two backends, or one backend
// against the trace's snapshots; bisection of the first differing frame.
#include "gltape/conformance/compare.h"

#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <sys/stat.h>

#include "gltape/api_model.h"
#include "gltape/trace_format.h"
#include "gltape/backend.h"
#include "gltape/conformance/report_images.h"
#include "gltape/replayer.h"
#include "gltape/trace_reader.h"

namespace gltape::conformance {

namespace {

using replay::Buffers;
using replay::Replayer;
using replay::StopAt;

FrameView view_of(const Buffers& b) {
  return {b.width, b.height, b.color.empty() ? nullptr : b.color.data(), b.depth.empty() ? nullptr : b.depth.data(),
          b.stencil.empty() ? nullptr : b.stencil.data()};
}

// One backend replaying the trace, with the test-only perturbation.
class Side {
 public:
  bool open(const std::string& backend, const std::string& path, uint64_t perturb, std::string* err, int perturb_x = -1,
            int perturb_y = -1) {
    backend_ = replay::make_backend(backend, err);
    if (!backend_) return false;
    replayer_ = std::make_unique<Replayer>(*backend_);
    perturb_ = perturb;
    perturb_x_ = perturb_x;
    perturb_y_ = perturb_y;
    return replayer_->open(path, err);
  }
  Replayer& r() { return *replayer_; }
  replay::Backend& backend() { return *backend_; }

  // Makes this side's context current again: two backends of the same kind
  // (osmesa vs osmesa) share one library and so one current context per thread.
  void activate() {
    uint64_t ctx = replayer_->current_context();
    std::string err;
    if (ctx) backend_->make_current(ctx, replayer_->width(), replayer_->height(), &err);
  }

  // To the next frame end (before its swap). False at the end or on failure.
  bool next_frame() {
    activate();
    while (true) {
      uint64_t before = replayer_->frame_count();
      bool pending = !perturbed_ && perturb_ != kNoCall;
      if (!replayer_->run_until(StopAt::FrameEnd, pending ? perturb_ : replay::kNoLimit)) return false;
      if (replayer_->frame_count() > before) return true;
      if (pending && last_call() != kNoCall && last_call() >= perturb_) perturb();
    }
  }
  // To right after call c (which must lie ahead). False when the trace ends first.
  bool to_call(uint64_t c) {
    activate();
    if (!perturbed_ && perturb_ != kNoCall && perturb_ <= c && (last_call() == kNoCall || perturb_ > last_call())) {
      if (!replayer_->run_until(StopAt::Call, perturb_)) return false;
      perturb();
    }
    if (last_call() != kNoCall && last_call() >= c) return last_call() == c;
    return replayer_->run_until(StopAt::Call, c) && last_call() == c;
  }
  uint64_t last_call() const {
    uint64_t c = replayer_->last_call_number();
    return c == replay::kNoLimit ? kNoCall : c;
  }
  bool read(Buffers* b, std::string* err) {
    activate();
    return replayer_->read_buffers(b, err);
  }
  std::vector<std::string> unfaithful() const {
    std::vector<std::string> out;
    for (const auto& u : replayer_->unfaithful())
      out.push_back(u.what + " (first at call " + std::to_string(u.first_call) + ", " + std::to_string(u.count) +
                    " time" + (u.count == 1 ? "" : "s") + ")");
    return out;
  }

 private:
  // A 4x4 magenta square at the centre, state saved and restored.
  void perturb() {
    perturbed_ = true;
    auto push = reinterpret_cast<void (*)(GLbitfield)>(backend_->get_proc_address("glPushAttrib"));
    auto pop = reinterpret_cast<void (*)()>(backend_->get_proc_address("glPopAttrib"));
    auto enable = reinterpret_cast<void (*)(GLenum)>(backend_->get_proc_address("glEnable"));
    auto scissor = reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei)>(backend_->get_proc_address("glScissor"));
    auto clear_color =
        reinterpret_cast<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(backend_->get_proc_address("glClearColor"));
    auto clear = reinterpret_cast<void (*)(GLbitfield)>(backend_->get_proc_address("glClear"));
    if (!push || !pop || !enable || !scissor || !clear_color || !clear) return;
    GLint x = static_cast<GLint>(replayer_->width() / 2) - 2, y = static_cast<GLint>(replayer_->height() / 2) - 2;
    if (perturb_x_ >= 0 && perturb_y_ >= 0) {
      x = perturb_x_;
      y = perturb_y_;
    }
    push(GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT);
    enable(GL_SCISSOR_TEST);
    scissor(std::max(x, 0), std::max(y, 0), 4, 4);
    clear_color(1, 0, 1, 1);
    clear(GL_COLOR_BUFFER_BIT);
    pop();
  }

  std::unique_ptr<replay::Backend> backend_;
  std::unique_ptr<Replayer> replayer_;
  uint64_t perturb_ = kNoCall;
  int perturb_x_ = -1, perturb_y_ = -1;
  bool perturbed_ = false;
};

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

// GL state both backends can be asked for, compared after the divergent call.
struct StateQuery {
  const char* name;
  int count;  // values
  char kind;  // 'f' glGetFloatv, 'i' glGetIntegerv, 'e' glIsEnabled
};
const StateQuery kState[] = {
    {"GL_CURRENT_COLOR", 4, 'f'},
    {"GL_CURRENT_NORMAL", 3, 'f'},
    {"GL_CURRENT_TEXTURE_COORDS", 4, 'f'},
    {"GL_VIEWPORT", 4, 'i'},
    {"GL_DEPTH_RANGE", 2, 'f'},
    {"GL_MODELVIEW_MATRIX", 16, 'f'},
    {"GL_PROJECTION_MATRIX", 16, 'f'},
    {"GL_TEXTURE_MATRIX", 16, 'f'},
    {"GL_COLOR_CLEAR_VALUE", 4, 'f'},
    {"GL_DEPTH_CLEAR_VALUE", 1, 'f'},
    {"GL_POINT_SIZE", 1, 'f'},
    {"GL_LINE_WIDTH", 1, 'f'},
    {"GL_POLYGON_OFFSET_FACTOR", 1, 'f'},
    {"GL_POLYGON_OFFSET_UNITS", 1, 'f'},
    {"GL_FOG_COLOR", 4, 'f'},
    {"GL_FOG_DENSITY", 1, 'f'},
    {"GL_FOG_START", 1, 'f'},
    {"GL_FOG_END", 1, 'f'},
    {"GL_LIGHT_MODEL_AMBIENT", 4, 'f'},
    {"GL_ALPHA_TEST_REF", 1, 'f'},
    {"GL_SHADE_MODEL", 1, 'i'},
    {"GL_CULL_FACE_MODE", 1, 'i'},
    {"GL_FRONT_FACE", 1, 'i'},
    {"GL_DEPTH_FUNC", 1, 'i'},
    {"GL_DEPTH_WRITEMASK", 1, 'i'},
    {"GL_BLEND_SRC", 1, 'i'},
    {"GL_BLEND_DST", 1, 'i'},
    {"GL_MATRIX_MODE", 1, 'i'},
    {"GL_SCISSOR_BOX", 4, 'i'},
    {"GL_COLOR_WRITEMASK", 4, 'i'},
    {"GL_POLYGON_MODE", 2, 'i'},
    {"GL_STENCIL_FUNC", 1, 'i'},
    {"GL_STENCIL_REF", 1, 'i'},
    {"GL_STENCIL_VALUE_MASK", 1, 'i'},
    {"GL_STENCIL_FAIL", 1, 'i'},
    {"GL_STENCIL_PASS_DEPTH_FAIL", 1, 'i'},
    {"GL_STENCIL_PASS_DEPTH_PASS", 1, 'i'},
    {"GL_STENCIL_WRITEMASK", 1, 'i'},
    {"GL_FOG_MODE", 1, 'i'},
    {"GL_ALPHA_TEST_FUNC", 1, 'i'},
    {"GL_LOGIC_OP_MODE", 1, 'i'},
    {"GL_LIGHTING", 1, 'e'},
    {"GL_LIGHT0", 1, 'e'},
    {"GL_LIGHT1", 1, 'e'},
    {"GL_LIGHT2", 1, 'e'},
    {"GL_LIGHT3", 1, 'e'},
    {"GL_DEPTH_TEST", 1, 'e'},
    {"GL_BLEND", 1, 'e'},
    {"GL_CULL_FACE", 1, 'e'},
    {"GL_TEXTURE_1D", 1, 'e'},
    {"GL_TEXTURE_2D", 1, 'e'},
    {"GL_FOG", 1, 'e'},
    {"GL_ALPHA_TEST", 1, 'e'},
    {"GL_STENCIL_TEST", 1, 'e'},
    {"GL_SCISSOR_TEST", 1, 'e'},
    {"GL_NORMALIZE", 1, 'e'},
    {"GL_COLOR_MATERIAL", 1, 'e'},
    {"GL_POLYGON_OFFSET_FILL", 1, 'e'},
    {"GL_LINE_SMOOTH", 1, 'e'},
    {"GL_POINT_SMOOTH", 1, 'e'},
    {"GL_POLYGON_SMOOTH", 1, 'e'},
    {"GL_COLOR_LOGIC_OP", 1, 'e'},
    {"GL_CLIP_PLANE0", 1, 'e'},
};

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

bool query_state(replay::Backend& be, const StateQuery& q, double* out) {
  uint32_t e = 0;
  if (!api::enum_value(q.name, &e)) return false;
  if (q.kind == 'f') {
    auto get = reinterpret_cast<void (*)(GLenum, GLfloat*)>(be.get_proc_address("glGetFloatv"));
    if (!get) return false;
    GLfloat v[16] = {};
    get(e, v);
    for (int i = 0; i < q.count; ++i) out[i] = v[i];
  } else if (q.kind == 'i') {
    auto get = reinterpret_cast<void (*)(GLenum, GLint*)>(be.get_proc_address("glGetIntegerv"));
    if (!get) return false;
    GLint v[16] = {};
    get(e, v);
    for (int i = 0; i < q.count; ++i) out[i] = v[i];
  } else {
    auto is = reinterpret_cast<GLboolean (*)(GLenum)>(be.get_proc_address("glIsEnabled"));
    if (!is) return false;
    out[0] = is(e) ? 1 : 0;
  }
  return true;
}

std::vector<std::string> state_differences(Side& a, Side& b, const std::string& name_a, const std::string& name_b) {
  std::vector<std::string> out;
  for (const StateQuery& q : kState) {
    double va[16], vb[16];
    a.activate();
    bool got_a = query_state(a.backend(), q, va);
    b.activate();
    if (!got_a || !query_state(b.backend(), q, vb)) continue;
    bool same = true;
    for (int i = 0; i < q.count && same; ++i) {
      double tol = q.kind == 'f' ? 1e-5 * std::max({1.0, std::fabs(va[i]), std::fabs(vb[i])}) : 0;
      if (!(std::fabs(va[i] - vb[i]) <= tol)) same = false;
    }
    if (!same)
      out.push_back(std::string(q.name) + ": " + name_a + " " + state_value(q, va) + ", " + name_b + " " +
                    state_value(q, vb));
  }
  return out;
}

// Replays A and B afresh to the start of frame `frame` (calls first..last)
// and compares after each framebuffer-writing call.
void bisect(const std::string& path, const CompareOptions& opt, uint64_t frame, uint64_t first, uint64_t last,
            TraceResult* t, std::string* log) {
  Bisection& bis = t->bisection;
  bis.frame = frame;
  std::vector<uint64_t> calls;
  std::string err;
  if (!candidate_calls(path, first, last, &calls, &err)) {
    bis.note = "could not scan the trace: " + err;
    return;
  }
  Side a, b;
  if (!a.open(opt.backend_a, path, kNoCall, &err) ||
      !b.open(opt.backend_b, path, opt.perturb_call, &err, opt.perturb_x, opt.perturb_y)) {
    bis.note = "could not replay again: " + err;
    return;
  }
  Buffers ba, bb;
  if (first > 0) {
    // Both must agree when the frame begins, else the frame's calls are not where it went wrong.
    if (!a.to_call(first - 1) || !b.to_call(first - 1)) {
      bis.note = "replay ended before frame " + std::to_string(frame);
      return;
    }
    if (a.read(&ba, &err) && b.read(&bb, &err)) {
      FrameCompare c = compare_frame(view_of(ba), view_of(bb), opt.policy);
      if (!c.matched) {
        // An earlier frame, not compared (--frames), already differed: search from the first call.
        *log += "  frame " + std::to_string(frame) + ": the buffers already differ when it begins (after call " +
                std::to_string(first - 1) + "); bisecting from the start of the trace\n";
        bisect(path, opt, frame, 0, last, t, log);
        return;
      }
    }
  }
  uint64_t checked = 0;
  for (uint64_t c : calls) {
    if (!a.to_call(c) || !b.to_call(c)) {
      bis.note = "replay stopped before call " + std::to_string(c);
      return;
    }
    ++checked;
    if (!a.read(&ba, &err) || !b.read(&bb, &err)) {
      bis.note = "cannot read buffers after call " + std::to_string(c) + ": " + err;
      return;
    }
    FrameCompare cmp = compare_frame(view_of(ba), view_of(bb), opt.policy);
    if (cmp.matched) continue;
    bis.done = true;
    bis.call = c;
    bis.call_text = a.r().last_call_text();
    bis.summary = cmp.summary();
    bis.state = state_differences(a, b, opt.backend_a, opt.backend_b);
    bis.note = "buffers compared after " + std::to_string(checked) + " of the frame's " + std::to_string(calls.size()) +
               " framebuffer-writing calls (lockstep, fresh replays)";
    *log += "  frame " + std::to_string(frame) + ": first divergent call: " + bis.call_text + "\n";
    for (const auto& s : bis.state) *log += "    state differs: " + s + "\n";
    return;
  }
  bis.note = "no call of frame " + std::to_string(frame) + " left the buffers different when replayed again";
  *log += "  frame " + std::to_string(frame) + ": bisection: " + bis.note + "\n";
}

void record_frame(const CompareOptions& opt, TraceResult* t, uint64_t frame, uint64_t last_call, const FrameView& a,
                  const FrameView& b, std::string* log) {
  bool images = !opt.report_dir.empty();
  FrameCompare cmp = compare_frame(a, b, opt.policy, images);
  FrameResult f;
  f.frame = frame;
  f.last_call = last_call;
  f.width = a.width;
  f.height = a.height;
  f.matched = cmp.matched;
  f.size_differs = cmp.size_differs;
  f.summary = cmp.summary();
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

void compare_lockstep(const std::string& path, const CompareOptions& opt, TraceResult* t, std::string* log) {
  Side a, b;
  std::string err;
  if (!a.open(opt.backend_a, path, kNoCall, &err) ||
      !b.open(opt.backend_b, path, opt.perturb_call, &err, opt.perturb_x, opt.perturb_y)) {
    fail(t, 3, err, log);
    return;
  }
  uint64_t frame_first_call = 0;  // first call of the frame being replayed
  bool bisected = false;
  Buffers ba, bb;
  while (true) {
    bool more_a = a.next_frame();
    bool more_b = b.next_frame();
    if (!more_a || !more_b) {
      if (more_a != more_b)
        fail(t, 1,
             std::string("backend ") + (more_a ? opt.backend_b : opt.backend_a) + " stopped at frame " +
                 std::to_string((more_a ? b : a).r().frame_count()) + " while the other went on",
             log);
      break;
    }
    uint64_t frame = a.r().frame_count() - 1;
    uint64_t last_call = a.last_call() == kNoCall ? 0 : a.last_call();
    if (frame >= opt.first_frame && frame <= opt.last_frame) {
      bool ok_a = a.read(&ba, &err), ok_b = ok_a && b.read(&bb, &err);
      if (!ok_a || !ok_b) {
        fail(t, 3,
             "frame " + std::to_string(frame) + ": cannot read the buffers of " +
                 (ok_a ? opt.backend_b : opt.backend_a) + ": " + err,
             log);
        break;
      }
      size_t before = t->frames_differed;
      record_frame(opt, t, frame, last_call, view_of(ba), view_of(bb), log);
      if (opt.bisect && !bisected && t->frames_differed > before) {
        bisected = true;
        bisect(path, opt, frame, frame_first_call, last_call, t, log);
      }
    }
    frame_first_call = last_call + 1;
    if (frame >= opt.last_frame) break;
  }
  for (Side* s : {&a, &b}) {
    Replayer& r = s->r();
    if (r.status() == replay::Status::Damaged) fail(t, 3, r.error(), log);
    else if (r.status() == replay::Status::Failed) fail(t, 3, r.error(), log);
  }
  t->unfaithful_a = a.unfaithful();
  t->unfaithful_b = b.unfaithful();
  t->description_a = a.backend().description();  // known once a context exists
  t->description_b = b.backend().description();
}

void compare_snapshots(const std::string& path, const CompareOptions& opt, TraceResult* t, std::string* log) {
  Side a;
  std::string err;
  if (!a.open(opt.backend_a, path, opt.perturb_call, &err, opt.perturb_x, opt.perturb_y)) {
    fail(t, 3, err, log);
    return;
  }
  t->description_b = "capture-time snapshots stored in the trace";
  trace::TraceReader reader;
  if (!reader.open(path)) {
    fail(t, 3, reader.error(), log);
    return;
  }
  trace::Record rec;
  uint64_t snapshots = 0;
  Buffers ba;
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
    if (!a.to_call(call)) {
      fail(t, 3, "replay on " + opt.backend_a + " stopped before call " + std::to_string(call) + ": " + a.r().error(),
           log);
      break;
    }
    if (!a.read(&ba, &err)) {
      fail(t, 3, "frame " + std::to_string(frame) + ": cannot read the buffers of " + opt.backend_a + ": " + err, log);
      break;
    }
    record_frame(opt, t, frame, call, view_of(ba), snap.view(), log);
  }
  if (!reader.ok()) fail(t, 3, reader.error(), log);
  if (a.r().status() == replay::Status::Damaged || a.r().status() == replay::Status::Failed)
    fail(t, 3, a.r().error(), log);
  if (snapshots == 0 && !t->error) fail(t, 2, "the trace has no snapshots in the frames asked for", log);
  if (opt.bisect) t->bisection.note = "bisection needs two backends; not done with --against-snapshots";
  t->unfaithful_a = a.unfaithful();
  t->description_a = a.backend().description();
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

bool backend_available(const std::string& name, std::string* error) {
  return replay::make_backend(name, error) != nullptr;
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
