// The GLSL front end after the preprocessor: lexer, recursive-descent
// parser and type checker in one pass (GLSL 1.10/1.20 chapters 4-6), the
// built-in declarations parsed first from a prelude written in GLSL.
// Errors stop the compilation at the first one: "0:LINE(COL): error: ...".
#include <cctype>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "shader/glsl.h"
#include "shader/glsl_builtins.h"
#include "shader/glsl_preprocess.h"

namespace sgl::glsl {

int Type::element_size() const {
  if (base == Base::kStruct) return st ? st->size : 0;
  if (base == Base::kVoid) return 0;
  return rows * cols;
}

Type scalar_type(Base b) {
  Type t;
  t.base = b;
  return t;
}
Type vector_type(Base b, int n) {
  Type t;
  t.base = b;
  t.rows = uint8_t(n);
  return t;
}
Type matrix_type(int cols, int rows) {
  Type t;
  t.base = Base::kFloat;
  t.rows = uint8_t(rows);
  t.cols = uint8_t(cols);
  return t;
}

std::string type_name(const Type& t) {
  std::string s;
  switch (t.base) {
    case Base::kVoid: s = "void"; break;
    case Base::kStruct: s = t.st ? t.st->name : "struct"; break;
    case Base::kSampler:
      switch (t.sampler) {
        case GL_SAMPLER_1D: s = "sampler1D"; break;
        case GL_SAMPLER_2D: s = "sampler2D"; break;
        case GL_SAMPLER_3D: s = "sampler3D"; break;
        case GL_SAMPLER_CUBE: s = "samplerCube"; break;
        case GL_SAMPLER_1D_SHADOW: s = "sampler1DShadow"; break;
        default: s = "sampler2DShadow"; break;
      }
      break;
    default: {
      const char* scalar = t.base == Base::kFloat ? "float" : t.base == Base::kInt ? "int" : "bool";
      const char* prefix = t.base == Base::kFloat ? "vec" : t.base == Base::kInt ? "ivec" : "bvec";
      if (t.cols > 1) {
        s = t.cols == t.rows ? "mat" + std::to_string(t.cols)
                             : "mat" + std::to_string(t.cols) + "x" + std::to_string(t.rows);
      } else if (t.rows > 1) {
        s = prefix + std::to_string(t.rows);
      } else {
        s = scalar;
      }
    }
  }
  if (t.array > 0) s += "[" + std::to_string(t.array) + "]";
  return s;
}

GLenum type_gl_enum(const Type& t) {
  switch (t.base) {
    case Base::kSampler: return t.sampler;
    case Base::kFloat:
      if (t.cols > 1) {
        static const GLenum kMat[3][3] = {{GL_FLOAT_MAT2, GL_FLOAT_MAT2x3, GL_FLOAT_MAT2x4},
                                          {GL_FLOAT_MAT3x2, GL_FLOAT_MAT3, GL_FLOAT_MAT3x4},
                                          {GL_FLOAT_MAT4x2, GL_FLOAT_MAT4x3, GL_FLOAT_MAT4}};
        return kMat[t.cols - 2][t.rows - 2];
      }
      return t.rows == 1 ? GL_FLOAT : GLenum(GL_FLOAT_VEC2 + t.rows - 2);
    case Base::kInt: return t.rows == 1 ? GL_INT : GLenum(GL_INT_VEC2 + t.rows - 2);
    case Base::kBool: return t.rows == 1 ? GL_BOOL : GLenum(GL_BOOL_VEC2 + t.rows - 2);
    default: return 0;
  }
}

void eval_constant(const Expr* e, float* out);  // glsl_exec.cpp

namespace {

struct CompileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Tok : uint8_t { kIdent, kInt, kFloat, kBool, kPunct, kEnd };

struct Token {
  Tok kind;
  std::string text;
  int line, col;
  double num = 0;
};

const std::set<std::string>& reserved_words() {
  static const std::set<std::string> k = {"asm",           "class",         "union",
                                          "enum",          "typedef",       "template",
                                          "this",          "packed",        "goto",
                                          "switch",        "default",       "inline",
                                          "noinline",      "volatile",      "public",
                                          "static",        "extern",        "external",
                                          "interface",     "long",          "short",
                                          "double",        "half",          "fixed",
                                          "unsigned",      "input",         "output",
                                          "hvec2",         "hvec3",         "hvec4",
                                          "dvec2",         "dvec3",         "dvec4",
                                          "fvec2",         "fvec3",         "fvec4",
                                          "sampler2DRect", "sampler3DRect", "sampler2DRectShadow",
                                          "sizeof",        "cast",          "namespace",
                                          "using",         "lowp",          "mediump",
                                          "highp",         "precision",     "case"};
  return k;
}

class Parser {
 public:
  Parser(Unit* u, int version) : u_(u), version_(version) { scopes_.emplace_back(); }

  void lex(const std::vector<SourceLine>& lines);
  void parse_unit(bool builtin);
  std::string warnings;

 private:
  struct Symbol {
    Variable* var = nullptr;
    std::vector<Function*> fns;
    StructType* st = nullptr;
  };

  // ---- tokens
  const Token& peek(int k = 0) const { return toks_[std::min(p_ + size_t(k), toks_.size() - 1)]; }
  bool is(const char* s, int k = 0) const {
    const Token& t = peek(k);
    return (t.kind == Tok::kPunct || t.kind == Tok::kIdent) && t.text == s;
  }
  bool accept(const char* s) {
    if (is(s)) {
      ++p_;
      return true;
    }
    return false;
  }
  [[noreturn]] void fail(const Token& t, const std::string& msg) {
    throw CompileError("0:" + std::to_string(t.line) + "(" + std::to_string(t.col) + "): error: " + msg);
  }
  [[noreturn]] void fail_line(int line, const std::string& msg) {
    throw CompileError("0:" + std::to_string(line) + "(1): error: " + msg);
  }
  void expect(const char* s) {
    if (!accept(s)) {
      const Token& t = peek();
      fail(t, std::string("syntax error, unexpected ") + (t.kind == Tok::kEnd ? "end of file" : "`" + t.text + "'") +
                  ", expecting `" + s + "'");
    }
  }
  std::string ident() {
    const Token& t = peek();
    if (t.kind != Tok::kIdent || is_type_word(t.text) || is_keyword(t.text))
      fail(t, "syntax error, unexpected " + (t.kind == Tok::kEnd ? std::string("end of file") : "`" + t.text + "'") +
                  ", expecting an identifier");
    ++p_;
    return t.text;
  }

  // ---- symbols
  Symbol* lookup(const std::string& name) {
    for (size_t i = scopes_.size(); i-- > 0;) {
      auto it = scopes_[i].find(name);
      if (it != scopes_[i].end()) return &it->second;
    }
    return nullptr;
  }
  bool is_keyword(const std::string& s) const {
    static const std::set<std::string> k = {"attribute", "const",  "uniform", "varying", "centroid", "break",
                                            "continue",  "do",     "for",     "while",   "if",       "else",
                                            "in",        "out",    "inout",   "true",    "false",    "invariant",
                                            "discard",   "return", "struct"};
    return k.count(s) > 0;
  }
  bool is_type_word(const std::string& s) const {
    static const std::set<std::string> k = {
        "void",           "float",     "int",       "bool",      "vec2",        "vec3",
        "vec4",           "ivec2",     "ivec3",     "ivec4",     "bvec2",       "bvec3",
        "bvec4",          "mat2",      "mat3",      "mat4",      "mat2x2",      "mat2x3",
        "mat2x4",         "mat3x2",    "mat3x3",    "mat3x4",    "mat4x2",      "mat4x3",
        "mat4x4",         "sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler1DShadow",
        "sampler2DShadow"};
    return k.count(s) > 0;
  }
  bool starts_type() {
    const Token& t = peek();
    if (t.kind != Tok::kIdent) return false;
    if (is_type_word(t.text) || t.text == "struct") return true;
    Symbol* s = lookup(t.text);
    return s && s->st;
  }
  Type parse_type();
  Type parse_struct();
  int parse_array_size();

  // ---- declarations
  Variable* declare_var(const Token& at, const std::string& name, const Type& t, Qualifier q, bool global);
  void parse_declaration_rest(const Type& t, Qualifier q, const Token& at, bool global, std::vector<Stmt*>* out);
  void parse_function(const Type& ret, const std::string& name, const Token& at);
  Stmt* parse_statement();
  Stmt* parse_block(bool new_scope);
  Stmt* parse_simple_decl_or_expr();

