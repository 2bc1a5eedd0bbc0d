// The viewer's first pass over a trace: every call's text as `gltape dump`
// prints it (trace::format_call), its function, whether it lies between a
// glBegin and its glEnd, and where each frame's calls start and end.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gltape::viewer {

struct FrameSpan {
  uint64_t first_call = 0;  // the frame's first call
  uint64_t end_call = 0;    // one past its last call
  uint32_t width = 0, height = 0;
  bool ended = true;  // false: calls after the last frame end
};

class TraceIndex {
 public:
  // Reads the whole trace. progress gets the fraction of the file read.
  // False and *err when it cannot be opened; a damaged trace keeps what came
  // before the damage (true, *err set to the reader's message).
  bool build(const std::string& path, const std::function<void(double)>& progress, std::string* err);

  uint64_t call_count() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  // The frames, then (ended false) the calls after the last frame end if any.
  const std::vector<FrameSpan>& frames() const { return frames_; }
  uint64_t ended_frame_count() const;
  const std::vector<std::pair<std::string, std::string>>& header() const { return header_; }
  std::string call_text(uint64_t call) const;
  // True when the call is glBegin or a call after it and before its glEnd:
  // after it neither the GL state nor the buffers can be read.
  bool inside_begin_end(uint64_t call) const { return inside_[call] != 0; }
  // The frame holding `call` (frames().size() if none).
  size_t frame_of(uint64_t call) const;
  // Calls of `frame` whose function name contains `needle` (case-insensitive).
  std::vector<uint64_t> find(size_t frame, const std::string& needle) const;

 private:
  std::vector<std::pair<std::string, std::string>> header_;
  std::vector<FrameSpan> frames_;
  std::string text_;               // every call's text, one after another
  std::vector<uint64_t> offsets_;  // call i's text is text_[offsets_[i], offsets_[i+1])
  std::vector<uint32_t> function_;
  std::vector<std::string> function_names_;  // by the trace's function id
  std::vector<uint8_t> inside_;
};

}  // namespace gltape::viewer
