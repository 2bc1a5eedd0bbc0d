// The named objects of one kind a context holds (textures, buffers, queries,
// renderbuffers, framebuffers, samplers, shaders, programs): a map of owned
// objects whose copy copies every object, so a copy of the context
// (context_snapshot.cpp) shares none of them with the original.
#pragma once
#include <GL/gl.h>

#include <map>
#include <memory>

namespace sgl {

template <typename T>
struct ObjectMap : std::map<GLuint, std::unique_ptr<T>> {
  using Base = std::map<GLuint, std::unique_ptr<T>>;
  ObjectMap() = default;
  ObjectMap(ObjectMap&&) noexcept = default;
  ObjectMap& operator=(ObjectMap&&) noexcept = default;
  ObjectMap(const ObjectMap& o) : Base() {
    for (const auto& [name, object] : o)
      this->emplace_hint(this->end(), name, object ? std::make_unique<T>(*object) : nullptr);
  }
  ObjectMap& operator=(const ObjectMap& o) {
    if (this != &o) {
      ObjectMap copy(o);
      Base::swap(copy);
    }
    return *this;
  }
  ~ObjectMap() = default;
};

}  // namespace sgl
