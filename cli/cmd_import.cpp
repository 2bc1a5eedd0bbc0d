// gltape import FILE.trace -o OUT.gltape: an apitrace trace as a gltape trace.
#include <cinttypes>

#include "cli_parse.h"
#ifdef GLTAPE_HAVE_IMPORT
#include "gltape/apitrace_import.h"
#endif

namespace gltape::cli {

int cmd_import(int argc, char** argv) {
  CLI::App app{
      "Convert an apitrace trace (.trace, snappy-compressed, as apitrace 11 writes it) of a GL 1.x program into a "
      "gltape trace: calls, blobs, user-memory arrays, contexts, make-current with drawable sizes, frame ends. "
      "What is left out is listed, one line per kind, with its first call number (import/README.md).",
      argv[0]};
  std::string input, output;
  bool quiet = false;
  app.add_option("FILE", input, "apitrace trace")->required();
  app.add_option("-o,--output", output, "gltape trace to write")->required();
  app.add_flag("-q,--quiet", quiet, "print only errors and what was left out");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;
#ifdef GLTAPE_HAVE_IMPORT
  apitrace::ImportResult r;
  if (!apitrace::import_trace(input, output, &r)) {
    std::fprintf(stderr, "gltape import: %s\n", r.error.c_str());
    return r.status == 2 ? kExitUsage : kExitBadTrace;
  }
  for (const std::string& line : r.not_imported)
    std::fprintf(stderr, "gltape import: not imported: %s\n", line.c_str());
  if (!quiet)
    std::printf("imported %" PRIu64 " of %" PRIu64 " apitrace calls: %" PRIu64 " frames, %" PRIu64 " contexts, %" PRIu64
                " client arrays; %" PRIu64 " -> %" PRIu64 " bytes\n",
                r.calls_written, r.calls_read, r.frames, r.contexts, r.client_arrays, r.input_bytes, r.output_bytes);
  return kExitOk;
#else
  std::fprintf(stderr, "gltape import: this gltape was built without snappy (libsnappy-dev): import left out\n");
  return kExitUsage;
#endif
}

}  // namespace gltape::cli