  // ---- expressions
  Expr* mk(ExprOp op, const Type& t, int line) {
    u_->exprs.push_back(std::make_unique<Expr>());
    Expr* e = u_->exprs.back().get();
    e->op = op;
    e->type = t;
    e->line = line;
    return e;
  }
  Stmt* mks(StmtOp op, int line) {
    u_->stmts.push_back(std::make_unique<Stmt>());
    Stmt* s = u_->stmts.back().get();
    s->op = op;
    s->line = line;
    return s;
  }
  Expr* fold(Expr* e) {
    bool all = true;
    for (Expr* a : e->args) all = all && a->constant;
    if (!all || e->type.base == Base::kSampler) return e;
    switch (e->op) {
      case ExprOp::kAssign:
      case ExprOp::kAddAssign:
      case ExprOp::kSubAssign:
      case ExprOp::kMulAssign:
      case ExprOp::kDivAssign:
      case ExprOp::kPreInc:
      case ExprOp::kPreDec:
      case ExprOp::kPostInc:
      case ExprOp::kPostDec:
      case ExprOp::kCall:
      case ExprOp::kVar: return e;
      case ExprOp::kBuiltin:
        if (!builtin_is_pure(e->builtin)) return e;
        break;
      default: break;
    }
    e->value.assign(size_t(e->type.size()), 0.0f);
    eval_constant(e, e->value.data());
    e->constant = true;
    return e;
  }
  Expr* convert(Expr* e, const Type& to, const Token& at, const char* what);
  bool can_convert(const Type& from, const Type& to) const {
    if (from == to) return true;
    if (version_ < 120) return false;
    return from.base == Base::kInt && to.base == Base::kFloat && from.rows == to.rows && from.cols == to.cols &&
           from.array == to.array;
  }
  Expr* to_float(Expr* e) {
    if (e->type.base != Base::kInt || version_ < 120 || e->type.array) return e;
    Type t = e->type;
    t.base = Base::kFloat;
    Expr* c = mk(ExprOp::kConstruct, t, e->line);
    c->args.push_back(e);
    return fold(c);
  }
  void check_lvalue(Expr* e, const Token& at, const char* what);
  Expr* expression();
  Expr* assignment();
  Expr* conditional();
  Expr* binary(int prec);
  Expr* unary();
  Expr* postfix();
  Expr* primary();
  Expr* make_binary(const std::string& op, Expr* l, Expr* r, const Token& at);
  Expr* call(const std::string& name, const Token& at, const Type* ctor);
  Expr* construct(const Type& t, std::vector<Expr*> args, const Token& at);
  Expr* field(Expr* base, const std::string& name, const Token& at);

  Unit* u_;
  int version_;
  bool decl_flat_ = false;  // the global declaration being parsed is `flat'
  std::vector<Token> toks_;
  size_t p_ = 0;
  std::vector<std::map<std::string, Symbol>> scopes_;
  Function* fn_ = nullptr;
  int loops_ = 0;
  int switches_ = 0;  // enclosing switch statements (break leaves the innermost)
  bool builtin_ = false;
};

void Parser::lex(const std::vector<SourceLine>& lines) {
  toks_.clear();
  p_ = 0;
  for (const SourceLine& sl : lines) {
    const std::string& s = sl.text;
    size_t i = 0;
    while (i < s.size()) {
      unsigned char c = s[i];
      int col = int(i) + 1;
      if (std::isspace(c)) {
        ++i;
        continue;
      }
      if (std::isalpha(c) || c == '_') {
        size_t j = i;
        while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
        std::string w = s.substr(i, j - i);
        Token t{Tok::kIdent, w, sl.line, col};
        if (w == "true" || w == "false") {
          t.kind = Tok::kBool;
          t.num = w == "true";
        }
        toks_.push_back(t);
        i = j;
        continue;
      }
      if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
        size_t j = i;
        bool is_float = false;
        if (c == '0' && j + 1 < s.size() && (s[j + 1] == 'x' || s[j + 1] == 'X')) {
          j += 2;
          while (j < s.size() && std::isxdigit(static_cast<unsigned char>(s[j]))) ++j;
        } else {
          while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
          if (j < s.size() && s[j] == '.') {
            is_float = true;
            ++j;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
          }
          if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
            size_t k = j + 1;
            if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
            if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
              is_float = true;
              j = k;
              while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
            }
          }
        }
        std::string num = s.substr(i, j - i);
        Token t{is_float ? Tok::kFloat : Tok::kInt, num, sl.line, col};
        if (is_float) {
          t.num = std::strtof(num.c_str(), nullptr);
          if (j < s.size() && (s[j] == 'f' || s[j] == 'F')) {
            if (version_ < 120) fail(t, "float suffix `f' requires GLSL 1.20");
            ++j;
          }
        } else {
          bool octal = num.size() > 1 && num[0] == '0' && num[1] != 'x' && num[1] != 'X';
          if (octal && num.find_first_of("89") != std::string::npos) fail(t, "invalid octal number `" + num + "'");
          t.num = double(std::strtoll(num.c_str(), nullptr, 0));
        }
        if (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_'))
          fail(t, "invalid number `" + s.substr(i, j + 1 - i) + "'");
        toks_.push_back(t);
        i = j;
        continue;
      }
      static const char* const kPunct[] = {"<<=", ">>=", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^",
                                           "++",  "--",  "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="};
      std::string p(1, char(c));
      for (const char* k : kPunct)
        if (s.compare(i, std::char_traits<char>::length(k), k) == 0) {
          p = k;
          break;
        }
      if (std::string("+-*/%<>=!&|^~?:;,.()[]{}").find(char(c)) == std::string::npos)
        fail(Token{Tok::kPunct, p, sl.line, col}, std::string("invalid character `") + char(c) + "'");
      toks_.push_back(Token{Tok::kPunct, p, sl.line, col});
      i += p.size();
    }
  }
  int last = lines.empty() ? 1 : lines.back().line;
  toks_.push_back(Token{Tok::kEnd, "", last, 1});
}

int Parser::parse_array_size() {
  const Token& at = peek();
  Expr* e = conditional();
  if (!e->constant || e->type != scalar_type(Base::kInt)) fail(at, "array size must be a constant integer expression");
  int n = int(e->value[0]);
  if (n <= 0) fail(at, "array size must be greater than zero");
  expect("]");
  return n;
}

Type Parser::parse_struct() {
  const Token& at = peek();
  expect("struct");
  std::string name;
  if (peek().kind == Tok::kIdent && !is("{")) name = ident();
  if (!name.empty() && name.compare(0, 3, "gl_") == 0 && !builtin_)
    fail(at, "identifier `" + name + "' uses reserved `gl_' prefix");
  expect("{");
  u_->structs.push_back(std::make_unique<StructType>());
  StructType* st = u_->structs.back().get();
  st->name = name.empty() ? "#anon_struct" : name;
  while (!accept("}")) {
    if (is("const") || is("uniform") || is("varying") || is("attribute"))
      fail(peek(), "qualifiers are not allowed on struct members");
    Type ft = parse_type();
    if (ft.base == Base::kVoid) fail(peek(), "struct member of type void");
    if (ft.base == Base::kSampler) fail(peek(), "samplers are not allowed in structs here");
    do {
      const Token& ft_at = peek();
      std::string fname = ident();
      Type t = ft;
      if (accept("[")) t.array = parse_array_size();
      for (const StructField& f : st->fields)
        if (f.name == fname) fail(ft_at, "duplicate struct member `" + fname + "'");
      st->fields.push_back({fname, t, st->size});
      st->size += t.size();
    } while (accept(","));
    expect(";");
  }
  if (st->fields.empty()) fail(at, "empty struct");
  if (!name.empty()) {
    auto& scope = scopes_.back();
    if (scope.count(name)) fail(at, "`" + name + "' redeclared");
    scope[name].st = st;
  }
  Type t;
  t.base = Base::kStruct;
  t.st = st;
  return t;
}

