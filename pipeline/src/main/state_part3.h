// Part 3's share of glGet* (called from get.cpp after part 2's): raster
// position, render mode, pixel transfer, evaluator grids, buffer bindings.
#pragma once
#include "main/context.h"

namespace sgl {

// kind: 0 bool, 1 int, 2 enum, 3 float, 4 colour, 5 matrix (get.cpp's Kind).
bool lookup_part3(Context* ctx, GLenum pname, double* v, int* n, int* kind);

// raster_pos.cpp / evaluators.cpp internals used by other part 3 files.
void set_raster_pos(Context* ctx, float x, float y, float z, float w);
void set_window_pos(Context* ctx, float x, float y, float z);
void eval_coord1(Context* ctx, float u);
void eval_coord2(Context* ctx, float u, float v);
// glPushAttrib/glPopAttrib(GL_EVAL_BIT): grids and evaluator enables.
void push_eval_state(Context* ctx, EvalGrid* out);
void pop_eval_state(Context* ctx, const EvalGrid& saved);

}  // namespace sgl
