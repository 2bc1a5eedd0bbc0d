// A small JSON value: enough to write compare results and read them back for
// `gltape report merge`. Numbers are doubles; objects keep insertion order.
//
//   Json j = Json::object();
//   j.set("frames", Json(3));
//   std::string text = j.dump();
//   Json back;
//   std::string err;
//   if (!Json::parse(text, &back, &err)) ...
//   back.get("frames").number();   // 3
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gltape::conformance {

class Json {
 public:
  enum class Type : uint8_t { Null, Bool, Number, String, Array, Object };

  Json() = default;
  Json(bool b) : type_(Type::Bool), bool_(b) {}
  Json(double d) : type_(Type::Number), num_(d) {}
  Json(int v) : type_(Type::Number), num_(v) {}
  Json(int64_t v) : type_(Type::Number), num_(static_cast<double>(v)) {}
  Json(uint64_t v) : type_(Type::Number), num_(static_cast<double>(v)) {}
  Json(uint32_t v) : type_(Type::Number), num_(v) {}
  Json(const char* s) : type_(Type::String), str_(s) {}
  Json(std::string s) : type_(Type::String), str_(std::move(s)) {}
  static Json array() { Json j; j.type_ = Type::Array; return j; }
  static Json object() { Json j; j.type_ = Type::Object; return j; }

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::Null; }
  bool boolean(bool fallback = false) const { return type_ == Type::Bool ? bool_ : fallback; }
  double number(double fallback = 0) const { return type_ == Type::Number ? num_ : fallback; }
  uint64_t u64(uint64_t fallback = 0) const;
  const std::string& str() const;  // "" unless a string

  // Arrays.
  void push(Json v) { items_.push_back(std::move(v)); }
  size_t size() const { return type_ == Type::Object ? members_.size() : items_.size(); }
  const Json& at(size_t i) const;
  // Objects.
  void set(const std::string& key, Json v);
  const Json& get(const std::string& key) const;  // a null Json when absent
  bool has(const std::string& key) const;
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }

  std::string dump() const;   // compact, UTF-8 passed through, control characters escaped
  static bool parse(const std::string& text, Json* out, std::string* error);

 private:
  void dump_to(std::string& out) const;
  Type type_ = Type::Null;
  bool bool_ = false;
  double num_ = 0;
  std::string str_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace gltape::conformance