Type Parser::parse_type() {
  if (is("struct")) return parse_struct();
  const Token& t = peek();
  if (t.kind != Tok::kIdent) fail(t, "syntax error, expecting a type");
  const std::string& w = t.text;
  Type r;
  if (w == "void") r.base = Base::kVoid;
  else if (w == "float") r = scalar_type(Base::kFloat);
  else if (w == "int") r = scalar_type(Base::kInt);
  else if (w == "bool") r = scalar_type(Base::kBool);
  else if (w.size() == 4 && w.compare(0, 3, "vec") == 0) r = vector_type(Base::kFloat, w[3] - '0');
  else if (w.size() == 5 && w.compare(0, 4, "ivec") == 0) r = vector_type(Base::kInt, w[4] - '0');
  else if (w.size() == 5 && w.compare(0, 4, "bvec") == 0) r = vector_type(Base::kBool, w[4] - '0');
  else if (w.size() == 4 && w.compare(0, 3, "mat") == 0) r = matrix_type(w[3] - '0', w[3] - '0');
  else if (w.size() == 6 && w.compare(0, 3, "mat") == 0 && w[4] == 'x') {
    if (version_ < 120) fail(t, "`" + w + "' requires GLSL 1.20");
    r = matrix_type(w[3] - '0', w[5] - '0');
  } else if (w.compare(0, 7, "sampler") == 0 && is_type_word(w)) {
    r.base = Base::kSampler;
    r.sampler = w == "sampler1D"         ? GL_SAMPLER_1D
                : w == "sampler2D"       ? GL_SAMPLER_2D
                : w == "sampler3D"       ? GL_SAMPLER_3D
                : w == "samplerCube"     ? GL_SAMPLER_CUBE
                : w == "sampler1DShadow" ? GL_SAMPLER_1D_SHADOW
                                         : GL_SAMPLER_2D_SHADOW;
  } else {
    Symbol* s = lookup(w);
    if (!s || !s->st) {
      if (reserved_words().count(w)) fail(t, "illegal use of reserved word `" + w + "'");
      fail(t, "syntax error, unexpected `" + w + "', expecting a type");
    }
    r.base = Base::kStruct;
    r.st = s->st;
  }
  ++p_;
  if (is("[")) {  // 1.20 array type: float[3]
    if (version_ < 120) fail(peek(), "array types require GLSL 1.20");
    ++p_;
    if (accept("]")) r.array = -1;  // sized by the initializer
    else r.array = parse_array_size();
  }
  return r;
}

Variable* Parser::declare_var(const Token& at, const std::string& name, const Type& t, Qualifier q, bool global) {
  if (name.compare(0, 3, "gl_") == 0 && !builtin_) {
    if (name == "gl_TexCoord" && global) {  // redeclaration with a size (GLSL 1.20 7.6)
      Symbol* s = lookup(name);
      if (s && s->var) {
        if (t.array > kMaxTextureCoords) fail(at, "gl_TexCoord redeclared larger than gl_MaxTextureCoords");
        return s->var;
      }
    }
    fail(at, "identifier `" + name + "' uses reserved `gl_' prefix");
  }
  if (name.find("__") != std::string::npos && !builtin_)
    warnings += "0:" + std::to_string(at.line) + "(" + std::to_string(at.col) + "): warning: identifier `" + name +
                "' uses reserved `__' string\n";
  if (reserved_words().count(name)) fail(at, "illegal use of reserved word `" + name + "'");
  auto& scope = scopes_.back();
  if (scope.count(name)) fail(at, "`" + name + "' redeclared");
  if (t.base == Base::kVoid) fail(at, "`" + name + "' declared as type void");
  u_->vars.push_back(std::make_unique<Variable>());
  Variable* v = u_->vars.back().get();
  v->name = name;
  v->type = t;
  v->qual = q;
  v->builtin = builtin_;
  v->flat = decl_flat_ && global;
  v->line = at.line;
  v->storage = q == Qualifier::kUniform ? Storage::kUniform : Storage::kMemory;
  v->read_only = q == Qualifier::kConst || q == Qualifier::kUniform || q == Qualifier::kAttribute ||
                 (q == Qualifier::kVarying && u_->stage == ShaderStage::kFragment);
  if (global) u_->globals.push_back(v);
  scope[name].var = v;
  return v;
}

Expr* Parser::convert(Expr* e, const Type& to, const Token& at, const char* what) {
  if (e->type == to) return e;
  if (can_convert(e->type, to)) {
    Expr* c = mk(ExprOp::kConstruct, to, e->line);
    c->args.push_back(e);
    return fold(c);
  }
  fail(at, std::string(what) + " of type " + type_name(e->type) + " cannot be assigned to variable of type " +
               type_name(to));
}

void Parser::parse_declaration_rest(const Type& base_type, Qualifier q, const Token& at0, bool global,
                                    std::vector<Stmt*>* out) {
  for (;;) {
    const Token& at = peek();
    std::string name = ident();
    Type t = base_type;
    if (accept("[")) {
      if (t.array) fail(at, "arrays of arrays are not allowed");
      if (accept("]")) t.array = -1;
      else t.array = parse_array_size();
    }
    // qualifier rules (GLSL 1.20 4.3)
    const bool float_only = q == Qualifier::kAttribute || q == Qualifier::kVarying;
    if (float_only && (t.base != Base::kFloat))
      fail(at, std::string(q == Qualifier::kAttribute ? "attribute" : "varying") + " `" + name +
                   "' must be of a float, vector or matrix type");
    if (q == Qualifier::kAttribute && t.array) fail(at, "attribute `" + name + "' cannot be an array");
    if (q == Qualifier::kOut && t.base != Base::kFloat)
      fail(at,
           "fragment output `" + name + "' must be of a float or vector type (softgl has no integer colour buffers)");
    if (q == Qualifier::kOut && (t.array || t.is_matrix()))
      fail(at, "fragment output `" + name + "' must be a float or a vector");
    if (q == Qualifier::kAttribute && u_->stage != ShaderStage::kVertex && !builtin_)
      fail(at, "`attribute' qualifier is not allowed in a fragment shader");
    if (t.base == Base::kSampler && q != Qualifier::kUniform)
      fail(at, "sampler `" + name + "' must be declared uniform");
    Expr* init = nullptr;
    const Token& init_at = peek();
    if (accept("=")) {
      if (q == Qualifier::kAttribute || q == Qualifier::kVarying || q == Qualifier::kOut)
        fail(init_at, "cannot initialize a" + std::string(q == Qualifier::kAttribute ? "n attribute"
                                                          : q == Qualifier::kOut     ? " fragment output"
                                                                                     : " varying"));
      if (q == Qualifier::kUniform && version_ < 120) fail(init_at, "cannot initialize uniforms in GLSL 1.10");
      init = assignment();
      if (t.array == -1) t.array = init->type.array;
      init = convert(init, t, init_at, "initializer");
      if ((q == Qualifier::kConst || q == Qualifier::kUniform) && !init->constant)
        fail(init_at, "initializer of " + std::string(q == Qualifier::kConst ? "const" : "uniform") + " variable `" +
                          name + "' must be a constant expression");
    } else if (q == Qualifier::kConst) {
      fail(at, "const declaration of `" + name + "' requires an initializer");
    }
    if (t.array == -1) fail(at, "array `" + name + "' needs a size");
    Variable* v = declare_var(at, name, t, q, global);
    if (init && init->constant && (q == Qualifier::kConst || q == Qualifier::kUniform)) v->const_value = init->value;
    if (init && q != Qualifier::kUniform) {
      Stmt* s = mks(StmtOp::kDecl, at.line);
      s->var = v;
      s->init_expr = init;
      if (global && q != Qualifier::kConst) u_->global_inits.push_back(s);
      if (out) out->push_back(s);
    }
    if (accept(",")) continue;
    if (!is(";")) {
      const Token& t2 = peek();
      fail(t2, "syntax error, unexpected " + (t2.kind == Tok::kEnd ? std::string("end of file") : "`" + t2.text + "'") +
                   ", expecting `,' or `;'");
    }
    ++p_;
    (void)at0;
    return;
  }
}

