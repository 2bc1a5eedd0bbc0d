// Look-ups over the generated API tables (api_table.cpp).
#include "gltape/api_model.h"

#include <algorithm>
#include <cstdio>
#include <unordered_map>

namespace gltape::api {

namespace {

const std::unordered_map<std::string_view, const Function*>& name_index() {
  static const auto* index = [] {
    auto* m = new std::unordered_map<std::string_view, const Function*>();
    m->reserve(kFunctionCount * 2);
    for (size_t i = 0; i < kFunctionCount; ++i) m->emplace(kFunctionTable[i].name, &kFunctionTable[i]);
    return m;
  }();
  return *index;
}

bool in_groups(const char* groups, std::string_view group) {
  if (group.empty()) return false;
  std::string_view g(groups);
  while (!g.empty()) {
    size_t comma = g.find(',');
    if (g.substr(0, comma) == group) return true;
    if (comma == std::string_view::npos) break;
    g.remove_prefix(comma + 1);
  }
  return false;
}

}  // namespace

const Function* find_function(std::string_view name) {
  const auto& index = name_index();
  auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

const char* enum_name(uint32_t value, std::string_view group) {
  const EnumEntry* begin = kEnumTable;
  const EnumEntry* end = kEnumTable + kEnumCount;
  const EnumEntry* lo = std::lower_bound(begin, end, value, [](const EnumEntry& e, uint32_t v) { return e.value < v; });
  if (lo == end || lo->value != value) return nullptr;
  for (const EnumEntry* e = lo; e != end && e->value == value; ++e)
    if (in_groups(e->groups, group)) return e->name;
  // Values 0 and 1 have dozens of names; without a group say the number.
  if (value <= 1 && !group.empty()) return nullptr;
  return lo->name;
}

std::string bitfield_string(uint32_t value, std::string_view group) {
  std::string out;
  uint32_t rest = value;
  for (size_t i = 0; i < kEnumCount && rest; ++i) {
    const EnumEntry& e = kEnumTable[i];
    if (e.value && (rest & e.value) == e.value && in_groups(e.groups, group) && (e.value & (e.value - 1)) == 0) {
      if (!out.empty()) out += '|';
      out += e.name;
      rest &= ~e.value;
    }
  }
  if (rest || out.empty()) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%x", rest);
    if (!out.empty()) out += '|';
    out += buf;
  }
  return out;
}

bool enum_value(std::string_view name, uint32_t* value) {
  for (size_t i = 0; i < kEnumCount; ++i)
    if (name == kEnumTable[i].name) {
      *value = kEnumTable[i].value;
      return true;
    }
  return false;
}

size_t kind_size(Kind k) {
  switch (k) {
    case Kind::Bool:
    case Kind::I8:
    case Kind::U8: return 1;
    case Kind::I16:
    case Kind::U16: return 2;
    case Kind::I32:
    case Kind::U32:
    case Kind::F32:
    case Kind::Enum:
    case Kind::Bitfield: return 4;
    case Kind::I64:
    case Kind::U64:
    case Kind::F64:
    case Kind::Handle: return 8;
    default: return 0;
  }
}

const char* kind_name(Kind k) {
  static const char* const names[] = {"void", "bool", "i8",  "u8",   "i16",      "u16",    "i32",    "u32",   "i64",
                                      "u64",  "f32",  "f64", "enum", "bitfield", "handle", "string", "array", "opaque"};
  auto i = static_cast<size_t>(k);
  return i < sizeof names / sizeof names[0] ? names[i] : "?";
}

}  // namespace gltape::api
