// Parsing of "A-B", "A-", "-B" and "A" ranges for --frames and --calls.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace gltape::cli {

struct Range {
  uint64_t first = 0;
  uint64_t last = std::numeric_limits<uint64_t>::max();
  bool contains(uint64_t v) const { return v >= first && v <= last; }
  bool all() const { return first == 0 && last == std::numeric_limits<uint64_t>::max(); }
};

// False (and a message in *error) when text is not a range.
bool parse_range(const std::string& text, Range* out, std::string* error);

}  // namespace gltape::cli