void Parser::parse_function(const Type& ret, const std::string& name, const Token& at) {
  expect("(");
  u_->functions.push_back(std::make_unique<Function>());
  Function* f = u_->functions.back().get();
  f->name = name;
  f->ret = ret;
  f->line = at.line;
  if (ret.array) fail(at, "functions cannot return arrays");
  scopes_.emplace_back();
  if (!(is("void") && is(")", 1)) && !is(")")) {
    do {
      Qualifier pq = Qualifier::kIn;
      bool is_const = accept("const");
      if (accept("in")) pq = Qualifier::kIn;
      else if (accept("out")) pq = Qualifier::kOut;
      else if (accept("inout")) pq = Qualifier::kInOut;
      if (is_const && pq != Qualifier::kIn) fail(peek(), "const parameters must be `in'");
      const Token& pat = peek();
      Type pt = parse_type();
      if (pt.base == Base::kVoid) fail(pat, "parameter of type void");
      std::string pname;
      if (peek().kind == Tok::kIdent && !is(",") && !is(")")) pname = ident();
      if (accept("[")) pt.array = parse_array_size();
      if (pname.empty()) pname = "#param" + std::to_string(f->params.size());
      Variable* v = declare_var(pat, pname, pt, is_const ? Qualifier::kConst : Qualifier::kNone, false);
      v->read_only = is_const;
      if (pt.base == Base::kSampler) {
        v->storage = Storage::kMemory;
        if (pq != Qualifier::kIn) fail(pat, "sampler parameters must be `in'");
      }
      f->params.push_back(v);
      f->param_qual.push_back(pq);
    } while (accept(","));
  } else if (is("void")) {
    ++p_;
  }
  expect(")");
  if (name == "main") {
    if (ret.base != Base::kVoid) fail(at, "main() must return void");
    if (!f->params.empty()) fail(at, "main() must not take any parameters");
  }
  // an earlier declaration with the same parameters
  Symbol& sym = scopes_.front()[name];
  if (sym.var || sym.st) fail(at, "`" + name + "' redeclared as a function");
  Function* prev = nullptr;
  for (Function* g : sym.fns) {
    bool same = g->params.size() == f->params.size();
    for (size_t i = 0; same && i < f->params.size(); ++i) same = g->params[i]->type == f->params[i]->type;
    if (same) prev = g;
  }
  if (prev && prev->ret != ret) fail(at, "function `" + name + "' redeclared with a different return type");
  if (prev)
    for (size_t i = 0; i < f->params.size(); ++i)
      if (prev->param_qual[i] != f->param_qual[i])
        fail(at, "function `" + name + "' redeclared with different parameter qualifiers");
  if (accept(";")) {
    scopes_.pop_back();
    if (!prev) sym.fns.push_back(f);
    return;
  }
  if (prev && prev->body) fail(at, "function `" + name + "' redefinition");
  Function* target = prev ? prev : f;
  if (!prev) sym.fns.push_back(f);
  target->params = f->params;
  target->line = at.line;
  fn_ = target;
  if (ret.base != Base::kVoid) {
    u_->vars.push_back(std::make_unique<Variable>());
    target->ret_var = u_->vars.back().get();
    target->ret_var->name = "#return";
    target->ret_var->type = ret;
  }
  if (!is("{")) fail(peek(), "syntax error, expecting `{' or `;'");
  target->body = parse_block(false);
  fn_ = nullptr;
  scopes_.pop_back();
}

Stmt* Parser::parse_block(bool new_scope) {
  const Token& at = peek();
  expect("{");
  if (new_scope) scopes_.emplace_back();
  Stmt* b = mks(StmtOp::kBlock, at.line);
  while (!accept("}")) {
    if (peek().kind == Tok::kEnd) fail(peek(), "syntax error, unexpected end of file, expecting `}'");
    b->list.push_back(parse_statement());
  }
  if (new_scope) scopes_.pop_back();
  return b;
}

Stmt* Parser::parse_simple_decl_or_expr() {
  const Token& at = peek();
  Qualifier q = Qualifier::kNone;
  if (is("attribute") || is("varying") || is("uniform"))
    fail(at, "`" + at.text + "' qualifier is not allowed in a function body");
  if (is("in") || is("out") || is("inout")) fail(at, "`" + at.text + "' qualifier is not allowed here");
  if (accept("const")) q = Qualifier::kConst;
  if (q == Qualifier::kConst || starts_type()) {
    // a constructor call starts an expression: vec4(...)
    bool ctor = q == Qualifier::kNone && !is("struct") && is("(", 1);
    if (!ctor) {
      Type t = parse_type();
      Stmt* b = mks(StmtOp::kBlock, at.line);
      if (accept(";")) return b;  // struct definition alone
      parse_declaration_rest(t, q, at, false, &b->list);
      return b;
    }
  }
  Stmt* s = mks(StmtOp::kExpr, at.line);
  s->expr = expression();
  expect(";");
  return s;
}

Stmt* Parser::parse_statement() {
  const Token& at = peek();
  if (is("{")) return parse_block(true);
  if (accept(";")) return mks(StmtOp::kBlock, at.line);
  if (accept("if")) {
    Stmt* s = mks(StmtOp::kIf, at.line);
    expect("(");
    const Token& cat = peek();
    s->expr = expression();
    if (s->expr->type != scalar_type(Base::kBool)) fail(cat, "if-statement condition must be scalar boolean");
    expect(")");
    scopes_.emplace_back();
    s->body = parse_statement();
    scopes_.pop_back();
    if (accept("else")) {
      scopes_.emplace_back();
      s->other = parse_statement();
      scopes_.pop_back();
    }
    return s;
  }
  if (accept("while")) {
    Stmt* s = mks(StmtOp::kWhile, at.line);
    expect("(");
    scopes_.emplace_back();
    const Token& cat = peek();
    s->expr = expression();
    if (s->expr->type != scalar_type(Base::kBool)) fail(cat, "loop condition must be scalar boolean");
    expect(")");
    ++loops_;
    s->body = parse_statement();
    --loops_;
    scopes_.pop_back();
    return s;
  }
  if (accept("do")) {
    Stmt* s = mks(StmtOp::kDoWhile, at.line);
    ++loops_;
    scopes_.emplace_back();
    s->body = parse_statement();
    scopes_.pop_back();
    --loops_;
    expect("while");
    expect("(");
    const Token& cat = peek();
    s->expr = expression();
    if (s->expr->type != scalar_type(Base::kBool)) fail(cat, "loop condition must be scalar boolean");
    expect(")");
    expect(";");
    return s;
  }
  if (accept("for")) {
    Stmt* s = mks(StmtOp::kFor, at.line);
    expect("(");
    scopes_.emplace_back();
    if (!accept(";")) s->init = parse_simple_decl_or_expr();
    if (!is(";")) {
      const Token& cat = peek();
      s->expr = expression();
      if (s->expr->type != scalar_type(Base::kBool)) fail(cat, "loop condition must be scalar boolean");
    }
    expect(";");
    if (!is(")")) s->step = expression();
    expect(")");
    ++loops_;
    s->body = parse_statement();
    --loops_;
    scopes_.pop_back();
    return s;
  }
  if (version_ >= 130 && accept("switch")) {  // GLSL 1.30 6.2
    Stmt* s = mks(StmtOp::kSwitch, at.line);
    expect("(");
    const Token& sat = peek();
    s->expr = expression();
    if (s->expr->type != scalar_type(Base::kInt)) fail(sat, "switch-statement expression must be of type int");
    expect(")");
    expect("{");
    scopes_.emplace_back();
    ++switches_;
    std::vector<float> labels;
    bool has_default = false;
    while (!accept("}")) {
      const Token& lat = peek();
      if (lat.kind == Tok::kEnd) fail(lat, "syntax error, unexpected end of file, expecting `}'");
      if (accept("case")) {
        Expr* v = expression();
        if (!v->constant || v->type != scalar_type(Base::kInt))
          fail(lat, "case label must be a constant integer expression");
        for (float w : labels)
          if (w == v->value[0]) fail(lat, "duplicate case value " + std::to_string(int(w)));
        labels.push_back(v->value[0]);
        expect(":");
        Stmt* c = mks(StmtOp::kCase, lat.line);
        c->expr = v;
        s->list.push_back(c);
        continue;
      }
      if (accept("default")) {
        if (has_default) fail(lat, "multiple default labels in one switch");
        has_default = true;
        expect(":");
        s->list.push_back(mks(StmtOp::kCase, lat.line));
        continue;
      }
      if (s->list.empty()) fail(lat, "statement before the first case label of a switch");
      s->list.push_back(parse_statement());
    }
    --switches_;
    scopes_.pop_back();
    return s;
  }
  if (accept("break") || accept("continue")) {
    if (loops_ == 0 && !(at.text == "break" && switches_ > 0)) fail(at, "`" + at.text + "' may only appear in a loop");
    Stmt* s = mks(at.text == "break" ? StmtOp::kBreak : StmtOp::kContinue, at.line);
    expect(";");
    return s;
  }
  if (accept("discard")) {
    if (u_->stage != ShaderStage::kFragment) fail(at, "discard may only appear in a fragment shader");
    u_->uses_discard = true;
    expect(";");
    return mks(StmtOp::kDiscard, at.line);
  }
  if (accept("return")) {
    Stmt* s = mks(StmtOp::kReturn, at.line);
    s->var = fn_->ret_var;
    if (!is(";")) {
      const Token& eat = peek();
      s->expr = expression();
      if (fn_->ret.base == Base::kVoid)
        fail(eat, "`return' with a value, in function `" + fn_->name + "' returning void");
      if (s->expr->type != fn_->ret) {
        if (!can_convert(s->expr->type, fn_->ret))
          fail(eat, "`return' with wrong type " + type_name(s->expr->type) + ", in function `" + fn_->name +
                        "' returning " + type_name(fn_->ret));
        s->expr = convert(s->expr, fn_->ret, eat, "return value");
      }
    } else if (fn_->ret.base != Base::kVoid) {
      fail(at, "`return' with no value, in function " + fn_->name + " returning non-void");
    }
    expect(";");
    return s;
  }
  return parse_simple_decl_or_expr();
}

