// The contexts the program created (under the writer lock).
#pragma once

#include "shim.h"

namespace gltape::capture {

// The state of context `handle`, created (default config) if not seen before.
ContextState& context_state(uint64_t handle);
// nullptr if never seen.
ContextState* find_context(uint64_t handle);
// After a fork: Context records for every context, MakeCurrent for this thread's.
void replay_contexts_after_fork(trace::TraceWriter& w);

// GLX drawables created with glXCreateWindow/Pbuffer/Pixmap (their size comes
// from glXQueryDrawable; plain X windows from XGetGeometry).
void add_glx_drawable(uint64_t drawable);
bool is_glx_drawable(uint64_t drawable);

}  // namespace gltape::capture
