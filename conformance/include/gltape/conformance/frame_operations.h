// Which fixed-point rounding steps each frame of a trace goes through
// (texturing, blending, fog, a GLSL program), found by scanning its calls,
// for the per-frame colour tolerance of the default policy (POLICIES.md,
// "Rounding of filtered and blended values").
//
//   std::string err;
//   std::vector<FrameOperations> ops;
//   if (!scan_frame_operations("gears.gltape", &ops, &err)) ...   // ops[f] for frame f
//   compare_frame(a, b, policy, false, frame_operations_at(ops, f));
//
// The scan follows glEnable/glDisable of GL_BLEND, GL_FOG and the texture
// targets per texture unit (glActiveTexture), glUseProgram,
// glPushAttrib/glPopAttrib, and display lists (what a list enables and draws
// takes effect at each glCallList/glCallLists), per trace context. A frame
// counts an operation when it was enabled at any of the frame's draws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltape/conformance/image_compare.h"

namespace gltape::conformance {

// False and *error when the trace cannot be read; a damaged trace yields the
// frames before the damage (true, *error set).
bool scan_frame_operations(const std::string& path, std::vector<FrameOperations>* out, std::string* error);

// ops[frame], or every operation for a frame the scan did not reach (a frame
// beyond the trace's end gets the most permissive tolerance, never a false alarm).
FrameOperations frame_operations_at(const std::vector<FrameOperations>& ops, uint64_t frame);

}  // namespace gltape::conformance
