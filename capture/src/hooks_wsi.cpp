// Window-system hooks: contexts (with their framebuffer config), make-current
// (with the drawable size), frame ends at swaps (and at glFlush/glFinish for
// single-buffered drawables), and --snapshots readbacks before the swap.
#include <time.h>

#include <cstring>
#include <vector>

#include "contexts.h"
#include "hooks.h"
#include "shim.h"
#include "gl_headers.h"  // last: X11 macros (Bool, None, Status) must not reach our headers

namespace gltape::capture {

void* real_symbol(const char* name);  // resolve.cpp

namespace {

using api::Fn;

trace::FramebufferConfig glx_visual_config(Display* dpy, XVisualInfo* vis) {
  trace::FramebufferConfig c;
  auto get = real_fn<int (*)(Display*, XVisualInfo*, int, int*)>(Fn::glXGetConfig);
  if (!get || !dpy || !vis) return c;
  auto q = [&](int attrib, uint32_t* out) {
    int v = 0;
    if (get(dpy, vis, attrib, &v) == 0) *out = static_cast<uint32_t>(v);
  };
  q(GLX_RED_SIZE, &c.red);
  q(GLX_GREEN_SIZE, &c.green);
  q(GLX_BLUE_SIZE, &c.blue);
  q(GLX_ALPHA_SIZE, &c.alpha);
  q(GLX_DEPTH_SIZE, &c.depth);
  q(GLX_STENCIL_SIZE, &c.stencil);
  q(GLX_ACCUM_RED_SIZE, &c.accum_red);
  q(GLX_ACCUM_GREEN_SIZE, &c.accum_green);
  q(GLX_ACCUM_BLUE_SIZE, &c.accum_blue);
  q(GLX_ACCUM_ALPHA_SIZE, &c.accum_alpha);
  q(GLX_SAMPLES, &c.samples);
  uint32_t db = 1;
  q(GLX_DOUBLEBUFFER, &db);
  c.double_buffered = db != 0;
  return c;
}

trace::FramebufferConfig glx_fbconfig_config(Display* dpy, GLXFBConfig config) {
  trace::FramebufferConfig c;
  auto get = real_fn<int (*)(Display*, GLXFBConfig, int, int*)>(Fn::glXGetFBConfigAttrib);
  if (!get || !dpy || !config) return c;
  auto q = [&](int attrib, uint32_t* out) {
    int v = 0;
    if (get(dpy, config, attrib, &v) == 0) *out = static_cast<uint32_t>(v);
  };
  q(GLX_RED_SIZE, &c.red);
  q(GLX_GREEN_SIZE, &c.green);
  q(GLX_BLUE_SIZE, &c.blue);
  q(GLX_ALPHA_SIZE, &c.alpha);
  q(GLX_DEPTH_SIZE, &c.depth);
  q(GLX_STENCIL_SIZE, &c.stencil);
  q(GLX_ACCUM_RED_SIZE, &c.accum_red);
  q(GLX_ACCUM_GREEN_SIZE, &c.accum_green);
  q(GLX_ACCUM_BLUE_SIZE, &c.accum_blue);
  q(GLX_ACCUM_ALPHA_SIZE, &c.accum_alpha);
  q(GLX_SAMPLES, &c.samples);
  uint32_t db = 1;
  q(GLX_DOUBLEBUFFER, &db);
  c.double_buffered = db != 0;
  return c;
}

trace::FramebufferConfig egl_config(EGLDisplay dpy, EGLConfig config) {
  trace::FramebufferConfig c;
  auto get = real_fn<EGLBoolean (*)(EGLDisplay, EGLConfig, EGLint, EGLint*)>(Fn::eglGetConfigAttrib);
  if (!get || !dpy || !config) return c;
  auto q = [&](EGLint attrib, uint32_t* out) {
    EGLint v = 0;
    if (get(dpy, config, attrib, &v)) *out = static_cast<uint32_t>(v);
  };
  q(EGL_RED_SIZE, &c.red);
  q(EGL_GREEN_SIZE, &c.green);
  q(EGL_BLUE_SIZE, &c.blue);
  q(EGL_ALPHA_SIZE, &c.alpha);
  q(EGL_DEPTH_SIZE, &c.depth);
  q(EGL_STENCIL_SIZE, &c.stencil);
  q(EGL_SAMPLES, &c.samples);
  c.accum_red = c.accum_green = c.accum_blue = c.accum_alpha = 0;
  c.double_buffered = true;  // EGL surfaces decide; see eglMakeCurrent
  return c;
}

int ignore_x_error(Display*, XErrorEvent*) { return 0; }

uint64_t now_ns();

// Size of a GLX drawable: glXQueryDrawable for GLX drawables, XGetGeometry
// (with X errors trapped, so a bad drawable cannot end the program) for
// windows and pixmaps.
void glx_size(Display* dpy, GLXDrawable drawable, uint32_t* w, uint32_t* h) {
  *w = *h = 0;
  if (!dpy || !drawable) return;
  if (is_glx_drawable(drawable)) {
    auto query = real_fn<void (*)(Display*, GLXDrawable, int, unsigned*)>(Fn::glXQueryDrawable);
    if (query) {
      unsigned v = 0;
      query(dpy, drawable, GLX_WIDTH, &v);
      *w = v;
      v = 0;
      query(dpy, drawable, GLX_HEIGHT, &v);
      *h = v;
    }
    return;
  }
  using Handler = int (*)(Display*, XErrorEvent*);
  static auto set_handler = reinterpret_cast<Handler (*)(Handler)>(real_symbol("XSetErrorHandler"));
  static auto get_geometry =
      reinterpret_cast<Status (*)(Display*, Drawable, Window*, int*, int*, unsigned*, unsigned*, unsigned*, unsigned*)>(
          real_symbol("XGetGeometry"));
  if (!set_handler || !get_geometry) return;
  Handler old = set_handler(ignore_x_error);
  Window root;
  int x, y;
  unsigned width = 0, height = 0, border, depth;
  if (get_geometry(dpy, drawable, &root, &x, &y, &width, &height, &border, &depth)) {
    *w = width;
    *h = height;
  }
  set_handler(old);
}

void egl_size(EGLDisplay dpy, EGLSurface surface, uint32_t* w, uint32_t* h) {
  *w = *h = 0;
  if (!dpy || surface == EGL_NO_SURFACE) return;
  auto query = real_fn<EGLBoolean (*)(EGLDisplay, EGLSurface, EGLint, EGLint*)>(Fn::eglQuerySurface);
  if (!query) return;
  EGLint v = 0;
  if (query(dpy, surface, EGL_WIDTH, &v)) *w = static_cast<uint32_t>(v);
  v = 0;
  if (query(dpy, surface, EGL_HEIGHT, &v)) *h = static_cast<uint32_t>(v);
}

void announce(W& w, ContextState& s) {
  if (s.announced) return;
  s.announced = true;
  w.context(s.handle, s.share, s.config);
}

void make_current(W& w, uint64_t ctx, uint64_t display, uint64_t draw, bool egl) {
  ThreadState& t = t_thread;
  if (!ctx) {
    t.ctx = nullptr;
    t.draw = 0;
    t.frame_width = t.frame_height = 0;
    w.make_current(0, 0, 0, 0);
    return;
  }
  ContextState& s = context_state(ctx);
  s.egl = egl;
  announce(w, s);
  t.ctx = &s;
  t.display = display;
  t.draw = draw;
  t.egl = egl;
  if (egl) {
    egl_size(reinterpret_cast<EGLDisplay>(display), reinterpret_cast<EGLSurface>(draw), &t.frame_width,
             &t.frame_height);
    t.single_buffered = draw == 0;
    if (draw) {
      auto query = real_fn<EGLBoolean (*)(EGLDisplay, EGLSurface, EGLint, EGLint*)>(Fn::eglQuerySurface);
      EGLint rb = EGL_BACK_BUFFER;
      if (query &&
          query(reinterpret_cast<EGLDisplay>(display), reinterpret_cast<EGLSurface>(draw), EGL_RENDER_BUFFER, &rb))
        t.single_buffered = rb == EGL_SINGLE_BUFFER;
    }
  } else {
    glx_size(reinterpret_cast<Display*>(display), draw, &t.frame_width, &t.frame_height);
    t.size_drawable = draw;
    t.size_time_ns = now_ns();
    t.size_dirty = false;
    t.single_buffered = !s.config.double_buffered;
  }
  w.make_current(ctx, draw, t.frame_width, t.frame_height);
}

// GL version of the current context as major*10+minor (0 if unknown).
int gl_version(ContextState& s) {
  if (s.gl_version >= 0) return s.gl_version;
  auto get_string = real_fn<const GLubyte* (*)(GLenum)>(Fn::glGetString);
  const char* v = get_string ? reinterpret_cast<const char*>(get_string(GL_VERSION)) : nullptr;
  int major = 0, minor = 0;
  if (v && std::sscanf(v, "%d.%d", &major, &minor) == 2) s.gl_version = major * 10 + minor;
  else s.gl_version = 0;
  return s.gl_version;
}

// --snapshots: colour, depth and stencil of the buffer about to be shown,
// read with the real glReadPixels; the pack state, read buffer and pack
// buffer binding are restored, so the program sees no change.
void take_snapshot(bool front) {
  ThreadState& t = t_thread;
  if (!g_settings.snapshots || !tracing() || !t.ctx || !t.draw) return;
  uint32_t w = t.frame_width, h = t.frame_height;
  if (!w || !h || static_cast<uint64_t>(w) * h > (64u << 20)) return;
  auto get = real_fn<void (*)(GLenum, GLint*)>(Fn::glGetIntegerv);
  auto read_buffer = real_fn<void (*)(GLenum)>(Fn::glReadBuffer);
  auto store = real_fn<void (*)(GLenum, GLint)>(Fn::glPixelStorei);
  auto read = real_fn<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)>(Fn::glReadPixels);
  auto bind = real_fn<PFNGLBINDBUFFERPROC>(Fn::glBindBuffer);
  if (!get || !read_buffer || !store || !read) return;
  ContextState& s = *t.ctx;
  static const GLenum kPack[] = {GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS,
                                 GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST};
  GLint saved[6] = {4, 0, 0, 0, 0, 0};
  for (int i = 0; i < 6; ++i) get(kPack[i], &saved[i]);
  GLint saved_read = GL_BACK;
  get(GL_READ_BUFFER, &saved_read);
  GLint pbo = 0;
  bool has_pbo = gl_version(s) >= 21 && bind;
  if (has_pbo) get(GL_PIXEL_PACK_BUFFER_BINDING, &pbo);
  if (pbo) bind(GL_PIXEL_PACK_BUFFER, 0);
  store(GL_PACK_ALIGNMENT, 1);
  store(GL_PACK_ROW_LENGTH, 0);
  store(GL_PACK_SKIP_PIXELS, 0);
  store(GL_PACK_SKIP_ROWS, 0);
  store(GL_PACK_SWAP_BYTES, 0);
  store(GL_PACK_LSB_FIRST, 0);
  bool egl_surface = t.egl;
  read_buffer(front && !egl_surface ? GL_FRONT : GL_BACK);
  static thread_local std::vector<uint8_t> rgba, stencil;
  static thread_local std::vector<float> depth;
  size_t n = static_cast<size_t>(w) * h;
  rgba.resize(n * 4);
  read(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  bool want_depth = s.config.depth > 0, want_stencil = s.config.stencil > 0;
  if (want_depth) {
    depth.resize(n);
    read(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  }
  if (want_stencil) {
    stencil.resize(n);
    read(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil.data());
  }
  read_buffer(static_cast<GLenum>(saved_read));
  for (int i = 0; i < 6; ++i) store(kPack[i], saved[i]);
  if (pbo) bind(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pbo));
  Recorder rec;
  if (rec)
    rec.writer().snapshot(w, h, rgba.data(), want_depth ? depth.data() : nullptr,
                          want_stencil ? stencil.data() : nullptr);
}

uint64_t now_ns() {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000u + static_cast<uint64_t>(ts.tv_nsec);
}

// The size of an X window costs a server round trip (~50-100 us), too much
// for every frame of a fast program. It is queried again when the program
// set a viewport of another size (what programs do on a resize), when the
// drawable changes, or when 250 ms have passed.
void frame_size_glx(Display* dpy, GLXDrawable drawable) {
  ThreadState& t = t_thread;
  uint64_t now = now_ns();
  if (!t.size_dirty && t.size_drawable == drawable && now - t.size_time_ns < 250u * 1000 * 1000) return;
  glx_size(dpy, drawable, &t.frame_width, &t.frame_height);
  t.size_drawable = drawable;
  t.size_time_ns = now;
  t.size_dirty = false;
}

// Before a single-buffered frame end (glFlush/glFinish): size and snapshot.
void pre_flush() {
  ThreadState& t = t_thread;
  if (!t.ctx || !t.single_buffered || !tracing()) return;
  if (t.egl)
    egl_size(reinterpret_cast<EGLDisplay>(t.display), reinterpret_cast<EGLSurface>(t.draw), &t.frame_width,
             &t.frame_height);
  else frame_size_glx(reinterpret_cast<Display*>(t.display), t.draw);
  take_snapshot(true);
}

}  // namespace

void hook_glViewport(W&, GLint, GLint, GLsizei width, GLsizei height) {
  ThreadState& t = t_thread;
  if (static_cast<uint32_t>(width) != t.frame_width || static_cast<uint32_t>(height) != t.frame_height)
    t.size_dirty = true;
}

// ---- GLX ----
void hook_glXCreateContext(W& w, Display* dpy, XVisualInfo* vis, GLXContext share, Bool, GLXContext ret) {
  if (!ret) return;
  ContextState& s = context_state(to_u64(ret));
  s.share = to_u64(share);
  s.config = glx_visual_config(dpy, vis);
  s.announced = true;
  w.context(s.handle, s.share, s.config);
}

void hook_glXCreateNewContext(W& w, Display* dpy, GLXFBConfig config, int, GLXContext share, Bool, GLXContext ret) {
  if (!ret) return;
  ContextState& s = context_state(to_u64(ret));
  s.share = to_u64(share);
  s.config = glx_fbconfig_config(dpy, config);
  s.announced = true;
  w.context(s.handle, s.share, s.config);
}

void hook_glXCreateContextAttribsARB(W& w, Display* dpy, GLXFBConfig config, GLXContext share, Bool direct, const int*,
                                     GLXContext ret) {
  hook_glXCreateNewContext(w, dpy, config, 0, share, direct, ret);
}

void hook_glXDestroyContext(W& w, Display*, GLXContext ctx) {
  if (ctx) w.context_destroy(to_u64(ctx));
}

void hook_glXMakeCurrent(W& w, Display* dpy, GLXDrawable drawable, GLXContext ctx, Bool ret) {
  if (ret) make_current(w, to_u64(ctx), to_u64(dpy), drawable, false);
}

void hook_glXMakeContextCurrent(W& w, Display* dpy, GLXDrawable draw, GLXDrawable, GLXContext ctx, Bool ret) {
  if (ret) make_current(w, to_u64(ctx), to_u64(dpy), draw, false);
}

void hook_pre_glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  if (!tracing()) return;
  frame_size_glx(dpy, drawable);
  if (!t_thread.single_buffered) take_snapshot(false);
}

