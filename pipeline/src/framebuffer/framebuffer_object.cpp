// Framebuffer objects: EXT_framebuffer_object, ARB_framebuffer_object's core
// names with separate draw and read bindings, EXT_framebuffer_blit and
// EXT_packed_depth_stencil's depth-stencil renderbuffers and attachments.
//
// The rest of the pipeline draws into Context::fb. Binding a framebuffer
// object for drawing "installs" it: the window's Framebuffer is parked in
// ctx->fbo.window_fb and ctx->fb is rebuilt from the attachments (colour
// buffer pointing at the renderbuffer's RGBA8 storage, or at an RGBA8 copy
// of the attached texture image, of the colour attachment the draw buffer
// names; depth/stencil vectors moved in from their renderbuffers).
// Uninstalling (binding another framebuffer, changing an attachment of the
// bound one, deleting it) moves the storage back and writes the RGBA8 copy
// into the texture image, so a texture rendered to is sampled after
// glBindFramebuffer(GL_FRAMEBUFFER, 0), as the extension's usage model has
// it. A command that reads pixels installs the read framebuffer for its
// duration (ReadFramebufferScope) when it differs from the draw one. Front
// and back of an object are both the installed colour attachment. An
// incomplete framebuffer has width 0, so nothing draws.
//
// Each framebuffer keeps its own draw and read buffer (GL 3.0 4.2.1): the
// bound draw (read) framebuffer's is ColorState::draw_buffer
// (PixelModeState::read_buffer); binding swaps them with the stored ones.
#include <algorithm>
#include <cmath>

#include "framebuffer/framebuffer_object.h"
#include "main/context.h"
#include "raster/raster_queue.h"
#include "raster/fragment_ops.h"
#include "texture/texture_compressed.h"
#include "texture/texture_format.h"
#include "texture/texture_object.h"

using namespace sgl;

