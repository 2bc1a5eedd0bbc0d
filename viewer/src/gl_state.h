// The GL state of a backend's current context, read with glGet*/glIsEnabled
// (so it works on every backend) and shown as text: matrices, current
// values, enables, blend/depth/stencil/alpha state, viewport and scissor,
// fog, lights and materials, texture units and their bound textures.
// Reading leaves the context as it was (the active texture unit and the
// pack state are restored; errors the queries raised are drained).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltape/backend.h"

namespace gltape::viewer {

struct StateItem {
  std::string group;  // "matrices", "enables", "light 0"...
  std::string name;   // "GL_MODELVIEW_MATRIX"
  std::string value;  // "1, 0, 0, 1", "GL_LESS", "true"
};

// What a texture unit has bound to GL_TEXTURE_2D, level 0, as RGBA8 rows bottom-up.
struct BoundTexture {
  uint32_t unit = 0;
  uint32_t name = 0;  // the backend's texture name
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// Must not be called between glBegin and glEnd (the queries would be errors).
std::vector<StateItem> read_gl_state(replay::Backend& backend);
std::vector<BoundTexture> read_bound_textures(replay::Backend& backend);

}  // namespace gltape::viewer
