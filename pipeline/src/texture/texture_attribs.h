// glPushAttrib/glPopAttrib of texture state that is not a plain copy of
// Context::texture (texture_attribs.cpp): the parameters of the bound
// texture objects (GL_TEXTURE_BIT) and the texture enables of every unit
// (GL_ENABLE_BIT). Pop runs after the rest of glPopAttrib.
#pragma once
#include "main/context.h"

namespace sgl {

void push_texture_attribs(Context* ctx, GLbitfield mask, TexturePushState* out);
void pop_texture_attribs(Context* ctx, GLbitfield mask, const TexturePushState& saved);

}  // namespace sgl