void Parser::parse_unit(bool builtin) {
  builtin_ = builtin;
  while (peek().kind != Tok::kEnd) {
    const Token& at = peek();
    if (accept(";")) continue;
    if (accept("invariant")) {
      if (version_ < 120 && !builtin) fail(at, "`invariant' requires GLSL 1.20");
      if (peek().kind == Tok::kIdent && is(";", 1)) {  // invariant gl_Position;
        std::string n = peek().text;
        ++p_;
        Symbol* s = lookup(n);
        if (!s || !s->var) fail(at, "`" + n + "' undeclared");
        expect(";");
        continue;
      }
    }
    // GLSL 1.30 4.3.6: interpolation qualifiers
    if (version_ >= 130 && is("noperspective"))
      fail(at, "`noperspective' interpolation is not implemented by softgl (smooth and flat varyings only)");
    const bool flat = version_ >= 130 && accept("flat");
    if (version_ >= 130 && !flat) accept("smooth");
    accept("centroid");
    const bool vertex = u_->stage == ShaderStage::kVertex;
    Qualifier q = Qualifier::kNone;
    if (accept("const")) q = Qualifier::kConst;
    else if (accept("attribute")) q = Qualifier::kAttribute;
    else if (accept("varying")) q = Qualifier::kVarying;
    else if (accept("uniform")) q = Qualifier::kUniform;
    // GLSL 1.30 4.3.4-4.3.6: a vertex stage's in is an attribute and its out a
    // varying; a fragment stage's in a varying and its out a fragment output
    else if (version_ >= 130 && accept("in")) q = vertex ? Qualifier::kAttribute : Qualifier::kVarying;
    else if (version_ >= 130 && accept("out")) q = vertex ? Qualifier::kVarying : Qualifier::kOut;
    else if (is("in") || is("out") || is("inout"))
      fail(at, "`" + at.text + "' qualifier in a global declaration requires GLSL 1.30");
    if (q == Qualifier::kNone && !starts_type()) {
      const Token& t = peek();
      if (t.kind == Tok::kIdent && reserved_words().count(t.text))
        fail(t, "illegal use of reserved word `" + t.text + "'");
      fail(t, "syntax error, unexpected `" + t.text + "'");
    }
    Type t = parse_type();
    if (accept(";")) continue;  // struct definition alone
    const Token& nat = peek();
    if (q == Qualifier::kNone && peek().kind == Tok::kIdent && is("(", 1)) {
      std::string name = ident();
      if (name.compare(0, 3, "gl_") == 0 && !builtin) fail(nat, "identifier `" + name + "' uses reserved `gl_' prefix");
      parse_function(t, name, nat);
      continue;
    }
    if (flat && q != Qualifier::kVarying)
      fail(at, "`flat' applies to the outputs of a vertex shader and the inputs of a fragment shader");
    decl_flat_ = flat;
    parse_declaration_rest(t, q, at, true, nullptr);
    decl_flat_ = false;
  }
}

// ---- expressions -----------------------------------------------------------

void Parser::check_lvalue(Expr* e, const Token& at, const char* what) {
  switch (e->op) {
    case ExprOp::kVar:
      if (e->var->read_only || e->var->storage == Storage::kUniform)
        fail(at, std::string(what) + ": `" + e->var->name + "' is read-only");
      return;
    case ExprOp::kIndex:
    case ExprOp::kField: check_lvalue(e->args[0], at, what); return;
    case ExprOp::kSwizzle:
      for (int i = 0; i < e->nswizzle; ++i)
        for (int j = 0; j < i; ++j)
          if (e->swizzle[i] == e->swizzle[j])
            fail(at, std::string(what) + ": swizzle with repeated components is not an l-value");
      check_lvalue(e->args[0], at, what);
      return;
    default: fail(at, std::string(what) + ": not an l-value");
  }
}

Expr* Parser::expression() {
  Expr* e = assignment();
  while (is(",")) {
    ++p_;
    Expr* r = assignment();
    Expr* c = mk(ExprOp::kComma, r->type, r->line);
    c->args = {e, r};
    e = c;
  }
  return e;
}

Expr* Parser::assignment() {
  Expr* l = conditional();
  static const std::pair<const char*, ExprOp> kOps[] = {{"=", ExprOp::kAssign},
                                                        {"+=", ExprOp::kAddAssign},
                                                        {"-=", ExprOp::kSubAssign},
                                                        {"*=", ExprOp::kMulAssign},
                                                        {"/=", ExprOp::kDivAssign}};
  // GLSL 1.30's integer compound assignments: l = l OP r
  static const char* const kIntOps[] = {"%=", "&=", "|=", "^=", "<<=", ">>="};
  for (const char* s : kIntOps) {
    if (!is(s)) continue;
    const Token& at = peek();
    if (version_ < 130) fail(at, std::string("operator `") + s + "' is reserved in GLSL 1.10/1.20");
    ++p_;
    check_lvalue(l, at, "assignment");
    Expr* r = assignment();
    Expr* b = make_binary(std::string(s, std::strlen(s) - 1), l, r, at);
    if (b->type != l->type)
      fail(at, "type mismatch: " + type_name(b->type) + " result assigned to " + type_name(l->type));
    Expr* e = mk(ExprOp::kAssign, l->type, at.line);
    e->args = {l, b};
    return e;
  }
  for (const auto& [s, op] : kOps) {
    if (!is(s)) continue;
    const Token& at = peek();
    ++p_;
    check_lvalue(l, at, "assignment");
    Expr* r = assignment();
    Expr* e = mk(op, l->type, at.line);
    if (op == ExprOp::kAssign) {
      if (l->type.array && version_ < 120) fail(at, "assignment to an array requires GLSL 1.20");
      if (r->type != l->type && !can_convert(r->type, l->type))
        fail(at,
             "value of type " + type_name(r->type) + " cannot be assigned to variable of type " + type_name(l->type));
      r = convert(r, l->type, at, "value");
    } else {
      static const char* const kBin[] = {"", "+", "-", "*", "/"};
      // the operation's node stands as the right operand: l is read, then written
      Expr* b = make_binary(kBin[int(op) - int(ExprOp::kAssign)], l, r, at);
      if (b->type != l->type)
        fail(at, "type mismatch: " + type_name(b->type) + " result assigned to " + type_name(l->type));
      r = b;
    }
    e->args = {l, r};
    return e;
  }
  return l;
}

Expr* Parser::conditional() {
  Expr* c = binary(0);
  if (!is("?")) return c;
  const Token& at = peek();
  ++p_;
  if (c->type != scalar_type(Base::kBool)) fail(at, "?: condition must be a scalar boolean");
  Expr* a = assignment();
  expect(":");
  Expr* b = assignment();
  if (a->type != b->type) {
    if (can_convert(a->type, b->type)) a = convert(a, b->type, at, "value");
    else if (can_convert(b->type, a->type)) b = convert(b, a->type, at, "value");
    else fail(at, "second and third operands of ?: must have the same type");
  }
  if (a->type.array && version_ < 120) fail(at, "?: on arrays requires GLSL 1.20");
  Expr* e = mk(ExprOp::kTernary, a->type, at.line);
  e->args = {c, a, b};
  return fold(e);
}

