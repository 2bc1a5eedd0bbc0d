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
  uint64_t mismatched = 0, deviating = 0, failing = 0, deviating_cap = 0;
  double max_diff = 0;
  BBox bbox;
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
  uint64_t frames_matched = 0, frames_differed = 0, frames_total = 0;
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
};

// results.json's text: one line of JSON, without the newline. Bytes of the
// strings that are not UTF-8 are written as U+FFFD.
std::string results_json_text(const RunResults& r);
// Reads that text back; a field that is absent takes its default. On failure
// *error says what and where ("parse error at line 1, column 7: ...").
bool parse_results_json(const std::string& text, RunResults* out, std::string* error);

}  // namespace gltape::conformance