void hook_glXSwapBuffers(W& w, Display*, GLXDrawable) {
  if (!t_thread.single_buffered) end_frame(w);
}

void hook_after_glXSwapBuffers(Display*, GLXDrawable) { after_frame(); }

void hook_glXCreateWindow(W&, Display*, GLXFBConfig, Window, const int*, GLXWindow ret) {
  if (ret) add_glx_drawable(ret);
}
void hook_glXCreatePbuffer(W&, Display*, GLXFBConfig, const int*, GLXPbuffer ret) {
  if (ret) add_glx_drawable(ret);
}
void hook_glXCreatePixmap(W&, Display*, GLXFBConfig, Pixmap, const int*, GLXPixmap ret) {
  if (ret) add_glx_drawable(ret);
}
void hook_glXCreateGLXPixmap(W&, Display*, XVisualInfo*, Pixmap, GLXPixmap ret) {
  if (ret) add_glx_drawable(ret);
}

// ---- EGL ----
void hook_eglCreateContext(W& w, EGLDisplay dpy, EGLConfig config, EGLContext share, const EGLint*, EGLContext ret) {
  if (ret == EGL_NO_CONTEXT) return;
  ContextState& s = context_state(to_u64(ret));
  s.share = to_u64(share);
  s.egl = true;
  s.config = egl_config(dpy, config);
  s.announced = true;
  w.context(s.handle, s.share, s.config);
}

