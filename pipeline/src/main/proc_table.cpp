// softgl_get_proc_address: name -> function for every implemented gl* entry
// point (hand list entry_points.inc + generated vertex variants).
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
#include "main/entry_points.inc"
#include "main/entry_points_part2.inc"
#include "main/entry_points_part3.inc"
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
