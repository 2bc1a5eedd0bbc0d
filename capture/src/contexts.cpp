// Context registry: ContextState objects live until the process ends (a
// thread may still point at a destroyed context's state; they are small).
#include "contexts.h"

#include <unordered_map>
#include <unordered_set>

namespace gltape::capture {

namespace {
std::unordered_map<uint64_t, ContextState*>& contexts() {
  static auto* map = new std::unordered_map<uint64_t, ContextState*>;
  return *map;
}
std::unordered_set<uint64_t>& glx_drawables() {
  static auto* set = new std::unordered_set<uint64_t>;
  return *set;
}
}  // namespace

ContextState& context_state(uint64_t handle) {
  auto& map = contexts();
  auto it = map.find(handle);
  if (it != map.end()) return *it->second;
  auto* state = new ContextState;
  state->handle = handle;
  map.emplace(handle, state);
  return *state;
}

ContextState* find_context(uint64_t handle) {
  auto& map = contexts();
  auto it = map.find(handle);
  return it == map.end() ? nullptr : it->second;
}

void replay_contexts_after_fork(trace::TraceWriter& w) {
  for (const auto& [handle, state] : contexts()) w.context(handle, state->share, state->config);
  if (t_thread.ctx) w.make_current(t_thread.ctx->handle, t_thread.draw, t_thread.frame_width, t_thread.frame_height);
}

void add_glx_drawable(uint64_t drawable) { glx_drawables().insert(drawable); }
bool is_glx_drawable(uint64_t drawable) { return glx_drawables().count(drawable) != 0; }

}  // namespace gltape::capture
