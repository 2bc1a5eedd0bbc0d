// Selection and feedback (GL 1.5 sections 5.2, 5.3). While glRenderMode is
// GL_SELECT or GL_FEEDBACK, primitive assembly hands each primitive that
// survives clipping and culling here instead of to the rasterizer.
//
// Selection: every such primitive (and every valid glRasterPos) sets the hit
// flag and widens [min z, max z] by the window z of its (clipped) vertices;
// a hit record {name count, min z, max z, names...} is written when the name
// stack changes or the mode is left, z scaled to [0, 2^32 - 1].
// Feedback: tokens and vertices of the feedback type are written; polygons
// reach here as triangles (primitive.cpp fans them), so they come back as
// GL_POLYGON_TOKEN 3 each, as in Mesa.
#pragma once
#include "main/context.h"
#include "raster/raster.h"

namespace sgl {

inline bool render_mode_is_render(const Context* ctx) { return ctx->render_mode.mode == GL_RENDER; }

void select_hit(Context* ctx, double z);
void feedback_token(Context* ctx, float v);
// One feedback vertex: window x, y, z, clip w, colour and texture unit 0.
void feedback_vertex(Context* ctx, const float win[4], const Vec4& color, const Vec4& tex);

// mode: the polygon mode of the face (GL_FILL/GL_LINE/GL_POINT); edge[i] the
// flag of edge i -> i+1; flat: the provoking colour in flat shading or null.
void select_feedback_polygon(Context* ctx, const bool* edge, const RasterVertex* rv, int n, GLenum mode,
                             const RasterVertex* flat);
void select_feedback_line(Context* ctx, const RasterVertex& a, const RasterVertex& b, const RasterVertex* flat);
void select_feedback_point(Context* ctx, const RasterVertex& v);
// GL_BITMAP_TOKEN / GL_DRAW_PIXEL_TOKEN / GL_COPY_PIXEL_TOKEN with the raster position.
void feedback_raster_token(Context* ctx, GLenum token);

}  // namespace sgl
