#include "tnl/clip.h"

namespace sgl {

static float plane_distance(const Context* ctx, const Vertex& v, int plane) {
  const Vec4& c = v.clip;
  switch (plane) {
    case 0: return c[3] + c[0];
    case 1: return c[3] - c[0];
    case 2: return c[3] + c[1];
    case 3: return c[3] - c[1];
    case 4: return c[3] + c[2];
    case 5: return c[3] - c[2];
    default: {
      if (ctx->program_flags.clip_distance) return v.clip_distance[plane - 6];  // GLSL 1.30 gl_ClipDistance
      const Vec4& p = ctx->transform.clip_plane[plane - 6];
      return p[0] * v.eye[0] + p[1] * v.eye[1] + p[2] * v.eye[2] + p[3] * v.eye[3];
    }
  }
}

static uint32_t active_planes(const Context* ctx) {
  uint32_t m = 0x3F;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (ctx->transform.clip_enabled[i]) m |= 1u << (6 + i);
  return m;
}

uint32_t clip_outcode(const Context* ctx, const Vertex& v) {
  // the view volume without branches (plane_distance's six cases), then the
  // enabled user planes (every vertex of every primitive comes here)
  const Vec4& c = v.clip;
  uint32_t code = uint32_t(c[3] + c[0] < 0.0f) | uint32_t(c[3] - c[0] < 0.0f) << 1 | uint32_t(c[3] + c[1] < 0.0f) << 2 |
                  uint32_t(c[3] - c[1] < 0.0f) << 3 | uint32_t(c[3] + c[2] < 0.0f) << 4 |
                  uint32_t(c[3] - c[2] < 0.0f) << 5;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (ctx->transform.clip_enabled[i] && plane_distance(ctx, v, 6 + i) < 0.0f) code |= 1u << (6 + i);
  return code;
}

static Vec4 lerp4(const Vec4& a, const Vec4& b, float t) {
  Vec4 r;
  for (int i = 0; i < 4; ++i) r[i] = a[i] + (b[i] - a[i]) * t;
  return r;
}

Vertex lerp_vertex(const Vertex& a, const Vertex& b, float t, int units) {
  Vertex r = a;
  r.win_valid = false;
  r.obj = lerp4(a.obj, b.obj, t);
  r.eye = lerp4(a.eye, b.eye, t);
  r.clip = lerp4(a.clip, b.clip, t);
  for (int f = 0; f < 2; ++f) {
    r.color[f] = lerp4(a.color[f], b.color[f], t);
    r.secondary[f] = lerp4(a.secondary[f], b.secondary[f], t);
  }
  for (int u = 0; u < units; ++u) r.texcoord[u] = lerp4(a.texcoord[u], b.texcoord[u], t);
  r.fogcoord = a.fogcoord + (b.fogcoord - a.fogcoord) * t;
  for (int i = 0; i < kMaxClipPlanes; ++i)
    r.clip_distance[i] = a.clip_distance[i] + (b.clip_distance[i] - a.clip_distance[i]) * t;
  return r;
}

// Point on edge (in, out) where the distance to the plane is zero,
// interpolated from the inside vertex.
static Vertex intersect(const Vertex& in, float din, const Vertex& out, float dout, int units) {
  float t = din / (din - dout);
  return lerp_vertex(in, out, t, units);
}

void clip_polygon(const Context* ctx, const Vertex* verts, int n, std::vector<Vertex>* out) {
  uint32_t planes = active_planes(ctx);
  const int units = texcoord_units(ctx);
  std::vector<Vertex> a(verts, verts + n), b;
  for (int p = 0; p < 6 + kMaxClipPlanes; ++p) {
    if (!(planes >> p & 1)) continue;
    int m = static_cast<int>(a.size());
    if (m == 0) break;
    bool any_out = false;
    std::vector<float> d(m);
    for (int i = 0; i < m; ++i) {
      d[i] = plane_distance(ctx, a[i], p);
      if (d[i] < 0.0f) any_out = true;
    }
    if (!any_out) continue;
    b.clear();
    for (int i = 0; i < m; ++i) {
      int j = (i + 1) % m;
      const Vertex& vi = a[i];
      const Vertex& vj = a[j];
      bool in_i = d[i] >= 0.0f, in_j = d[j] >= 0.0f;
      if (in_i) b.push_back(vi);
      if (in_i != in_j) {
        Vertex x = in_i ? intersect(vi, d[i], vj, d[j], units) : intersect(vj, d[j], vi, d[i], units);
        // Leaving: the new edge runs along the plane (not a boundary edge).
        // Entering: the rest of the original edge i -> j keeps its flag.
        x.edge = in_i ? false : vi.edge;
        b.push_back(x);
      }
    }
    a.swap(b);
  }
  out->swap(a);
}

bool clip_line(const Context* ctx, Vertex* a, Vertex* b) {
  uint32_t planes = active_planes(ctx);
  const int units = texcoord_units(ctx);
  for (int p = 0; p < 6 + kMaxClipPlanes; ++p) {
    if (!(planes >> p & 1)) continue;
    float da = plane_distance(ctx, *a, p), db = plane_distance(ctx, *b, p);
    if (da < 0.0f && db < 0.0f) return false;
    if (da >= 0.0f && db >= 0.0f) continue;
    if (da < 0.0f) {
      *a = intersect(*b, db, *a, da, units);
    } else {
      *b = intersect(*a, da, *b, db, units);
    }
  }
  return true;
}

}  // namespace sgl
