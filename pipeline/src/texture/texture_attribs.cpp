// glPushAttrib/glPopAttrib of the texture objects' parameters and of every
// unit's texture enables (see texture_attribs.h).
#include "texture/texture_attribs.h"

#include "texture/texture_object.h"

namespace sgl {

constexpr int kUnitEnables = TexturePushState::kEnables;
static_assert(TexturePushState::kUnits == kMaxTextureUnits);

static bool* unit_enable(TextureUnitState& u, int k) {
  bool* slots[kUnitEnables] = {&u.enabled_1d, &u.enabled_2d, &u.enabled_3d, &u.enabled_cube, &u.enabled_rect,
                               &u.gen_s,      &u.gen_t,      &u.gen_r,      &u.gen_q};
  return slots[k];
}

void push_texture_attribs(Context* ctx, GLbitfield mask, TexturePushState* out) {
  if (mask & GL_TEXTURE_BIT)
    for (int u = 0; u < kMaxTextureImageUnits; ++u)
      for (int t = 0; t < kTexTargetCount; ++t) {
        const GLuint name = ctx->texture.binding[u][t];
        // the default objects are one per target: saved once, with unit 0's
        if (u > 0 && name == 0) continue;
        TextureObject* obj = bound_texture(ctx, u, t);
        out->params.push_back({u, t, name, obj->params});
      }
  if (mask & GL_ENABLE_BIT)
    for (int u = 0; u < kMaxTextureUnits; ++u)
      for (int k = 0; k < kUnitEnables; ++k) out->enables[u][k] = *unit_enable(ctx->texture.unit[u], k);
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
      for (int k = 0; k < kUnitEnables; ++k) *unit_enable(ctx->texture.unit[u], k) = saved.enables[u][k];
}

}  // namespace sgl