namespace {

bool color_format(GLenum f) {
  switch (f) {
    case GL_RGB:
    case GL_RGBA:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
    case GL_R3_G3_B2: return true;
    default: return false;
  }
}
// The base formats of textures Mesa's compatibility profile renders to
// besides RGB and RGBA (its base-format rules with ARB_framebuffer_object):
// every ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY format, sized or not.
bool luminance_alpha_base(GLenum base) {
  return base == GL_ALPHA || base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY;
}
// A renderbuffer format of those bases (GL_ALPHA8, GL_LUMINANCE, ...): its
// base, else 0 (the component counts 1 and 2 too, as in Mesa).
GLenum luminance_alpha_renderbuffer_base(GLenum f) {
  const TextureFormat* tf = f > 4 ? texture_format(f) : nullptr;
  if (!tf || is_integer_format(*tf) || compressed_format(f) || !luminance_alpha_base(tf->base)) return 0;
  return tf->base;
}
bool depth_stencil_format(GLenum f) {
  return f == GL_DEPTH_STENCIL_EXT || f == GL_DEPTH24_STENCIL8_EXT || f == GL_DEPTH32F_STENCIL8;
}
bool depth_format(GLenum f) {
  return f == GL_DEPTH_COMPONENT || f == GL_DEPTH_COMPONENT16 || f == GL_DEPTH_COMPONENT24 ||
         f == GL_DEPTH_COMPONENT32 || depth_stencil_format(f);
}
bool stencil_format(GLenum f) {
  return f == GL_STENCIL_INDEX || f == GL_STENCIL_INDEX1_EXT || f == GL_STENCIL_INDEX4_EXT ||
         f == GL_STENCIL_INDEX8_EXT || f == GL_STENCIL_INDEX16_EXT || depth_stencil_format(f);
}
bool has_alpha_bits(GLenum f) {
  return color_format(f) && f != GL_RGB && f != GL_RGB4 && f != GL_RGB5 && f != GL_RGB8 && f != GL_RGB10 &&
         f != GL_RGB12 && f != GL_RGB16 && f != GL_R3_G3_B2;
}

Renderbuffer* find_rb(Context* ctx, GLuint name) {
  auto it = ctx->fbo.renderbuffers.find(name);
  return it == ctx->fbo.renderbuffers.end() ? nullptr : it->second.get();
}
FramebufferObject* find_fbo(Context* ctx, GLuint name) {
  auto it = ctx->fbo.framebuffers.find(name);
  return it == ctx->fbo.framebuffers.end() ? nullptr : it->second.get();
}

int face_of(GLenum textarget) {
  if (textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
    return int(textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  return 0;
}

TextureObject* find_texture(Context* ctx, GLuint name) {
  auto it = ctx->textures.objects.find(name);
  return it == ctx->textures.objects.end() ? nullptr : it->second.get();
}

TextureImage* attached_image(Context* ctx, const FboAttachment& a) {
  if (a.type != GL_TEXTURE) return nullptr;
  TextureObject* t = find_texture(ctx, a.name);
  if (!t || a.level < 0 || a.level >= kMaxTextureLevels) return nullptr;
  TextureImage* img = &t->image[face_of(a.textarget)][a.level];
  if (!img->defined()) return nullptr;
  // a layer the image lacks: attachment incomplete (GL 3.0 4.4.4)
  const int layers = a.textarget == GL_TEXTURE_1D_ARRAY   ? img->height
                     : a.textarget == GL_TEXTURE_2D_ARRAY ? img->depth
                     : a.textarget == GL_TEXTURE_3D       ? img->depth - 2 * img->border
                                                          : 1;
  const int layer =
      a.textarget == GL_TEXTURE_1D_ARRAY || a.textarget == GL_TEXTURE_2D_ARRAY || a.textarget == GL_TEXTURE_3D
          ? a.zoffset
          : 0;
  return layer >= 0 && layer < layers ? img : nullptr;
}

// The texel an attachment's pixel (x, y) is: the attached layer of a 3D or
// 2D array texture (its zoffset), the attached row of a 1D array texture.
// (Its index in the image's texels.)
size_t attached_texel(const TextureImage* img, const FboAttachment& a, int x, int y) {
  const int b = img->border;
  if (a.textarget == GL_TEXTURE_1D_ARRAY) return img->texel_index(x + b, a.zoffset, 0);
  if (a.textarget == GL_TEXTURE_2D_ARRAY) return img->texel_index(x + b, y + b, a.zoffset);
  if (a.textarget == GL_TEXTURE_3D) return img->texel_index(x + b, y + b, a.zoffset + b);
  return img->texel_index(x + b, y + b, 0);
}

// The size of an attached texture image as a framebuffer sees it (one row of
// a 1D array texture).
void attached_size(const TextureImage* img, const FboAttachment& a, int* w, int* h) {
  *w = img->width - 2 * img->border;
  *h = a.textarget == GL_TEXTURE_1D_ARRAY ? 1 : img->height - 2 * img->border;
}

// Size and internal format of an attachment; false when nothing usable is attached.
bool attachment_info(Context* ctx, const FboAttachment& a, int* w, int* h, GLenum* fmt) {
  if (a.type == GL_RENDERBUFFER_EXT) {
    Renderbuffer* rb = find_rb(ctx, a.name);
    if (!rb || rb->width == 0 || rb->height == 0) return false;
    *w = rb->width;
    *h = rb->height;
    *fmt = rb->internal_format;
    return true;
  }
  if (a.type == GL_TEXTURE) {
    TextureImage* img = attached_image(ctx, a);
    if (!img) return false;
    attached_size(img, a, w, h);
    *fmt = img->internal_format;
    if (img->base_format == GL_DEPTH_COMPONENT) *fmt = depth_stencil_format(*fmt) ? *fmt : GL_DEPTH_COMPONENT;
    if (img->base_format == GL_RGB) *fmt = color_format(*fmt) ? *fmt : GL_RGB;
    if (img->base_format == GL_RGBA) *fmt = color_format(*fmt) ? *fmt : GL_RGBA;
    if (luminance_alpha_base(img->base_format)) *fmt = img->base_format;
    return *w > 0 && *h > 0;
  }
  return false;
}

int color_index(GLenum buf) {
  return buf >= GL_COLOR_ATTACHMENT0_EXT && buf < GL_COLOR_ATTACHMENT0_EXT + kMaxColorAttachments
             ? int(buf - GL_COLOR_ATTACHMENT0_EXT)
             : -1;
}

// Completeness as Mesa decides it where ARB_framebuffer_object is supported:
// every attachment complete, at least one image, one size (soft keeps
// EXT_framebuffer_object's equal-dimensions rule: its buffers share one
// stride); neither differing colour formats nor draw/read buffers naming an
// empty attachment make it incomplete (GL 4.1's rules, which Mesa follows).
GLenum check_status(Context* ctx, const FramebufferObject& f, int* out_w, int* out_h) {
  int w = -1, h = -1, n = 0;
  auto visit = [&](const FboAttachment& a, int kind) -> GLenum {
    if (a.type == GL_NONE) return GL_FRAMEBUFFER_COMPLETE_EXT;
    int aw, ah;
    GLenum fmt;
    if (!attachment_info(ctx, a, &aw, &ah, &fmt)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    // integer textures (EXT_texture_integer): soft has no integer colour buffers
    if (const TextureImage* img = attached_image(ctx, a))
      if (is_integer_format(*texture_format(img->internal_format))) return GL_FRAMEBUFFER_UNSUPPORTED_EXT;
    bool ok = kind == 0   ? color_format(fmt) || luminance_alpha_base(fmt) || luminance_alpha_renderbuffer_base(fmt)
              : kind == 1 ? depth_format(fmt)
                          : stencil_format(fmt);
    if (!ok) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    if (w >= 0 && (aw != w || ah != h)) return GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT;
    w = aw;
    h = ah;
    ++n;
    return GL_FRAMEBUFFER_COMPLETE_EXT;
  };
  for (const FboAttachment& a : f.color)
    if (GLenum e = visit(a, 0); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (GLenum e = visit(f.depth, 1); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (GLenum e = visit(f.stencil, 2); e != GL_FRAMEBUFFER_COMPLETE_EXT) return e;
  if (n == 0) return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT;
  if (out_w) *out_w = w;
  if (out_h) *out_h = h;
  return GL_FRAMEBUFFER_COMPLETE_EXT;
}

GLenum status_of(Context* ctx, GLuint name) {
  FramebufferObject* f = find_fbo(ctx, name);
  return f ? check_status(ctx, *f, nullptr, nullptr) : GL_FRAMEBUFFER_COMPLETE_EXT;
}

// Makes ctx->fb framebuffer object `name` with colour attachment `ci` (-1:
// none; colour writes go to scratch memory).
void install(Context* ctx, GLuint name, int ci) {
  raster_flush(ctx);
  FramebufferObjectState& p = ctx->fbo;
  FramebufferObject* f = find_fbo(ctx, name);
  if (!f || p.installed) return;
  Framebuffer fb;
  int w = 0, h = 0;
  if (check_status(ctx, *f, &w, &h) != GL_FRAMEBUFFER_COMPLETE_EXT) w = h = 0;
  fb.width = w;
  fb.height = h;
  p.texture_color.assign(size_t(w) * h * 4, 0);
  uint8_t* color = p.texture_color.data();
  bool alpha = true;
  GLenum base = 0;  // ColorBuffer::base
  const FboAttachment none;
  const FboAttachment& c = ci >= 0 ? f->color[ci] : none;
  if (w > 0 && c.type == GL_RENDERBUFFER_EXT) {
    Renderbuffer* rb = find_rb(ctx, c.name);
    color = rb->color.data();
    alpha = has_alpha_bits(rb->internal_format);
    if (GLenum b = luminance_alpha_renderbuffer_base(rb->internal_format)) {
      base = b;
      alpha = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA;
    }
  } else if (w > 0 && c.type == GL_TEXTURE) {
    TextureImage* img = attached_image(ctx, c);
    if (luminance_alpha_base(img->base_format)) {
      base = img->base_format;
      alpha = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA;  // L and I: no alpha bits
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float t[4];
        img->texel_values(attached_texel(img, c, x, y), t);
        for (int k = 0; k < 4; ++k) color[(size_t(y) * w + x) * 4 + k] = float_to_u8(t[k]);
      }
  }
  for (ColorBuffer* cb : {&fb.back, &fb.front}) {
    cb->data = w > 0 ? color : nullptr;
    cb->stride = w * 4;
    cb->y_up = true;
    cb->height = h;
    cb->alpha = alpha;
    cb->base = uint16_t(base);
  }
  if (w > 0 && f->depth.type == GL_RENDERBUFFER_EXT) {
    fb.depth = std::move(find_rb(ctx, f->depth.name)->depth);
  } else if (w > 0 && f->depth.type == GL_TEXTURE) {
    TextureImage* img = attached_image(ctx, f->depth);
    fb.depth.resize(size_t(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        float t[4];
        img->texel_values(attached_texel(img, f->depth, x, y), t);
        fb.depth[size_t(y) * w + x] = depth_to_u24(t[0]);
      }
  }
  if (w > 0 && f->stencil.type == GL_RENDERBUFFER_EXT) {
    fb.stencil = std::move(find_rb(ctx, f->stencil.name)->stencil);
  } else if (w > 0 && f->stencil.type == GL_TEXTURE) {
    if (f->texture_stencil.size() != size_t(w) * h) f->texture_stencil.assign(size_t(w) * h, 0);
    fb.stencil = std::move(f->texture_stencil);
  }
  p.window_fb = std::move(ctx->fb);
  ctx->fb = std::move(fb);
  p.installed = true;
  p.installed_name = name;
  p.installed_color = ci;
}

void write_back_texture(Context* ctx, const FboAttachment& a, bool depth) {
  raster_flush(ctx);
  TextureObject* t = find_texture(ctx, a.name);
  TextureImage* img = attached_image(ctx, a);
  if (!t || !img) return;
  Framebuffer& fb = ctx->fb;
  // respecified (glTexImage) while attached: the installed copy no longer fits
  int iw = 0, ih = 0;
  attached_size(img, a, &iw, &ih);
  if (iw != fb.width || ih != fb.height) return;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      const size_t n = attached_texel(img, a, x, y);
      float tx[4];
      img->texel_values(n, tx);
      if (depth) {
        float z = float(double(fb.depth[size_t(y) * fb.width + x]) / kDepthMax);
        tx[0] = tx[1] = tx[2] = z;
      } else if (luminance_alpha_base(img->base_format)) {
        // L and I from R, A from A, quantized as the format stores them
        // (LUMINANCE4_ALPHA4: 4 bits), as Mesa's render writes them
        const uint8_t* c = &ctx->fbo.texture_color[(size_t(y) * fb.width + x) * 4];
        float rgba[4];
        for (int k = 0; k < 4; ++k) rgba[k] = c[k] / 255.0f;
        store_texel(*texture_format(img->internal_format), rgba, tx, TexelSource::kClient);
      } else {
        const uint8_t* c = &ctx->fbo.texture_color[(size_t(y) * fb.width + x) * 4];
        for (int k = 0; k < 4; ++k) tx[k] = c[k] / 255.0f;
      }
      write_texel(*img, n, tx);
    }
  t->dirty = true;
  if (t->params.generate_mipmap && a.level == t->params.base_level) generate_mipmaps(t, face_of(a.textarget));
}

void uninstall(Context* ctx) {
  raster_flush(ctx);
  FramebufferObjectState& p = ctx->fbo;
  if (!p.installed) return;
  FramebufferObject* f = find_fbo(ctx, p.installed_name);
  Framebuffer& fb = ctx->fb;
  if (f && fb.width > 0) {
    const int ci = p.installed_color;
    if (ci >= 0 && f->color[ci].type == GL_TEXTURE) write_back_texture(ctx, f->color[ci], false);
    if (f->depth.type == GL_TEXTURE) write_back_texture(ctx, f->depth, true);
    if (f->depth.type == GL_RENDERBUFFER_EXT)
      if (Renderbuffer* rb = find_rb(ctx, f->depth.name)) rb->depth = std::move(fb.depth);
    if (f->stencil.type == GL_RENDERBUFFER_EXT)
      if (Renderbuffer* rb = find_rb(ctx, f->stencil.name)) rb->stencil = std::move(fb.stencil);
    if (f->stencil.type == GL_TEXTURE) f->texture_stencil = std::move(fb.stencil);
  }
  ctx->fb = std::move(p.window_fb);
  p.window_fb = Framebuffer();
  p.installed = false;
  p.installed_name = 0;
}

// Installs the draw framebuffer (nothing for the window).
void install_draw(Context* ctx) {
  if (ctx->fbo.framebuffer_binding != 0)
    install(ctx, ctx->fbo.framebuffer_binding, color_index(ctx->color.draw_buffer));
}

// Re-derives ctx->fb after a change that may affect the bound framebuffer.
void refresh(Context* ctx) {
  uninstall(ctx);
  install_draw(ctx);
}

FramebufferObject* bound_fbo(Context* ctx, GLenum target, bool* ok) {
  *ok = true;
  switch (target) {
    case GL_FRAMEBUFFER_EXT:
    case GL_DRAW_FRAMEBUFFER_EXT: return find_fbo(ctx, ctx->fbo.framebuffer_binding);
    case GL_READ_FRAMEBUFFER_EXT: return find_fbo(ctx, ctx->fbo.read_framebuffer_binding);
    default: *ok = false; return nullptr;
  }
}

// The attachment points `attachment` names: one, or depth and stencil for
// GL_DEPTH_STENCIL_ATTACHMENT. Zero with the error raised.
int attachment_points(Context* ctx, GLenum target, GLenum attachment, FboAttachment* out[2]) {
  bool ok;
  FramebufferObject* f = bound_fbo(ctx, target, &ok);
  if (!ok) {
    set_error(ctx, GL_INVALID_ENUM);
    return 0;
  }
  if (!f) {
    set_error(ctx, GL_INVALID_OPERATION);
    return 0;
  }
  if (int ci = color_index(attachment); ci >= 0) {
    out[0] = &f->color[ci];
    return 1;
  }
  if (attachment == GL_DEPTH_ATTACHMENT_EXT) {
    out[0] = &f->depth;
    return 1;
  }
  if (attachment == GL_STENCIL_ATTACHMENT_EXT) {
    out[0] = &f->stencil;
    return 1;
  }
  if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
    out[0] = &f->depth;
    out[1] = &f->stencil;
    return 2;
  }
  set_error(ctx, GL_INVALID_ENUM);
  return 0;
}

void attach(Context* ctx, FboAttachment* points[2], int n, const FboAttachment& a) {
  uninstall(ctx);
  for (int i = 0; i < n; ++i) *points[i] = a;
  install_draw(ctx);
}

void framebuffer_texture(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset,
                         int dims) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* points[2];
  const int n = attachment_points(ctx, target, attachment, points);
  if (!n) return;
  FboAttachment a;
  if (texture != 0) {
    TextureObject* t = find_texture(ctx, texture);
    if (!t) SGL_ERROR(GL_INVALID_OPERATION, );
    // dims 0: glFramebufferTextureLayer, of a 3D or array texture
    bool ok =
        dims == 0   ? textarget == GL_TEXTURE_3D || textarget == GL_TEXTURE_1D_ARRAY || textarget == GL_TEXTURE_2D_ARRAY
        : dims == 1 ? textarget == GL_TEXTURE_1D
        : dims == 3 ? textarget == GL_TEXTURE_3D
                    : (textarget == GL_TEXTURE_2D ||
                       (textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z));
    if (!ok) SGL_ERROR(GL_INVALID_ENUM, );
    if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
    a.type = GL_TEXTURE;
    a.name = texture;
    a.textarget = textarget;
    a.level = level;
    a.zoffset = zoffset;
  }
  attach(ctx, points, n, a);
}

// Colour attachment `buf` of the read (or draw) framebuffer installed as
// ctx->fb matches what a command needs now.
bool installed_matches(Context* ctx, GLuint name, GLenum buf) {
  const FramebufferObjectState& p = ctx->fbo;
  if (name == 0) return !p.installed;
  return p.installed && p.installed_name == name && p.installed_color == color_index(buf);
}

void bind_framebuffer(Context* ctx, GLenum target, GLuint name) {
  FramebufferObjectState& p = ctx->fbo;
  const bool draw = target != GL_READ_FRAMEBUFFER_EXT, read = target != GL_DRAW_FRAMEBUFFER_EXT;
  uninstall(ctx);
  if (name) {
    auto& slot = p.framebuffers[name];
    if (!slot) slot = std::make_unique<FramebufferObject>();
  }
  // the bound framebuffer's buffer (draw or read) is the context's; the
  // others keep theirs, the window's in window_slot
  auto rebind = [&](GLuint* binding, GLenum FramebufferObject::*buffer, GLenum* current, GLenum* window_slot) {
    if (*binding == name) return;
    FramebufferObject* old = find_fbo(ctx, *binding);
    (old ? old->*buffer : *window_slot) = *current;
    FramebufferObject* now = find_fbo(ctx, name);
    *current = now ? now->*buffer : *window_slot;
    *binding = name;
  };
  if (draw)
    rebind(&p.framebuffer_binding, &FramebufferObject::draw_buffer, &ctx->color.draw_buffer, &p.window_draw_buffer);
  if (read)
    rebind(&p.read_framebuffer_binding, &FramebufferObject::read_buffer, &ctx->pixel_mode.read_buffer,
           &p.window_read_buffer);
  install_draw(ctx);
}

bool valid_framebuffer_target(GLenum target) {
  return target == GL_FRAMEBUFFER_EXT || target == GL_DRAW_FRAMEBUFFER_EXT || target == GL_READ_FRAMEBUFFER_EXT;
}

void renderbuffer_storage(Context* ctx, GLenum target, GLsizei samples, GLenum internal_format, GLsizei w, GLsizei h) {
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  const bool color = color_format(internal_format) || luminance_alpha_renderbuffer_base(internal_format);
  if (!color && !depth_format(internal_format) && !stencil_format(internal_format)) SGL_ERROR(GL_INVALID_ENUM, );
  if (w < 0 || h < 0 || w > kMaxRenderbufferSize || h > kMaxRenderbufferSize) SGL_ERROR(GL_INVALID_VALUE, );
  if (samples < 0 || samples > kMaxSamples) SGL_ERROR(GL_INVALID_VALUE, );
  Renderbuffer* rb = find_rb(ctx, ctx->fbo.renderbuffer_binding);
  if (!rb) SGL_ERROR(GL_INVALID_OPERATION, );
  uninstall(ctx);
  rb->internal_format = internal_format;
  rb->width = w;
  rb->height = h;
  rb->samples = samples;
  size_t n = size_t(w) * h;
  rb->color.assign(color ? n * 4 : 0, 0);
  rb->depth.assign(depth_format(internal_format) ? n : 0, 0);
  rb->stencil.assign(stencil_format(internal_format) ? n : 0, 0);
  install_draw(ctx);
}

// GL_FRAMEBUFFER_ATTACHMENT_{RED..STENCIL}_SIZE of an attachment's image.
int attachment_bits(Context* ctx, const FboAttachment& a, GLenum pname) {
  int w, h;
  GLenum fmt;
  if (!attachment_info(ctx, a, &w, &h, &fmt)) return 0;
  const bool c = color_format(fmt);
  const TextureImage* img = a.type == GL_TEXTURE ? attached_image(ctx, a) : nullptr;
  if (const TextureFormat* tf = img ? texture_format(img->internal_format) : nullptr) {
    const bool depth = tf->base == GL_DEPTH_COMPONENT;
    switch (pname) {
      case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: return depth ? 0 : tf->bits[0];
      case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: return depth ? 0 : tf->bits[1];
      case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: return depth ? 0 : tf->bits[2];
      case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: return tf->base == GL_RGBA ? tf->bits[3] : 0;
      case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: return depth ? tf->bits[0] : 0;
      case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: return tf->stencil_bits;
      default: return 0;
    }
  }
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: return c ? 8 : 0;
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: return has_alpha_bits(fmt) ? 8 : 0;
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: return depth_format(fmt) ? 24 : 0;
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: return stencil_format(fmt) ? 8 : 0;
    default: return 0;
  }
}

}  // namespace

namespace sgl {

void park_framebuffer_object(Context* ctx) { uninstall(ctx); }
void restore_framebuffer_object(Context* ctx) { install_draw(ctx); }

ReadFramebufferScope::ReadFramebufferScope(Context* ctx) : ctx_(ctx) {
  const FramebufferObjectState& p = ctx->fbo;
  if (p.read_framebuffer_binding == p.framebuffer_binding &&
      (p.read_framebuffer_binding == 0 || color_index(ctx->pixel_mode.read_buffer) == p.installed_color))
    return;
  if (installed_matches(ctx, p.read_framebuffer_binding, ctx->pixel_mode.read_buffer)) return;
  uninstall(ctx);
  if (p.read_framebuffer_binding != 0)
    install(ctx, p.read_framebuffer_binding, color_index(ctx->pixel_mode.read_buffer));
  swapped_ = true;
}

ReadFramebufferScope::~ReadFramebufferScope() {
  if (swapped_) refresh(ctx_);
}

bool draw_framebuffer_complete(Context* ctx) {
  if (status_of(ctx, ctx->fbo.framebuffer_binding) == GL_FRAMEBUFFER_COMPLETE_EXT) return true;
  set_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
  return false;
}

bool read_framebuffer_complete(Context* ctx) {
  if (status_of(ctx, ctx->fbo.read_framebuffer_binding) == GL_FRAMEBUFFER_COMPLETE_EXT) return true;
  set_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION_EXT);
  return false;
}

GLenum check_framebuffer_object_buffer(Context*, GLenum buf, bool) {
  if (buf == GL_NONE || color_index(buf) >= 0) return GL_NO_ERROR;
  if (buf >= GL_COLOR_ATTACHMENT0_EXT && buf <= GL_COLOR_ATTACHMENT15_EXT) return GL_INVALID_OPERATION;
  switch (buf) {
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_RIGHT:
    case GL_FRONT_LEFT:
    case GL_FRONT_RIGHT:
    case GL_BACK_LEFT:
    case GL_BACK_RIGHT:
    case GL_FRONT_AND_BACK: return GL_INVALID_OPERATION;
    default:
      if (buf >= GL_AUX0 && buf <= GL_AUX3) return GL_INVALID_OPERATION;
      return GL_INVALID_ENUM;
  }
}

void framebuffer_draw_buffer_changed(Context* ctx) {
  if (ctx->fbo.framebuffer_binding != 0 && ctx->fbo.installed_color != color_index(ctx->color.draw_buffer))
    refresh(ctx);
}

}  // namespace sgl

extern "C" {

void glGenRenderbuffers(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->fbo.renderbuffers.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->fbo.renderbuffers.count(ctx->fbo.next_renderbuffer)) ++ctx->fbo.next_renderbuffer;
    names[i] = ctx->fbo.next_renderbuffer++;
    ctx->fbo.renderbuffers[names[i]] = nullptr;
  }
}

