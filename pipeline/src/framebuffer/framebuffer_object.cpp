// EXT_framebuffer_object: renderbuffers, framebuffer objects with
// renderbuffer and texture attachments, completeness, render to texture.
//
// The rest of the pipeline draws into Context::fb. Binding a framebuffer
// object "installs" it: the window's Framebuffer is parked in
// ctx->fbo.window_fb and ctx->fb is rebuilt from the attachments (colour
// buffer pointing at the renderbuffer's RGBA8 storage, or at an RGBA8 copy
// of the attached texture image; depth/stencil vectors moved in from their
// renderbuffers). Uninstalling (binding another framebuffer, changing an
// attachment of the bound one, deleting it) moves the storage back and
// writes the RGBA8 copy into the texture image, so a texture rendered to is
// sampled after glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0), as the
// extension's usage model has it. Front and back of an FBO are both colour
// attachment 0. An incomplete framebuffer has width 0, so nothing draws.
#include <algorithm>
#include <cmath>

#include "main/context.h"
#include "raster/raster_queue.h"
#include "raster/fragment_ops.h"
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
bool depth_format(GLenum f) {
  return f == GL_DEPTH_COMPONENT || f == GL_DEPTH_COMPONENT16 || f == GL_DEPTH_COMPONENT24 || f == GL_DEPTH_COMPONENT32;
}
bool stencil_format(GLenum f) {
  return f == GL_STENCIL_INDEX || f == GL_STENCIL_INDEX1_EXT || f == GL_STENCIL_INDEX4_EXT ||
         f == GL_STENCIL_INDEX8_EXT || f == GL_STENCIL_INDEX16_EXT;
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
  return img->defined() ? img : nullptr;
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
    *w = img->width - 2 * img->border;
    *h = img->height - 2 * img->border;
    *fmt = img->base_format == GL_DEPTH_COMPONENT ? GL_DEPTH_COMPONENT : img->internal_format;
    if (img->base_format == GL_RGB) *fmt = color_format(*fmt) ? *fmt : GL_RGB;
    if (img->base_format == GL_RGBA) *fmt = color_format(*fmt) ? *fmt : GL_RGBA;
    return *w > 0 && *h > 0;
  }
  return false;
}

