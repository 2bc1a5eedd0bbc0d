// One side (A or B) of a lockstep comparison: something that delivers a
// trace's frames, frame end by frame end, and (where it replays) the buffers
// after any call and the GL state for bisection.
//
//   SideOptions so;
//   so.spec = "osmesa:env.GALLIUM_DRIVER=softpipe";
//   so.label = "B";
//   std::unique_ptr<CompareSide> s = make_compare_side(so);
//   if (!s->open("gears.gltape", &err)) ... s->death() ...
//   while (s->next_frame()) { FrameView v; s->read(&v, &err); ... }
//
// Implementations: in this process (compare_side_local.cpp, one Backend and
// Replayer) and in a child process (compare_side_process.cpp: the child
// replays, the parent drives it over a pipe and reads its frames from shared
// memory, so a crash or hang of the GL implementation ends only the child).
// A side may deliver frame ends only (stored frames): can_bisect() false.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gltape/conformance/compare.h"
#include "gltape/conformance/image_compare.h"

namespace gltape::conformance {

// A GL state value both sides are asked for after the divergent call.
struct StateQuery {
  const char* name;  // the enum's name, e.g. "GL_CURRENT_COLOR"
  int count;         // values (at most 16)
  char kind;         // 'f' glGetFloatv, 'i' glGetIntegerv, 'e' glIsEnabled
};
// The state compared by bisection, in a fixed order (indices are shared by both sides and the child protocol).
const std::vector<StateQuery>& state_queries();

// Answers to state_queries(), by index.
struct StateValues {
  std::vector<bool> got;       // false: this side could not answer that query
  std::vector<double> values;  // 16 per query, first `count` meaningful
};

// How a side ended when it did not end normally.
struct SideDeath {
  bool died = false;        // the side's process crashed, exited or was killed
  bool hung = false;        // killed after not answering within the timeout
  int signal = 0;           // the signal that ended it (0: it exited)
  int exit_status = 0;      // its exit status when it exited
  uint64_t call = kNoCall;  // the call it was executing (kNoCall: before the first)
  uint64_t frame = 0;       // the frame it was in
  std::string text;         // one line: "side B (osmesa:env.X=1) crashed (signal 11) at call 1234, frame 5"
};

struct SideOptions {
  std::string spec;                    // backend spec, NAME[:OPTION=VALUE,...] (replay/include/gltape/backend.h)
  std::string label = "A";             // "A" or "B": names the side in messages
  uint64_t perturb_call = kNoCall;     // tests only: the magenta square after this call (CompareOptions)
  int perturb_x = -1, perturb_y = -1;  // its corner; -1: centred
  bool in_process = false;             // true: in this process (GLTAPE_COMPARE_IN_PROCESS=1)
  double timeout_seconds = 300;        // child side: longest wait for one answer before it counts as hung
};

class CompareSide {
 public:
  virtual ~CompareSide() = default;

  // Opens the trace and gets ready to replay it (a child side: starts the child). False and *err (one line).
  virtual bool open(const std::string& trace_path, std::string* err) = 0;
  // Runs to the next frame end (before its swap). False at the end of the trace or on failure (error(), death()).
  virtual bool next_frame() = 0;
  // Whether to_call() and query_state() work (false: a side that delivers frame ends only).
  virtual bool can_bisect() const = 0;
  // Runs to right after call c, which must lie ahead. False when the trace ends first, or when !can_bisect().
  virtual bool to_call(uint64_t c) = 0;
  // Frames ended so far (at a frame end: the ended frame is frame_count() - 1).
  virtual uint64_t frame_count() const = 0;
  // Number of the last call handled; kNoCall before the first.
  virtual uint64_t last_call() const = 0;
  // The last call handled, as `gltape dump` prints it ("" when unknown).
  virtual std::string last_call_text() const = 0;
  // The buffers as the next swap would show them; *out stays valid until the next call on this side.
  virtual bool read(FrameView* out, std::string* err) = 0;
  // Answers state_queries() in the current context. False when it cannot (see can_bisect()).
  virtual bool query_state(StateValues* out) = 0;
  // Empty while the replay is fine; else one line: the trace is damaged, or the backend failed.
  virtual std::string error() const = 0;
  // What the backend could not reproduce, one line each ("glFoo: not provided (first at call 12, 3 times)").
  virtual std::vector<std::string> unfaithful() const = 0;
  // One line about the implementation behind the side (renderer, version, options); best once a context exists.
  virtual std::string description() const = 0;
  // Whether and how the side died (crash, exit or hang); died false while it lives or after a normal end.
  virtual const SideDeath& death() const = 0;
};

// The side for options.spec: in this process or in a child process (options.in_process).
std::unique_ptr<CompareSide> make_compare_side(const SideOptions& options);
// The side in this process; on_call (may be empty) is told each call's number before it is dispatched.
std::unique_ptr<CompareSide> make_local_side(const SideOptions& options, std::function<void(uint64_t)> on_call = {});
// The side in a child process forked by open(), driven over a pipe, its frames read from shared memory.
std::unique_ptr<CompareSide> make_process_side(const SideOptions& options);

}  // namespace gltape::conformance
