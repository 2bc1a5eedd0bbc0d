// One backend replaying the trace to whichever call the page asks for.
// Forward seeks go on from where the replay is; a seek backwards starts a
// fresh backend and replays from the start of the trace (viewer/README.md
// has the measured cost). Used on the viewer's GL thread only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "gltape/backend.h"
#include "gltape/replayer.h"

namespace gltape::viewer {

class ReplaySession {
 public:
  ReplaySession(std::string trace, std::string backend_spec);
  ~ReplaySession();
  // Replays until `call` is the last call handled. False and *err when the
  // backend cannot be made or the trace ends or is damaged before it.
  bool seek(uint64_t call, std::string* err);
  // The backend and replayer of the last successful seek.
  replay::Backend& backend() { return *backend_; }
  replay::Replayer& replayer() { return *replayer_; }
  const std::string& spec() const { return spec_; }
  uint64_t restarts() const { return restarts_; }

 private:
  bool restart(std::string* err);
  std::string trace_, spec_;
  std::unique_ptr<replay::Backend> backend_;
  std::unique_ptr<replay::Replayer> replayer_;
  uint64_t restarts_ = 0;
};

}  // namespace gltape::viewer
