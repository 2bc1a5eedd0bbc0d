// Lockstep comparison of one trace on two backends (or one backend against
// the trace's capture-time snapshots), frame by frame, and bisection of the
// first differing frame down to the first call after which the buffers differ.
//
//   gltape::conformance::CompareOptions opt;          // soft vs osmesa, default policy
//   std::string log;
//   TraceResult r = gltape::conformance::compare_trace("gears.gltape", 0, opt, &log);
//   fputs(log.c_str(), stdout);                        // the lines `gltape compare` prints
//   r.frames_differed ...
//
// Each side (A, B) replays in its own child process (conformance/src/
// compare_side.h), so the two can be two builds of one library (env/lib
// options of their specs) and a crash or hang of one ends only that trace,
// with one line naming the side and the call. GLTAPE_COMPARE_IN_PROCESS=1
// keeps everything in this process (for a debugger). run_compare forks one
// process per trace as well (jobs > 1: several at once).
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "gltape/conformance/policy.h"
#include "gltape/conformance/results.h"

namespace gltape::conformance {

inline constexpr uint64_t kNoCall = std::numeric_limits<uint64_t>::max();

struct CompareOptions {
  // Backend specs, NAME[:OPTION=VALUE,...] (replay/include/gltape/backend.h).
  std::string backend_a = "soft";
  std::string backend_b = "osmesa";
  bool against_snapshots = false;  // compare backend_a with the trace's Snapshot records
  Policy policy;
  uint64_t first_frame = 0, last_frame = std::numeric_limits<uint64_t>::max();
  bool bisect = false;
  std::string report_dir;  // non-empty: write the frames' images under it
  // Tests only: right after this call, the compared backend (B; A with
  // --against-snapshots) gets a 4x4 magenta square drawn at the centre of its
  // drawable (or at perturb_x, perturb_y), so a test can check that compare
  // and bisection catch it.
  uint64_t perturb_call = kNoCall;
  int perturb_x = -1, perturb_y = -1;  // the square's lower left corner; -1: centred
  bool verbose = false;                // also print matching frames
  // Golden results: DIR/<trace name>.hashes holds per-frame hashes of backend
  // A's buffers. Non-empty: a frame whose hashes differ from the file counts
  // as differing. update_golden: rewrite the file instead, printing what changed.
  std::string golden_dir;
  bool update_golden = false;
  // A side's child that gives no answer (a frame, a read, a call) within this
  // many seconds is killed and reported as hung. GLTAPE_COMPARE_TIMEOUT=S overrides it.
  double side_timeout_seconds = 300;
};

// Whether the spec parses and its backend can be made here (false and a
// one-line *error: bad spec, unknown, or not installed). Probed in a child
// process unless GLTAPE_COMPARE_IN_PROCESS=1.
bool backend_available(const std::string& spec, std::string* error);

// Compares one trace; `index` is its position in the whole file list (names
// its image folder). Lines for the user are appended to *log.
TraceResult compare_trace(const std::string& path, uint64_t index, const CompareOptions& options, std::string* log);

struct RunOptions {
  int jobs = 1;           // > 1: one forked process per trace, this many at once
  bool progress = false;  // a progress line on stderr
  // Called in file order as each trace's result becomes available (log: its lines).
  std::function<void(const TraceResult&, const std::string& log)> on_trace;
};

// Compares files[i] with index indices[i], in parallel with jobs > 1.
RunResults run_compare(const std::vector<std::string>& files, const std::vector<uint64_t>& indices,
                       const CompareOptions& options, const RunOptions& run);

}  // namespace gltape::conformance
