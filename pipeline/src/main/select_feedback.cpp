#include "main/select_feedback.h"

#include <algorithm>
#include <cmath>

#include "main/display_list.h"

using namespace sgl;

namespace sgl {

void select_hit(Context* ctx, double z) {
  SelectState& s = ctx->render_mode.select;
  s.hit = true;
  z = std::clamp(z, 0.0, 1.0);
  s.min_z = std::min(s.min_z, z);
  s.max_z = std::max(s.max_z, z);
}

static void select_write(SelectState& s, GLuint v) {
  if (s.count < s.size) s.buffer[s.count++] = v;
  else s.overflow = true;
}

static GLuint scale_z(double z) { return static_cast<GLuint>(std::llround(z * 4294967295.0)); }

// Writes the pending hit record (if the hit flag is set) and clears the flag.
static void write_hit_record(Context* ctx) {
  SelectState& s = ctx->render_mode.select;
  if (!s.hit) return;
  select_write(s, static_cast<GLuint>(s.names.size()));
  select_write(s, scale_z(s.min_z));
  select_write(s, scale_z(s.max_z));
  for (GLuint n : s.names) select_write(s, n);
  ++s.hits;
  s.hit = false;
  s.min_z = 1.0;
  s.max_z = 0.0;
}

void feedback_token(Context* ctx, float v) {
  FeedbackState& f = ctx->render_mode.feedback;
  if (f.count < f.size) f.buffer[f.count++] = v;
  else f.overflow = true;
}

void feedback_vertex(Context* ctx, const float win[4], const Vec4& color, const Vec4& tex) {
  GLenum t = ctx->render_mode.feedback.type;
  feedback_token(ctx, win[0]);
  feedback_token(ctx, win[1]);
  if (t != GL_2D) feedback_token(ctx, win[2]);
  if (t == GL_4D_COLOR_TEXTURE) feedback_token(ctx, win[3]);
  if (t == GL_3D_COLOR || t == GL_3D_COLOR_TEXTURE || t == GL_4D_COLOR_TEXTURE)
    for (int k = 0; k < 4; ++k) feedback_token(ctx, color[k]);
  if (t == GL_3D_COLOR_TEXTURE || t == GL_4D_COLOR_TEXTURE)
    for (int k = 0; k < 4; ++k) feedback_token(ctx, tex[k]);
}

static void fb_vertex(Context* ctx, const RasterVertex& v, const RasterVertex* flat) {
  float win[4] = {v.x, v.y, float(v.z), v.q != 0.0f ? 1.0f / v.q : 0.0f};
  feedback_vertex(ctx, win, flat ? flat->color : v.color, v.texcoord[0]);
}

void select_feedback_polygon(Context* ctx, const bool* edge, const RasterVertex* rv, int n, GLenum mode,
                             const RasterVertex* flat) {
  if (ctx->render_mode.mode == GL_SELECT) {
    for (int i = 0; i < n; ++i) select_hit(ctx, rv[i].z);
    return;
  }
  if (mode == GL_FILL) {
    feedback_token(ctx, float(GL_POLYGON_TOKEN));
    feedback_token(ctx, float(n));
    for (int i = 0; i < n; ++i) fb_vertex(ctx, rv[i], flat);
  } else if (mode == GL_LINE) {
    // Edges from the closing one (n-1 -> 0) on, the order Mesa feeds back.
    bool first = true;
    for (int e = 0; e < n; ++e) {
      const int i = (e + n - 1) % n;
      if (!edge[i]) continue;
      feedback_token(ctx, float(first ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
      first = false;
      fb_vertex(ctx, rv[i], flat);
      fb_vertex(ctx, rv[(i + 1) % n], flat);
    }
  } else {
    for (int i = 0; i < n; ++i) {
      if (!edge[i]) continue;
      feedback_token(ctx, float(GL_POINT_TOKEN));
      fb_vertex(ctx, rv[i], flat);
    }
  }
}

void select_feedback_line(Context* ctx, const RasterVertex& a, const RasterVertex& b, const RasterVertex* flat) {
  if (ctx->render_mode.mode == GL_SELECT) {
    select_hit(ctx, a.z);
    select_hit(ctx, b.z);
    return;
  }
  // The stipple counter is reset at the start of each independent line and
  // each strip (primitive.cpp); nothing advances it in feedback mode, so it
  // marks the first segment.
  feedback_token(ctx, float(ctx->line_stipple_counter == 0 ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
  ctx->line_stipple_counter = 1;
  fb_vertex(ctx, a, flat);
  fb_vertex(ctx, b, flat);
}

void select_feedback_point(Context* ctx, const RasterVertex& v) {
  if (ctx->render_mode.mode == GL_SELECT) {
    select_hit(ctx, v.z);
    return;
  }
  feedback_token(ctx, float(GL_POINT_TOKEN));
  fb_vertex(ctx, v, nullptr);
}

void feedback_raster_token(Context* ctx, GLenum token) {
  const RasterPos& rp = ctx->current.raster;
  if (ctx->render_mode.mode != GL_FEEDBACK || !rp.valid) return;
  feedback_token(ctx, float(token));
  feedback_vertex(ctx, rp.win, rp.color, rp.texcoord[0]);
}

}  // namespace sgl

extern "C" {

GLint glRenderMode(GLenum mode) {
  SGL_OUTSIDE_BEGIN(0);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) SGL_ERROR(GL_INVALID_ENUM, 0);
  RenderModeState& p = ctx->render_mode;
  GLint result = 0;
  switch (p.mode) {
    case GL_SELECT:
      write_hit_record(ctx);
      result = p.select.overflow ? -1 : p.select.hits;
      p.select.count = 0;
      p.select.hits = 0;
      p.select.overflow = false;
      p.select.names.clear();
      break;
    case GL_FEEDBACK:
      result = p.feedback.overflow ? -1 : p.feedback.count;
      p.feedback.count = 0;
      p.feedback.overflow = false;
      break;
    default: break;
  }
  if (mode == GL_SELECT && !p.select.buffer) SGL_ERROR(GL_INVALID_OPERATION, result);
  if (mode == GL_FEEDBACK && !p.feedback.buffer) SGL_ERROR(GL_INVALID_OPERATION, result);
  if (mode == GL_SELECT) {
    p.select.hit = false;
    p.select.min_z = 1.0;
    p.select.max_z = 0.0;
  }
  p.mode = mode;
  return result;
}

void glSelectBuffer(GLsizei size, GLuint* buffer) {
  SGL_OUTSIDE_BEGIN();
  if (size < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (ctx->render_mode.mode == GL_SELECT) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->render_mode.select.buffer = buffer;
  ctx->render_mode.select.size = size;
  ctx->render_mode.select.count = 0;
}

void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  SGL_OUTSIDE_BEGIN();
  if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
      type != GL_4D_COLOR_TEXTURE)
    SGL_ERROR(GL_INVALID_ENUM, );
  if (size < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (ctx->render_mode.mode == GL_FEEDBACK) SGL_ERROR(GL_INVALID_OPERATION, );
  ctx->render_mode.feedback.buffer = buffer;
  ctx->render_mode.feedback.size = size;
  ctx->render_mode.feedback.type = type;
  ctx->render_mode.feedback.count = 0;
}

void glPassThrough(GLfloat token) {
  SGL_DLIST(glPassThrough(token));
  SGL_OUTSIDE_BEGIN();
  if (ctx->render_mode.mode != GL_FEEDBACK) return;
  feedback_token(ctx, float(GL_PASS_THROUGH_TOKEN));
  feedback_token(ctx, token);
}

void glInitNames(void) {
  SGL_DLIST(glInitNames());
  SGL_OUTSIDE_BEGIN();
  if (ctx->render_mode.mode != GL_SELECT) return;
  write_hit_record(ctx);
  ctx->render_mode.select.names.clear();
}

void glPushName(GLuint name) {
  SGL_DLIST(glPushName(name));
  SGL_OUTSIDE_BEGIN();
  if (ctx->render_mode.mode != GL_SELECT) return;
  write_hit_record(ctx);
  if (int(ctx->render_mode.select.names.size()) >= kMaxNameStackDepth) SGL_ERROR(GL_STACK_OVERFLOW, );
  ctx->render_mode.select.names.push_back(name);
}

void glPopName(void) {
  SGL_DLIST(glPopName());
  SGL_OUTSIDE_BEGIN();
  if (ctx->render_mode.mode != GL_SELECT) return;
  write_hit_record(ctx);
  if (ctx->render_mode.select.names.empty()) SGL_ERROR(GL_STACK_UNDERFLOW, );
  ctx->render_mode.select.names.pop_back();
}

void glLoadName(GLuint name) {
  SGL_DLIST(glLoadName(name));
  SGL_OUTSIDE_BEGIN();
  if (ctx->render_mode.mode != GL_SELECT) return;
  if (ctx->render_mode.select.names.empty()) SGL_ERROR(GL_INVALID_OPERATION, );
  write_hit_record(ctx);
  ctx->render_mode.select.names.back() = name;
}

}  // extern "C"
