// gltape history TRACE --frame F --pixel X,Y [--backend B | --a A --b B]:
// everything that touched one pixel in one frame (conformance/pixel_history.h).
#include <cstdio>
#include <string>

#include "cli_parse.h"
#include "gltape/conformance/pixel_history.h"
#include "gltape/replayer.h"
#include "trace_open.h"

namespace gltape::cli {

int cmd_history(int argc, char** argv) {
  CLI::App app{
      "Pixel history: every call of a frame that touched a pixel, in call order, with the value after it; on soft "
      "also each fragment the call generated there and what every per-fragment test did to it. With --a and --b, "
      "the two backends' histories side by side (each in its own process) and the first call after which they "
      "disagree.",
      argv[0]};
  std::string path, pixel, backend = "soft", side_a, side_b;
  uint64_t frame = 0;
  bool every = false;
  int tolerance = 2;
  app.add_option("TRACE", path, "trace file")->required();
  app.add_option("--frame", frame, "frame number (from 0)")->required();
  app.add_option("--pixel", pixel, "X,Y in window coordinates (y from the bottom row)")->required();
  app.add_option("--backend", backend, "backend spec NAME[:OPTION=VALUE,...] (default soft)");
  app.add_option("--a", side_a, "side-by-side: backend spec of side A");
  app.add_option("--b", side_b, "side-by-side: backend spec of side B");
  app.add_flag("--every-write", every,
               "list every call that can write the framebuffer, also those that left the pixel as it was");
  app.add_option("--color-tolerance", tolerance,
                 "side-by-side: colour difference, in 1/255, still counted as agreeing (default 2)");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;

  int x = -1, y = -1;
  char end = 0;
  if (std::sscanf(pixel.c_str(), "%d,%d%c", &x, &y, &end) != 2 || x < 0 || y < 0) {
    std::fprintf(stderr, "gltape history: --pixel %s: expected X,Y (two non-negative integers)\n", pixel.c_str());
    return kExitUsage;
  }
  if (side_a.empty() != side_b.empty()) {
    std::fprintf(stderr, "gltape history: --a and --b go together\n");
    return kExitUsage;
  }
  {
    trace::TraceReader reader;
    if (int rc = open_trace(reader, path); rc >= 0) return rc;
  }
  conformance::HistoryOptions o;
  o.trace = path;
  o.frame = frame;
  o.x = x;
  o.y = y;
  o.every_write = every;
  std::string err;
  if (side_a.empty()) {
    replay::report_backend_crashes("gltape history");
    o.spec = backend;
    conformance::PixelHistory h;
    if (!conformance::pixel_history(o, &h, &err)) {
      std::fprintf(stderr, "gltape history: %s\n", err.c_str());
      return kExitUsage;
    }
    std::fputs(conformance::format_history(h).c_str(), stdout);
    return h.error.empty() ? kExitOk : kExitBadTrace;
  }
  conformance::PixelHistory h[2];
  const std::string specs[2] = {side_a, side_b};
  o.every_write = true;  // a value on both sides after every writing call
  for (int k = 0; k < 2; ++k) {
    o.spec = specs[k];
    if (!conformance::pixel_history_in_child(o, &h[k], &err)) {
      std::fprintf(stderr, "gltape history: side %c (%s): %s\n", k == 0 ? 'A' : 'B', specs[k].c_str(), err.c_str());
      return kExitUsage;
    }
  }
  std::fputs(conformance::format_histories(h[0], h[1], tolerance).c_str(), stdout);
  uint64_t first = 0;
  return conformance::first_disagreement(h[0], h[1], tolerance, &first) ? kExitDiffer : kExitOk;
}

}  // namespace gltape::cli
