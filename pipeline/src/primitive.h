// Primitive assembly: glBegin/glEnd vertex streams for the ten modes become
// points, lines and polygons; polygons are clipped, culled, and drawn in
// their polygon mode. See primitive.cpp for the provoking-vertex table.
#pragma once
#include "context.h"

namespace sgl {

void prim_begin(Context* ctx, GLenum mode);
void prim_vertex(Context* ctx, const Vertex& v);
void prim_end(Context* ctx);

// One polygon (independent triangle, quad, strip/fan triangle or polygon)
// in clip coordinates. verts[i].edge tells whether edge i -> i+1 is a
// boundary edge. provoking supplies the colour in flat shading.
void draw_polygon(Context* ctx, const Vertex* verts, int n, const Vertex& provoking);
void draw_line(Context* ctx, const Vertex& a, const Vertex& b, const Vertex& provoking);
void draw_point(Context* ctx, const Vertex& v);

}  // namespace sgl
