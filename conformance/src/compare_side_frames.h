// The side of a comparison that reads stored frames (`frames:FILE`, written
// by `gltape replay --save-frames FILE`, format/FRAMES.md) instead of
// replaying: it delivers frame ends only (can_bisect() false) and creates
// no backend and loads no GL.
#pragma once

#include <memory>
#include <string>

#include "compare_side.h"

namespace gltape::conformance {

// Whether a side spec names stored frames ("frames:FILE").
bool is_frames_spec(const std::string& spec);
// The stored-frames side for options.spec ("frames:FILE"); opened by open(trace).
std::unique_ptr<CompareSide> make_frames_side(const SideOptions& options);

}  // namespace gltape::conformance
