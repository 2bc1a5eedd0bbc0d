// glArrayElement between glBegin and glEnd, replayed as the immediate-mode
// calls it stands for.
//
// The capture records, before each glArrayElement, the one element it reads
// of every enabled client-memory array (capture/README.md). Outside
// glBegin/glEnd the replayer points the arrays at those records and calls
// glArrayElement; inside, a gl*Pointer call is GL_INVALID_OPERATION on Mesa
// (GL 2.1 section 2.8 allows it to be), so the arrays cannot be pointed
// anywhere. GL 2.1 section 2.8 defines glArrayElement(i) as the sequence of
// glEdgeFlagv, glMultiTexCoord*v, glColor*v, glSecondaryColor3*v,
// glFogCoord*v, glNormal3*v, glIndex*v, glVertexAttrib*v of the enabled
// arrays' element i, then glVertex*v (or generic attribute 0): that sequence
// is what this replays, with each array's own type and size, so the values
// reach the GL exactly as glArrayElement would pass them.
//
// Limits: an array sourced from a buffer object is read by glArrayElement
// from the buffer and has no record, so it is not part of the sequence (the
// replay cannot read a buffer inside glBegin/glEnd either).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "gltape/backend.h"

namespace gltape::replay {

// One recorded element of one array slot (format/SPEC.md's ClientArray
// slots: fixed-function arrays below 32, the glInterleavedArrays slot 31,
// generic attribute k at 32 + k).
struct RecordedElement {
  uint32_t slot = 0;
  int32_t size = 0;  // components (or GL_BGRA); the glInterleavedArrays format for slot 31
  uint32_t type = 0;
  bool normalized = false;    // generic attributes
  uint32_t attrib_index = 0;  // generic attributes: the backend's index
  const uint8_t* data = nullptr;
  size_t bytes = 0;
};

using ResolveProc = ProcAddress (*)(void* self, const char* name);

// Issues the calls of one glArrayElement for the elements (any order; at
// most one per slot). `client_active_texture` is the unit an interleaved
// array's coordinates go to. False (and *why) where an element cannot be
// passed: its type or size has no entry point, or its bytes are short.
bool replay_array_element(ResolveProc resolve, void* self, const RecordedElement* elements, size_t count,
                          uint32_t client_active_texture, std::string* why);

}  // namespace gltape::replay
