// The OSMesa-compatible context API (see include/softgl/osmesa.h).
#include <softgl/osmesa.h>
#include <softgl/softgl.h>

#include <cstring>

#include "main/context.h"
#include "raster/raster_queue.h"

using namespace sgl;

namespace {

struct OsContext {
  Context gl;
  GLenum format = OSMESA_RGBA;
  void* buffer = nullptr;
  int row_length = 0;  // OSMESA_ROW_LENGTH, 0 = width
  bool y_up = true;    // OSMESA_Y_UP
};

OsContext* from_handle(OSMesaContext c) { return reinterpret_cast<OsContext*>(c); }
OSMesaContext to_handle(OsContext* c) { return reinterpret_cast<OSMesaContext>(c); }

OsContext* current_os() {
  Context* c = current_context();
  return c ? static_cast<OsContext*>(c->owner) : nullptr;
}

// The window framebuffer: parked in fbo.window_fb while a framebuffer object
// is installed (framebuffer_object.cpp), ctx->fb otherwise.
Framebuffer& window_fb(Context& gl) { return gl.fbo.installed ? gl.fbo.window_fb : gl.fb; }

OSMesaContext create(GLenum format, GLint alpha, GLint depth, GLint stencil, GLint accum) {
  if (format != OSMESA_RGBA) return nullptr;
  OsContext* c = new OsContext;
  c->gl.alpha_bits = alpha > 0 ? 8 : 0;
  c->gl.depth_bits = depth > 0 ? 24 : 0;
  c->gl.stencil_bits = stencil > 0 ? 8 : 0;
  c->gl.accum_bits = accum > 0 ? 16 : 0;
  c->format = format;
  c->gl.owner = c;
  init_context_state(&c->gl);
  return to_handle(c);
}

}  // namespace

extern "C" {

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext) { return create(format, 8, 24, 8, 0); }

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                     OSMesaContext) {
  return create(format, 8, depthBits, stencilBits, accumBits);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attribs, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  int alpha = 8, depth = 24, stencil = 8, accum = 0, major = 1, minor = 0;
  for (int i = 0; attribs && attribs[i]; i += 2) {
    int v = attribs[i + 1];
    switch (attribs[i]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(v); break;
      case OSMESA_DEPTH_BITS: depth = v; break;
      case OSMESA_STENCIL_BITS: stencil = v; break;
      case OSMESA_ACCUM_BITS: accum = v; break;
      case SOFTGL_ALPHA_BITS: alpha = v; break;
      case OSMESA_PROFILE:
        if (v != OSMESA_COMPAT_PROFILE) return nullptr;
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
      default: return nullptr;
    }
  }
  if (major > 1 || (major == 1 && minor > 5)) return nullptr;  // we implement GL 1.5
  return create(format, alpha, depth, stencil, accum);
}

void OSMesaDestroyContext(OSMesaContext handle) {
  OsContext* c = from_handle(handle);
  if (!c) return;
  if (current_context() == &c->gl) set_current_context(nullptr);
  c->gl.queued_jobs = 0;  // dropped, as a destroyed context's unfinished rendering is
  delete c;
}

GLboolean OSMesaMakeCurrent(OSMesaContext handle, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  OsContext* c = from_handle(handle);
  if (Context* prev = current_context()) raster_flush(prev);
  if (!c) {
    set_current_context(nullptr);
    return GL_TRUE;
  }
  if (!buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 || width > kMaxViewportDim ||
      height > kMaxViewportDim)
    return GL_FALSE;
  c->buffer = buffer;
  Context& gl = c->gl;
  raster_flush(&gl);
  // the window's buffers, also while a framebuffer object is bound (it stays bound)
  window_fb(gl).bind(buffer, width, height, c->row_length, c->y_up, gl.alpha_bits > 0, gl.depth_bits > 0,
                     gl.stencil_bits > 0, gl.accum_bits > 0);
  if (!gl.ever_current) {
    gl.ever_current = true;
    gl.viewport.w = width;
    gl.viewport.h = height;
    gl.scissor.w = width;
    gl.scissor.h = height;
  }
  set_current_context(&gl);
  return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext(void) { return to_handle(current_os()); }

void OSMesaPixelStore(GLint pname, GLint value) {
  OsContext* c = current_os();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return;
      c->row_length = value;
      break;
    case OSMESA_Y_UP: c->y_up = value != 0; break;
    default: return;
  }
  raster_flush(&c->gl);
  window_fb(c->gl).set_layout(c->row_length, c->y_up);
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
  OsContext* c = current_os();
  switch (pname) {
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT: *value = kMaxViewportDim; return;
    default: break;
  }
  if (!c) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = window_fb(c->gl).width; break;
    case OSMESA_HEIGHT: *value = window_fb(c->gl).height; break;
    case OSMESA_FORMAT: *value = static_cast<GLint>(c->format); break;
    case OSMESA_TYPE: *value = GL_UNSIGNED_BYTE; break;
    case OSMESA_ROW_LENGTH: *value = c->row_length; break;
    case OSMESA_Y_UP: *value = c->y_up ? 1 : 0; break;
    default: break;
  }
}

