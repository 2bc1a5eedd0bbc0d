// Comparison of two renderings of one frame, buffer by buffer, under a Policy.
//
//   gltape::conformance::FrameView a{w, h, rgba_a, depth_a, stencil_a};
//   gltape::conformance::FrameView b{w, h, rgba_b, depth_b, stencil_b};
//   FrameCompare r = compare_frame(a, b, Policy::default_policy());
//   if (!r.matched) printf("%s\n", r.summary().c_str());
//
// Buffers are in the layout the backends hand over (docs/DESIGN.md): colour
// RGBA8, depth float window z, stencil uint8, rows bottom-up, no padding. A
// null buffer on either side means "not available": that buffer is skipped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltape/conformance/policy.h"

namespace gltape::conformance {

struct FrameView {
  uint32_t width = 0, height = 0;
  const uint8_t* color = nullptr;    // width * height * 4
  const float* depth = nullptr;      // width * height
  const uint8_t* stencil = nullptr;  // width * height
};

// An owning frame (snapshots, test images, readbacks kept for bisection).
struct FrameImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> color;
  std::vector<float> depth;
  std::vector<uint8_t> stencil;
  FrameView view() const {
    return {width, height, color.empty() ? nullptr : color.data(), depth.empty() ? nullptr : depth.data(),
            stencil.empty() ? nullptr : stencil.data()};
  }
};

enum class BufferKind : uint8_t { Color = 0, Depth = 1, Stencil = 2 };
const char* buffer_name(BufferKind k);  // "color", "depth", "stencil"

// Per pixel verdict, kept for the difference images of the report.
enum PixelClass : uint8_t { kPixelOk = 0, kPixelDeviating = 1, kPixelFailing = 2 };

struct BBox {
  int32_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive; empty when x1 < x0 (y from the bottom)
  bool empty() const { return x1 < x0; }
  void add(int32_t x, int32_t y);
};

struct BufferCompare {
  bool compared = false;  // false: a side had no such buffer
  bool matched = true;
  uint64_t mismatched = 0;  // pixels outside tolerance at their own position
  uint64_t deviating = 0;   // ... of which accepted by the position-deviation search
  uint64_t isolated = 0;    // ... of which accepted as isolated single pixels (Policy::isolated)
  uint64_t failing = 0;     // ... of which not accepted (mismatched - deviating - isolated)
  uint64_t deviating_cap = 0;
  double max_diff = 0;  // colour: largest channel difference (0..255); depth: window z; stencil: value
  BBox bbox;            // of the mismatched pixels
  // The failing pixel of the largest difference (without failing pixels:
  // the mismatched one); -1 when none mismatched. Its history is what the
  // report links to.
  int32_t worst_x = -1, worst_y = -1;
  std::vector<uint8_t> classes;  // PixelClass per pixel, filled when asked for
};

struct FrameCompare {
  bool matched = true;
  int color_tolerance = 0;  // the colour tolerance used: policy.color + rounding steps * policy.rounding
  bool size_differs = false;
  uint32_t width = 0, height = 0;
  BufferCompare buffers[3];  // indexed by BufferKind
  const BufferCompare& color() const { return buffers[0]; }
  const BufferCompare& depth() const { return buffers[1]; }
  const BufferCompare& stencil() const { return buffers[2]; }
  // One line: "match" or "color 12 px differ (max 45, box 3,4-10,12); stencil ...".
  std::string summary() const;
};

// The fixed-point rounding steps a frame's draws went through: texture
// filtering and environment, blending, fog. The GL spec leaves their
// arithmetic approximate (POLICIES.md), so each adds Policy::rounding to the
// colour tolerance of that frame. Found by scan_frame_operations
// (frame_operations.h) from the trace's calls.
enum FrameOperation : uint32_t {
  kOpTexture = 1,  // a texture unit enabled (filtering + environment: two steps)
  kOpBlend = 2,    // GL_BLEND (one step)
  kOpFog = 4,      // GL_FOG (one step)
  kOpProgram = 8,  // a GLSL program in use (its texture lookups and arithmetic: two steps)
};
struct FrameOperations {
  uint32_t mask = 0;
  int rounding_steps() const;
  std::string describe() const;  // "texture+blend", "" when none
};

// keep_classes: fill BufferCompare::classes (for difference images).
// ops: what the frame's draws did (raises the colour tolerance by
// policy.rounding per rounding step).
FrameCompare compare_frame(const FrameView& a, const FrameView& b, const Policy& policy, bool keep_classes = false,
                           FrameOperations ops = {});

}  // namespace gltape::conformance