void glDeleteRenderbuffers(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  uninstall(ctx);
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (!name) continue;
    if (ctx->fbo.renderbuffer_binding == name) ctx->fbo.renderbuffer_binding = 0;
    // detached from the bound draw and read framebuffers (GL 3.0 4.4.2)
    for (GLuint bound : {ctx->fbo.framebuffer_binding, ctx->fbo.read_framebuffer_binding})
      if (FramebufferObject* f = find_fbo(ctx, bound)) {
        for (FboAttachment* a : {&f->color[0], &f->color[1], &f->color[2], &f->color[3], &f->depth, &f->stencil})
          if (a->type == GL_RENDERBUFFER_EXT && a->name == name) *a = FboAttachment();
      }
    ctx->fbo.renderbuffers.erase(name);
  }
  install_draw(ctx);
}

GLboolean glIsRenderbuffer(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return find_rb(ctx, name) ? GL_TRUE : GL_FALSE;
}

// Any name binds, generated or not: GL 3.0 deprecates names the program
// makes up but keeps them in the compatibility profile, as Mesa does for
// the core entry points too.
void glBindRenderbufferEXT(GLenum target, GLuint name) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  if (name) {
    auto& slot = ctx->fbo.renderbuffers[name];
    if (!slot) slot = std::make_unique<Renderbuffer>();
  }
  ctx->fbo.renderbuffer_binding = name;
}