GLenum check_status(Context* ctx, const FramebufferObject& f, int* out_w, int* out_h) {
  int w = -1, h = -1, n = 0;
  GLenum color_fmt = 0;
  auto visit = [&](const FboAttachment& a, int kind) -> GLenum {
    if (a.type == GL_NONE) return GL_FRAMEBUFFER_COMPLETE_EXT;
    int aw, ah;
    GLenum fmt;
    if (!attachment_info(ctx, a, &aw, &ah, &fmt)) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    bool ok = kind == 0 ? color_format(fmt) : kind == 1 ? depth_format(fmt) : stencil_format(fmt);
    if (!ok) return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT_EXT;
    if (kind == 0) {
      if (color_fmt && color_fmt != fmt) return GL_FRAMEBUFFER_INCOMPLETE_FORMATS_EXT;
      color_fmt = fmt;
    }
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
  if (ctx->color.draw_buffer != GL_NONE && f.color[0].type == GL_NONE) return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER_EXT;
  if (ctx->pixel_mode.read_buffer != GL_NONE && f.color[0].type == GL_NONE)
    return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER_EXT;
  if (out_w) *out_w = w;
  if (out_h) *out_h = h;
  return GL_FRAMEBUFFER_COMPLETE_EXT;
}

void install(Context* ctx) {
  raster_flush(ctx);
  FramebufferObjectState& p = ctx->fbo;
  FramebufferObject* f = find_fbo(ctx, p.framebuffer_binding);
  if (!f || p.installed) return;
  Framebuffer fb;
  int w = 0, h = 0;
  if (check_status(ctx, *f, &w, &h) != GL_FRAMEBUFFER_COMPLETE_EXT) w = h = 0;
  fb.width = w;
  fb.height = h;
  p.texture_color.assign(size_t(w) * h * 4, 0);
  uint8_t* color = p.texture_color.data();
  const FboAttachment& c0 = f->color[0];
  if (w > 0 && c0.type == GL_RENDERBUFFER_EXT) {
    color = find_rb(ctx, c0.name)->color.data();
  } else if (w > 0 && c0.type == GL_TEXTURE) {
    const TextureImage* img = attached_image(ctx, c0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* t = img->texel(x + img->border, y + img->border, 0);
        for (int k = 0; k < 4; ++k) color[(size_t(y) * w + x) * 4 + k] = float_to_u8(t[k]);
      }
  }
  for (ColorBuffer* cb : {&fb.back, &fb.front}) {
    cb->data = w > 0 ? color : nullptr;
    cb->stride = w * 4;
    cb->y_up = true;
    cb->height = h;
  }
  if (w > 0 && f->depth.type == GL_RENDERBUFFER_EXT) {
    fb.depth = std::move(find_rb(ctx, f->depth.name)->depth);
  } else if (w > 0 && f->depth.type == GL_TEXTURE) {
    const TextureImage* img = attached_image(ctx, f->depth);
    fb.depth.resize(size_t(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        fb.depth[size_t(y) * w + x] = depth_to_u24(img->texel(x + img->border, y + img->border, 0)[0]);
  }
  if (w > 0 && f->stencil.type == GL_RENDERBUFFER_EXT) fb.stencil = std::move(find_rb(ctx, f->stencil.name)->stencil);
  p.window_fb = std::move(ctx->fb);
  ctx->fb = std::move(fb);
  p.installed = true;
}

void write_back_texture(Context* ctx, const FboAttachment& a, bool depth) {
  raster_flush(ctx);
  TextureObject* t = find_texture(ctx, a.name);
  TextureImage* img = attached_image(ctx, a);
  if (!t || !img) return;
  Framebuffer& fb = ctx->fb;
  // respecified (glTexImage) while attached: the installed copy no longer fits
  if (img->width - 2 * img->border != fb.width || img->height - 2 * img->border != fb.height) return;
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) {
      float* tx = const_cast<float*>(img->texel(x + img->border, y + img->border, 0));
      if (depth) {
        float z = float(double(fb.depth[size_t(y) * fb.width + x]) / kDepthMax);
        tx[0] = tx[1] = tx[2] = z;
      } else {
        const uint8_t* c = &ctx->fbo.texture_color[(size_t(y) * fb.width + x) * 4];
        for (int k = 0; k < 4; ++k) tx[k] = c[k] / 255.0f;
      }
    }
  if (t->params.generate_mipmap && a.level == t->params.base_level) generate_mipmaps(t, face_of(a.textarget));
}

void uninstall(Context* ctx) {
  raster_flush(ctx);
  FramebufferObjectState& p = ctx->fbo;
  if (!p.installed) return;
  FramebufferObject* f = find_fbo(ctx, p.framebuffer_binding);
  Framebuffer& fb = ctx->fb;
  if (f && fb.width > 0) {
    if (f->color[0].type == GL_TEXTURE) write_back_texture(ctx, f->color[0], false);
    if (f->depth.type == GL_TEXTURE) write_back_texture(ctx, f->depth, true);
    if (f->depth.type == GL_RENDERBUFFER_EXT)
      if (Renderbuffer* rb = find_rb(ctx, f->depth.name)) rb->depth = std::move(fb.depth);
    if (f->stencil.type == GL_RENDERBUFFER_EXT)
      if (Renderbuffer* rb = find_rb(ctx, f->stencil.name)) rb->stencil = std::move(fb.stencil);
  }
  ctx->fb = std::move(p.window_fb);
  p.window_fb = Framebuffer();
  p.installed = false;
}

// Re-derives ctx->fb after a change that may affect the bound framebuffer.
void refresh(Context* ctx) {
  if (ctx->fbo.framebuffer_binding == 0) return;
  uninstall(ctx);
  install(ctx);
}

FboAttachment* attachment_point(Context* ctx, GLenum target, GLenum attachment) {
  if (target != GL_FRAMEBUFFER_EXT) {
    set_error(ctx, GL_INVALID_ENUM);
    return nullptr;
  }
  FramebufferObject* f = find_fbo(ctx, ctx->fbo.framebuffer_binding);
  if (!f) {
    set_error(ctx, GL_INVALID_OPERATION);
    return nullptr;
  }
  if (attachment >= GL_COLOR_ATTACHMENT0_EXT && attachment < GL_COLOR_ATTACHMENT0_EXT + kMaxColorAttachments)
    return &f->color[attachment - GL_COLOR_ATTACHMENT0_EXT];
  if (attachment == GL_DEPTH_ATTACHMENT_EXT) return &f->depth;
  if (attachment == GL_STENCIL_ATTACHMENT_EXT) return &f->stencil;
  set_error(ctx, GL_INVALID_ENUM);
  return nullptr;
}

void framebuffer_texture(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level, GLint zoffset,
                         int dims) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* a = attachment_point(ctx, target, attachment);
  if (!a) return;
  if (texture != 0) {
    TextureObject* t = find_texture(ctx, texture);
    if (!t) SGL_ERROR(GL_INVALID_OPERATION, );
    bool ok = dims == 1   ? textarget == GL_TEXTURE_1D
              : dims == 3 ? textarget == GL_TEXTURE_3D
                          : (textarget == GL_TEXTURE_2D || (textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X &&
                                                            textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z));
    if (!ok) SGL_ERROR(GL_INVALID_ENUM, );
    if (level < 0 || level >= kMaxTextureLevels) SGL_ERROR(GL_INVALID_VALUE, );
  }
  uninstall(ctx);
  if (texture == 0) {
    *a = FboAttachment();
  } else {
    a->type = GL_TEXTURE;
    a->name = texture;
    a->textarget = textarget;
    a->level = level;
    a->zoffset = zoffset;
  }
  install(ctx);
}

}  // namespace

