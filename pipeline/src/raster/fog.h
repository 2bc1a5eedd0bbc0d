// Fog (GL 1.5 3.10) and the glFog entry points. The fog coordinate is
// |z_eye| of each vertex (GL_FRAGMENT_DEPTH) or the current fog coordinate
// (GL_FOG_COORD), interpolated perspective-correctly; the factor is then
// computed per fragment whatever GL_FOG_HINT says (the NICEST behaviour).
//
//   Vec4 c = apply_fog(ctx->fog, frag.fogcoord, colour);  // after colour sum
#pragma once
#include "main/context.h"

namespace sgl {

// f of equations 3.24-3.26, clamped to [0, 1].
float fog_factor(GLenum mode, float z, float density, float start, float end);

// C = f * C_in + (1 - f) * C_fog for RGB; alpha unchanged.
Vec4 apply_fog(const FogState& F, float coord, const Vec4& c);

}  // namespace sgl
