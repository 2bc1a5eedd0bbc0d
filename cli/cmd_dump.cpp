// gltape dump FILE: one call per line.
#include <cinttypes>

#include "cli_parse.h"
#include "gltape/call_format.h"
#include "range.h"
#include "trace_open.h"

namespace gltape::cli {

int cmd_dump(int argc, char** argv) {
  CLI::App app{
      "Print a trace's calls, one per line: NUMBER name(arg, ...) = ret, enums by name, blobs by size and hash.",
      argv[0]};
  std::string path, calls_text, frames_text;
  bool events = false, data = false;
  app.add_option("FILE", path, "trace file")->required();
  app.add_option("--calls", calls_text, "only calls A-B (call numbers, inclusive; A-, -B and A also work)");
  app.add_option("--frames", frames_text, "only calls of frames A-B (frame numbers from 0, inclusive)");
  app.add_flag("--events", events, "also print frame ends, contexts, make-current and other non-call records");
  app.add_flag("--data", data,
               "instead of call lines, write the bytes of the selected calls' data and string arguments "
               "(shader sources, texels, arrays) to standard output, one after another; with --events also the "
               "client-array records' bytes");
  if (int rc = parse_or_exit(app, argc, argv); rc >= 0) return rc;
  Range calls, frames;
  std::string err;
  if ((!calls_text.empty() && !parse_range(calls_text, &calls, &err)) ||
      (!frames_text.empty() && !parse_range(frames_text, &frames, &err))) {
    std::fprintf(stderr, "gltape dump: %s\n", err.c_str());
    return kExitUsage;
  }
  trace::TraceReader reader;
  if (int rc = open_trace(reader, path); rc >= 0) return rc;
  trace::Record rec;
  uint64_t frame = 0;
  std::string line;
  bool early = false;
  while (reader.next(rec)) {
    bool in_frames = frames.contains(frame);
    if (rec.type == trace::RecordType::Call) {
      if (rec.call.number > calls.last) {
        early = true;
        break;
      }
      if (in_frames && calls.contains(rec.call.number) && data) {
        for (uint32_t i = 0; i < rec.call.nargs; ++i) {
          const trace::Value& v = rec.call.args[i];
          bool bytes = v.tag == trace::Value::Tag::Data || v.tag == trace::Value::Tag::String;
          if (bytes && v.data) std::fwrite(v.data, 1, v.size, stdout);
        }
      } else if (in_frames && calls.contains(rec.call.number)) {
        line = trace::format_call(rec.call);
        line += '\n';
        std::fwrite(line.data(), 1, line.size(), stdout);
      }
    } else {
      const bool event_in_range = in_frames && (calls.all() || calls.contains(reader.calls_read()));
      if (events && data && event_in_range && rec.type == trace::RecordType::ClientArray && rec.data.data)
        std::fwrite(rec.data.data, 1, rec.data.size, stdout);
      if (events && !data && event_in_range) {
        line = trace::format_event(rec);
        line += '\n';
        std::fwrite(line.data(), 1, line.size(), stdout);
      }
      if (rec.type == trace::RecordType::FrameEnd) {
        ++frame;
        if (frame > frames.last) {
          early = true;
          break;
        }
      }
    }
  }
  std::fflush(stdout);
  return finish_trace(reader, !early);
}

}  // namespace gltape::cli
