// The built-in functions of GLSL 1.20 (section 8): their signatures, for
// the type checker, and their evaluation, for the interpreter.
#pragma once
#include <string>
#include <vector>

#include "shader/glsl.h"

namespace sgl::glsl {

enum BuiltinFn {
#define SGL_GLSL_BUILTIN(name) kFn_##name,
#include "shader/glsl_builtin_list.inc"
#undef SGL_GLSL_BUILTIN
  kBuiltinFnCount
};

// -1 when name is no built-in function of that GLSL version (110, 120, 130).
int builtin_function_id(const std::string& name, int version);
const char* builtin_function_name(int id);

// The result type of built-in id over args (int arguments already
// converted where GLSL 1.20 converts them), false when no overload matches.
bool builtin_signature(int id, const std::vector<Type>& args, ShaderStage stage, Type* result);
// Whether arguments of type int convert to float for this built-in (1.20).
bool builtin_takes_float(int id);

struct BuiltinArgs {
  const float* v[4];
  Type t[4];
  int n;
};
// Evaluates built-in id into out (result type r); inv supplies the
// samplers and the derivative records (null for constant folding).
void eval_builtin(int id, const BuiltinArgs& a, const Type& r, Invocation* inv, float* out);

// Whether a built-in can be folded at compile time (no texture, derivative or noise).
bool builtin_is_pure(int id);

// GLSL 1.30's texture functions: the texel offset argument, which must be
// a constant integer expression (GLSL 1.30 8.7), -1 for none.
int builtin_offset_argument(int id);

}  // namespace sgl::glsl
