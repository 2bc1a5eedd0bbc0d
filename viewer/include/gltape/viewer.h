// gltape view: a local web UI to browse a trace (viewer/README.md).
//
//   gltape::viewer::ViewerOptions opt;
//   opt.trace = "gears.gltape";
//   opt.backend_b = "osmesa";            // optional: side by side with a difference heatmap
//   return gltape::viewer::run_viewer(opt);   // serves until the process is ended
//
// The server listens on 127.0.0.1 only, prints its URL with a random token
// that every request must carry, serves the page compiled into the binary
// and answers the page's questions (calls, buffers and GL state after any
// call) by replaying the trace on the backend(s).
#pragma once

#include <string>

namespace gltape::viewer {

struct ViewerOptions {
  std::string trace;
  std::string backend_a = "soft";  // spec, NAME[:OPTIONS] (replay/include/gltape/backend.h)
  std::string backend_b;           // "": one backend
  int port = 0;                    // 0: any free port
  // Memory for save points of the soft backend's contexts (seeks restore
  // the nearest and replay on from it; viewer/README.md), in MiB; 0: none.
  size_t snapshot_mb = 1024;
};

// Indexes the trace, then serves until the process ends. Returns an exit
// status (2: usage/missing file, 3: unreadable trace) when it cannot start.
int run_viewer(const ViewerOptions& options);

}  // namespace gltape::viewer
