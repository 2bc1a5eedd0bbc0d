// gltape report: placeholder until its layer lands (see the issues).
#include <cstdio>

#include "commands.h"

namespace gltape::cli {

int cmd_report(int, char**) {
  std::fprintf(stderr, "gltape report: not available in this build yet\n");
  return kExitUsage;
}

}  // namespace gltape::cli