void hook_eglDestroyContext(W& w, EGLDisplay, EGLContext ctx, EGLBoolean ret) {
  if (ret && ctx != EGL_NO_CONTEXT) w.context_destroy(to_u64(ctx));
}

void hook_eglMakeCurrent(W& w, EGLDisplay dpy, EGLSurface draw, EGLSurface, EGLContext ctx, EGLBoolean ret) {
  if (ret) make_current(w, to_u64(ctx), to_u64(dpy), to_u64(draw), true);
}

void hook_pre_eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
  if (!tracing()) return;
  egl_size(dpy, surface, &t_thread.frame_width, &t_thread.frame_height);
  if (!t_thread.single_buffered) take_snapshot(false);
}

void hook_eglSwapBuffers(W& w, EGLDisplay, EGLSurface, EGLBoolean) {
  if (!t_thread.single_buffered) end_frame(w);
}

void hook_after_eglSwapBuffers(EGLDisplay, EGLSurface, EGLBoolean) { after_frame(); }

// ---- single-buffered frame ends ----
void hook_pre_glFinish() { pre_flush(); }
void hook_glFinish(W& w) {
  if (t_thread.ctx && t_thread.single_buffered) end_frame(w);
}
void hook_after_glFinish() { after_frame(); }
void hook_pre_glFlush() { pre_flush(); }
void hook_glFlush(W& w) {
  if (t_thread.ctx && t_thread.single_buffered) end_frame(w);
}
void hook_after_glFlush() { after_frame(); }

}  // namespace gltape::capture
