#include "shader/glsl_preprocess.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

namespace sgl::glsl {
namespace {

struct PPToken {
  enum Kind { kIdent, kNumber, kPunct, kSpace } kind;
  std::string text;
};

struct Macro {
  bool function = false;
  std::vector<std::string> params;
  std::vector<PPToken> body;
};

std::vector<PPToken> pp_tokenize(const std::string& s) {
  std::vector<PPToken> out;
  size_t i = 0;
  while (i < s.size()) {
    unsigned char c = s[i];
    if (std::isspace(c)) {
      size_t j = i;
      while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      out.push_back({PPToken::kSpace, " "});
      i = j;
    } else if (std::isalpha(c) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
      out.push_back({PPToken::kIdent, s.substr(i, j - i)});
      i = j;
    } else if (std::isdigit(c) ||
               (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      size_t j = i;
      while (j < s.size()) {
        unsigned char d = s[j];
        if (std::isalnum(d) || d == '.' || d == '_') {
          ++j;
        } else if ((d == '+' || d == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E') &&
                   !(s[i] == '0' && j > i + 1 && (s[i + 1] == 'x' || s[i + 1] == 'X'))) {
          ++j;
        } else {
          break;
        }
      }
      out.push_back({PPToken::kNumber, s.substr(i, j - i)});
      i = j;
    } else {
      static const char* const kTwo[] = {"<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^", "++",
                                         "--", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "##"};
      std::string p(1, char(c));
      for (const char* t : kTwo)
        if (s.compare(i, 2, t) == 0) p = t;
      out.push_back({PPToken::kPunct, p});
      i += p.size();
    }
  }
  return out;
}

std::string join(const std::vector<PPToken>& t, size_t from = 0) {
  std::string s;
  for (size_t i = from; i < t.size(); ++i) s += t[i].text;
  return s;
}

class Preprocessor {
 public:
  Preprocessor(const char* stage) : stage_(stage) {}
  Preprocessed run(const std::string& source);

 private:
  void error(int line, const std::string& msg) {
    out_.ok = false;
    out_.log += "0:" + std::to_string(line) + "(1): preprocessor error: " + msg + "\n";
  }
  void warning(int line, const std::string& msg) {
    out_.log += "0:" + std::to_string(line) + "(1): preprocessor warning: " + msg + "\n";
  }
  std::vector<PPToken> expand(const std::vector<PPToken>& in, std::set<std::string>& disabled, int line);
  bool eval_if(const std::vector<PPToken>& toks, size_t from, int line);
  void directive(const std::string& text, int line, bool first_token);

  const char* stage_;
  Preprocessed out_;
  std::map<std::string, Macro> macros_;
  struct Cond {
    bool active;  // this group is being emitted
    bool taken;   // some group of this #if was taken
    bool parent;  // the enclosing groups are active
    bool seen_else;
  };
  std::vector<Cond> conds_;
  int line_offset_ = 0;  // #line: reported = physical + offset
  int cur_line_ = 0;
  bool seen_code_ = false;
  bool active() const { return conds_.empty() || conds_.back().active; }
};

std::vector<PPToken> Preprocessor::expand(const std::vector<PPToken>& in, std::set<std::string>& disabled, int line) {
  std::vector<PPToken> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const PPToken& t = in[i];
    if (t.kind != PPToken::kIdent) {
      out.push_back(t);
      continue;
    }
    if (t.text == "__LINE__") {
      out.push_back({PPToken::kNumber, std::to_string(line)});
      continue;
    }
    if (t.text == "__FILE__") {
      out.push_back({PPToken::kNumber, "0"});
      continue;
    }
    if (t.text == "__VERSION__") {
      out.push_back({PPToken::kNumber, std::to_string(out_.version)});
      continue;
    }
    auto it = macros_.find(t.text);
    if (it == macros_.end() || disabled.count(t.text)) {
      out.push_back(t);
      continue;
    }
    const Macro& m = it->second;
    if (!m.function) {
      disabled.insert(t.text);
      std::vector<PPToken> r = expand(m.body, disabled, line);
      disabled.erase(t.text);
      out.insert(out.end(), r.begin(), r.end());
      continue;
    }
    size_t j = i + 1;
    while (j < in.size() && in[j].kind == PPToken::kSpace) ++j;
    if (j >= in.size() || in[j].text != "(") {  // a function-like macro's name alone is no call
      out.push_back(t);
      continue;
    }
    std::vector<std::vector<PPToken>> args(1);
    int depth = 0;
    size_t k = j + 1;
    for (; k < in.size(); ++k) {
      const std::string& x = in[k].text;
      if (in[k].kind == PPToken::kPunct && x == "(") ++depth;
      if (in[k].kind == PPToken::kPunct && x == ")") {
        if (depth == 0) break;
        --depth;
      }
      if (in[k].kind == PPToken::kPunct && x == "," && depth == 0) {
        args.emplace_back();
        continue;
      }
      args.back().push_back(in[k]);
    }
    if (k >= in.size()) {
      error(line, "unterminated argument list of macro `" + t.text + "'");
      return out;
    }
    if (m.params.empty() && args.size() == 1 && join(args[0]).find_first_not_of(' ') == std::string::npos) args.clear();
    if (args.size() != m.params.size()) {
      error(line, "macro `" + t.text + "' expects " + std::to_string(m.params.size()) + " arguments, got " +
                      std::to_string(args.size()));
      return out;
    }
    std::vector<PPToken> body;
    for (const PPToken& b : m.body) {
      bool replaced = false;
      if (b.kind == PPToken::kIdent)
        for (size_t p = 0; p < m.params.size(); ++p)
          if (m.params[p] == b.text) {
            std::vector<PPToken> a = expand(args[p], disabled, line);
            body.insert(body.end(), a.begin(), a.end());
            replaced = true;
            break;
          }
      if (!replaced) body.push_back(b);
    }
    disabled.insert(t.text);
    std::vector<PPToken> r = expand(body, disabled, line);
    disabled.erase(t.text);
    out.insert(out.end(), r.begin(), r.end());
    i = k;
  }
  return out;
}

// #if expressions: integer C arithmetic over the expanded tokens.
struct IfParser {
  std::vector<PPToken> t;
  size_t p = 0;
  bool bad = false;
  const std::string& peek() {
    static const std::string kEnd;
    return p < t.size() ? t[p].text : kEnd;
  }
  bool eat(const char* s) {
    if (peek() == s) {
      ++p;
      return true;
    }
    return false;
  }
  long long primary() {
    if (eat("(")) {
      long long v = expr(0);
      if (!eat(")")) bad = true;
      return v;
    }
    if (eat("-")) return -primary();
    if (eat("+")) return primary();
    if (eat("!")) return !primary();
    if (eat("~")) return ~primary();
    if (p >= t.size()) {
      bad = true;
      return 0;
    }
    const PPToken& x = t[p++];
    if (x.kind == PPToken::kNumber) return std::strtoll(x.text.c_str(), nullptr, 0);
    if (x.kind == PPToken::kIdent) return 0;  // an undefined name
    bad = true;
    return 0;
  }
  static int prec(const std::string& op) {
    static const std::map<std::string, int> kPrec = {{"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4},  {"&", 5},  {"==", 6},
                                                     {"!=", 6}, {"<", 7},  {">", 7}, {"<=", 7}, {">=", 7}, {"<<", 8},
                                                     {">>", 8}, {"+", 9},  {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
    auto it = kPrec.find(op);
    return it == kPrec.end() ? -1 : it->second;
  }
  long long expr(int min_prec) {
    long long l = primary();
    for (;;) {
      std::string op = peek();
      int pr = prec(op);
      if (pr < 0 || pr <= min_prec - 1 || pr < min_prec) break;
      ++p;
      long long r = expr(pr + 1);
      if (op == "||") l = l || r;
      else if (op == "&&") l = l && r;
      else if (op == "|") l |= r;
      else if (op == "^") l ^= r;
      else if (op == "&") l &= r;
      else if (op == "==") l = l == r;
      else if (op == "!=") l = l != r;
      else if (op == "<") l = l < r;
      else if (op == ">") l = l > r;
      else if (op == "<=") l = l <= r;
      else if (op == ">=") l = l >= r;
      else if (op == "<<") l = r >= 0 && r < 63 ? l << r : 0;
      else if (op == ">>") l = r >= 0 && r < 63 ? l >> r : 0;
      else if (op == "+") l += r;
      else if (op == "-") l -= r;
      else if (op == "*") l *= r;
      else if (r == 0) bad = true;
      else if (op == "/") l /= r;
      else l %= r;
    }
    return l;
  }
};

bool Preprocessor::eval_if(const std::vector<PPToken>& toks, size_t from, int line) {
  std::vector<PPToken> pre;  // defined X / defined(X) replaced before expansion
  for (size_t i = from; i < toks.size(); ++i) {
    if (toks[i].kind == PPToken::kIdent && toks[i].text == "defined") {
      size_t j = i + 1;
      while (j < toks.size() && toks[j].kind == PPToken::kSpace) ++j;
      bool paren = j < toks.size() && toks[j].text == "(";
      if (paren) {
        ++j;
        while (j < toks.size() && toks[j].kind == PPToken::kSpace) ++j;
      }
      if (j >= toks.size() || toks[j].kind != PPToken::kIdent) {
        error(line, "`defined' without a macro name");
        return false;
      }
      bool d = macros_.count(toks[j].text) || toks[j].text == "__LINE__" || toks[j].text == "__FILE__" ||
               toks[j].text == "__VERSION__";
      if (paren) {
        ++j;
        while (j < toks.size() && toks[j].kind == PPToken::kSpace) ++j;
        if (j >= toks.size() || toks[j].text != ")") {
          error(line, "missing `)' after `defined'");
          return false;
        }
      }
      pre.push_back({PPToken::kNumber, d ? "1" : "0"});
      i = j;
    } else {
      pre.push_back(toks[i]);
    }
  }
  std::set<std::string> disabled;
  IfParser ip;
  for (const PPToken& t : expand(pre, disabled, line))
    if (t.kind != PPToken::kSpace) ip.t.push_back(t);
  if (ip.t.empty()) {
    error(line, "#if with no expression");
    return false;
  }
  long long v = ip.expr(0);
  if (ip.bad || ip.p != ip.t.size()) {
    error(line, "syntax error in #if expression");
    return false;
  }
  return v != 0;
}

void Preprocessor::directive(const std::string& text, int line, bool first_token) {
  std::vector<PPToken> toks;
  for (const PPToken& t : pp_tokenize(text.substr(text.find('#') + 1))) toks.push_back(t);
  size_t i = 0;
  auto skip_space = [&]() {
    while (i < toks.size() && toks[i].kind == PPToken::kSpace) ++i;
  };
  skip_space();
  if (i >= toks.size()) return;  // the null directive
  const std::string name = toks[i++].text;
  skip_space();
  auto rest_words = [&]() {
    std::vector<std::string> w;
    for (size_t k = i; k < toks.size(); ++k)
      if (toks[k].kind != PPToken::kSpace) w.push_back(toks[k].text);
    return w;
  };
  // conditionals are processed even inside skipped groups
  if (name == "if" || name == "ifdef" || name == "ifndef") {
    bool parent = active();
    bool v = false;
    if (parent) {
      if (name == "if") {
        v = eval_if(toks, i, line);
      } else {
        auto w = rest_words();
        if (w.empty()) {
          error(line, "#" + name + " without a macro name");
        } else {
          v = macros_.count(w[0]) > 0;
          if (name == "ifndef") v = !v;
        }
      }
    }
    conds_.push_back({parent && v, v, parent, false});
    return;
  }
  if (name == "elif" || name == "else" || name == "endif") {
    if (conds_.empty()) {
      error(line, "#" + name + " without #if");
      return;
    }
    Cond& c = conds_.back();
    if (name == "endif") {
      conds_.pop_back();
      return;
    }
    if (c.seen_else) {
      error(line, "#" + name + " after #else");
      return;
    }
    if (name == "else") {
      c.seen_else = true;
      c.active = c.parent && !c.taken;
      c.taken = true;
    } else {
      bool v = c.parent && !c.taken && eval_if(toks, i, line);
      c.active = v;
      c.taken = c.taken || v;
    }
    return;
  }
  if (!active()) return;
  if (name == "version") {
    auto w = rest_words();
    if (!first_token) {
      error(line, "#version must occur before any other statement in the program");
      return;
    }
    int v = w.empty() ? 0 : std::atoi(w[0].c_str());
    if (v != 110 && v != 120 && v != 130) {
      error(line, "GLSL " + std::to_string(v / 100) + "." + std::to_string(v % 100 < 10 ? v % 100 * 10 : v % 100) +
                      " is not supported. Supported versions are: 1.10, 1.20, and 1.30");
      return;
    }
    out_.version = v;
    return;
  }
  if (name == "define") {
    if (i >= toks.size() || toks[i].kind != PPToken::kIdent) {
      error(line, "#define without a macro name");
      return;
    }
    std::string mname = toks[i++].text;
    if (mname.compare(0, 3, "GL_") == 0) {
      error(line, "macro names starting with \"GL_\" are reserved");
      return;
    }
    if (mname.find("__") != std::string::npos) {
      error(line, "macro names containing \"__\" are reserved");
      return;
    }
    Macro m;
    if (i < toks.size() && toks[i].text == "(") {  // no space: function-like
      m.function = true;
      ++i;
      for (;;) {
        skip_space();
        if (i < toks.size() && toks[i].text == ")") {
          ++i;
          break;
        }
        if (i >= toks.size() || toks[i].kind != PPToken::kIdent) {
          error(line, "bad parameter list of macro `" + mname + "'");
          return;
        }
        m.params.push_back(toks[i++].text);
        skip_space();
        if (i < toks.size() && toks[i].text == ",") ++i;
      }
    }
    skip_space();
    m.body.assign(toks.begin() + long(i), toks.end());
    while (!m.body.empty() && m.body.back().kind == PPToken::kSpace) m.body.pop_back();
    macros_[mname] = m;
    return;
  }
  if (name == "undef") {
    auto w = rest_words();
    if (w.empty()) error(line, "#undef without a macro name");
    else macros_.erase(w[0]);
    return;
  }
  if (name == "error") {
    error(line, "#error " + join(toks, i));
    return;
  }
  if (name == "pragma") return;  // optimize, debug, STDGL: no effect here
  if (name == "extension") {
    auto w = rest_words();
    if (w.size() != 3 || w[1] != ":") {
      error(line, "#extension expects `name : behavior'");
      return;
    }
    const std::string& ext = w[0];
    const std::string& beh = w[2];
    if (beh != "require" && beh != "enable" && beh != "warn" && beh != "disable") {
      error(line, "unknown extension behavior `" + beh + "'");
      return;
    }
    if (ext == "all") {
      if (beh == "require" || beh == "enable") error(line, "cannot " + beh + " `all' extensions");
      return;
    }
    if (ext == "GL_EXT_gpu_shader4") {
      out_.gpu_shader4 = beh != "disable";
      return;
    }
    if (beh == "require") error(line, "extension `" + ext + "' unsupported in " + stage_ + " shader");
    else if (beh != "disable") warning(line, "extension `" + ext + "' unsupported in " + stage_ + " shader");
    return;
  }
  if (name == "line") {
    std::set<std::string> disabled;
    std::vector<std::string> w;
    for (const PPToken& t : expand(std::vector<PPToken>(toks.begin() + long(i), toks.end()), disabled, line))
      if (t.kind != PPToken::kSpace) w.push_back(t.text);
    if (w.empty()) {
      error(line, "#line without a line number");
      return;
    }
    // the next line has number w[0]
    line_offset_ = std::atoi(w[0].c_str()) - (cur_line_ + 1);
    return;
  }
  error(line, "invalid directive `#" + name + "'");
}

Preprocessed Preprocessor::run(const std::string& src) {
  // comments out (newlines kept), continuation lines joined (a blank line kept in their place)
  std::string s;
  s.reserve(src.size());
  int pending_newlines = 0;
  for (size_t i = 0; i < src.size(); ++i) {
    char c = src[i];
    if (c == '\\' && i + 1 < src.size() && (src[i + 1] == '\n' || src[i + 1] == '\r')) {
      ++i;
      if (src[i] == '\r' && i + 1 < src.size() && src[i + 1] == '\n') ++i;
      ++pending_newlines;
      continue;
    }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      while (i < src.size() && src[i] != '\n') ++i;
      --i;
      continue;
    }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') {
      size_t e = src.find("*/", i + 2);
      if (e == std::string::npos) {
        error(1 + int(std::count(src.begin(), src.begin() + long(i), '\n')), "unterminated comment");
        e = src.size() - 2;
      }
      s += ' ';
      for (size_t k = i; k < e; ++k)
        if (src[k] == '\n') s += '\n';
      i = e + 1;
      continue;
    }
    if (c == '\r') continue;
    s += c;
    if (c == '\n') {
      s.append(size_t(pending_newlines), '\n');
      pending_newlines = 0;
    }
  }
  size_t pos = 0;
  cur_line_ = 0;
  while (pos <= s.size()) {
    size_t e = s.find('\n', pos);
    if (e == std::string::npos) e = s.size();
    std::string text = s.substr(pos, e - pos);
    ++cur_line_;
    int line = cur_line_ + line_offset_;
    size_t first = text.find_first_not_of(" \t\f\v");
    if (first != std::string::npos && text[first] == '#') {
      directive(text, line, !seen_code_);
      seen_code_ = true;
      out_.lines.push_back({line, ""});
    } else {
      if (first != std::string::npos) seen_code_ = true;
      if (active() && first != std::string::npos) {
        std::set<std::string> disabled;
        out_.lines.push_back({line, join(expand(pp_tokenize(text), disabled, line))});
      } else {
        out_.lines.push_back({line, ""});
      }
    }
    pos = e + 1;
  }
  if (!conds_.empty()) error(cur_line_ + line_offset_, "unterminated #if");
  return out_;
}

}  // namespace

Preprocessed preprocess_glsl(const std::string& source, const char* stage_name) {
  Preprocessor p(stage_name);
  return p.run(source);
}

}  // namespace sgl::glsl
