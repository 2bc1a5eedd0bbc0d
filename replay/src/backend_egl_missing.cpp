#include "backends.h"
namespace gltape::replay {
std::unique_ptr<Backend> make_egl_backend(std::string* err) {
  *err = "egl backend: not written yet";
  return nullptr;
}
}  // namespace gltape::replay