GLboolean OSMesaGetDepthBuffer(OSMesaContext handle, GLint* width, GLint* height, GLint* bytesPerValue, void** buffer) {
  OsContext* c = from_handle(handle);
  if (!c || !window_fb(c->gl).has_depth()) {
    *width = *height = *bytesPerValue = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  raster_flush(&c->gl);
  *width = window_fb(c->gl).width;
  *height = window_fb(c->gl).height;
  *bytesPerValue = 4;
  *buffer = window_fb(c->gl).depth.data();
  return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext handle, GLint* width, GLint* height, GLint* format, void** buffer) {
  OsContext* c = from_handle(handle);
  if (!c || !c->buffer) {
    *width = *height = *format = 0;
    *buffer = nullptr;
    return GL_FALSE;
  }
  raster_flush(&c->gl);
  *width = window_fb(c->gl).width;
  *height = window_fb(c->gl).height;
  *format = static_cast<GLint>(c->format);
  *buffer = c->buffer;
  return GL_TRUE;
}

OSMESAproc OSMesaGetProcAddress(const char* name) {
  if (!name) return nullptr;
  static const struct {
    const char* name;
    OSMESAproc fn;
  } os_funcs[] = {
      {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(&OSMesaCreateContext)},
      {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextExt)},
      {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(&OSMesaCreateContextAttribs)},
      {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(&OSMesaDestroyContext)},
      {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent)},
      {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(&OSMesaGetCurrentContext)},
      {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(&OSMesaPixelStore)},
      {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(&OSMesaGetIntegerv)},
      {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetDepthBuffer)},
      {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(&OSMesaGetColorBuffer)},
      {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(&OSMesaGetProcAddress)},
  };
  for (const auto& f : os_funcs)
    if (std::strcmp(f.name, name) == 0) return f.fn;
  return reinterpret_cast<OSMESAproc>(softgl_get_proc_address(name));
}

void softgl_swap_buffers(OSMesaContext handle) {
  OsContext* c = from_handle(handle);
  if (!c || !c->buffer) return;
  raster_flush(&c->gl);
  Framebuffer& fb = window_fb(c->gl);
  for (int y = 0; y < fb.height; ++y)
    std::memcpy(fb.front_buffer().pixel(0, y), fb.back.pixel(0, y), size_t(fb.width) * 4);
}

GLboolean softgl_get_front_buffer(OSMesaContext handle, GLint* width, GLint* height, void** buffer) {
  OsContext* c = from_handle(handle);
  if (!c || !c->buffer) return GL_FALSE;
  raster_flush(&c->gl);
  *width = window_fb(c->gl).width;
  *height = window_fb(c->gl).height;
  *buffer = window_fb(c->gl).front_buffer().data;
  return GL_TRUE;
}

GLboolean softgl_get_stencil_buffer(OSMesaContext handle, GLint* width, GLint* height, void** buffer) {
  OsContext* c = from_handle(handle);
  if (!c || !window_fb(c->gl).has_stencil()) return GL_FALSE;
  raster_flush(&c->gl);
  *width = window_fb(c->gl).width;
  *height = window_fb(c->gl).height;
  *buffer = window_fb(c->gl).stencil.data();
  return GL_TRUE;
}

void softgl_watch_pixel(OSMesaContext handle, GLint x, GLint y) {
  OsContext* c = from_handle(handle);
  if (!c) return;
  raster_flush(&c->gl);  // what was drawn before is not the watch's
  if (x < 0 || y < 0) {
    c->gl.pixel_watch.reset();
    return;
  }
  if (!c->gl.pixel_watch) c->gl.pixel_watch = std::make_unique<PixelWatch>();
  c->gl.pixel_watch->x = x;
  c->gl.pixel_watch->y = y;
}

GLint softgl_take_fragments(OSMesaContext handle, softgl_fragment* out, GLint max) {
  OsContext* c = from_handle(handle);
  if (!c || !c->gl.pixel_watch) return 0;
  raster_flush(&c->gl);
  PixelWatch& w = *c->gl.pixel_watch;
  GLint n = 0;
  while (n < max && out && !w.records.empty()) {
    out[n++] = w.records.front();
    w.records.pop_front();
  }
  if (n == 0) {
    w.primitive = 0;
    w.dropped = 0;
  }
  return n;
}

}  // extern "C"

namespace sgl {
// The GL context of an OSMesa context (context_snapshot.cpp).
Context* osmesa_gl_context(OSMesaContext handle) {
  OsContext* c = from_handle(handle);
  return c ? &c->gl : nullptr;
}
}  // namespace sgl