void glBindRenderbuffer(GLenum target, GLuint name) { glBindRenderbufferEXT(target, name); }

void glRenderbufferStorage(GLenum target, GLenum internal_format, GLsizei w, GLsizei h) {
  SGL_OUTSIDE_BEGIN();
  renderbuffer_storage(ctx, target, 0, internal_format, w, h);
}

void glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internal_format, GLsizei w, GLsizei h) {
  SGL_OUTSIDE_BEGIN();
  renderbuffer_storage(ctx, target, samples, internal_format, w, h);
}

void glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  Renderbuffer* rb = find_rb(ctx, ctx->fbo.renderbuffer_binding);
  if (!rb) SGL_ERROR(GL_INVALID_OPERATION, );
  const GLenum f = rb->internal_format;
  const bool c = color_format(f);
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH_EXT: *v = rb->width; break;
    case GL_RENDERBUFFER_HEIGHT_EXT: *v = rb->height; break;
    case GL_RENDERBUFFER_INTERNAL_FORMAT_EXT: *v = GLint(f); break;
    case GL_RENDERBUFFER_SAMPLES: *v = rb->samples; break;
    case GL_RENDERBUFFER_RED_SIZE_EXT:
    case GL_RENDERBUFFER_GREEN_SIZE_EXT:
    case GL_RENDERBUFFER_BLUE_SIZE_EXT: *v = c ? 8 : 0; break;
    case GL_RENDERBUFFER_ALPHA_SIZE_EXT: *v = has_alpha_bits(f) ? 8 : 0; break;
    case GL_RENDERBUFFER_DEPTH_SIZE_EXT: *v = depth_format(f) ? 24 : 0; break;
    case GL_RENDERBUFFER_STENCIL_SIZE_EXT: *v = stencil_format(f) ? 8 : 0; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGenFramebuffers(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->fbo.framebuffers.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->fbo.framebuffers.count(ctx->fbo.next_framebuffer)) ++ctx->fbo.next_framebuffer;
    names[i] = ctx->fbo.next_framebuffer++;
    ctx->fbo.framebuffers[names[i]] = nullptr;
  }
}

