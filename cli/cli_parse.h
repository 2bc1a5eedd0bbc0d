// CLI11 glue shared by the subcommands: one-line errors, exit status 2.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "commands.h"

namespace gltape::cli {

// Parses; returns -1 to go on, or the exit status to return (help: 0, error: 2).
inline int parse_or_exit(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return kExitUsage;
  }
  return -1;
}

}  // namespace gltape::cli
