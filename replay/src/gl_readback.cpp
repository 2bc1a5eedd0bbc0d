#include "gl_readback.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>

namespace gltape::replay {

template <typename Fp>
static Fp as(ProcAddress p) {
  return reinterpret_cast<Fp>(p);
}

bool GLReadback::init(Resolve resolve, void* self, std::string* err) {
  auto get = [&](const char* n) { return resolve(self, n); };
  read_pixels_ = get("glReadPixels");
  pixel_storei_ = get("glPixelStorei");
  pixel_transferf_ = get("glPixelTransferf");
  pixel_transferi_ = get("glPixelTransferi");
  push_attrib_ = get("glPushAttrib");
  pop_attrib_ = get("glPopAttrib");
  push_client_attrib_ = get("glPushClientAttrib");
  pop_client_attrib_ = get("glPopClientAttrib");
  read_buffer_ = get("glReadBuffer");
  get_error_ = get("glGetError");
  get_integerv = get("glGetIntegerv");
  get_string = get("glGetString");
  viewport = get("glViewport");
  scissor = get("glScissor");
  finish = get("glFinish");
  bind_framebuffer_ = get("glBindFramebuffer");
  if (!bind_framebuffer_) bind_framebuffer_ = get("glBindFramebufferEXT");
  if (!read_pixels_ || !pixel_storei_ || !pixel_transferf_ || !push_attrib_ || !pop_attrib_ || !push_client_attrib_ ||
      !pop_client_attrib_ || !read_buffer_ || !get_integerv) {
    if (err) *err = "the backend lacks the GL 1.1 functions needed to read buffers back";
    return false;
  }
  return true;
}

bool GLReadback::read(uint32_t width, uint32_t height, uint32_t framebuffer, uint32_t read_buffer, bool depth,
                      bool stencil, Buffers* out, std::string* err) {
  out->width = width;
  out->height = height;
  size_t n = static_cast<size_t>(width) * height;
  out->color.assign(n * 4, 0);
  out->depth.clear();
  out->stencil.clear();
  if (n == 0) return true;
  // GL cannot re-raise an error: the replayer drains the trace's errors
  // before reading buffers, so any error after this is ours.
  GLint old_read_fbo = 0;
  if (bind_framebuffer_) as<void (*)(GLenum, GLint*)>(get_integerv)(GL_READ_FRAMEBUFFER_BINDING, &old_read_fbo);
  as<void (*)(GLbitfield)>(push_attrib_)(GL_PIXEL_MODE_BIT);  // read buffer, pixel transfer
  as<void (*)(GLbitfield)>(push_client_attrib_)(GL_CLIENT_PIXEL_STORE_BIT);
  auto store = as<void (*)(GLenum, GLint)>(pixel_storei_);
  store(GL_PACK_ALIGNMENT, 1);
  store(GL_PACK_ROW_LENGTH, 0);
  store(GL_PACK_SKIP_ROWS, 0);
  store(GL_PACK_SKIP_PIXELS, 0);
  store(GL_PACK_SWAP_BYTES, 0);
  store(GL_PACK_LSB_FIRST, 0);
  auto tf = as<void (*)(GLenum, GLfloat)>(pixel_transferf_);
  for (GLenum e : {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE}) tf(e, 1.0f);
  for (GLenum e : {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS}) tf(e, 0.0f);
  if (pixel_transferi_) {
    auto ti = as<void (*)(GLenum, GLint)>(pixel_transferi_);
    ti(GL_MAP_COLOR, 0);
    ti(GL_MAP_STENCIL, 0);
    ti(GL_INDEX_SHIFT, 0);
    ti(GL_INDEX_OFFSET, 0);
  }
  if (bind_framebuffer_) as<void (*)(GLenum, GLuint)>(bind_framebuffer_)(GL_READ_FRAMEBUFFER, framebuffer);
  as<void (*)(GLenum)>(read_buffer_)(read_buffer);
  auto rp = as<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)>(read_pixels_);
  GLsizei w = static_cast<GLsizei>(width), h = static_cast<GLsizei>(height);
  rp(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out->color.data());
  if (depth) {
    out->depth.assign(n, 0.0f);
    rp(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, out->depth.data());
  }
  if (stencil) {
    out->stencil.assign(n, 0);
    rp(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out->stencil.data());
  }
  as<void (*)()>(pop_client_attrib_)();
  as<void (*)()>(pop_attrib_)();
  if (bind_framebuffer_)
    as<void (*)(GLenum, GLuint)>(bind_framebuffer_)(GL_READ_FRAMEBUFFER, static_cast<GLuint>(old_read_fbo));
  GLenum e = get_error_ ? as<GLenum (*)()>(get_error_)() : GL_NO_ERROR;
  if (e != GL_NO_ERROR) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "reading the buffers back raised GL error 0x%04x", e);
    if (err) *err = buf;
    return false;
  }
  return true;
}

}  // namespace gltape::replay
