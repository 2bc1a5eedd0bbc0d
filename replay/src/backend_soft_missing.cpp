// Built when the pipeline (softgl_core) is not part of this build.
#include "backends.h"

namespace gltape::replay {

std::unique_ptr<Backend> make_soft_backend(std::string* err) {
  *err = "soft backend: not in this build (the pipeline, softgl_core, was not built); try --backend osmesa";
  return nullptr;
}

}  // namespace gltape::replay
