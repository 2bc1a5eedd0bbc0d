#include <GL/gl.h>

#include "backends.h"

namespace gltape::replay {

uint32_t map_to_single_buffer(uint32_t buffer, uint32_t the_buffer) {
  switch (buffer) {
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK: return the_buffer;
    default: return buffer;
  }
}

std::vector<std::string> backend_names() { return {"soft", "osmesa", "egl", "window"}; }

std::unique_ptr<Backend> make_backend(const std::string& name, std::string* err) {
  std::string e;
  std::unique_ptr<Backend> b;
  if (name == "soft") b = make_soft_backend(&e);
  else if (name == "osmesa") b = make_osmesa_backend(&e);
  else if (name == "egl") b = make_egl_backend(&e);
  else if (name == "window") b = make_window_backend(&e);
  else e = "unknown backend '" + name + "' (soft, osmesa, egl, window)";
  if (!b && err) *err = e;
  return b;
}

}  // namespace gltape::replay
