// The GLSL interpreter: walks the typed tree over flat float values
// (glsl.h). Deterministic: plain IEEE float operations in a fixed order.
// A loop that runs past kMaxLoopIterations in one invocation stops (an
// untrusted trace cannot hang the pipeline).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "shader/glsl.h"
#include "shader/glsl_builtins.h"

namespace sgl::glsl {
namespace {

constexpr size_t kScratchFloats = size_t(1) << 18;
constexpr long kMaxLoopIterations = 1 << 20;

struct Scratch {
  std::vector<float> buf = std::vector<float>(kScratchFloats);
  size_t top = 0;
};
thread_local Scratch t_scratch;

struct Mark {  // frees what was taken from the scratch stack since it was made
  size_t saved;
  Mark() : saved(t_scratch.top) {}
  ~Mark() { t_scratch.top = saved; }
};

float* take(int n) {
  static thread_local float overflow[256];
  if (t_scratch.top + size_t(n) > kScratchFloats || n > int(kScratchFloats)) return n <= 256 ? overflow : nullptr;
  float* p = t_scratch.buf.data() + t_scratch.top;
  t_scratch.top += size_t(n);
  return p;
}

enum class Flow { kNext, kBreak, kContinue, kReturn, kDiscard };

struct LValue {
  float* p = nullptr;
  int n = 0;
  bool swizzled = false;
  int idx[16];  // with swizzled: component k is p[idx[k]]
};

class Exec {
 public:
  explicit Exec(Invocation* inv) : inv_(inv) {}
  void eval(const Expr* e, float* out);
  Flow exec(const Stmt* s);
  bool stopped() const { return iterations_ > kMaxLoopIterations; }

 private:
  const float* storage(const Variable* v) {
    if (v->storage == Storage::kUniform) return inv_->uniforms + v->offset;
    return inv_->memory + v->offset;
  }
  // storage of a var/index/field chain without swizzles, or null
  const float* address(const Expr* e);
  LValue lvalue(const Expr* e);
  void store(const LValue& lv, const float* v) {
    if (!lv.p) return;
    if (!lv.swizzled) std::memcpy(lv.p, v, sizeof(float) * size_t(lv.n));
    else
      for (int k = 0; k < lv.n; ++k) lv.p[lv.idx[k]] = v[k];
  }
  void load(const LValue& lv, float* out) {
    if (!lv.p) {
      std::fill(out, out + lv.n, 0.0f);
      return;
    }
    if (!lv.swizzled) std::memcpy(out, lv.p, sizeof(float) * size_t(lv.n));
    else
      for (int k = 0; k < lv.n; ++k) out[k] = lv.p[lv.idx[k]];
  }
  int index_value(const Expr* e, int limit) {
    float i;
    eval(e, &i);
    int k = int(i);
    return std::clamp(k, 0, limit - 1);  // out of range: undefined in GLSL; clamped here
  }
  void arith(const Expr* e, const float* a, const float* b, float* out);
  void construct(const Expr* e, float* out);
  void call(const Expr* e, float* out);

