// Context snapshots (softgl.h: softgl_context_snapshot): a deep copy of a
// context's ContextState (main/context.h), the shader objects it holds
// through a shared_ptr, and the caller's colour buffer, which the context
// does not own. Copying is a struct copy: every object map is an ObjectMap,
// which copies its objects; what needs more than that is here:
// - colour buffer pointers of the copy point at the original's storage
//   (the front buffer, an installed framebuffer object's colour: a
//   renderbuffer or the RGBA8 copy of a texture) and are re-pointed;
// - the window's back buffer is the caller's memory: its pixels are copied,
//   its binding (pointer, stride, orientation) stays the live context's;
// - texels held by a snapshot are taken off the texture budget and counted
//   again when restored (the same bytes, image by image).
#include <softgl/softgl.h>

#include <cstring>
#include <memory>
#include <vector>

#include "main/context.h"
#include "main/shader_state.h"
#include "raster/raster_queue.h"

namespace sgl {
Context* osmesa_gl_context(OSMesaContext handle);  // osmesa.cpp
}  // namespace sgl

using namespace sgl;

struct softgl_snapshot {
  ContextState state;
  // The caller's colour buffer (the window's back buffer), rows bottom-up, width*4 bytes each.
  std::vector<uint8_t> window_color;
  // Where the installed framebuffer object's colour buffer was: none, the
  // texture copy (fbo.texture_color) or renderbuffer `color_rb`.
  enum class FboColor { None, TextureCopy, Renderbuffer } fbo_color = FboColor::None;
  GLuint color_rb = 0;
  std::vector<size_t> texel_charges;  // TexelCharge::bytes of every image, in traversal order
  size_t bytes = 0;
};

namespace {

Framebuffer& window_fb(ContextState& s) { return s.fbo.installed ? s.fbo.window_fb : s.fb; }

template <typename F>
void for_each_image(TextureTable& t, F&& f) {
  auto object = [&](TextureObject& o) {
    for (auto& face : o.image)
      for (TextureImage& im : face) f(im);
  };
  for (auto& [name, o] : t.objects)
    if (o) object(*o);
  for (TextureObject& o : t.defaults) object(o);
  for (TextureObject& o : t.proxies) object(o);
}

void copy_rows(const ColorBuffer& from, int w, int h, uint8_t* to) {
  for (int y = 0; y < h; ++y) std::memcpy(to + size_t(y) * w * 4, from.pixel(0, y), size_t(w) * 4);
}
void put_rows(const uint8_t* from, int w, int h, const ColorBuffer& to) {
  for (int y = 0; y < h; ++y) std::memcpy(to.pixel(0, y), from + size_t(y) * w * 4, size_t(w) * 4);
}

// The front buffer points at its own store (when allocated).
void repoint_front(Framebuffer& fb) {
  if (!fb.front_lazy && !fb.front_store.empty()) fb.front.data = fb.front_store.data();
}

// The colour buffer an installed framebuffer object draws into, in s.
uint8_t* fbo_color_data(ContextState& s, softgl_snapshot::FboColor where, GLuint rb) {
  switch (where) {
    case softgl_snapshot::FboColor::TextureCopy: return s.fbo.texture_color.data();
    case softgl_snapshot::FboColor::Renderbuffer: {
      auto it = s.fbo.renderbuffers.find(rb);
      return it != s.fbo.renderbuffers.end() && it->second ? it->second->color.data() : nullptr;
    }
    case softgl_snapshot::FboColor::None: break;
  }
  return nullptr;
}

size_t state_bytes(ContextState& s) {
  size_t n = sizeof(ContextState);
  auto fb_bytes = [](const Framebuffer& fb) {
    return fb.front_store.size() + fb.depth.size() * 4 + fb.stencil.size() + fb.accum.size() * 2;
  };
  n += fb_bytes(s.fb) + fb_bytes(s.fbo.window_fb) + s.fbo.texture_color.size();
  for_each_image(s.textures, [&](TextureImage& im) {
    n += im.texels.size() * sizeof(float) + im.texel_codes.size() + im.blocks.size();
  });
  for (auto& [name, b] : s.buffer_objects.objects)
    if (b) n += b->data.size();
  for (auto& [name, rb] : s.fbo.renderbuffers)
    if (rb) n += rb->color.size() + rb->depth.size() * 4 + rb->stencil.size();
  n += s.attrib_stack.size() * sizeof(AttribRecord) + s.vertex_cache.size() * sizeof(Context::CachedVertex);
  return n;
}

}  // namespace