Expr* Parser::make_binary(const std::string& op, Expr* l, Expr* r, const Token& at) {
  const Type bool_t = scalar_type(Base::kBool);
  if (op == "&&" || op == "||" || op == "^^") {
    if (l->type != bool_t || r->type != bool_t) fail(at, "operands of `" + op + "' must be scalar booleans");
    Expr* e = mk(op == "&&" ? ExprOp::kAnd : op == "||" ? ExprOp::kOr : ExprOp::kXor, bool_t, at.line);
    e->args = {l, r};
    return fold(e);
  }
  if (op == "==" || op == "!=") {
    if (l->type != r->type) {
      if (can_convert(l->type, r->type)) l = convert(l, r->type, at, "operand");
      else if (can_convert(r->type, l->type)) r = convert(r, l->type, at, "operand");
      else fail(at, "operands of `" + op + "' must have the same type");
    }
    if (l->type.base == Base::kSampler) fail(at, "samplers cannot be compared");
    if (l->type.array && version_ < 120) fail(at, "array comparison requires GLSL 1.20");
    Expr* e = mk(op == "==" ? ExprOp::kEq : ExprOp::kNotEq, bool_t, at.line);
    e->args = {l, r};
    return fold(e);
  }
  if (op == "%" || op == "&" || op == "|" || op == "^" || op == "<<" || op == ">>") {
    if (version_ < 130) fail(at, "operator `" + op + "' is reserved in GLSL 1.10/1.20");
    // GLSL 1.30 5.9: int operands, scalar with vector or vectors of one size
    const Type& a = l->type;
    const Type& b = r->type;
    const bool ints =
        a.base == Base::kInt && b.base == Base::kInt && !a.array && !b.array && a.cols == 1 && b.cols == 1;
    if (!ints) fail(at, "operands of `" + op + "' must be integer scalars or vectors");
    const bool shift = op == "<<" || op == ">>";
    if (!a.is_scalar() && !b.is_scalar() && a.rows != b.rows) fail(at, "vector size mismatch for `" + op + "'");
    if (shift && a.is_scalar() && !b.is_scalar()) fail(at, "a scalar cannot be shifted by a vector");
    Expr* e = mk(op == "%"    ? ExprOp::kMod
                 : op == "&"  ? ExprOp::kBitAnd
                 : op == "|"  ? ExprOp::kBitOr
                 : op == "^"  ? ExprOp::kBitXor
                 : op == "<<" ? ExprOp::kShl
                              : ExprOp::kShr,
                 a.is_scalar() ? b : a, at.line);
    e->args = {l, r};
    return fold(e);
  }
  if (!l->type.is_numeric() || !r->type.is_numeric()) fail(at, "operands to arithmetic operators must be numeric");
  if (l->type.base != r->type.base) {
    if (version_ < 120) fail(at, "type mismatch: " + type_name(l->type) + " " + op + " " + type_name(r->type));
    l = to_float(l);
    r = to_float(r);
  }
  const Type& a = l->type;
  const Type& b = r->type;
  if (op == "<" || op == ">" || op == "<=" || op == ">=") {
    if (!a.is_scalar() || !b.is_scalar()) fail(at, "operands to relational operators must be scalar and numeric");
    Expr* e = mk(op == "<"    ? ExprOp::kLess
                 : op == ">"  ? ExprOp::kGreater
                 : op == "<=" ? ExprOp::kLessEq
                              : ExprOp::kGreaterEq,
                 bool_t, at.line);
    e->args = {l, r};
    return fold(e);
  }
  ExprOp eop = op == "+" ? ExprOp::kAdd : op == "-" ? ExprOp::kSub : op == "*" ? ExprOp::kMul : ExprOp::kDiv;
  Type rt;
  if (a.is_scalar()) {
    rt = b;
  } else if (b.is_scalar()) {
    rt = a;
  } else if (a.is_vector() && b.is_vector()) {
    if (a.rows != b.rows) fail(at, "vector size mismatch for arithmetic operator");
    rt = a;
  } else if (eop == ExprOp::kMul && (a.is_matrix() || b.is_matrix())) {
    if (a.is_matrix() && b.is_matrix()) {
      if (a.cols != b.rows) fail(at, "size mismatch for matrix multiplication");
      rt = matrix_type(b.cols, a.rows);
    } else if (a.is_matrix()) {  // mat * vec
      if (a.cols != b.rows) fail(at, "size mismatch for matrix-vector multiplication");
      rt = vector_type(Base::kFloat, a.rows);
    } else {  // vec * mat
      if (a.rows != b.rows) fail(at, "size mismatch for vector-matrix multiplication");
      rt = vector_type(Base::kFloat, b.cols);
    }
  } else {
    if (a != b) fail(at, "type mismatch: " + type_name(a) + " " + op + " " + type_name(b));
    rt = a;
  }
  Expr* e = mk(eop, rt, at.line);
  e->args = {l, r};
  return fold(e);
}