extern "C" {

void glGenRenderbuffersEXT(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->fbo.renderbuffers.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->fbo.renderbuffers.count(ctx->fbo.next_renderbuffer)) ++ctx->fbo.next_renderbuffer;
    names[i] = ctx->fbo.next_renderbuffer++;
    ctx->fbo.renderbuffers[names[i]] = nullptr;
  }
}

void glDeleteRenderbuffersEXT(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  uninstall(ctx);
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (!name) continue;
    if (ctx->fbo.renderbuffer_binding == name) ctx->fbo.renderbuffer_binding = 0;
    if (FramebufferObject* f = find_fbo(ctx, ctx->fbo.framebuffer_binding)) {
      for (FboAttachment* a : {&f->color[0], &f->color[1], &f->color[2], &f->color[3], &f->depth, &f->stencil})
        if (a->type == GL_RENDERBUFFER_EXT && a->name == name) *a = FboAttachment();
    }
    ctx->fbo.renderbuffers.erase(name);
  }
  install(ctx);
}

GLboolean glIsRenderbufferEXT(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return find_rb(ctx, name) ? GL_TRUE : GL_FALSE;
}

void glBindRenderbufferEXT(GLenum target, GLuint name) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  if (name) {
    auto& slot = ctx->fbo.renderbuffers[name];
    if (!slot) slot = std::make_unique<Renderbuffer>();
  }
  ctx->fbo.renderbuffer_binding = name;
}

void glRenderbufferStorageEXT(GLenum target, GLenum internal_format, GLsizei w, GLsizei h) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  if (!color_format(internal_format) && !depth_format(internal_format) && !stencil_format(internal_format))
    SGL_ERROR(GL_INVALID_ENUM, );
  if (w < 0 || h < 0 || w > kMaxRenderbufferSize || h > kMaxRenderbufferSize) SGL_ERROR(GL_INVALID_VALUE, );
  Renderbuffer* rb = find_rb(ctx, ctx->fbo.renderbuffer_binding);
  if (!rb) SGL_ERROR(GL_INVALID_OPERATION, );
  uninstall(ctx);
  rb->internal_format = internal_format;
  rb->width = w;
  rb->height = h;
  size_t n = size_t(w) * h;
  rb->color.assign(color_format(internal_format) ? n * 4 : 0, 0);
  rb->depth.assign(depth_format(internal_format) ? n : 0, 0);
  rb->stencil.assign(stencil_format(internal_format) ? n : 0, 0);
  install(ctx);
}

void glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  Renderbuffer* rb = find_rb(ctx, ctx->fbo.renderbuffer_binding);
  if (!rb) SGL_ERROR(GL_INVALID_OPERATION, );
  const GLenum f = rb->internal_format;
  const bool c = color_format(f), has_alpha = c && f != GL_RGB && f != GL_RGB4 && f != GL_RGB5 && f != GL_RGB8 &&
                                              f != GL_RGB10 && f != GL_RGB12 && f != GL_RGB16 && f != GL_R3_G3_B2;
  switch (pname) {
    case GL_RENDERBUFFER_WIDTH_EXT: *v = rb->width; break;
    case GL_RENDERBUFFER_HEIGHT_EXT: *v = rb->height; break;
    case GL_RENDERBUFFER_INTERNAL_FORMAT_EXT: *v = GLint(f); break;
    case GL_RENDERBUFFER_RED_SIZE_EXT:
    case GL_RENDERBUFFER_GREEN_SIZE_EXT:
    case GL_RENDERBUFFER_BLUE_SIZE_EXT: *v = c ? 8 : 0; break;
    case GL_RENDERBUFFER_ALPHA_SIZE_EXT: *v = has_alpha ? 8 : 0; break;
    case GL_RENDERBUFFER_DEPTH_SIZE_EXT: *v = depth_format(f) ? 24 : 0; break;
    case GL_RENDERBUFFER_STENCIL_SIZE_EXT: *v = stencil_format(f) ? 8 : 0; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGenFramebuffersEXT(GLsizei n, GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  if (!objects_fit(ctx->fbo.framebuffers.size(), n)) SGL_ERROR(GL_OUT_OF_MEMORY, );
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->fbo.framebuffers.count(ctx->fbo.next_framebuffer)) ++ctx->fbo.next_framebuffer;
    names[i] = ctx->fbo.next_framebuffer++;
    ctx->fbo.framebuffers[names[i]] = nullptr;
  }
}

