// softgl_get_proc_address: name -> function for every implemented gl* entry
// point (both tables are generated: entry_points.inc from the API model by
// gen/gen_entry_points.py, the vertex variants by gen/gen_vertex_variants.py).
#include <softgl/softgl.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "main/context.h"

namespace {

struct Entry {
  const char* name;
  void* fn;
};

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = [] {
    std::vector<Entry> v = {
#define SGL_ENTRY(n) {#n, reinterpret_cast<void*>(&::n)},
#define SGL_ALIAS(a, n) {#a, reinterpret_cast<void*>(&::n)},
#include "entry_points.inc"
#include "vertex_variants_names.inc"
#undef SGL_ENTRY
#undef SGL_ALIAS
    };
    std::sort(v.begin(), v.end(), [](const Entry& a, const Entry& b) { return std::strcmp(a.name, b.name) < 0; });
    return v;
  }();
  return t;
}

}  // namespace

extern "C" void* softgl_get_proc_address(const char* name) {
  if (!name) return nullptr;
  const auto& t = table();
  auto it = std::lower_bound(t.begin(), t.end(), name,
                             [](const Entry& e, const char* n) { return std::strcmp(e.name, n) < 0; });
  if (it != t.end() && std::strcmp(it->name, name) == 0) return it->fn;
  return nullptr;
}