  Invocation* inv_;
  long iterations_ = 0;
};

const float* Exec::address(const Expr* e) {
  if (e->constant) return e->value.data();  // a const variable has no memory of its own
  switch (e->op) {
    case ExprOp::kVar: return storage(e->var);
    case ExprOp::kField: {
      const float* b = address(e->args[0]);
      return b ? b + e->field_offset : nullptr;
    }
    case ExprOp::kIndex: {
      const Type& bt = e->args[0]->type;
      if (bt.is_vector() && !bt.array) return nullptr;
      const float* b = address(e->args[0]);
      if (!b) return nullptr;
      int limit = bt.array ? bt.array : bt.cols;
      return b + index_value(e->args[1], limit) * e->type.size();
    }
    default: return nullptr;
  }
}

LValue Exec::lvalue(const Expr* e) {
  LValue r;
  switch (e->op) {
    case ExprOp::kVar:
      r.p = inv_->memory + e->var->offset;
      r.n = e->type.size();
      return r;
    case ExprOp::kField: {
      LValue b = lvalue(e->args[0]);
      r = b;
      r.n = e->type.size();
      r.p = b.p ? b.p + e->field_offset : nullptr;
      return r;
    }
    case ExprOp::kIndex: {
      LValue b = lvalue(e->args[0]);
      const Type& bt = e->args[0]->type;
      int limit = bt.array ? bt.array : bt.is_matrix() ? bt.cols : bt.rows;
      int i = index_value(e->args[1], limit);
      int es = e->type.size();
      r.n = es;
      r.p = b.p;
      if (b.swizzled) {
        r.swizzled = true;
        for (int k = 0; k < es; ++k) r.idx[k] = b.idx[i * es + k];
      } else if (r.p) {
        r.p += i * es;
      }
      return r;
    }
    case ExprOp::kSwizzle: {
      LValue b = lvalue(e->args[0]);
      r.p = b.p;
      r.n = e->nswizzle;
      r.swizzled = true;
      for (int k = 0; k < e->nswizzle; ++k) r.idx[k] = b.swizzled ? b.idx[e->swizzle[k]] : e->swizzle[k];
      return r;
    }
    default: return r;  // the checker admits no other l-value
  }
}

void Exec::arith(const Expr* e, const float* a, const float* b, float* out) {
  const Type& ta = e->args[0]->type;
  const Type& tb = e->args[1]->type;
  const bool is_int = e->type.base == Base::kInt;
  if (e->op == ExprOp::kMul && !ta.is_scalar() && !tb.is_scalar() && (ta.is_matrix() || tb.is_matrix())) {
    if (ta.is_matrix() && tb.is_matrix()) {  // (cols_b x rows_a)
      for (int c = 0; c < tb.cols; ++c)
        for (int r = 0; r < ta.rows; ++r) {
          float s = 0.0f;
          for (int k = 0; k < ta.cols; ++k) s += a[k * ta.rows + r] * b[c * tb.rows + k];
          out[c * ta.rows + r] = s;
        }
    } else if (ta.is_matrix()) {  // mat * column vector
      for (int r = 0; r < ta.rows; ++r) {
        float s = 0.0f;
        for (int k = 0; k < ta.cols; ++k) s += a[k * ta.rows + r] * b[k];
        out[r] = s;
      }
    } else {  // row vector * mat
      for (int c = 0; c < tb.cols; ++c) {
        float s = 0.0f;
        for (int k = 0; k < tb.rows; ++k) s += a[k] * b[c * tb.rows + k];
        out[c] = s;
      }
    }
    return;
  }
  const int n = e->type.size();
  const bool sa = ta.size() == 1, sb = tb.size() == 1;
  for (int k = 0; k < n; ++k) {
    float x = sa ? a[0] : a[k], y = sb ? b[0] : b[k], r;
    switch (e->op) {
      case ExprOp::kAdd: r = x + y; break;
      case ExprOp::kSub: r = x - y; break;
      case ExprOp::kMul: r = x * y; break;
      default:
        if (is_int) r = y == 0.0f ? 0.0f : std::trunc(x / y);
        else r = x / y;
        break;
    }
    if (is_int) r = float(int32_t(int64_t(r)));  // wrap as 32-bit
    out[k] = r;
  }
}

// GLSL 1.30's integer operators on ints held as floats (exact up to 2^24;
// results beyond are rounded to a float: glsl.h's value model). % and the
// shifts follow C on 32-bit ints; a zero divisor, a negative or too large
// shift give 0 (undefined in GLSL).
int32_t to_int32(float v) {  // an int value held as a float (2^31 rounds from 2^31 - 1: clamped back)
  return std::isfinite(v) ? int32_t(std::clamp(double(v), -2147483648.0, 2147483647.0)) : 0;
}

float integer_op(ExprOp op, float x, float y) {
  const int32_t a = to_int32(x), b = to_int32(y);
  switch (op) {
    case ExprOp::kMod: return b == 0 || (a == INT32_MIN && b == -1) ? 0.0f : float(a % b);
    case ExprOp::kBitAnd: return float(a & b);
    case ExprOp::kBitOr: return float(a | b);
    case ExprOp::kBitXor: return float(a ^ b);
    case ExprOp::kShl: return b < 0 || b > 31 ? 0.0f : float(int32_t(uint32_t(a) << b));
    default: return b < 0 || b > 31 ? 0.0f : float(a >> b);  // kShr: arithmetic, as C on Mesa's targets
  }
}

float convert_component(Base to, float v) {
  switch (to) {
    case Base::kInt:
      return std::isfinite(v) ? float(int32_t(std::clamp(double(std::trunc(v)), -2147483648.0, 2147483647.0))) : 0.0f;
    case Base::kBool: return v != 0.0f ? 1.0f : 0.0f;
    default: return v;
  }
}

void Exec::construct(const Expr* e, float* out) {
  const Type& t = e->type;
  if (t.array || t.base == Base::kStruct) {  // concatenation of converted arguments
    int off = 0;
    for (const Expr* a : e->args) {
      eval(a, out + off);
      off += a->type.size();
    }
    return;
  }
  Mark m;
  int total = 0;
  for (const Expr* a : e->args) total += a->type.size();
  float* flat = take(total);
  if (!flat) {
    std::fill(out, out + t.size(), 0.0f);
    return;
  }
  int off = 0;
  for (const Expr* a : e->args) {
    eval(a, flat + off);
    off += a->type.size();
  }
  for (int k = 0; k < total; ++k) flat[k] = convert_component(t.base, flat[k]);
  const int n = t.size();
  const Type& a0 = e->args[0]->type;
  if (t.is_matrix()) {
    if (e->args.size() == 1 && a0.is_scalar()) {
      for (int c = 0; c < t.cols; ++c)
        for (int r = 0; r < t.rows; ++r) out[c * t.rows + r] = c == r ? flat[0] : 0.0f;
      return;
    }
    if (e->args.size() == 1 && a0.is_matrix()) {
      for (int c = 0; c < t.cols; ++c)
        for (int r = 0; r < t.rows; ++r)
          out[c * t.rows + r] = c < a0.cols && r < a0.rows ? flat[c * a0.rows + r] : c == r ? 1.0f : 0.0f;
      return;
    }
  } else if (e->args.size() == 1 && a0.is_scalar()) {
    for (int k = 0; k < n; ++k) out[k] = flat[0];
    return;
  }
  for (int k = 0; k < n; ++k) out[k] = k < total ? flat[k] : 0.0f;
}

void Exec::call(const Expr* e, float* out) {
  Function* f = e->fn->definition ? e->fn->definition : e->fn;
  if (!f->body) {
    std::fill(out, out + e->type.size(), 0.0f);
    return;
  }
  Mark m;
  std::vector<float*> vals(e->args.size());
  for (size_t i = 0; i < e->args.size(); ++i) {
    vals[i] = take(e->args[i]->type.size());
    if (!vals[i]) return;
    if (e->fn->param_qual[i] != Qualifier::kOut) eval(e->args[i], vals[i]);
    else std::fill(vals[i], vals[i] + e->args[i]->type.size(), 0.0f);
  }
  for (size_t i = 0; i < e->args.size(); ++i)
    std::memcpy(inv_->memory + f->params[i]->offset, vals[i], sizeof(float) * size_t(e->args[i]->type.size()));
  Flow fl = exec(f->body);
  if (fl == Flow::kDiscard) inv_->discarded = true;
  for (size_t i = 0; i < e->args.size(); ++i)
    if (e->fn->param_qual[i] != Qualifier::kIn) store(lvalue(e->args[i]), inv_->memory + f->params[i]->offset);
  if (e->type.base != Base::kVoid)
    if (f->ret_var) std::memcpy(out, inv_->memory + f->ret_var->offset, sizeof(float) * size_t(e->type.size()));
}

void Exec::eval(const Expr* e, float* out) {
  if (e->constant) {
    std::memcpy(out, e->value.data(), sizeof(float) * e->value.size());
    return;
  }
  const int n = e->type.size();
  switch (e->op) {
    case ExprOp::kConst: std::memcpy(out, e->value.data(), sizeof(float) * e->value.size()); return;
    case ExprOp::kVar: std::memcpy(out, storage(e->var), sizeof(float) * size_t(n)); return;
    case ExprOp::kIndex:
    case ExprOp::kField: {
      if (const float* p = address(e)) {
        std::memcpy(out, p, sizeof(float) * size_t(n));
        return;
      }
      Mark m;
      const Expr* b = e->args[0];
      float* tmp = take(b->type.size());
      if (!tmp) return;
      eval(b, tmp);
      if (e->op == ExprOp::kField) {
        std::memcpy(out, tmp + e->field_offset, sizeof(float) * size_t(n));
      } else {
        const Type& bt = b->type;
        int limit = bt.array ? bt.array : bt.is_matrix() ? bt.cols : bt.rows;
        std::memcpy(out, tmp + index_value(e->args[1], limit) * n, sizeof(float) * size_t(n));
      }
      return;
    }
    case ExprOp::kSwizzle: {
      float tmp[4];
      const float* p = address(e->args[0]);
      if (!p) {
        eval(e->args[0], tmp);
        p = tmp;
      }
      float r[4];
      for (int k = 0; k < e->nswizzle; ++k) r[k] = p[e->swizzle[k]];
      std::memcpy(out, r, sizeof(float) * size_t(e->nswizzle));
      return;
    }
    case ExprOp::kCall: call(e, out); return;
    case ExprOp::kBuiltin: {
      Mark m;
      BuiltinArgs a;
      a.n = int(e->args.size());
      for (int i = 0; i < a.n; ++i) {
        float* v = take(e->args[size_t(i)]->type.size());
        if (!v) return;
        eval(e->args[size_t(i)], v);
        a.v[i] = v;
        a.t[i] = e->args[size_t(i)]->type;
      }
      eval_builtin(e->builtin, a, e->type, inv_, out);
      return;
    }
    case ExprOp::kConstruct: construct(e, out); return;
    case ExprOp::kNeg:
      eval(e->args[0], out);
      for (int k = 0; k < n; ++k) out[k] = e->type.base == Base::kInt ? float(int32_t(-int64_t(out[k]))) : -out[k];
      return;
    case ExprOp::kNot:
      eval(e->args[0], out);
      out[0] = out[0] == 0.0f ? 1.0f : 0.0f;
      return;
    case ExprOp::kPreInc:
    case ExprOp::kPreDec:
    case ExprOp::kPostInc:
    case ExprOp::kPostDec: {
      LValue lv = lvalue(e->args[0]);
      float old[16], nv[16];
      load(lv, old);
      float d = e->op == ExprOp::kPreInc || e->op == ExprOp::kPostInc ? 1.0f : -1.0f;
      for (int k = 0; k < n; ++k) nv[k] = old[k] + d;
      store(lv, nv);
      std::memcpy(out, e->op == ExprOp::kPreInc || e->op == ExprOp::kPreDec ? nv : old, sizeof(float) * size_t(n));
      return;
    }
    case ExprOp::kAdd:
    case ExprOp::kSub:
    case ExprOp::kMul:
    case ExprOp::kDiv: {
      float a[16], b[16];
      eval(e->args[0], a);
      eval(e->args[1], b);
      arith(e, a, b, out);
      return;
    }
    case ExprOp::kMod:
    case ExprOp::kBitAnd:
    case ExprOp::kBitOr:
    case ExprOp::kBitXor:
    case ExprOp::kShl:
    case ExprOp::kShr: {
      float a[4], b[4];
      eval(e->args[0], a);
      eval(e->args[1], b);
      const bool sa = e->args[0]->type.size() == 1, sb = e->args[1]->type.size() == 1;
      for (int k = 0; k < n; ++k) out[k] = integer_op(e->op, a[sa ? 0 : k], b[sb ? 0 : k]);
      return;
    }
    case ExprOp::kBitNot: {
      float a[4];
      eval(e->args[0], a);
      for (int k = 0; k < n; ++k) out[k] = float(~to_int32(a[k]));
      return;
    }
    case ExprOp::kLess:
    case ExprOp::kGreater:
    case ExprOp::kLessEq:
    case ExprOp::kGreaterEq: {
      float a, b;
      eval(e->args[0], &a);
      eval(e->args[1], &b);
      out[0] = e->op == ExprOp::kLess      ? a < b
               : e->op == ExprOp::kGreater ? a > b
               : e->op == ExprOp::kLessEq  ? a <= b
                                           : a >= b;
      return;
    }
    case ExprOp::kEq:
    case ExprOp::kNotEq: {
      Mark m;
      int sz = e->args[0]->type.size();
      float* a = take(sz);
      float* b = take(sz);
      if (!a || !b) return;
      eval(e->args[0], a);
      eval(e->args[1], b);
      bool eq = true;
      for (int k = 0; k < sz; ++k) eq = eq && a[k] == b[k];
      out[0] = (e->op == ExprOp::kEq) == eq ? 1.0f : 0.0f;
      return;
    }
    case ExprOp::kAnd:
    case ExprOp::kOr: {
      float a;
      eval(e->args[0], &a);
      if ((e->op == ExprOp::kAnd) == (a == 0.0f)) {
        out[0] = a;
        return;
      }
      eval(e->args[1], out);
      return;
    }
    case ExprOp::kXor: {
      float a, b;
      eval(e->args[0], &a);
      eval(e->args[1], &b);
      out[0] = (a != 0.0f) != (b != 0.0f);
      return;
    }
    case ExprOp::kAssign:
    case ExprOp::kAddAssign:
    case ExprOp::kSubAssign:
    case ExprOp::kMulAssign:
    case ExprOp::kDivAssign: {
      Mark m;
      float* v = take(n);
      if (!v) return;
      eval(e->args[1], v);
      store(lvalue(e->args[0]), v);
      std::memcpy(out, v, sizeof(float) * size_t(n));
      return;
    }
    case ExprOp::kTernary: {
      float c;
      eval(e->args[0], &c);
      eval(e->args[c != 0.0f ? 1 : 2], out);
      return;
    }
    case ExprOp::kComma: {
      Mark m;
      float* tmp = take(e->args[0]->type.size());
      if (tmp) eval(e->args[0], tmp);
      eval(e->args[1], out);
      return;
    }
  }
}

Flow Exec::exec(const Stmt* s) {
  if (stopped()) return Flow::kReturn;
  switch (s->op) {
    case StmtOp::kExpr: {
      Mark m;
      float* tmp = take(std::max(1, s->expr->type.size()));
      if (tmp) eval(s->expr, tmp);
      return inv_->discarded ? Flow::kDiscard : Flow::kNext;
    }
    case StmtOp::kDecl:
      if (s->init_expr) {
        Mark m;
        float* tmp = take(s->var->type.size());
        if (!tmp) return Flow::kNext;
        eval(s->init_expr, tmp);
        std::memcpy(inv_->memory + s->var->offset, tmp, sizeof(float) * size_t(s->var->type.size()));
      }
      return inv_->discarded ? Flow::kDiscard : Flow::kNext;
    case StmtOp::kBlock:
      for (const Stmt* c : s->list) {
        Flow f = exec(c);
        if (f != Flow::kNext) return f;
      }
      return Flow::kNext;
    case StmtOp::kIf: {
      float c;
      eval(s->expr, &c);
      if (inv_->discarded) return Flow::kDiscard;
      if (c != 0.0f) return exec(s->body);
      return s->other ? exec(s->other) : Flow::kNext;
    }
    case StmtOp::kFor:
    case StmtOp::kWhile:
    case StmtOp::kDoWhile: {
      if (s->init) {
        Flow f = exec(s->init);
        if (f != Flow::kNext) return f;
      }
      bool first = true;
      for (;;) {
        if (++iterations_ > kMaxLoopIterations) return Flow::kReturn;
        if (s->expr && !(s->op == StmtOp::kDoWhile && first)) {
          float c;
          eval(s->expr, &c);
          if (inv_->discarded) return Flow::kDiscard;
          if (c == 0.0f) break;
        }
        first = false;
        Flow f = exec(s->body);
        if (f == Flow::kBreak) break;
        if (f == Flow::kReturn || f == Flow::kDiscard) return f;
        if (s->step) {
          float tmp[16];
          Mark m;
          float* big = s->step->type.size() > 16 ? take(s->step->type.size()) : tmp;
          if (big) eval(s->step, big);
        }
      }
      return Flow::kNext;
    }
    case StmtOp::kReturn:
      if (s->expr) {
        // the enclosing function's return slot: found through the statement's function (set at link)
        Mark m;
        float* tmp = take(s->expr->type.size());
        if (!tmp) return Flow::kReturn;
        eval(s->expr, tmp);
        if (s->var) std::memcpy(inv_->memory + s->var->offset, tmp, sizeof(float) * size_t(s->expr->type.size()));
      }
      return inv_->discarded ? Flow::kDiscard : Flow::kReturn;
    case StmtOp::kSwitch: {
      float sel;
      eval(s->expr, &sel);
      if (inv_->discarded) return Flow::kDiscard;
      size_t start = s->list.size();
      for (size_t i = 0; i < s->list.size() && start == s->list.size(); ++i)
        if (s->list[i]->op == StmtOp::kCase && s->list[i]->expr && s->list[i]->expr->value[0] == sel) start = i;
      for (size_t i = 0; i < s->list.size() && start == s->list.size(); ++i)
        if (s->list[i]->op == StmtOp::kCase && !s->list[i]->expr) start = i;  // default
      for (size_t i = start; i < s->list.size(); ++i) {                       // falls through the labels
        Flow f = exec(s->list[i]);
        if (f == Flow::kBreak) return Flow::kNext;
        if (f != Flow::kNext) return f;
      }
      return Flow::kNext;
    }
    case StmtOp::kCase: return Flow::kNext;
    case StmtOp::kBreak: return Flow::kBreak;
    case StmtOp::kContinue: return Flow::kContinue;
    case StmtOp::kDiscard: inv_->discarded = true; return Flow::kDiscard;
  }
  return Flow::kNext;
}

}  // namespace

void eval_constant(const Expr* e, float* out) {
  Invocation inv{};
  float none[1] = {0};
  inv.memory = none;
  inv.uniforms = none;
  Exec x(&inv);
  // the arguments are constants: a node with folded arguments
  Expr copy = *e;
  copy.constant = false;
  x.eval(&copy, out);
}

bool run_invocation(Invocation* inv) {
  Exec x(inv);
  inv->discarded = false;
  inv->cursor = 0;
  for (const auto& u : inv->exe->units)
    for (const Stmt* s : u->global_inits) {
      x.exec(s);
      if (inv->discarded) return false;
    }
  if (inv->exe->main && inv->exe->main->body) x.exec(inv->exe->main->body);
  return !inv->discarded;
}

}  // namespace sgl::glsl
