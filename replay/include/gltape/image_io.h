// Writing (and, for tests, reading) the images of `gltape replay --dump`.
//
//   gltape::replay::write_png_rgba8("frame-000000-color.png", w, h, buffers.color.data(), &err);
//   gltape::replay::write_exr_depth("frame-000000-depth.exr", w, h, buffers.depth.data(), &err);
//   gltape::replay::write_png_gray8("frame-000000-stencil.png", w, h, buffers.stencil.data(), &err);
//
// Inputs are rows bottom-up (GL order); files are written top row first, as
// image viewers expect. Colour and stencil PNGs use libpng, the depth EXR
// (one 32-bit float channel "Z", window z) OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gltape::replay {

bool write_png_rgba8(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba_bottom_up,
                     std::string* err);
bool write_png_gray8(const std::string& path, uint32_t width, uint32_t height, const uint8_t* gray_bottom_up,
                     std::string* err);
bool write_exr_depth(const std::string& path, uint32_t width, uint32_t height, const float* depth_bottom_up,
                     std::string* err);

// Readers giving rows bottom-up again (tests, conformance).
bool read_png(const std::string& path, uint32_t* width, uint32_t* height, int* channels,
              std::vector<uint8_t>* pixels_bottom_up, std::string* err);
bool read_exr_depth(const std::string& path, uint32_t* width, uint32_t* height, std::vector<float>* depth_bottom_up,
                    std::string* err);

}  // namespace gltape::replay
