// Buffer objects (GL 1.5 section 2.9) as vertex-array and index sources.
#pragma once
#include "main/context.h"

namespace sgl {

// Buffer object `name` (nullptr if none or not created yet).
BufferObject* find_buffer(Context* ctx, GLuint name);
// Address of `offset` inside buffer `name` (nullptr if it has no storage).
const void* buffer_address(Context* ctx, GLuint name, const void* offset);
// glDrawElements' indices: an offset into the bound element array buffer,
// or a client pointer when none is bound.
const void* element_address(Context* ctx, const void* indices);
// A pixel command's client pointer, or, with a buffer bound to target
// (GL_PIXEL_UNPACK_BUFFER: the command reads `bytes`; GL_PIXEL_PACK_BUFFER:
// it writes them), the address of that offset in the buffer. False, with
// GL_INVALID_OPERATION raised, when the buffer is mapped or the bytes leave
// it (GL 2.1 sections 4.3.5 and 6.1.13, ARB_pixel_buffer_object).
bool pixel_buffer_address(Context* ctx, GLenum target, const void* pointer, size_t bytes, const void** out);
// Records the array buffer binding in a gl*Pointer call (arrays.cpp).
void bind_array_pointer(Context* ctx, ArrayState* a, const void* p);

}  // namespace sgl