// GL_FRAMEBUFFER binds both the draw and the read framebuffer,
// GL_DRAW_FRAMEBUFFER/GL_READ_FRAMEBUFFER (EXT_framebuffer_blit) one of them;
// any name binds (as glBindRenderbuffer).
void glBindFramebufferEXT(GLenum target, GLuint name) {
  SGL_OUTSIDE_BEGIN();
  if (!valid_framebuffer_target(target)) SGL_ERROR(GL_INVALID_ENUM, );
  bind_framebuffer(ctx, target, name);
}

void glBindFramebuffer(GLenum target, GLuint name) { glBindFramebufferEXT(target, name); }

void glDeleteFramebuffers(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (!name || !ctx->fbo.framebuffers.count(name)) continue;
    // a bound framebuffer is unbound first (its binding reverts to the window)
    if (ctx->fbo.framebuffer_binding == name) bind_framebuffer(ctx, GL_DRAW_FRAMEBUFFER_EXT, 0);
    if (ctx->fbo.read_framebuffer_binding == name) bind_framebuffer(ctx, GL_READ_FRAMEBUFFER_EXT, 0);
    ctx->fbo.framebuffers.erase(name);
  }
}

GLboolean glIsFramebuffer(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return find_fbo(ctx, name) ? GL_TRUE : GL_FALSE;
}

