// The side of a comparison that replays in this process: one Backend and one
// Replayer, with the tests' perturbation (a magenta square after a call).
#include <GL/gl.h>

#include <algorithm>
#include <cstdio>

#include "compare_side.h"
#include "gltape/api_model.h"
#include "gltape/backend.h"
#include "gltape/replayer.h"

namespace gltape::conformance {

namespace {

using replay::Buffers;
using replay::Replayer;
using replay::StopAt;

bool query_one(replay::Backend& be, const StateQuery& q, double* out) {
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

class LocalSide final : public CompareSide {
 public:
  LocalSide(const SideOptions& options, std::function<void(uint64_t)> on_call)
      : options_(options), on_call_(std::move(on_call)) {}

  bool open(const std::string& path, std::string* err) override {
    backend_ = replay::make_backend(options_.spec, err);
    if (!backend_) return false;
    replay::ReplayOptions ro;
    if (on_call_)
      ro.call_filter = [this](trace::Call& c) {
        on_call_(c.number);
        return true;
      };
    replayer_ = std::make_unique<Replayer>(*backend_, ro);
    if (!replayer_->open(path, err)) return false;
    // what the backend lacks of what the trace calls: said before the first
    // frame, and listed with what this side could not reproduce
    std::string lack_err;
    if (replay::find_lacks(*backend_, path, &lacks_, &lack_err))
      for (const replay::Lack& l : lacks_)
        std::fprintf(stderr, "gltape compare: %s: side %s: %s\n", path.c_str(), options_.label.c_str(),
                     l.describe(options_.spec).c_str());
    return true;
  }

  bool next_frame() override {
    activate();
    while (true) {
      uint64_t before = replayer_->frame_count();
      bool pending = !perturbed_ && options_.perturb_call != kNoCall;
      if (!replayer_->run_until(StopAt::FrameEnd, pending ? options_.perturb_call : replay::kNoLimit)) return false;
      if (replayer_->frame_count() > before) return true;
      if (pending && last_call() != kNoCall && last_call() >= options_.perturb_call) perturb();
    }
  }
  bool can_bisect() const override { return true; }
  bool to_call(uint64_t c) override {
    activate();
    const uint64_t p = options_.perturb_call;
    if (!perturbed_ && p != kNoCall && p <= c && (last_call() == kNoCall || p > last_call())) {
      if (!replayer_->run_until(StopAt::Call, p)) return false;
      perturb();
    }
    if (last_call() != kNoCall && last_call() >= c) return last_call() == c;
    return replayer_->run_until(StopAt::Call, c) && last_call() == c;
  }
  uint64_t frame_count() const override { return replayer_ ? replayer_->frame_count() : 0; }
  uint64_t last_call() const override {
    uint64_t c = replayer_ ? replayer_->last_call_number() : replay::kNoLimit;
    return c == replay::kNoLimit ? kNoCall : c;
  }
  std::string last_call_text() const override { return replayer_ ? replayer_->last_call_text() : ""; }
  bool read(FrameView* out, std::string* err) override {
    activate();
    if (!replayer_->read_buffers(&buffers_, err)) return false;
    *out = view();
    return true;
  }
  bool query_state(StateValues* out) override {
    activate();
    const auto& qs = state_queries();
    out->got.assign(qs.size(), false);
    out->values.assign(qs.size() * 16, 0.0);
    for (size_t i = 0; i < qs.size(); ++i) out->got[i] = query_one(*backend_, qs[i], &out->values[i * 16]);
    return true;
  }
  std::string error() const override {
    if (!replayer_) return "";
    replay::Status s = replayer_->status();
    return s == replay::Status::Damaged || s == replay::Status::Failed ? replayer_->error() : "";
  }
  std::vector<std::string> unfaithful() const override {
    std::vector<std::string> out;
    if (!replayer_) return out;
    for (const replay::Lack& l : lacks_) out.push_back(l.describe(options_.spec));
    for (const auto& u : replayer_->unfaithful())
      out.push_back(u.what + " (first at call " + std::to_string(u.first_call) + ", " + std::to_string(u.count) +
                    " time" + (u.count == 1 ? "" : "s") + ")");
    return out;
  }
  std::string description() const override { return backend_ ? backend_->description() : options_.spec; }
  const SideDeath& death() const override { return death_; }

  // The buffers last read.
  FrameView view() const {
    const Buffers& b = buffers_;
    return {b.width, b.height, b.color.empty() ? nullptr : b.color.data(), b.depth.empty() ? nullptr : b.depth.data(),
            b.stencil.empty() ? nullptr : b.stencil.data()};
  }

 private:
  // Makes this side's context current again: two backends of the same kind
  // (osmesa vs osmesa) in one process share one library and so one current
  // context per thread.
  void activate() {
    uint64_t ctx = replayer_->current_context();
    std::string err;
    if (ctx) backend_->make_current(ctx, replayer_->width(), replayer_->height(), &err);
  }

  // A 4x4 magenta square at the centre (or the options' corner), state saved and restored.
  void perturb() {
    perturbed_ = true;
    auto proc = [&](const char* n) { return backend_->get_proc_address(n); };
    auto push = reinterpret_cast<void (*)(GLbitfield)>(proc("glPushAttrib"));
    auto pop = reinterpret_cast<void (*)()>(proc("glPopAttrib"));
    auto enable = reinterpret_cast<void (*)(GLenum)>(proc("glEnable"));
    auto scissor = reinterpret_cast<void (*)(GLint, GLint, GLsizei, GLsizei)>(proc("glScissor"));
    auto clear_color = reinterpret_cast<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(proc("glClearColor"));
    auto clear = reinterpret_cast<void (*)(GLbitfield)>(proc("glClear"));
    if (!push || !pop || !enable || !scissor || !clear_color || !clear) return;
    GLint x = static_cast<GLint>(replayer_->width() / 2) - 2, y = static_cast<GLint>(replayer_->height() / 2) - 2;
    if (options_.perturb_x >= 0 && options_.perturb_y >= 0) {
      x = options_.perturb_x;
      y = options_.perturb_y;
    }
    push(GL_SCISSOR_BIT | GL_COLOR_BUFFER_BIT);
    enable(GL_SCISSOR_TEST);
    scissor(std::max(x, 0), std::max(y, 0), 4, 4);
    clear_color(1, 0, 1, 1);
    clear(GL_COLOR_BUFFER_BIT);
    pop();
  }

  SideOptions options_;
  std::function<void(uint64_t)> on_call_;
  std::unique_ptr<replay::Backend> backend_;
  std::unique_ptr<Replayer> replayer_;
  std::vector<replay::Lack> lacks_;  // what the backend lacks of what the trace calls (open)
  Buffers buffers_;
  bool perturbed_ = false;
  SideDeath death_;  // a side in this process never dies alone
};

}  // namespace

std::unique_ptr<CompareSide> make_local_side(const SideOptions& options, std::function<void(uint64_t)> on_call) {
  return std::make_unique<LocalSide>(options, std::move(on_call));
}

}  // namespace gltape::conformance
