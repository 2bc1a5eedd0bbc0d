// Conversion of an apitrace trace into a gltape trace (import/README.md).
//
//   gltape::apitrace::ImportResult r;
//   if (!gltape::apitrace::import_trace("app.trace", "app.gltape", &r)) {
//     fprintf(stderr, "%s\n", r.error.c_str());   // one line; exit status r.status
//   }
//   for (const auto& line : r.not_imported) puts(line.c_str());
//
// Calls become call records of the API model's functions, their arguments
// encoded as the capture shim encodes them; the calls apitrace made up for
// its retracer become what gltape records instead: user-memory arrays at
// draw time become client array records, the drawable size apitrace writes
// as a glViewport after a make-current becomes the make-current's size.
// Context creation gets the framebuffer config the program asked for.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gltape::apitrace {

struct ImportResult {
  // Set on failure: 2 the input is missing or the output cannot be written,
  // 3 the input is not a readable apitrace trace.
  int status = 0;
  std::string error;           // one line, naming the call and byte offset of damage
  uint64_t calls_read = 0;     // apitrace calls, made-up ones included
  uint64_t calls_written = 0;  // gltape call records
  uint64_t frames = 0;
  uint64_t contexts = 0;
  uint64_t client_arrays = 0;
  uint64_t input_bytes = 0, output_bytes = 0;
  // What apitrace recorded that has no gltape counterpart here, or what it
  // did not record: one line per kind, with how often and its first call.
  std::vector<std::string> not_imported;
};

bool import_trace(const std::string& input, const std::string& output, ImportResult* result);

}  // namespace gltape::apitrace