GLenum glCheckFramebufferStatus(GLenum target) {
  SGL_OUTSIDE_BEGIN(0);
  if (!valid_framebuffer_target(target)) SGL_ERROR(GL_INVALID_ENUM, 0);
  return status_of(
      ctx, target == GL_READ_FRAMEBUFFER_EXT ? ctx->fbo.read_framebuffer_binding : ctx->fbo.framebuffer_binding);
}

void glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  framebuffer_texture(target, attachment, textarget, texture, level, 0, 1);
}
void glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  framebuffer_texture(target, attachment, textarget, texture, level, 0, 2);
}
void glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level,
                            GLint zoffset) {
  framebuffer_texture(target, attachment, textarget, texture, level, zoffset, 3);
}

// A layer of a 3D texture or of a 1D or 2D array texture (soft has no
// cube-map-array textures).
void glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer) {
  SGL_GET_CTX();
  GLenum textarget = GL_TEXTURE_3D;
  if (texture != 0) {
    TextureObject* t = find_texture(ctx, texture);
    if (t) textarget = t->target;
    if (t && textarget != GL_TEXTURE_3D && textarget != GL_TEXTURE_1D_ARRAY && textarget != GL_TEXTURE_2D_ARRAY &&
        !ctx->in_begin)
      SGL_ERROR(GL_INVALID_OPERATION, );
    if (layer < 0 && !ctx->in_begin) SGL_ERROR(GL_INVALID_VALUE, );
  }
  framebuffer_texture(target, attachment, textarget, texture, level, layer, 0);
}

void glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum rbtarget, GLuint rb) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* points[2];
  const int n = attachment_points(ctx, target, attachment, points);
  if (!n) return;
  if (rbtarget != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  if (rb && !find_rb(ctx, rb)) SGL_ERROR(GL_INVALID_OPERATION, );
  FboAttachment a;
  if (rb != 0) {
    a.type = GL_RENDERBUFFER_EXT;
    a.name = rb;
  }
  attach(ctx, points, n, a);
}

void glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* points[2];
  const int n = attachment_points(ctx, target, attachment, points);
  if (!n) return;
  // GL_DEPTH_STENCIL_ATTACHMENT: one object attached to both, else an error
  if (n == 2 && (points[0]->type != points[1]->type || points[0]->name != points[1]->name))
    SGL_ERROR(GL_INVALID_OPERATION, );
  const FboAttachment* a = points[0];
  const bool texture = a->type == GL_TEXTURE;
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT: *v = GLint(a->type); return;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT: *v = GLint(a->name); return;
    default: break;
  }
  if (a->type == GL_NONE) SGL_ERROR(GL_INVALID_ENUM, );
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT:
      if (!texture) SGL_ERROR(GL_INVALID_ENUM, );
      *v = a->level;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_EXT:
      if (!texture) SGL_ERROR(GL_INVALID_ENUM, );
      *v = (a->textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a->textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
               ? GLint(a->textarget)
               : 0;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT:  // = GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER
      if (!texture) SGL_ERROR(GL_INVALID_ENUM, );
      *v = a->zoffset;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: *v = GL_LINEAR; break;
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
      if (n == 2) SGL_ERROR(GL_INVALID_OPERATION, );
      *v = attachment == GL_STENCIL_ATTACHMENT_EXT ? GL_UNSIGNED_INT : GL_UNSIGNED_NORMALIZED;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: *v = attachment_bits(ctx, *a, pname); break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGenerateMipmap(GLenum target) {
  SGL_OUTSIDE_BEGIN();
  int t = -1;
  switch (target) {
    case GL_TEXTURE_1D: t = kTex1D; break;
    case GL_TEXTURE_2D: t = kTex2D; break;
    case GL_TEXTURE_3D: t = kTex3D; break;
    case GL_TEXTURE_CUBE_MAP: t = kTexCube; break;
    case GL_TEXTURE_1D_ARRAY: t = kTex1DArray; break;
    case GL_TEXTURE_2D_ARRAY: t = kTex2DArray; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  raster_flush(ctx);  // queued triangles may sample this texture
  refresh(ctx);       // a texture being rendered to gets its latest contents first
  TextureObject* obj = bound_texture(ctx, int(ctx->texture.active), t);
  if (!obj) return;
  // integer formats cannot be filtered (Mesa's GL_INVALID_OPERATION, that of GL 4.x)
  const int base = obj->params.base_level;
  if (base < kMaxTextureLevels && obj->image[0][base].defined() &&
      is_integer_format(*texture_format(obj->image[0][base].internal_format)))
    SGL_ERROR(GL_INVALID_OPERATION, );
  for (int face = 0; face < (t == kTexCube ? 6 : 1); ++face) generate_mipmaps(obj, face);
  obj->dirty = true;
}

}  // extern "C"
