// glGet* for part 3 state (see state_part3.h).
#include <initializer_list>

#include "main/state_part3.h"

namespace sgl {

namespace {
enum { kBool = 0, kInt = 1, kEnum = 2, kFloat = 3, kColor = 4 };
}

bool lookup_part3(Context* ctx, GLenum pname, double* v, int* n, int* kind) {
  auto put = [&](int k, std::initializer_list<double> vals) {
    *kind = k;
    *n = 0;
    for (double d : vals) v[(*n)++] = d;
    return true;
  };
  auto put_vec = [&](int k, const float* p, int count) {
    *kind = k;
    *n = count;
    for (int i = 0; i < count; ++i) v[i] = p[i];
    return true;
  };
  const RasterPos& rp = ctx->current.raster;
  const PixelTransferState& t = ctx->pixel_mode.transfer;
  const Part3State& p = ctx->p3;
  const ClientState& cl = ctx->client;
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE)
    return put(kInt, {double(t.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size())});
  switch (pname) {
    case GL_CURRENT_RASTER_POSITION: return put_vec(kFloat, rp.win, 4);
    case GL_CURRENT_RASTER_POSITION_VALID: return put(kBool, {rp.valid ? 1.0 : 0.0});
    case GL_CURRENT_RASTER_COLOR: return put_vec(kColor, rp.color.v, 4);
    case GL_CURRENT_RASTER_SECONDARY_COLOR: return put_vec(kColor, rp.secondary.v, 4);
    case GL_CURRENT_RASTER_INDEX: return put(kFloat, {rp.index});
    case GL_CURRENT_RASTER_TEXTURE_COORDS: return put_vec(kFloat, rp.texcoord[ctx->texture.active].v, 4);
    case GL_CURRENT_RASTER_DISTANCE: return put(kFloat, {rp.distance});
    case GL_RENDER_MODE: return put(kEnum, {double(p.render_mode)});
    case GL_SELECTION_BUFFER_SIZE: return put(kInt, {double(p.select.size)});
    case GL_FEEDBACK_BUFFER_SIZE: return put(kInt, {double(p.feedback.size)});
    case GL_FEEDBACK_BUFFER_TYPE: return put(kEnum, {double(p.feedback.type)});
    case GL_NAME_STACK_DEPTH: return put(kInt, {double(p.select.names.size())});
    case GL_MAX_NAME_STACK_DEPTH: return put(kInt, {double(kMaxNameStackDepth)});
    case GL_MAP_COLOR: return put(kBool, {t.map_color ? 1.0 : 0.0});
    case GL_MAP_STENCIL: return put(kBool, {t.map_stencil ? 1.0 : 0.0});
    case GL_INDEX_SHIFT: return put(kInt, {double(t.index_shift)});
    case GL_INDEX_OFFSET: return put(kInt, {double(t.index_offset)});
    case GL_RED_SCALE: return put(kFloat, {t.scale[0]});
    case GL_GREEN_SCALE: return put(kFloat, {t.scale[1]});
    case GL_BLUE_SCALE: return put(kFloat, {t.scale[2]});
    case GL_ALPHA_SCALE: return put(kFloat, {t.scale[3]});
    case GL_RED_BIAS: return put(kFloat, {t.bias[0]});
    case GL_GREEN_BIAS: return put(kFloat, {t.bias[1]});
    case GL_BLUE_BIAS: return put(kFloat, {t.bias[2]});
    case GL_ALPHA_BIAS: return put(kFloat, {t.bias[3]});
    case GL_DEPTH_SCALE: return put(kFloat, {t.depth_scale});
    case GL_DEPTH_BIAS: return put(kFloat, {t.depth_bias});
    case GL_ZOOM_X: return put(kFloat, {t.zoom_x});
    case GL_ZOOM_Y: return put(kFloat, {t.zoom_y});
    case GL_MAX_PIXEL_MAP_TABLE: return put(kInt, {double(kMaxPixelMapTable)});
    case GL_MAX_EVAL_ORDER: return put(kInt, {double(kMaxEvalOrder)});
    case GL_MAP1_GRID_DOMAIN: return put(kFloat, {p.grid.u1_1, p.grid.u2_1});
    case GL_MAP1_GRID_SEGMENTS: return put(kInt, {double(p.grid.un1)});
    case GL_MAP2_GRID_DOMAIN: return put(kFloat, {p.grid.u1_2, p.grid.u2_2, p.grid.v1_2, p.grid.v2_2});
    case GL_MAP2_GRID_SEGMENTS: return put(kInt, {double(p.grid.un2), double(p.grid.vn2)});
    case GL_ARRAY_BUFFER_BINDING: return put(kInt, {double(p.array_buffer)});
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: return put(kInt, {double(p.element_array_buffer)});
    case GL_VERTEX_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.vertex.buffer)});
    case GL_NORMAL_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.normal.buffer)});
    case GL_COLOR_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.color.buffer)});
    case GL_INDEX_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.index.buffer)});
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.texcoord[cl.client_active].buffer)});
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.edgeflag.buffer)});
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.secondary.buffer)});
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: return put(kInt, {double(cl.fogcoord.buffer)});
    case GL_FRAMEBUFFER_BINDING_EXT: return put(kInt, {double(p.framebuffer_binding)});
    case GL_RENDERBUFFER_BINDING_EXT: return put(kInt, {double(p.renderbuffer_binding)});
    case GL_MAX_COLOR_ATTACHMENTS_EXT: return put(kInt, {double(kMaxColorAttachments)});
    case GL_MAX_RENDERBUFFER_SIZE_EXT: return put(kInt, {double(kMaxRenderbufferSize)});
    default: return false;
  }
}

}  // namespace sgl
