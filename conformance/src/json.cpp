// The small JSON value of json.h: a writer and a recursive-descent parser
// with a depth limit (merge reads files that may come from anywhere).
#include "gltape/conformance/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gltape::conformance {

namespace {
const Json kNull;
const std::string kEmpty;
}  // namespace

uint64_t Json::u64(uint64_t fallback) const {
  if (type_ != Type::Number || !(num_ >= 0) || num_ > 1.8e19) return fallback;
  return static_cast<uint64_t>(num_);
}

const std::string& Json::str() const { return type_ == Type::String ? str_ : kEmpty; }

const Json& Json::at(size_t i) const {
  if (type_ != Type::Array || i >= items_.size()) return kNull;
  return items_[i];
}

void Json::set(const std::string& key, Json v) {
  for (auto& m : members_)
    if (m.first == key) {
      m.second = std::move(v);
      return;
    }
  members_.emplace_back(key, std::move(v));
}

const Json& Json::get(const std::string& key) const {
  if (type_ != Type::Object) return kNull;
  for (const auto& m : members_)
    if (m.first == key) return m.second;
  return kNull;
}

bool Json::has(const std::string& key) const {
  for (const auto& m : members_)
    if (m.first == key) return true;
  return false;
}

static void dump_string(const std::string& s, std::string& out) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void Json::dump_to(std::string& out) const {
  switch (type_) {
    case Type::Null: out += "null"; break;
    case Type::Bool: out += bool_ ? "true" : "false"; break;
    case Type::Number: {
      if (!std::isfinite(num_)) {
        out += "null";
        break;
      }
      char buf[40];
      if (num_ == std::floor(num_) && std::fabs(num_) < 9e15)
        std::snprintf(buf, sizeof buf, "%.0f", num_);
      else
        std::snprintf(buf, sizeof buf, "%.17g", num_);
      out += buf;
      break;
    }
    case Type::String: dump_string(str_, out); break;
    case Type::Array:
      out += '[';
      for (size_t i = 0; i < items_.size(); ++i) {
        if (i) out += ',';
        items_[i].dump_to(out);
      }
      out += ']';
      break;
    case Type::Object:
      out += '{';
      for (size_t i = 0; i < members_.size(); ++i) {
        if (i) out += ',';
        dump_string(members_[i].first, out);
        out += ':';
        members_[i].second.dump_to(out);
      }
      out += '}';
      break;
  }
}

std::string Json::dump() const {
  std::string out;
  dump_to(out);
  return out;
}

namespace {

struct Parser {
  const std::string& s;
  size_t pos = 0;
  std::string error;
  static constexpr int kMaxDepth = 64;

  bool fail(const std::string& what) {
    if (error.empty()) error = what + " at byte " + std::to_string(pos);
    return false;
  }
  void ws() {
    while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\n' || s[pos] == '\r' || s[pos] == '\t')) ++pos;
  }
  bool literal(const char* word) {
    size_t n = std::char_traits<char>::length(word);
    if (s.compare(pos, n, word) != 0) return fail("bad literal");
    pos += n;
    return true;
  }
  static void put_utf8(uint32_t cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xc0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xe0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (cp & 0x3f));
    }
  }
  bool hex4(uint32_t* v) {
    if (pos + 4 > s.size()) return fail("short \\u escape");
    *v = 0;
    for (int i = 0; i < 4; ++i) {
      char c = s[pos++];
      *v <<= 4;
      if (c >= '0' && c <= '9') *v |= static_cast<uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f') *v |= static_cast<uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') *v |= static_cast<uint32_t>(c - 'A' + 10);
      else return fail("bad \\u escape");
    }
    return true;
  }
  bool string(std::string* out) {
    if (pos >= s.size() || s[pos] != '"') return fail("expected a string");
    ++pos;
    while (true) {
      if (pos >= s.size()) return fail("unterminated string");
      char c = s[pos++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in string");
      if (c != '\\') {
        *out += c;
        continue;
      }
      if (pos >= s.size()) return fail("unterminated escape");
      char e = s[pos++];
      switch (e) {
        case '"': *out += '"'; break;
        case '\\': *out += '\\'; break;
        case '/': *out += '/'; break;
        case 'b': *out += '\b'; break;
        case 'f': *out += '\f'; break;
        case 'n': *out += '\n'; break;
        case 'r': *out += '\r'; break;
        case 't': *out += '\t'; break;
        case 'u': {
          uint32_t cp;
          if (!hex4(&cp)) return false;
          if (cp >= 0xd800 && cp < 0xdc00 && s.compare(pos, 2, "\\u") == 0) {
            pos += 2;
            uint32_t lo;
            if (!hex4(&lo)) return false;
            if (lo >= 0xdc00 && lo < 0xe000) cp = 0x10000 + ((cp - 0xd800) << 10) + (lo - 0xdc00);
            else cp = 0xfffd;
          } else if (cp >= 0xd800 && cp < 0xe000) {
            cp = 0xfffd;
          }
          put_utf8(cp, *out);
          break;
        }
        default: return fail("bad escape");
      }
    }
  }
  bool value(Json* out, int depth) {
    if (depth > kMaxDepth) return fail("nesting too deep");
    ws();
    if (pos >= s.size()) return fail("unexpected end");
    char c = s[pos];
    if (c == '{') {
      ++pos;
      *out = Json::object();
      ws();
      if (pos < s.size() && s[pos] == '}') { ++pos; return true; }
      while (true) {
        ws();
        std::string key;
        if (!string(&key)) return false;
        ws();
        if (pos >= s.size() || s[pos] != ':') return fail("expected ':'");
        ++pos;
        Json v;
        if (!value(&v, depth + 1)) return false;
        out->set(key, std::move(v));
        ws();
        if (pos < s.size() && s[pos] == ',') { ++pos; continue; }
        if (pos < s.size() && s[pos] == '}') { ++pos; return true; }
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      ++pos;
      *out = Json::array();
      ws();
      if (pos < s.size() && s[pos] == ']') { ++pos; return true; }
      while (true) {
        Json v;
        if (!value(&v, depth + 1)) return false;
        out->push(std::move(v));
        ws();
        if (pos < s.size() && s[pos] == ',') { ++pos; continue; }
        if (pos < s.size() && s[pos] == ']') { ++pos; return true; }
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      std::string str;
      if (!string(&str)) return false;
      *out = Json(std::move(str));
      return true;
    }
    if (c == 't') { if (!literal("true")) return false; *out = Json(true); return true; }
    if (c == 'f') { if (!literal("false")) return false; *out = Json(false); return true; }
    if (c == 'n') { if (!literal("null")) return false; *out = Json(); return true; }
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char* begin = s.c_str() + pos;
      char* end = nullptr;
      double d = std::strtod(begin, &end);
      if (end == begin) return fail("bad number");
      pos += static_cast<size_t>(end - begin);
      *out = Json(d);
      return true;
    }
    return fail("unexpected character");
  }
};

}  // namespace

bool Json::parse(const std::string& text, Json* out, std::string* error) {
  Parser p{text, 0, {}};
  Json v;
  if (!p.value(&v, 0)) {
    *error = p.error;
    return false;
  }
  p.ws();
  if (p.pos != text.size()) {
    *error = "trailing characters at byte " + std::to_string(p.pos);
    return false;
  }
  *out = std::move(v);
  return true;
}

}  // namespace gltape::conformance
