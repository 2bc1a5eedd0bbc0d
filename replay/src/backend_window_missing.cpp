#include "backends.h"
namespace gltape::replay {
std::unique_ptr<Backend> make_window_backend(std::string* err) {
  *err = "window backend: not written yet";
  return nullptr;
}
}  // namespace gltape::replay
