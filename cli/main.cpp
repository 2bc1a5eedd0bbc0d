// gltape: capture, replay and compare OpenGL 1.x programs.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"

namespace {

const char kUsage[] =
    "usage: gltape COMMAND [OPTIONS]\n"
    "\n"
    "Commands:\n"
    "  capture   run a program with the capture shim and record its GL calls\n"
    "  replay    play a trace on a backend (soft, osmesa, egl, window)\n"
    "  compare   replay a trace on two backends and compare every frame\n"
    "  dump      print a trace's calls, one per line\n"
    "  info      summarize a trace (frames, calls, sizes, contexts, top functions)\n"
    "  report    merge sharded compare results into one report\n"
    "  history   everything that touched one pixel in one frame, call by call (fragments on soft)\n"
    "  view      browse a trace in a web browser: calls, buffers and GL state at any call\n"
    "  import    convert an apitrace trace (.trace) into a gltape trace\n"
    "\n"
    "Run 'gltape COMMAND --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace gltape::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return kExitUsage;
  }
  std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (cmd == "--version") {
    std::puts("gltape " GLTAPE_VERSION);
    return kExitOk;
  }
  // Each command sees argv[0] = "gltape COMMAND".
  std::string name = "gltape " + cmd;
  argv[1] = name.data();
  if (cmd == "info") return cmd_info(argc - 1, argv + 1);
  if (cmd == "dump") return cmd_dump(argc - 1, argv + 1);
  if (cmd == "capture") return cmd_capture(argc - 1, argv + 1);
  if (cmd == "replay") return cmd_replay(argc - 1, argv + 1);
  if (cmd == "compare") return cmd_compare(argc - 1, argv + 1);
  if (cmd == "report") return cmd_report(argc - 1, argv + 1);
  if (cmd == "history") return cmd_history(argc - 1, argv + 1);
  if (cmd == "view") return cmd_view(argc - 1, argv + 1);
  if (cmd == "import") return cmd_import(argc - 1, argv + 1);
  std::fprintf(stderr, "gltape: unknown command '%s' (see gltape --help)\n", cmd.c_str());
  return kExitUsage;
}
