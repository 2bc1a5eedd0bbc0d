// What `gltape compare` found, trace by trace and frame by frame: the model
// behind the text output, results.json, the HTML report and the JUnit file.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gltape/conformance/image_compare.h"

namespace gltape::conformance {

struct BufferStats {
  bool compared = false;
  bool matched = true;
  uint64_t mismatched = 0, deviating = 0, isolated = 0, failing = 0, deviating_cap = 0;
  double max_diff = 0;
  BBox bbox;
  int32_t worst_x = -1, worst_y = -1;  // BufferCompare::worst_x/_y
  static BufferStats from(const BufferCompare& b);
};

struct FrameResult {
  uint64_t frame = 0;      // frame number in the trace (0-based)
  uint64_t last_call = 0;  // the call after which the buffers were read
  uint32_t width = 0, height = 0;
  bool matched = true;
  bool size_differs = false;
  std::string summary;     // FrameCompare::summary()
  BufferStats buffers[3];  // by BufferKind
  // Image files relative to the report folder, by role: "a", "b", "thumb_a",
  // "thumb_b", "diff", "depth_a", "depth_b", "depth_diff", "stencil_a",
  // "stencil_b", "stencil_diff". Empty without --report.
  std::map<std::string, std::string> images;
  // Content hashes of backend A's colour, depth and stencil buffers
  // (16 hex digits each, "" when the buffer is absent): golden results.
  std::string hash_a[3];
  // --expect: a differing frame listed in the expectations file is expected
  // (does not fail); a listed frame that matches is fixed (its line can go).
  bool expected = false;
  bool fixed = false;
  std::string history_pixel;    // "X,Y" of images["history"], the largest differing pixel's history
  std::string expected_reason;  // the line's REASON
  std::string expected_where;   // FILE:LINE of the line
};

struct Bisection {
  bool done = false;               // a divergent call was found
  uint64_t frame = 0;              // the frame bisected
  uint64_t call = 0;               // first call after which the buffers differ
  std::string call_text;           // as `gltape dump` prints it
  std::string summary;             // the comparison right after that call
  std::vector<std::string> state;  // "GL_CURRENT_COLOR: a {1, 0, 0, 1} b {0, 1, 0, 1}"
  std::string note;                // how it was found, or why not
};

struct TraceResult {
  uint64_t index = 0;  // position in the command line's file list (before sharding)
  std::string path;
  std::vector<std::pair<std::string, std::string>> header;  // the trace's header fields (program, ...)
  std::string backend_a, backend_b;                         // names; backend_b is "snapshots" with --against-snapshots
  std::string description_a, description_b;
  std::string policy;   // Policy::describe()
  bool error = false;   // the trace could not be compared
  int exit_status = 0;  // this trace's own exit status (0, 1, 3)
  std::string error_text;
  // frames_differed counts the differences not listed as expected;
  // frames_expected the listed ones; frames_fixed the listed frames that
  // matched (they are also counted in frames_matched).
  uint64_t frames_matched = 0, frames_differed = 0, frames_total = 0;
  uint64_t frames_expected = 0, frames_fixed = 0;
  std::vector<FrameResult> frames;  // frames compared, in order
  std::vector<std::string> unfaithful_a, unfaithful_b;
  Bisection bisection;
  double seconds = 0;
  std::string program() const;  // the header's program field, else ""
};

struct RunResults {
  std::string policy;
  std::vector<TraceResult> traces;
  uint64_t frames_matched() const;
  uint64_t frames_differed() const;
  uint64_t frames_expected() const;
  uint64_t frames_fixed() const;
};

// Expected differences (`gltape compare --expect FILE`, as deqp-runner's
// baseline files): one line per expectation, `TRACE FRAMES REASON`, where
// TRACE is a trace's file name (with or without .gltape; directories are not
// compared), FRAMES a frame number, a range A-B or `*`, and REASON the rest
// of the line. `#` starts a comment; blank lines are ignored.
struct Expectation {
  std::string trace;
  uint64_t first = 0, last = 0;  // inclusive
  std::string reason;
  std::string where;  // FILE:LINE
};
struct Expectations {
  std::vector<Expectation> lines;
  // The first line that lists this trace's frame, nullptr if none.
  const Expectation* find(const std::string& trace_path, uint64_t frame) const;
};
// Reads an expectations file; a malformed line gives false and a one-line
// *error starting with FILE:LINE.
bool read_expectations(const std::string& path, Expectations* out, std::string* error);
bool parse_expectations(const std::string& text, const std::string& name, Expectations* out, std::string* error);
// Marks t's listed frames expected (they differ) or fixed (they match),
// moves the expected ones out of frames_differed, and sets the trace's exit
// status to 0 when nothing unexpected is left (an error stays an error).
void apply_expectations(const Expectations& e, TraceResult* t);

// results.json's text: one line of JSON, without the newline. Bytes of the
// strings that are not UTF-8 are written as U+FFFD.
std::string results_json_text(const RunResults& r);
// Reads that text back; a field that is absent takes its default. On failure
// *error says what and where ("parse error at line 1, column 7: ...").
bool parse_results_json(const std::string& text, RunResults* out, std::string* error);

}  // namespace gltape::conformance