extern "C" {

softgl_snapshot* softgl_context_snapshot(OSMesaContext handle) {
  Context* ctx = osmesa_gl_context(handle);
  if (!ctx || !ctx->ever_current || ctx->in_begin || ctx->lists.compiling) return nullptr;
  for (auto& [name, b] : ctx->buffer_objects.objects)
    if (b && b->mapped) return nullptr;
  raster_flush(ctx);
  auto snap = std::make_unique<softgl_snapshot>();
  snap->state = static_cast<const ContextState&>(*ctx);
  ContextState& s = snap->state;
  if (ctx->shaders) s.shaders = std::make_shared<ShaderState>(*ctx->shaders);
  // colour buffers the copy shares with the context
  repoint_front(s.fb);
  repoint_front(s.fbo.window_fb);
  if (s.fbo.installed) {
    const uint8_t* data = ctx->fb.back.data;
    if (data && data == ctx->fbo.texture_color.data()) {
      snap->fbo_color = softgl_snapshot::FboColor::TextureCopy;
    } else if (data) {
      for (auto& [name, rb] : ctx->fbo.renderbuffers)
        if (rb && rb->color.data() == data) {
          snap->fbo_color = softgl_snapshot::FboColor::Renderbuffer;
          snap->color_rb = name;
        }
    }
    uint8_t* copy = fbo_color_data(s, snap->fbo_color, snap->color_rb);
    s.fb.back.data = s.fb.front.data = copy;
  }
  // the caller's buffer: its pixels, not its address
  Framebuffer& live_window = window_fb(*ctx);
  Framebuffer& window = window_fb(s);
  if (live_window.back.data) {
    snap->window_color.resize(size_t(live_window.width) * live_window.height * 4);
    copy_rows(live_window.back, live_window.width, live_window.height, snap->window_color.data());
  }
  window.back.data = nullptr;
  for_each_image(s.textures, [&](TextureImage& im) {
    snap->texel_charges.push_back(im.charge.bytes);
    im.charge.uncount();
  });
  snap->bytes = sizeof(softgl_snapshot) + state_bytes(s) + snap->window_color.size() +
                snap->texel_charges.size() * sizeof(size_t);
  return snap.release();
}

GLboolean softgl_context_restore(OSMesaContext handle, const softgl_snapshot* snap) {
  Context* ctx = osmesa_gl_context(handle);
  if (!ctx || !snap) return GL_FALSE;
  const ContextState& s = snap->state;
  if (ctx->alpha_bits != s.alpha_bits || ctx->depth_bits != s.depth_bits || ctx->stencil_bits != s.stencil_bits ||
      ctx->accum_bits != s.accum_bits)
    return GL_FALSE;
  raster_flush(ctx);
  const Framebuffer& live_window = window_fb(*ctx);
  const Framebuffer& snap_window = s.fbo.installed ? s.fbo.window_fb : s.fb;
  if (!live_window.back.data || live_window.width != snap_window.width || live_window.height != snap_window.height ||
      snap->window_color.size() != size_t(live_window.width) * live_window.height * 4)
    return GL_FALSE;
  const ColorBuffer back = live_window.back;  // the caller's buffer stays bound
  static_cast<ContextState&>(*ctx) = s;
  if (s.shaders) ctx->shaders = std::make_shared<ShaderState>(*s.shaders);
  repoint_front(ctx->fb);
  repoint_front(ctx->fbo.window_fb);
  if (ctx->fbo.installed) {
    uint8_t* data = fbo_color_data(*ctx, snap->fbo_color, snap->color_rb);
    ctx->fb.back.data = ctx->fb.front.data = data;
  }
  Framebuffer& window = window_fb(*ctx);
  window.back.data = back.data;
  window.back.stride = back.stride;
  window.back.y_up = back.y_up;
  window.back.height = back.height;
  put_rows(snap->window_color.data(), window.width, window.height, window.back);
  size_t i = 0;
  for_each_image(ctx->textures, [&](TextureImage& im) {
    im.charge.count(i < snap->texel_charges.size() ? snap->texel_charges[i] : 0);
    ++i;
  });
  ctx->queued_jobs = 0;
  return GL_TRUE;
}

void softgl_snapshot_free(softgl_snapshot* snap) { delete snap; }

size_t softgl_snapshot_bytes(const softgl_snapshot* snap) { return snap ? snap->bytes : 0; }

}  // extern "C"
