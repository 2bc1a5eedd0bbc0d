// The server attribute stack (GL 2.1 section 6.1.14): glPushAttrib saves the
// groups of its mask, glPopAttrib restores them. The client attribute stack
// (glPushClientAttrib) is in tnl/arrays.cpp.
#include "main/context.h"
#include "main/display_list.h"
#include "texture/texture_attribs.h"
#include "tnl/evaluators.h"

using namespace sgl;

extern "C" {

void glPushAttrib(GLbitfield mask) {
  SGL_DLIST(glPushAttrib(mask));
  SGL_OUTSIDE_BEGIN();
  if (static_cast<int>(ctx->attrib_stack.size()) >= kAttribStackDepth) SGL_ERROR(GL_STACK_OVERFLOW, );
  AttribRecord r;
  r.mask = mask;
  r.current = ctx->current;
  r.point = ctx->point;
  r.line = ctx->line;
  r.polygon = ctx->polygon;
  r.polygon_stipple = ctx->polygon_stipple;
  r.lighting = ctx->lighting;
  r.transform = ctx->transform;
  r.viewport = ctx->viewport;
  r.color = ctx->color;
  r.depth = ctx->depth;
  r.stencil = ctx->stencil;
  r.scissor = ctx->scissor;
  r.hint = ctx->hint;
  r.fog = ctx->fog;
  r.pixel_mode = ctx->pixel_mode;
  r.multisample = ctx->multisample;
  r.accum = ctx->accum;
  r.texture = ctx->texture;
  r.list_base = ctx->lists.base;
  push_eval_state(ctx, &r.eval_grid);
  push_texture_attribs(ctx, mask, &r.texture_push);
  if (mask & GL_ENABLE_BIT) {
    for (GLenum cap : all_enable_caps()) {
      bool v = false;
      get_enable(ctx, cap, &v);
      r.enables.push_back({cap, v});
    }
  }
  ctx->attrib_stack.push_back(std::move(r));
}

void glPopAttrib(void) {
  SGL_DLIST(glPopAttrib());
  SGL_OUTSIDE_BEGIN();
  if (ctx->attrib_stack.empty()) SGL_ERROR(GL_STACK_UNDERFLOW, );
  AttribRecord& r = ctx->attrib_stack.back();
  GLbitfield m = r.mask;
  if (m & GL_CURRENT_BIT) ctx->current = r.current;
  if (m & GL_POINT_BIT) ctx->point = r.point;
  if (m & GL_LINE_BIT) ctx->line = r.line;
  if (m & GL_POLYGON_BIT) ctx->polygon = r.polygon;
  if (m & GL_POLYGON_STIPPLE_BIT) ctx->polygon_stipple = r.polygon_stipple;
  if (m & GL_LIGHTING_BIT) ctx->lighting = r.lighting;
  if (m & GL_TRANSFORM_BIT) ctx->transform = r.transform;
  if (m & GL_VIEWPORT_BIT) ctx->viewport = r.viewport;
  if (m & GL_COLOR_BUFFER_BIT) ctx->color = r.color;
  if (m & GL_DEPTH_BUFFER_BIT) ctx->depth = r.depth;
  if (m & GL_STENCIL_BUFFER_BIT) ctx->stencil = r.stencil;
  if (m & GL_SCISSOR_BIT) ctx->scissor = r.scissor;
  if (m & GL_HINT_BIT) ctx->hint = r.hint;
  if (m & GL_FOG_BIT) ctx->fog = r.fog;
  if (m & GL_PIXEL_MODE_BIT) ctx->pixel_mode = r.pixel_mode;
  if (m & GL_MULTISAMPLE_BIT) ctx->multisample = r.multisample;
  if (m & GL_ACCUM_BUFFER_BIT) ctx->accum = r.accum;
  if (m & GL_TEXTURE_BIT) ctx->texture = r.texture;
  if (m & GL_LIST_BIT) ctx->lists.base = r.list_base;
  if (m & GL_EVAL_BIT) pop_eval_state(ctx, r.eval_grid);
  if (m & GL_ENABLE_BIT) {
    for (auto& e : r.enables) {
      // restore without side effects (no colour-material re-application)
      bool cur = false;
      if (get_enable(ctx, e.first, &cur) && cur != e.second) {
        bool cm = ctx->lighting.color_material;
        set_enable(ctx, e.first, e.second);
        if (e.first != GL_COLOR_MATERIAL) ctx->lighting.color_material = cm;
      }
    }
  }
  pop_texture_attribs(ctx, m, r.texture_push);
  ctx->attrib_stack.pop_back();
}

}  // extern "C"
