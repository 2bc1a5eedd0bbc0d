// Part 2's share of glGet* and glPushAttrib/glPopAttrib (called from get.cpp):
// texture bindings and limits, fog, display lists.
#pragma once
#include "main/context.h"

namespace sgl {

// kind: 0 bool, 1 int, 2 enum, 3 float, 4 colour, 5 matrix (get.cpp's Kind).
bool lookup_part2(Context* ctx, GLenum pname, double* v, int* n, int* kind);

// glPushAttrib/glPopAttrib: texture object parameters (GL_TEXTURE_BIT) and
// the texture enables of every unit (GL_ENABLE_BIT). Pop runs last.
void push_texture_attribs(Context* ctx, GLbitfield mask, TexturePushState* out);
void pop_texture_attribs(Context* ctx, GLbitfield mask, const TexturePushState& saved);

}  // namespace sgl