void glBindFramebufferEXT(GLenum target, GLuint name) {
  SGL_OUTSIDE_BEGIN();
  if (target != GL_FRAMEBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  uninstall(ctx);
  if (name) {
    auto& slot = ctx->fbo.framebuffers[name];
    if (!slot) slot = std::make_unique<FramebufferObject>();
  }
  ctx->fbo.framebuffer_binding = name;
  install(ctx);
}

void glDeleteFramebuffersEXT(GLsizei n, const GLuint* names) {
  SGL_OUTSIDE_BEGIN();
  if (n < 0) SGL_ERROR(GL_INVALID_VALUE, );
  for (GLsizei i = 0; i < n; ++i) {
    GLuint name = names[i];
    if (!name) continue;
    if (ctx->fbo.framebuffer_binding == name) {
      uninstall(ctx);
      ctx->fbo.framebuffer_binding = 0;
    }
    ctx->fbo.framebuffers.erase(name);
  }
}

GLboolean glIsFramebufferEXT(GLuint name) {
  SGL_OUTSIDE_BEGIN(GL_FALSE);
  return find_fbo(ctx, name) ? GL_TRUE : GL_FALSE;
}

GLenum glCheckFramebufferStatusEXT(GLenum target) {
  SGL_OUTSIDE_BEGIN(0);
  if (target != GL_FRAMEBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, 0);
  FramebufferObject* f = find_fbo(ctx, ctx->fbo.framebuffer_binding);
  if (!f) return GL_FRAMEBUFFER_COMPLETE_EXT;  // the window-system framebuffer
  return check_status(ctx, *f, nullptr, nullptr);
}

void glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  framebuffer_texture(target, attachment, textarget, texture, level, 0, 1);
}
void glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level) {
  framebuffer_texture(target, attachment, textarget, texture, level, 0, 2);
}
void glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level,
                               GLint zoffset) {
  framebuffer_texture(target, attachment, textarget, texture, level, zoffset, 3);
}

void glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum rbtarget, GLuint rb) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* a = attachment_point(ctx, target, attachment);
  if (!a) return;
  if (rbtarget != GL_RENDERBUFFER_EXT) SGL_ERROR(GL_INVALID_ENUM, );
  if (rb && !find_rb(ctx, rb)) SGL_ERROR(GL_INVALID_OPERATION, );
  uninstall(ctx);
  if (rb == 0) {
    *a = FboAttachment();
  } else {
    a->type = GL_RENDERBUFFER_EXT;
    a->name = rb;
    a->textarget = 0;
    a->level = a->zoffset = 0;
  }
  install(ctx);
}

void glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname, GLint* v) {
  SGL_OUTSIDE_BEGIN();
  FboAttachment* a = attachment_point(ctx, target, attachment);
  if (!a) return;
  switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT: *v = GLint(a->type); break;
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME_EXT: *v = GLint(a->name); break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL_EXT:
      if (a->type != GL_TEXTURE) SGL_ERROR(GL_INVALID_ENUM, );
      *v = a->level;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE_EXT:
      if (a->type != GL_TEXTURE) SGL_ERROR(GL_INVALID_ENUM, );
      *v = (a->textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && a->textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
               ? GLint(a->textarget)
               : 0;
      break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT:
      if (a->type != GL_TEXTURE) SGL_ERROR(GL_INVALID_ENUM, );
      *v = a->zoffset;
      break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
}

void glGenerateMipmapEXT(GLenum target) {
  SGL_OUTSIDE_BEGIN();
  int t = -1;
  switch (target) {
    case GL_TEXTURE_1D: t = kTex1D; break;
    case GL_TEXTURE_2D: t = kTex2D; break;
    case GL_TEXTURE_3D: t = kTex3D; break;
    case GL_TEXTURE_CUBE_MAP: t = kTexCube; break;
    default: SGL_ERROR(GL_INVALID_ENUM, );
  }
  raster_flush(ctx);  // queued triangles may sample this texture
  refresh(ctx);       // a texture being rendered to gets its latest contents first
  TextureObject* obj = bound_texture(ctx, int(ctx->texture.active), t);
  if (!obj) return;
  for (int face = 0; face < (t == kTexCube ? 6 : 1); ++face) generate_mipmaps(obj, face);
  obj->dirty = true;
}

}  // extern "C"
