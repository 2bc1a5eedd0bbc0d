// Byte counts of pointer parameters, one function per size rule of
// format/gen/param_sizes.txt. They read the GL state the shim tracks (pixel
// store, buffer bindings); none of them calls GL except pixel_map_count and
// tex_image_bytes (queries that change no state).
#pragma once

#include <cstddef>
#include <cstdint>

#include "gltape/gl_sizes.h"
#include "shim.h"

namespace gltape::capture {

template <class T>
inline size_t count_bytes(T n, size_t elem_bytes) {
  return n > 0 ? static_cast<size_t>(n) * elem_bytes : 0;
}

// Values of a pname in the GL state tables (glLightfv, glGetFloatv, ...); 1 if
// unlisted; GL_COMPRESSED_TEXTURE_FORMATS asks GL.
size_t pname_count(uint32_t pname);
// The pure rules (gltape/gl_sizes.h), shared with the replay.
using glsizes::bitmap_bytes;
using glsizes::call_lists_bytes;
using glsizes::image_bytes;
using glsizes::interleaved_bytes;
using glsizes::map1_count;
using glsizes::map2_count;
using glsizes::strided_bytes;
using glsizes::type_size;
size_t pixel_map_count(uint32_t map);
// The bytes glGetTexImage wrote: the level's width, height and depth (asked
// of GL after the call) under the pack state; 0 for a level or target that
// does not exist.
size_t tex_image_bytes(uint32_t target, int32_t level, uint32_t format, uint32_t type);
size_t attribs_glx_bytes(const int* list, bool choose_visual);
size_t attribs_egl_bytes(const int32_t* list);
size_t attribs_egl_bytes(const intptr_t* list);

// Pixel data a call reads (glapi.reads_unpack_buffer): data, or the offset
// (an address) while a pixel unpack buffer is bound.
void put_pixels(trace::TraceWriter& w, const void* pixels, size_t bytes);
// Whether a pixel pack buffer is bound: glReadPixels and glGetPixelMap* then
// write into it, and their pointer is an offset with nothing to record.
inline bool pack_buffer_bound() { return current().pixel_pack_buffer != 0; }

// Element indices of a draw: data, or the offset when an element buffer is bound.
void put_indices(trace::TraceWriter& w, int64_t count, uint32_t type, const void* indices);
// glMultiDrawElements: the index arrays of every draw, concatenated (offsets
// as 64-bit values when an element buffer is bound).
void put_multi_indices(trace::TraceWriter& w, const int32_t* count, uint32_t type, const void* const* indices,
                       int64_t drawcount);
// glShaderSource: the `count` strings one after another (each length[i]
// bytes, or up to its NUL where length is NULL or length[i] < 0), as one array.
void put_shader_source(trace::TraceWriter& w, int64_t count, const char* const* strings, const int32_t* length);

}  // namespace gltape::capture
