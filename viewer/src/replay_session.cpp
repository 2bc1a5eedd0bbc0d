#include "replay_session.h"

#include <utility>

namespace gltape::viewer {

ReplaySession::ReplaySession(std::string trace, std::string backend_spec)
    : trace_(std::move(trace)), spec_(std::move(backend_spec)) {}

ReplaySession::~ReplaySession() {
  replayer_.reset();  // before the backend it drives
  backend_.reset();
}

bool ReplaySession::restart(std::string* err) {
  replayer_.reset();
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

bool ReplaySession::seek(uint64_t call, std::string* err) {
  bool behind = replayer_ && replayer_->last_call_number() != replay::kNoLimit && replayer_->last_call_number() > call;
  if ((!replayer_ || behind) && !restart(err)) return false;
  if (replayer_->last_call_number() == call) return true;
  replayer_->run_until(replay::StopAt::Call, call);
  if (replayer_->last_call_number() != call) {
    *err = "the replay stopped before call " + std::to_string(call);
    if (!replayer_->error().empty()) *err += ": " + replayer_->error();
    replayer_.reset();  // its position is no longer known to be useful
    return false;
  }
  return true;
}

}  // namespace gltape::viewer
