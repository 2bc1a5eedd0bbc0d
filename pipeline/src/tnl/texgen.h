// Texture coordinate generation (GL 1.5 2.11.4): OBJECT_LINEAR, EYE_LINEAR,
// SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP for S, T, R, Q, and the
// glTexGen/glGetTexGen entry points. Eye planes are stored multiplied by
// the inverse of the modelview matrix current at glTexGen time.
//
//   apply_texgen(ctx, unit, v, &coords);  // before the texture matrix
#pragma once
#include "main/context.h"

namespace sgl {

// Replaces the enabled components of *tc for unit u of vertex v (v->obj and
// v->eye set). Normals come from the current normal (normal matrix, rescale
// and normalize applied as for lighting).
void apply_texgen(Context* ctx, int unit, const Vertex& v, Vec4* tc);

}  // namespace sgl
