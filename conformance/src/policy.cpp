// Parsing and printing of tolerance policies (see conformance/POLICIES.md).
#include "gltape/conformance/policy.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace gltape::conformance {

Policy Policy::exact() {
  Policy p;
  p.base = "exact";
  p.color = 0;
  p.depth = 0;
  p.stencil = 0;
  p.deviation = 0;
  p.max_deviating = 0;
  p.max_deviating_percent = false;
  p.rounding = 0;
  p.isolated = 0;
  return p;
}

Policy Policy::default_policy() { return Policy{}; }

uint64_t Policy::deviating_cap(uint32_t w, uint32_t h) const {
  if (!max_deviating_percent) return static_cast<uint64_t>(max_deviating);
  double pixels = static_cast<double>(w) * static_cast<double>(h);
  return static_cast<uint64_t>(std::floor(pixels * max_deviating / 100.0));
}

static std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Policy::describe() const {
  std::string s = "color=" + std::to_string(color) + ",depth=" + format_number(depth) +
                  ",stencil=" + std::to_string(stencil) + ",deviation=" + std::to_string(deviation) +
                  ",max-deviating=" + format_number(max_deviating) + (max_deviating_percent ? "%" : "") +
                  ",alpha=" + (alpha ? "1" : "0") + ",rounding=" + std::to_string(rounding) +
                  ",isolated=" + std::to_string(isolated);
  return s;
}

static bool parse_int(const std::string& s, int lo, int hi, int* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(s.c_str(), &end, 10);
  if (errno || *end || v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

static bool parse_double(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(s.c_str(), &end);
  if (errno || *end || !std::isfinite(v) || v < 0) return false;
  *out = v;
  return true;
}

bool parse_policy(const std::string& text, Policy* out, std::string* error) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  Policy p;
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string& item = items[i];
    if (item.empty()) {
      *error = "empty item in tolerance policy '" + text + "'";
      return false;
    }
    size_t eq = item.find('=');
    if (eq == std::string::npos) {
      if (i != 0) {
        *error = "policy name '" + item + "' must come first in '" + text + "'";
        return false;
      }
      if (item == "exact") p = Policy::exact();
      else if (item == "default") p = Policy::default_policy();
      else {
        *error = "unknown tolerance policy '" + item + "' (exact, default, or key=value,...)";
        return false;
      }
      continue;
    }
    std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    bool ok = true;
    if (key == "color" || key == "colour") {
      ok = parse_int(value, 0, 255, &p.color);
    } else if (key == "depth") {
      ok = parse_double(value, &p.depth) && p.depth <= 1.0;
    } else if (key == "stencil") {
      ok = parse_int(value, 0, 255, &p.stencil);
    } else if (key == "deviation") {
      ok = parse_int(value, 0, 8, &p.deviation);
    } else if (key == "max-deviating") {
      bool percent = !value.empty() && value.back() == '%';
      if (percent) value.pop_back();
      ok = parse_double(value, &p.max_deviating) && (!percent || p.max_deviating <= 100.0);
      p.max_deviating_percent = percent;
    } else if (key == "rounding") {
      ok = parse_int(value, 0, 16, &p.rounding);
    } else if (key == "isolated") {
      ok = parse_int(value, 0, 1000000, &p.isolated);
    } else if (key == "alpha") {
      int a = 0;
      ok = parse_int(value, 0, 1, &a);
      p.alpha = a != 0;
    } else {
      *error = "unknown tolerance key '" + key +
               "' (color, depth, stencil, deviation, max-deviating, alpha, rounding, isolated)";
      return false;
    }
    if (!ok) {
      *error = "bad value '" + item.substr(eq + 1) + "' for tolerance key '" + key + "'";
      return false;
    }
    if (p.base == "exact" && key != "alpha") p.base = "custom";
    else if (p.base == "default") p.base = "custom";
  }
  *out = p;
  return true;
}

}  // namespace gltape::conformance
