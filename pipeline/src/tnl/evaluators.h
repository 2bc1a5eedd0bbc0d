// Evaluators (evaluators.cpp): what glPushAttrib/glPopAttrib(GL_EVAL_BIT)
// saves and restores, the grids and the evaluator enables.
#pragma once
#include "main/context.h"

namespace sgl {

void push_eval_state(Context* ctx, EvalGrid* out);
void pop_eval_state(Context* ctx, const EvalGrid& saved);

}  // namespace sgl
