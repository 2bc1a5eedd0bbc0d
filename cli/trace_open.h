// Opening a trace for a command: one-line errors with the right exit status.
#pragma once

#include <sys/stat.h>

#include <cstdio>
#include <string>

#include "commands.h"
#include "gltape/trace_reader.h"

namespace gltape::cli {

// Returns -1 when open, else the exit status (2: missing file, 3: not a readable trace).
inline int open_trace(trace::TraceReader& reader, const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    std::fprintf(stderr, "gltape: %s: no such file\n", path.c_str());
    return kExitUsage;
  }
  if (!reader.open(path)) {
    std::fprintf(stderr, "gltape: %s\n", reader.error().c_str());
    return kExitBadTrace;
  }
  return -1;
}

// After reading to the end: report damage (exit 3) or an unfinished trace (a warning).
// read_to_end: false when the command stopped early on purpose (a range ended).
inline int finish_trace(const trace::TraceReader& reader, bool read_to_end = true) {
  if (!reader.ok()) {
    std::fprintf(stderr, "gltape: %s\n", reader.error().c_str());
    return kExitBadTrace;
  }
  if (read_to_end && !reader.complete())
    std::fprintf(stderr,
                 "gltape: warning: trace has no end marker (the program crashed or was killed?); "
                 "read its %llu calls up to the last whole chunk\n",
                 static_cast<unsigned long long>(reader.calls_read()));
  return kExitOk;
}

}  // namespace gltape::cli
