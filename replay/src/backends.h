// Factories of the backends (backend.cpp picks one by name) and what they share.
#pragma once

#include <memory>
#include <string>

#include "gltape/backend.h"

namespace gltape::replay {

// Each takes the options parse_backend_spec let through for it (lib, device, platform).
std::unique_ptr<Backend> make_soft_backend(std::string* err);  // nullptr if not built
std::unique_ptr<Backend> make_osmesa_backend(const BackendSpec& spec, std::string* err);
std::unique_ptr<Backend> make_egl_backend(const BackendSpec& spec, std::string* err);
std::unique_ptr<Backend> make_window_backend(std::string* err);

// Off-screen backends have one colour buffer: every name of a default
// framebuffer's colour buffer (GL_FRONT, GL_BACK, GL_LEFT, GL_FRONT_LEFT,
// GL_BACK_LEFT, GL_FRONT_AND_BACK) becomes `the_buffer` (replay/README.md).
// GL_NONE, GL_AUXi, GL_RIGHT... and framebuffer-object attachments pass through.
uint32_t map_to_single_buffer(uint32_t buffer, uint32_t the_buffer);

}  // namespace gltape::replay