Expr* Parser::binary(int prec) {
  static const std::vector<std::vector<std::string>> kLevels = {
      {"||"},       {"^^"},     {"&&"},         {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<", ">", "<=", ">="},
      {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
  if (prec >= int(kLevels.size())) return unary();
  Expr* l = binary(prec + 1);
  for (;;) {
    const Token& at = peek();
    if (at.kind != Tok::kPunct) return l;
    bool match = false;
    for (const std::string& op : kLevels[size_t(prec)]) match = match || at.text == op;
    if (!match) return l;
    ++p_;
    Expr* r = binary(prec + 1);
    l = make_binary(at.text, l, r, at);
  }
}

Expr* Parser::unary() {
  const Token& at = peek();
  if (accept("+")) {
    Expr* e = unary();
    if (!e->type.is_numeric()) fail(at, "operand of unary `+' must be numeric");
    return e;
  }
  if (accept("-")) {
    Expr* e = unary();
    if (!e->type.is_numeric()) fail(at, "operand of unary `-' must be numeric");
    Expr* n = mk(ExprOp::kNeg, e->type, at.line);
    n->args = {e};
    return fold(n);
  }
  if (accept("!")) {
    Expr* e = unary();
    if (e->type != scalar_type(Base::kBool)) fail(at, "operand of `!' must be a scalar boolean");
    Expr* n = mk(ExprOp::kNot, e->type, at.line);
    n->args = {e};
    return fold(n);
  }
  if (accept("~")) {
    if (version_ < 130) fail(at, "operator `~' is reserved in GLSL 1.10/1.20");
    Expr* e = unary();
    if (e->type.base != Base::kInt || e->type.array || e->type.cols != 1)
      fail(at, "operand of `~' must be an integer scalar or vector");
    Expr* n = mk(ExprOp::kBitNot, e->type, at.line);
    n->args = {e};
    return fold(n);
  }
  if (is("++") || is("--")) {
    bool inc = at.text == "++";
    ++p_;
    Expr* e = unary();
    if (!e->type.is_numeric()) fail(at, "operand of `" + at.text + "' must be numeric");
    check_lvalue(e, at, inc ? "`++'" : "`--'");
    Expr* n = mk(inc ? ExprOp::kPreInc : ExprOp::kPreDec, e->type, at.line);
    n->args = {e};
    return n;
  }
  return postfix();
}

Expr* Parser::field(Expr* base, const std::string& name, const Token& at) {
  const Type& t = base->type;
  if (t.base == Base::kStruct && !t.array) {
    for (const StructField& f : t.st->fields)
      if (f.name == name) {
        Expr* e = mk(ExprOp::kField, f.type, at.line);
        e->args = {base};
        e->field_offset = f.offset;
        return fold(e);
      }
    fail(at, "`" + name + "' is not a member of struct " + t.st->name);
  }
  if (t.array && name == "length") {
    if (version_ < 120) fail(at, "length() on arrays requires GLSL 1.20");
    expect("(");
    expect(")");
    Expr* e = mk(ExprOp::kConst, scalar_type(Base::kInt), at.line);
    e->value = {float(t.array)};
    e->constant = true;
    return e;
  }
  if (!t.is_vector()) fail(at, "invalid swizzle or member `" + name + "' of " + type_name(t));
  static const char* const kSets[] = {"xyzw", "rgba", "stpq"};
  if (name.size() > 4) fail(at, "invalid swizzle `" + name + "'");
  int set = -1;
  Expr* e = mk(ExprOp::kSwizzle, vector_type(t.base, int(name.size())), at.line);
  if (name.size() == 1) e->type = scalar_type(t.base);
  for (size_t i = 0; i < name.size(); ++i) {
    int found = -1, fset = -1;
    for (int s = 0; s < 3 && found < 0; ++s) {
      const char* p = std::strchr(kSets[s], name[i]);
      if (p && name[i]) {
        found = int(p - kSets[s]);
        fset = s;
      }
    }
    if (found < 0 || (set >= 0 && fset != set)) fail(at, "invalid swizzle `" + name + "'");
    set = fset;
    if (found >= t.rows) fail(at, "swizzle `" + name + "' selects a component beyond " + type_name(t));
    e->swizzle[i] = uint8_t(found);
  }
  e->nswizzle = int(name.size());
  e->args = {base};
  return fold(e);
}

Expr* Parser::postfix() {
  Expr* e = primary();
  for (;;) {
    const Token& at = peek();
    if (accept("[")) {
      const Token& iat = peek();
      Expr* idx = expression();
      expect("]");
      if (idx->type != scalar_type(Base::kInt)) fail(iat, "array index must be an integer scalar");
      const Type& t = e->type;
      Type rt;
      int limit;
      if (t.array) {
        rt = t.element();
        limit = t.array;
      } else if (t.is_matrix()) {
        rt = vector_type(Base::kFloat, t.rows);
        limit = t.cols;
      } else if (t.is_vector()) {
        rt = scalar_type(t.base);
        limit = t.rows;
      } else {
        fail(at, "cannot index a value of type " + type_name(t));
      }
      if (idx->constant && (idx->value[0] < 0 || idx->value[0] >= limit))
        fail(iat,
             "index " + std::to_string(int(idx->value[0])) + " out of range [0.." + std::to_string(limit - 1) + "]");
      Expr* n = mk(ExprOp::kIndex, rt, at.line);
      n->args = {e, idx};
      e = fold(n);
    } else if (accept(".")) {
      const Token& fat = peek();
      if (fat.kind != Tok::kIdent) fail(fat, "syntax error, expecting a field name");
      ++p_;
      e = field(e, fat.text, fat);
    } else if (is("++") || is("--")) {
      ++p_;
      if (!e->type.is_numeric()) fail(at, "operand of `" + at.text + "' must be numeric");
      check_lvalue(e, at, at.text == "++" ? "`++'" : "`--'");
      Expr* n = mk(at.text == "++" ? ExprOp::kPostInc : ExprOp::kPostDec, e->type, at.line);
      n->args = {e};
      e = n;
    } else {
      return e;
    }
  }
}

Expr* Parser::construct(const Type& t, std::vector<Expr*> args, const Token& at) {
  const std::string tn = type_name(t);
  if (args.empty()) fail(at, "constructor `" + tn + "' needs arguments");
  if (t.array) {
    Type el = t.element();
    Type rt = t;
    if (rt.array < 0) rt.array = int(args.size());
    if (int(args.size()) != rt.array)
      fail(at, "array constructor `" + tn + "' needs " + std::to_string(rt.array) + " arguments");
    for (Expr*& a : args) {
      if (a->type != el && !can_convert(a->type, el))
        fail(at, "array constructor argument of type " + type_name(a->type) + ", expected " + type_name(el));
      a = convert(a, el, at, "argument");
    }
    Expr* e = mk(ExprOp::kConstruct, rt, at.line);
    e->args = args;
    return fold(e);
  }
  if (t.base == Base::kStruct) {
    if (args.size() != t.st->fields.size())
      fail(at, "wrong number of arguments to constructor of struct " + t.st->name);
    for (size_t i = 0; i < args.size(); ++i) {
      const Type& ft = t.st->fields[i].type;
      if (args[i]->type != ft && !can_convert(args[i]->type, ft))
        fail(at, "argument " + std::to_string(i + 1) + " of constructor " + t.st->name + " has type " +
                     type_name(args[i]->type) + ", expected " + type_name(ft));
      args[i] = convert(args[i], ft, at, "argument");
    }
    Expr* e = mk(ExprOp::kConstruct, t, at.line);
    e->args = args;
    return fold(e);
  }
  if (t.base == Base::kSampler || t.base == Base::kVoid) fail(at, "cannot construct " + tn);
  int need = t.size(), have = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const Type& a = args[i]->type;
    if (a.array || a.base == Base::kStruct || a.base == Base::kSampler)
      fail(at, "cannot construct `" + tn + "' from a non-numeric data type");
    if (have >= need && !(t.is_scalar() && i == 0)) fail(at, "too many parameters to `" + tn + "' constructor");
    if (a.is_matrix() && t.is_matrix() && args.size() > 1)
      fail(at, "a matrix argument to a matrix constructor must be the only one");
    have += a.size();
  }
  if (t.is_scalar() && args.size() != 1) fail(at, "too many parameters to `" + tn + "' constructor");
  bool single_scalar = args.size() == 1 && args[0]->type.is_scalar();
  bool mat_from_mat = t.is_matrix() && args.size() == 1 && args[0]->type.is_matrix();
  if (!single_scalar && !mat_from_mat && have < need && !t.is_scalar())
    fail(at, "too few components to construct `" + tn + "'");
  if (t.is_matrix() && !single_scalar && !mat_from_mat)
    for (Expr* a : args)
      if (a->type.is_matrix()) fail(at, "cannot construct `" + tn + "' from a matrix and other arguments");
  Expr* e = mk(ExprOp::kConstruct, t, at.line);
  e->args = args;
  return fold(e);
}

Expr* Parser::call(const std::string& name, const Token& at, const Type* ctor) {
  expect("(");
  std::vector<Expr*> args;
  if (!(is("void") && is(")", 1)) && !is(")")) {
    do args.push_back(assignment());
    while (accept(","));
  } else if (is("void")) {
    ++p_;
  }
  expect(")");
  if (ctor) return construct(*ctor, args, at);
  auto sig = [&]() {
    std::string s = name + "(";
    for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + type_name(args[i]->type);
    return s + ")";
  };
  Symbol* sym = lookup(name);
  if (sym && sym->var) fail(at, "`" + name + "' is not a function");
  std::vector<Function*> fns;
  if (sym) fns = sym->fns;
  if (!fns.empty()) {
    Function* exact = nullptr;
    std::vector<Function*> loose;
    for (Function* f : fns) {
      if (f->params.size() != args.size()) continue;
      bool ex = true, ok = true;
      for (size_t i = 0; i < args.size(); ++i) {
        const Type& pt = f->params[i]->type;
        if (args[i]->type != pt) ex = false;
        bool out = f->param_qual[i] != Qualifier::kIn;
        if (args[i]->type != pt && (out || !can_convert(args[i]->type, pt))) ok = false;
      }
      if (ex) exact = f;
      else if (ok) loose.push_back(f);
    }
    Function* f = exact;
    if (!f && loose.size() > 1) fail(at, "ambiguous call to `" + sig() + "'");
    if (!f && loose.size() == 1) f = loose[0];
    if (f) {
      for (size_t i = 0; i < args.size(); ++i) {
        if (f->param_qual[i] != Qualifier::kIn) check_lvalue(args[i], at, "out or inout argument");
        else args[i] = convert(args[i], f->params[i]->type, at, "argument");
      }
      Expr* e = mk(ExprOp::kCall, f->ret, at.line);
      e->fn = f;
      e->args = args;
      if (fn_) fn_->calls.push_back(f);
      return e;
    }
    if (builtin_function_id(name, version_) < 0) fail(at, "no matching function for call to `" + sig() + "'");
  }
  int id = builtin_function_id(name, version_);
  if (id < 0) {
    if (name == "ftransform") {
      if (u_->stage != ShaderStage::kVertex) fail(at, "no matching function for call to `" + sig() + "'");
      if (!args.empty()) fail(at, "no matching function for call to `" + sig() + "'");
      Symbol* mvp = lookup("gl_ModelViewProjectionMatrix");
      Symbol* v = lookup("gl_Vertex");
      Expr* a = mk(ExprOp::kVar, mvp->var->type, at.line);
      a->var = mvp->var;
      Expr* b = mk(ExprOp::kVar, v->var->type, at.line);
      b->var = v->var;
      mvp->var->used = v->var->used = true;
      return make_binary("*", a, b, at);
    }
    fail(at, "no function with name '" + name + "'");
  }
  if (builtin_takes_float(id))
    for (Expr*& a : args) a = to_float(a);
  std::vector<Type> types;
  for (Expr* a : args) types.push_back(a->type);
  Type rt;
  if (!builtin_signature(id, types, u_->stage, &rt)) fail(at, "no matching function for call to `" + sig() + "'");
  if (id == kFn_dFdx || id == kFn_dFdy || id == kFn_fwidth) u_->uses_derivatives = true;
  if (int k = builtin_offset_argument(id); k >= 0) {
    const Expr* off = args[size_t(k)];
    // outside [GL_MIN_PROGRAM_TEXEL_OFFSET, GL_MAX_PROGRAM_TEXEL_OFFSET] the
    // results are undefined (GL 3.0 3.8.8), not an error: soft applies them
    if (!off->constant)
      fail(at, "argument " + std::to_string(k + 1) + " of `" + name + "' must be a constant expression");
  }
  Expr* e = mk(ExprOp::kBuiltin, rt, at.line);
  e->builtin = id;
  e->args = args;
  return fold(e);
}

Expr* Parser::primary() {
  const Token& at = peek();
  switch (at.kind) {
    case Tok::kInt:
    case Tok::kFloat:
    case Tok::kBool: {
      ++p_;
      Expr* e = mk(ExprOp::kConst,
                   scalar_type(at.kind == Tok::kInt     ? Base::kInt
                               : at.kind == Tok::kFloat ? Base::kFloat
                                                        : Base::kBool),
                   at.line);
      e->value = {float(at.kind == Tok::kInt ? double(int32_t(uint32_t(int64_t(at.num)))) : at.num)};
      e->constant = true;
      return e;
    }
    case Tok::kPunct:
      if (accept("(")) {
        Expr* e = expression();
        expect(")");
        return e;
      }
      fail(at, "syntax error, unexpected `" + at.text + "'");
    case Tok::kEnd: fail(at, "syntax error, unexpected end of file");
    default: break;
  }
  if (starts_type() && !is("struct")) {
    Type t = parse_type();
    if (!is("(")) fail(peek(), "syntax error, expecting `(' after type `" + type_name(t) + "'");
    return call(type_name(t), at, &t);
  }
  if (is_keyword(at.text)) fail(at, "syntax error, unexpected `" + at.text + "'");
  if (reserved_words().count(at.text)) fail(at, "illegal use of reserved word `" + at.text + "'");
  ++p_;
  if (is("(")) return call(at.text, at, nullptr);
  Symbol* s = lookup(at.text);
  if (!s || !s->var) fail(at, "`" + at.text + "' undeclared");
  Variable* v = s->var;
  v->used = true;
  Expr* e = mk(ExprOp::kVar, v->type, at.line);
  e->var = v;
  if (v->qual == Qualifier::kConst && !v->const_value.empty()) {
    e->value = v->const_value;
    e->constant = true;
  }
  return e;
}

// The built-in declarations of GLSL 1.20 chapter 7, parsed before the shader.
const char kPreludeCommon[] = R"(
const int gl_MaxLights = 8;
const int gl_MaxClipPlanes = 8;
const int gl_MaxTextureUnits = 8;
const int gl_MaxTextureCoords = 8;
const int gl_MaxVertexAttribs = 16;
const int gl_MaxVertexUniformComponents = 1024;
const int gl_MaxVaryingFloats = 32;
const int gl_MaxVertexTextureImageUnits = 0;
const int gl_MaxCombinedTextureImageUnits = 8;
const int gl_MaxTextureImageUnits = 8;
const int gl_MaxFragmentUniformComponents = 1024;
const int gl_MaxDrawBuffers = 1;
uniform mat4 gl_ModelViewMatrix;
uniform mat4 gl_ProjectionMatrix;
uniform mat4 gl_ModelViewProjectionMatrix;
uniform mat4 gl_TextureMatrix[gl_MaxTextureCoords];
uniform mat3 gl_NormalMatrix;
uniform mat4 gl_ModelViewMatrixInverse;
uniform mat4 gl_ProjectionMatrixInverse;
uniform mat4 gl_ModelViewProjectionMatrixInverse;
uniform mat4 gl_TextureMatrixInverse[gl_MaxTextureCoords];
uniform mat4 gl_ModelViewMatrixTranspose;
uniform mat4 gl_ProjectionMatrixTranspose;
uniform mat4 gl_ModelViewProjectionMatrixTranspose;
uniform mat4 gl_TextureMatrixTranspose[gl_MaxTextureCoords];
uniform mat4 gl_ModelViewMatrixInverseTranspose;
uniform mat4 gl_ProjectionMatrixInverseTranspose;
uniform mat4 gl_ModelViewProjectionMatrixInverseTranspose;
uniform mat4 gl_TextureMatrixInverseTranspose[gl_MaxTextureCoords];
uniform float gl_NormalScale;
struct gl_DepthRangeParameters { float near; float far; float diff; };
uniform gl_DepthRangeParameters gl_DepthRange;
uniform vec4 gl_ClipPlane[gl_MaxClipPlanes];
struct gl_PointParameters { float size; float sizeMin; float sizeMax; float fadeThresholdSize;
  float distanceConstantAttenuation; float distanceLinearAttenuation; float distanceQuadraticAttenuation; };
uniform gl_PointParameters gl_Point;
struct gl_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
uniform gl_MaterialParameters gl_FrontMaterial;
uniform gl_MaterialParameters gl_BackMaterial;
struct gl_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector;
  vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff;
  float constantAttenuation; float linearAttenuation; float quadraticAttenuation; };
uniform gl_LightSourceParameters gl_LightSource[gl_MaxLights];
struct gl_LightModelParameters { vec4 ambient; };
uniform gl_LightModelParameters gl_LightModel;
struct gl_LightModelProducts { vec4 sceneColor; };
uniform gl_LightModelProducts gl_FrontLightModelProduct;
uniform gl_LightModelProducts gl_BackLightModelProduct;
struct gl_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };
uniform gl_LightProducts gl_FrontLightProduct[gl_MaxLights];
uniform gl_LightProducts gl_BackLightProduct[gl_MaxLights];
uniform vec4 gl_TextureEnvColor[gl_MaxTextureUnits];
uniform vec4 gl_EyePlaneS[gl_MaxTextureCoords];
uniform vec4 gl_EyePlaneT[gl_MaxTextureCoords];
uniform vec4 gl_EyePlaneR[gl_MaxTextureCoords];
uniform vec4 gl_EyePlaneQ[gl_MaxTextureCoords];
uniform vec4 gl_ObjectPlaneS[gl_MaxTextureCoords];
uniform vec4 gl_ObjectPlaneT[gl_MaxTextureCoords];
uniform vec4 gl_ObjectPlaneR[gl_MaxTextureCoords];
uniform vec4 gl_ObjectPlaneQ[gl_MaxTextureCoords];
struct gl_FogParameters { vec4 color; float density; float start; float end; float scale; };
uniform gl_FogParameters gl_Fog;
)";

