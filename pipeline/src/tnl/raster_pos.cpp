// The current raster position (GL 1.5 section 2.13): glRasterPos* runs the
// point through the per-vertex operations (transform, lighting, texgen and
// texture matrices), clip-tests it against the view volume and user clip
// planes (the valid bit) and keeps window coordinates, colours, texture
// coordinates and the raster distance. glWindowPos* (section 2.13.1) sets
// window coordinates directly and takes the current values unprocessed.
#include <cmath>

#include "tnl/clip.h"
#include "main/display_list.h"
#include "main/select_feedback.h"
#include "tnl/vertex.h"

namespace sgl {

static_assert(kRasterUnits == kMaxTextureUnits, "raster position carries every unit's coordinates");

static void set_raster_pos(Context* ctx, float x, float y, float z, float w) {
  Vertex v{};
  v.obj = vec4(x, y, z, w);
  v.edge = true;
  v.fogcoord = ctx->current.fogcoord;
  process_vertex(ctx, &v, VertexUse::kRasterPos);
  RasterPos& rp = ctx->current.raster;
  if (clip_outcode(ctx, v) != 0) {
    rp.valid = false;
    return;
  }
  const ViewportState& vp = ctx->viewport;
  float q = 1.0f / v.clip[3];
  rp.win[0] = (v.clip[0] * q + 1.0f) * (vp.w * 0.5f) + vp.x;
  rp.win[1] = (v.clip[1] * q + 1.0f) * (vp.h * 0.5f) + vp.y;
  double zn = double(v.clip[2]) / double(v.clip[3]);
  rp.win[2] = float(zn * ((vp.far_ - vp.near_) * 0.5) + (vp.far_ + vp.near_) * 0.5);
  rp.win[3] = v.clip[3];
  rp.valid = true;
  rp.color = v.color[0];
  rp.secondary = v.secondary[0];
  rp.index = ctx->current.index;
  for (int u = 0; u < kMaxTextureUnits; ++u) rp.texcoord[u] = v.texcoord[u];
  if (ctx->fog.coord_src == GL_FOG_COORD) rp.distance = ctx->current.fogcoord;
  else rp.distance = std::sqrt(v.eye[0] * v.eye[0] + v.eye[1] * v.eye[1] + v.eye[2] * v.eye[2]);
  if (ctx->render_mode.mode == GL_SELECT) select_hit(ctx, rp.win[2]);
}

static void set_window_pos(Context* ctx, float x, float y, float z) {
  RasterPos& rp = ctx->current.raster;
  const ViewportState& vp = ctx->viewport;
  rp.win[0] = x;
  rp.win[1] = y;
  if (z <= 0.0f) rp.win[2] = float(vp.near_);
  else if (z >= 1.0f) rp.win[2] = float(vp.far_);
  else rp.win[2] = float(vp.near_ + z * (vp.far_ - vp.near_));
  rp.win[3] = 1.0f;
  rp.valid = true;
  const Vec4& c = ctx->current.color;
  rp.color = vec4(clamp01(c[0]), clamp01(c[1]), clamp01(c[2]), clamp01(c[3]));
  const Vec4& s = ctx->current.secondary;
  rp.secondary = vec4(clamp01(s[0]), clamp01(s[1]), clamp01(s[2]), clamp01(s[3]));
  rp.index = ctx->current.index;
  for (int u = 0; u < kMaxTextureUnits; ++u) rp.texcoord[u] = ctx->current.texcoord[u];
  rp.distance = ctx->current.fogcoord;
  if (ctx->render_mode.mode == GL_SELECT) select_hit(ctx, rp.win[2]);
}

}  // namespace sgl

using namespace sgl;

static void raster_pos(float x, float y, float z, float w) {
  SGL_DLIST(raster_pos(x, y, z, w));
  SGL_OUTSIDE_BEGIN();
  set_raster_pos(ctx, x, y, z, w);
}

static void window_pos(float x, float y, float z) {
  SGL_DLIST(window_pos(x, y, z));
  SGL_OUTSIDE_BEGIN();
  set_window_pos(ctx, x, y, z);
}

extern "C" {

#define SGL_RASTER_POS(suffix, T)                                                                              \
  void glRasterPos2##suffix(T x, T y) { raster_pos(float(x), float(y), 0.0f, 1.0f); }                          \
  void glRasterPos3##suffix(T x, T y, T z) { raster_pos(float(x), float(y), float(z), 1.0f); }                 \
  void glRasterPos4##suffix(T x, T y, T z, T w) { raster_pos(float(x), float(y), float(z), float(w)); }        \
  void glRasterPos2##suffix##v(const T* v) { raster_pos(float(v[0]), float(v[1]), 0.0f, 1.0f); }               \
  void glRasterPos3##suffix##v(const T* v) { raster_pos(float(v[0]), float(v[1]), float(v[2]), 1.0f); }        \
  void glRasterPos4##suffix##v(const T* v) { raster_pos(float(v[0]), float(v[1]), float(v[2]), float(v[3])); } \
  void glWindowPos2##suffix(T x, T y) { window_pos(float(x), float(y), 0.0f); }                                \
  void glWindowPos3##suffix(T x, T y, T z) { window_pos(float(x), float(y), float(z)); }                       \
  void glWindowPos2##suffix##v(const T* v) { window_pos(float(v[0]), float(v[1]), 0.0f); }                     \
  void glWindowPos3##suffix##v(const T* v) { window_pos(float(v[0]), float(v[1]), float(v[2])); }

SGL_RASTER_POS(s, GLshort)
SGL_RASTER_POS(i, GLint)
SGL_RASTER_POS(f, GLfloat)
SGL_RASTER_POS(d, GLdouble)
#undef SGL_RASTER_POS

}  // extern "C"
