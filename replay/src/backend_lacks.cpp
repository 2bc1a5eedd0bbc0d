// What a backend lacks of what a trace calls, found before the replay starts
// (replayer.h: find_lacks).
#include <algorithm>
#include <map>

#include "dispatch.h"
#include "gltape/replayer.h"

namespace gltape::replay {

bool find_lacks(Backend& backend, const std::string& path, std::vector<Lack>* out, std::string* err) {
  out->clear();
  if (!backend.caps().procs_without_context) return true;  // nothing known before a context: nothing listed
  trace::TraceReader reader;
  if (!reader.open(path)) {
    *err = reader.error();
    return false;
  }
  // Per model function the trace calls: first call and count.
  struct Use {
    uint64_t first = 0, count = 0;
  };
  std::vector<Use> uses(kFnCount);
  trace::Record rec;
  while (reader.next(rec)) {
    if (rec.type != trace::RecordType::Call || !rec.call.fn || !rec.call.fn->model) continue;
    Use& u = uses[api::index_of(rec.call.fn->model)];
    if (u.count++ == 0) u.first = rec.call.number;
  }
  // Resolved the way the Replayer resolves (its own name, the alias, the fallback).
  auto fns = api::functions();
  std::map<std::string, size_t> by_feature;  // feature -> index in *out
  std::vector<std::pair<uint64_t, size_t>> order;
  for (size_t i = 0; i < kFnCount; ++i) {
    if (uses[i].count == 0) continue;
    ThunkKind kind = kThunkTable[i].kind;
    if (kind == ThunkKind::NotGL || kind == ThunkKind::Skip) continue;
    // replayed through glMapBuffer where the backend lacks them (special_calls.cpp)
    if (i == static_cast<size_t>(api::Fn::glMapBufferRange) ||
        i == static_cast<size_t>(api::Fn::glFlushMappedBufferRange))
      continue;
    const api::Function& f = fns[i];
    if (kind != ThunkKind::Unsupported) {
      if (backend.get_proc_address(f.name)) continue;
      if (f.alias[0] && backend.get_proc_address(f.alias)) continue;
      if (f.fallback[0] && backend.get_proc_address(f.fallback)) continue;
    }
    auto [it, fresh] = by_feature.try_emplace(f.feature, out->size());
    if (fresh) out->push_back(Lack{f.feature, f.name, uses[i].first, 0});
    Lack& l = (*out)[it->second];
    l.calls += uses[i].count;
    if (uses[i].first < l.first_call) {
      l.first_call = uses[i].first;
      l.first_function = f.name;
    }
  }
  std::stable_sort(out->begin(), out->end(), [](const Lack& a, const Lack& b) { return a.first_call < b.first_call; });
  if (!reader.ok()) *err = reader.error();  // what was read before the damage is still listed
  return true;
}

std::string Lack::describe(const std::string& backend_name) const {
  return backend_name + " lacks " + feature + ": " + first_function + " first at call " + std::to_string(first_call) +
         " (used " + std::to_string(calls) + (calls == 1 ? " time)" : " times)");
}

}  // namespace gltape::replay
