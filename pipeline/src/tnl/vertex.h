// Vertex specification: the core functions every generated glVertex*/glColor*/...
// variant calls, and the per-vertex hand-off into transform and assembly.
#pragma once
#include "main/context.h"

namespace sgl {

void api_vertex(float x, float y, float z, float w);
void api_color(float r, float g, float b, float a);
void api_secondary_color(float r, float g, float b);
void api_normal(float x, float y, float z);
void api_texcoord(GLenum unit, float s, float t, float r, float q);
void api_fogcoord(float f);
void api_edge_flag(bool flag);
void api_index(float i);

// Applies glColorMaterial tracking of the current colour to the materials.
void apply_color_material(Context* ctx);

// Builds a vertex from the current attributes, runs per-vertex operations
// and hands it to primitive assembly.
void emit_vertex(Context* ctx, float x, float y, float z, float w);
// How a processed vertex will be used.
enum class VertexUse {
  kOnce,       // the next vertex of the primitive in assembly, read by it alone
  kShared,     // may be assembled again (glDrawElements' vertex cache)
  kRasterPos,  // the raster position: every texture unit, always lit
};

// emit_vertex's vertex: position, current edge flag and fog coordinate, processed.
void make_vertex(Context* ctx, float x, float y, float z, float w, Vertex* v, VertexUse use = VertexUse::kOnce);

// transform.cpp: eye/clip coordinates, normal, lighting, texture matrices.
// The texture coordinates (texgen, texture matrix) of the units that can
// read them: a unit with a texture target enabled, unit 0 in feedback mode,
// every unit for the raster position. A vertex of a primitive is rasterized
// under the state it was processed in (no enable changes inside
// glBegin/glEnd), so the others, which nothing reads, keep the current
// coordinates as they are. Likewise, under GL_FLAT in render mode, a
// kOnce vertex that provokes no primitive (provoking_next) is not lit: no
// fragment reads its colour (clipping interpolates it, but flat shading
// takes the provoking vertex's), which is left zero.
void process_vertex(Context* ctx, Vertex* v, VertexUse use = VertexUse::kOnce);

}  // namespace sgl
