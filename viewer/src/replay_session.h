// One backend replaying the trace to whichever call the page asks for.
// Forward seeks go on from where the replay is. On a backend that can copy
// its contexts (soft: Backend::snapshot) every forward replay leaves save
// points (Replayer::save) after the call before each frame's first call and
// every `interval` calls, within a memory budget; a seek goes back to the
// nearest save point at or before the call (or ahead to it, when it is
// nearer than where the replay is) and replays on from there. Without save
// points a seek backwards starts a fresh backend and replays from the start
// of the trace. viewer/README.md has the measured cost. Used on the
// viewer's GL thread only.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gltape/backend.h"
#include "gltape/replayer.h"

namespace gltape::viewer {

struct SavePointOptions {
  uint64_t interval = 4096;               // calls between save points (doubled when over the budget)
  size_t budget_bytes = size_t(1) << 30;  // the memory save points may hold (0: none are taken)
};

class ReplaySession {
 public:
  ReplaySession(std::string trace, std::string backend_spec, SavePointOptions options = {});
  ~ReplaySession();
  // The first call of every frame (save points go before them).
  void set_frame_starts(std::vector<uint64_t> first_calls);
  // Replays until `call` is the last call handled. False and *err when the
  // backend cannot be made or the trace ends or is damaged before it.
  bool seek(uint64_t call, std::string* err);
  // The backend and replayer of the last successful seek.
  replay::Backend& backend() { return *backend_; }
  replay::Replayer& replayer() { return *replayer_; }
  const std::string& spec() const { return spec_; }
  uint64_t restarts() const { return restarts_; }
  uint64_t restores() const { return restores_; }
  size_t save_points() const { return points_.size(); }
  size_t save_point_bytes() const { return bytes_; }
  uint64_t interval() const { return options_.interval; }

 private:
  bool restart(std::string* err);
  // Replays forward to `call`, saving at the boundaries on the way.
  bool run_to(uint64_t call, std::string* err);
  // The next boundary after `call` where a save point belongs (kNoLimit: none).
  uint64_t next_boundary(uint64_t call) const;
  void add_point(uint64_t boundary);
  // Drops every other interval point (the interval doubles), or with none
  // left every other frame start; false when there is nothing to drop.
  bool thin_out();

  std::string trace_, spec_;
  SavePointOptions options_;
  std::unique_ptr<replay::Backend> backend_;
  std::unique_ptr<replay::Replayer> replayer_;
  uint64_t restarts_ = 0, restores_ = 0;
  std::vector<uint64_t> frame_points_;  // sorted: the call before each frame's first
  struct Point {
    uint64_t boundary;  // where it belongs (it may lie a few calls later: below)
    bool frame;         // before a frame's first call
    std::shared_ptr<const replay::SavePoint> saved;
  };
  std::map<uint64_t, Point> points_;  // by the last call it holds
  size_t bytes_ = 0;
  bool can_save_ = true;  // false once the backend gave no save point at all
  bool full_ = false;     // over the budget even after thinning: no more points
};

}  // namespace gltape::viewer
