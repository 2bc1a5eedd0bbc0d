// Clipping in homogeneous clip coordinates against the view volume
// (-w <= x, y, z <= w) and the enabled user clip planes (eye coordinates).
// Attributes are interpolated linearly in clip space, which is perspective
// correct. Intersections are always computed from the inside vertex toward
// the outside one, so an edge shared by two primitives is cut at the same
// point in both (no cracks).
#pragma once
#include <vector>

#include "main/context.h"

namespace sgl {

// Bit i set: vertex outside plane i (0..5 view volume, 6.. user planes).
uint32_t clip_outcode(const Context* ctx, const Vertex& v);

Vertex lerp_vertex(const Vertex& a, const Vertex& b, float t, int units);

// Clips a polygon (edge flags: verts[i].edge is the flag of edge i -> i+1).
// New edges that lie on a clip plane get edge flag false. Returns the
// clipped polygon in out (empty when fully clipped).
void clip_polygon(const Context* ctx, const Vertex* verts, int n, std::vector<Vertex>* out);

// Clips a segment in place; false when fully outside.
bool clip_line(const Context* ctx, Vertex* a, Vertex* b);

}  // namespace sgl
