#include "range.h"

#include <cctype>

namespace gltape::cli {

namespace {
bool parse_u64(const std::string& s, uint64_t* v) {
  if (s.empty() || s.size() > 19) return false;
  uint64_t x = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    x = x * 10 + static_cast<uint64_t>(c - '0');
  }
  *v = x;
  return true;
}
}  // namespace

bool parse_range(const std::string& text, Range* out, std::string* error) {
  Range r;
  size_t dash = text.find('-');
  bool ok;
  if (dash == std::string::npos) {
    ok = parse_u64(text, &r.first);
    r.last = r.first;
  } else {
    std::string a = text.substr(0, dash), b = text.substr(dash + 1);
    ok = (a.empty() || parse_u64(a, &r.first)) && (b.empty() || parse_u64(b, &r.last)) && !(a.empty() && b.empty());
  }
  if (!ok || r.first > r.last) {
    *error = "invalid range '" + text + "' (expected A-B, A-, -B or A)";
    return false;
  }
  *out = r;
  return true;
}

}  // namespace gltape::cli