const char kPreludeVertex[] = R"(
attribute vec4 gl_Color;
attribute vec4 gl_SecondaryColor;
attribute vec3 gl_Normal;
attribute vec4 gl_Vertex;
attribute vec4 gl_MultiTexCoord0;
attribute vec4 gl_MultiTexCoord1;
attribute vec4 gl_MultiTexCoord2;
attribute vec4 gl_MultiTexCoord3;
attribute vec4 gl_MultiTexCoord4;
attribute vec4 gl_MultiTexCoord5;
attribute vec4 gl_MultiTexCoord6;
attribute vec4 gl_MultiTexCoord7;
attribute float gl_FogCoord;
vec4 gl_Position;
float gl_PointSize;
vec4 gl_ClipVertex;
varying vec4 gl_FrontColor;
varying vec4 gl_BackColor;
varying vec4 gl_FrontSecondaryColor;
varying vec4 gl_BackSecondaryColor;
varying vec4 gl_TexCoord[gl_MaxTextureCoords];
varying float gl_FogFragCoord;
)";

const char kPreludeFragment[] = R"(
vec4 gl_FragCoord;
bool gl_FrontFacing;
vec4 gl_FragColor;
vec4 gl_FragData[gl_MaxDrawBuffers];
float gl_FragDepth;
vec2 gl_PointCoord;
varying vec4 gl_Color;
varying vec4 gl_SecondaryColor;
varying vec4 gl_TexCoord[gl_MaxTextureCoords];
varying float gl_FogFragCoord;
)";

}  // namespace

CompiledShader compile_glsl(const std::string& source, ShaderStage stage) {
  CompiledShader r;
  const char* stage_name = stage == ShaderStage::kVertex ? "vertex" : "fragment";
  Preprocessed pp = preprocess_glsl(source, stage_name);
  r.log = pp.log;
  if (!pp.ok) return r;
  auto unit = std::make_shared<Unit>();
  unit->stage = stage;
  unit->version = pp.version;
  Parser parser(unit.get(), pp.version);
  try {
    std::string prelude =
        std::string(kPreludeCommon) + (stage == ShaderStage::kVertex ? kPreludeVertex : kPreludeFragment);
    if (pp.version >= 130) {
      prelude += "const int gl_MaxClipDistances = 8;\n";
      if (stage == ShaderStage::kVertex) prelude += "float gl_ClipDistance[gl_MaxClipDistances];\n";
    }
    if (pp.gpu_shader4 && stage == ShaderStage::kFragment) prelude += "int gl_PrimitiveID;\n";
    std::vector<SourceLine> lines{{0, prelude}};
    for (char& c : lines[0].text)
      if (c == '\n') c = ' ';
    parser.lex(lines);
    parser.parse_unit(true);
    // gl_FragCoord, gl_FrontFacing, gl_PointCoord are inputs of the fragment stage
    for (Variable* v : unit->globals) {
      if (v->name == "gl_FragCoord" || v->name == "gl_FrontFacing" || v->name == "gl_PointCoord" ||
          v->name == "gl_PrimitiveID")
        v->read_only = true;
      if (v->qual == Qualifier::kVarying && stage == ShaderStage::kFragment) v->read_only = true;
    }
    parser.lex(pp.lines);
    parser.parse_unit(false);
  } catch (const CompileError& e) {
    r.log += parser.warnings;
    r.log += e.what();
    r.log += "\n";
    return r;
  }
  r.log += parser.warnings;
  r.ok = true;
  r.unit = unit;
  return r;
}

}  // namespace sgl::glsl
