// glGet* values of part 2's state: see state_part2.h.
#include "main/state_part2.h"

#include "texture/texture_object.h"

namespace sgl {

bool lookup_part2(Context* ctx, GLenum pname, double* v, int* n, int* kind) {
  auto put = [&](int k, std::initializer_list<double> vals) {
    *kind = k;
    *n = 0;
    for (double d : vals) v[(*n)++] = d;
    return true;
  };
  const TextureUnitState& tu = ctx->texture.unit[ctx->texture.active];
  const FogState& F = ctx->fog;
  switch (pname) {
    case GL_TEXTURE_BINDING_1D: return put(1, {double(tu.binding[kTex1D])});
    case GL_TEXTURE_BINDING_2D: return put(1, {double(tu.binding[kTex2D])});
    case GL_TEXTURE_BINDING_3D: return put(1, {double(tu.binding[kTex3D])});
    case GL_TEXTURE_BINDING_CUBE_MAP: return put(1, {double(tu.binding[kTexCube])});
    case GL_MAX_TEXTURE_SIZE: return put(1, {double(kMaxTextureSize)});
    case GL_MAX_3D_TEXTURE_SIZE: return put(1, {double(kMax3DTextureSize)});
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: return put(1, {double(kMaxCubeTextureSize)});
    case GL_MAX_TEXTURE_LOD_BIAS: return put(3, {double(kMaxTextureLodBias)});
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: return put(1, {0.0});
    case GL_COMPRESSED_TEXTURE_FORMATS: *n = 0; *kind = 2; return true;
    case GL_FOG_MODE: return put(2, {double(F.mode)});
    case GL_FOG_DENSITY: return put(3, {F.density});
    case GL_FOG_START: return put(3, {F.start});
    case GL_FOG_END: return put(3, {F.end});
    case GL_FOG_INDEX: return put(3, {F.index});
    case GL_FOG_COLOR: return put(4, {F.color[0], F.color[1], F.color[2], F.color[3]});
    case GL_FOG_COORD_SRC: return put(2, {double(F.coord_src)});
    case GL_LIST_BASE: return put(1, {double(ctx->lists.base)});
    case GL_LIST_INDEX: return put(1, {double(ctx->lists.compiling ? ctx->lists.compiling_name : 0)});
    case GL_LIST_MODE: return put(2, {double(ctx->lists.compiling ? ctx->lists.mode : 0)});
    case GL_MAX_LIST_NESTING: return put(1, {double(kMaxListNesting)});
    default: return false;
  }
}

static bool* unit_enable(TextureUnitState& u, int k) {
  bool* slots[8] = {&u.enabled_1d, &u.enabled_2d, &u.enabled_3d, &u.enabled_cube,
                    &u.gen_s,      &u.gen_t,      &u.gen_r,      &u.gen_q};
  return slots[k];
}

void push_texture_attribs(Context* ctx, GLbitfield mask, TexturePushState* out) {
  if (mask & GL_TEXTURE_BIT)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int t = 0; t < kTexTargetCount; ++t) {
        TextureObject* obj = bound_texture(ctx, u, t);
        out->params.push_back({u, t, ctx->texture.unit[u].binding[t], obj->params});
      }
  if (mask & GL_ENABLE_BIT)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int k = 0; k < 8; ++k) out->enables[u][k] = *unit_enable(ctx->texture.unit[u], k);
}

void pop_texture_attribs(Context* ctx, GLbitfield mask, const TexturePushState& saved) {
  if (mask & GL_TEXTURE_BIT)
    for (const SavedTextureParams& s : saved.params) {
      TextureObject* obj = s.name == 0 ? &ctx->textures.defaults[s.target] : nullptr;
      if (s.name != 0) {
        auto it = ctx->textures.objects.find(s.name);
        if (it == ctx->textures.objects.end()) continue;  // deleted meanwhile
        obj = it->second.get();
      }
      obj->params = s.params;
      obj->dirty = true;
    }
  if (mask & GL_ENABLE_BIT)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int k = 0; k < 8; ++k) *unit_enable(ctx->texture.unit[u], k) = saved.enables[u][k];
}

}  // namespace sgl
