// Fixed-function lighting (GL 1.5 section 2.14.1), evaluated per vertex in
// eye coordinates.
#pragma once
#include "main/context.h"

namespace sgl {

// Lights one face. normal must already be transformed (and normalized if
// wanted); eye is the vertex position in eye coordinates. Writes the primary
// colour and, with GL_SEPARATE_SPECULAR_COLOR, the secondary colour (else
// secondary is zero), both clamped to [0, 1].
void light_face(const LightingState& L, const Material& m, const Vec4& eye, const float normal[3], Vec4* primary,
                Vec4* secondary);

// Whether light_face reads the vertex position: a local viewer, or an
// enabled positional light (w != 0). Otherwise a face's colours depend on
// the normal and the material alone.
bool lighting_reads_position(const LightingState& L);

}  // namespace sgl
