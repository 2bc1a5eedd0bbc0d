// Reading a context's buffers through its own GL entry points, leaving its
// state as it was (pack state, pixel transfer, read buffer, framebuffer).
#pragma once

#include <cstdint>
#include <string>

#include "gltape/backend.h"

namespace gltape::replay {

class GLReadback {
 public:
  using Resolve = ProcAddress (*)(void* self, const char* name);
  // Resolves the few functions it needs; false if a required one is missing.
  bool init(Resolve resolve, void* self, std::string* err);
  // Reads width x height from `framebuffer` (0: the default one) and colour
  // buffer `read_buffer` (GL_BACK, GL_FRONT, GL_COLOR_ATTACHMENT0...).
  bool read(uint32_t width, uint32_t height, uint32_t framebuffer, uint32_t read_buffer, bool depth, bool stencil,
            Buffers* out, std::string* err);

  // A few entry points the backends use for their own drawables.
  ProcAddress get_integerv = nullptr;
  ProcAddress get_string = nullptr;
  ProcAddress viewport = nullptr;
  ProcAddress scissor = nullptr;
  ProcAddress finish = nullptr;

 private:
  ProcAddress read_pixels_ = nullptr, pixel_storei_ = nullptr, pixel_transferf_ = nullptr, pixel_transferi_ = nullptr,
              push_attrib_ = nullptr, pop_attrib_ = nullptr, push_client_attrib_ = nullptr,
              pop_client_attrib_ = nullptr, read_buffer_ = nullptr, bind_framebuffer_ = nullptr, get_error_ = nullptr;
};

}  // namespace gltape::replay
