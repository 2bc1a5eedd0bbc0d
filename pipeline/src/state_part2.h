// Part 2's share of glGet* and glPushAttrib/glPopAttrib (called from get.cpp):
// texture bindings and limits, fog, display lists.
#pragma once
#include "context.h"

namespace sgl {

// kind: 0 bool, 1 int, 2 enum, 3 float, 4 colour, 5 matrix (get.cpp's Kind).
bool lookup_part2(Context* ctx, GLenum pname, double* v, int* n, int* kind);

}  // namespace sgl
