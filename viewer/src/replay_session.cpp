#include "replay_session.h"

#include <algorithm>
#include <utility>

namespace gltape::viewer {

namespace {
// A boundary may fall where no save point can be taken (inside
// glBegin/glEnd): the next calls are tried, up to this many.
constexpr uint64_t kRetries = 64;
}  // namespace

ReplaySession::ReplaySession(std::string trace, std::string backend_spec, SavePointOptions options)
    : trace_(std::move(trace)), spec_(std::move(backend_spec)), options_(options) {
  if (options_.interval == 0) options_.interval = 1;
  if (options_.budget_bytes == 0) can_save_ = false;
}

ReplaySession::~ReplaySession() {
  points_.clear();    // the backend's snapshots, before the backend
  replayer_.reset();  // before the backend it drives
  backend_.reset();
}

void ReplaySession::set_frame_starts(std::vector<uint64_t> first_calls) {
  frame_points_.clear();
  for (uint64_t c : first_calls)
    if (c > 0) frame_points_.push_back(c - 1);
  std::sort(frame_points_.begin(), frame_points_.end());
  frame_points_.erase(std::unique(frame_points_.begin(), frame_points_.end()), frame_points_.end());
}

bool ReplaySession::restart(std::string* err) {
  replayer_.reset();
  // Save points are the backend's: they go with it.
  points_.clear();
  bytes_ = 0;
  backend_.reset();
  backend_ = replay::make_backend(spec_, err);
  if (!backend_) return false;
  replayer_ = std::make_unique<replay::Replayer>(*backend_);
  if (!replayer_->open(trace_, err)) {
    replayer_.reset();
    return false;
  }
  ++restarts_;
  return true;
}

uint64_t ReplaySession::next_boundary(uint64_t call) const {
  // the first call, so that a seek back to the start of the trace has a point too
  if (call == replay::kNoLimit) return 0;
  uint64_t from = call + 1;
  uint64_t every = (from + 1 + options_.interval - 1) / options_.interval * options_.interval - 1;
  auto f = std::lower_bound(frame_points_.begin(), frame_points_.end(), from);
  return f != frame_points_.end() ? std::min(every, *f) : every;
}

bool ReplaySession::thin_out() {
  bool intervals = false;
  for (const auto& [at, p] : points_) intervals |= !p.frame && p.boundary != 0;
  if (!intervals) {
    // only frame starts (and call 0) left: every other frame start goes
    if (frame_points_.size() < 2) return false;
    std::vector<uint64_t> kept;
    for (size_t i = 0; i < frame_points_.size(); i += 2) kept.push_back(frame_points_[i]);
    frame_points_.swap(kept);
  }
  // every other interval point goes: the interval doubles
  options_.interval *= 2;
  for (auto it = points_.begin(); it != points_.end();) {
    const Point& p = it->second;
    const bool keep =
        p.boundary == 0 || (p.frame ? std::binary_search(frame_points_.begin(), frame_points_.end(), p.boundary)
                                    : (p.boundary + 1) % options_.interval == 0);
    if (!keep) {
      bytes_ -= p.saved->bytes();
      it = points_.erase(it);
    } else {
      ++it;
    }
  }
  return true;
}

void ReplaySession::add_point(uint64_t boundary) {
  const uint64_t at = replayer_->last_call_number();
  if (points_.count(at)) return;
  auto saved = replayer_->save();
  if (!saved) return;
  const size_t n = saved->bytes();
  while (bytes_ + n > options_.budget_bytes && options_.interval < (uint64_t(1) << 40) && thin_out()) {}
  if (bytes_ + n > options_.budget_bytes) {
    full_ = true;
    return;
  }
  const bool frame = std::binary_search(frame_points_.begin(), frame_points_.end(), boundary);
  if (!frame && boundary != 0 && (boundary + 1) % options_.interval != 0) return;  // thinned away meanwhile
  points_[at] = Point{boundary, frame, std::move(saved)};
  bytes_ += n;
}

bool ReplaySession::run_to(uint64_t call, std::string* err) {
  for (;;) {
    uint64_t last = replayer_->last_call_number();
    if (last != replay::kNoLimit && last >= call) break;
    uint64_t stop = call;
    uint64_t boundary = replay::kNoLimit;
    if (can_save_ && !full_) {
      boundary = next_boundary(last);
      stop = std::min(stop, boundary);
    }
    replayer_->run_until(replay::StopAt::Call, stop);
    if (replayer_->last_call_number() != stop) break;
    if (boundary != stop) continue;
    // at a boundary: save here, or at one of the next calls
    add_point(boundary);
    for (uint64_t k = 1; k <= kRetries && !points_.count(replayer_->last_call_number()) && can_save_ && !full_ &&
                         replayer_->last_call_number() < call;
         ++k) {
      replayer_->run_until(replay::StopAt::Call, replayer_->last_call_number() + 1);
      add_point(boundary);
    }
    if (points_.empty() && replayer_->last_call_number() > 4 * options_.interval) can_save_ = false;  // none at all
  }
  if (replayer_->last_call_number() != call) {
    *err = "the replay stopped before call " + std::to_string(call);
    if (!replayer_->error().empty()) *err += ": " + replayer_->error();
    replayer_.reset();  // its position is no longer known to be useful
    return false;
  }
  return true;
}

bool ReplaySession::seek(uint64_t call, std::string* err) {
  // No replayer (a replay that failed): start again, without the points (a
  // new reader has not read the definitions they skip).
  if (!replayer_ && !restart(err)) return false;
  const uint64_t at = replayer_->last_call_number();
  if (at == call) return true;
  const bool behind = at != replay::kNoLimit && at > call;
  // the nearest save point at or before the call, if nearer than the replay
  auto it = points_.upper_bound(call);
  const Point* best = it == points_.begin() ? nullptr : &std::prev(it)->second;
  if (best && (at == replay::kNoLimit || behind || best->saved->last_call() > at)) {
    if (replayer_->restore(*best->saved)) {
      ++restores_;
      return run_to(call, err);
    }
    if (!restart(err)) return false;  // could not go back: start again
  } else if (behind) {
    if (!restart(err)) return false;
  }
  return run_to(call, err);
}

}  // namespace gltape::viewer
