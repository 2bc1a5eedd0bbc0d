// Primitive assembly: glBegin/glEnd vertex streams for the ten modes become
// points, lines and polygons; polygons are clipped, culled, and drawn in
// their polygon mode. See primitive.cpp for the provoking-vertex table.
#pragma once
#include "main/context.h"

namespace sgl {

void prim_begin(Context* ctx, GLenum mode);
void prim_vertex(Context* ctx, const Vertex& v);
void prim_end(Context* ctx);
// Whether the next vertex of the primitive in assembly is the provoking
// vertex of some point, line or polygon (see primitive.cpp's table).
bool provoking_next(const Context* ctx);
// The number of the primitive being drawn since its glBegin (or the draw
// command's), from 0, as gl_PrimitiveID counts them (EXT_gpu_shader4); 0
// outside glBegin/glEnd.
int primitive_number(const Context* ctx);

// A vertex's outcode and, when inside the clip volume, its window position
// (the clip planes and the viewport cannot change inside glBegin/glEnd).
void vertex_window(const Context* ctx, Vertex* v);

// One polygon (independent triangle, quad, strip/fan triangle or polygon)
// in clip coordinates, from vertices made by make_vertex. Edge i -> i+1 is a
// boundary edge when verts[i]->edge is set and bit i of not_edge is clear.
// provoking supplies the colour in flat shading.
void draw_polygon(Context* ctx, const Vertex* const* verts, int n, uint32_t not_edge, const Vertex& provoking);
void draw_line(Context* ctx, const Vertex& a, const Vertex& b, const Vertex& provoking);
void draw_point(Context* ctx, const Vertex& v);

}  // namespace sgl
