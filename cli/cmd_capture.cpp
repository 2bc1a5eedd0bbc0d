// gltape capture: placeholder until its layer lands (see the issues).
#include <cstdio>

#include "commands.h"

namespace gltape::cli {

int cmd_capture(int, char**) {
  std::fprintf(stderr, "gltape capture: not available in this build yet\n");
  return kExitUsage;
}

}  // namespace gltape::cli
