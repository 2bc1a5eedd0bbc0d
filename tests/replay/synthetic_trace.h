// Synthetic traces for the replay tests, written with TraceWriter: a clear
// and a few triangles per frame, glReadPixels with outputs, frame ends, a
// resize, client arrays, textures and display lists (names remapped).
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "gltape/api_model.h"
#include "gltape/trace_writer.h"

namespace gltape::test {

using api::Fn;

// Typed helpers over TraceWriter (arguments in the kinds of the API model).
class SynthWriter {
 public:
  trace::TraceWriter w;
  bool open(const std::string& path) {
    trace::Header h;
    h.set("program", "replay-synthetic");
    trace::WriterOptions o;
    o.background = false;
    o.chunk_bytes = 4096;  // several chunks even for a small trace (damage tests)
    std::string err;
    return w.open(path, h, o, &err);
  }
  // Scalars by the kind of each parameter; arrays as (pointer, bytes) via arr().
  struct Arg {
    enum { U, I, F, D, A, N } k;
    uint64_t u = 0;
    int64_t i = 0;
    double d = 0;
    const void* p = nullptr;
    size_t n = 0;
  };
  static Arg u(uint64_t v) {
    Arg a{Arg::U};
    a.u = v;
    return a;
  }
  static Arg i(int64_t v) {
    Arg a{Arg::I};
    a.i = v;
    return a;
  }
  static Arg f(double v) {
    Arg a{Arg::F};
    a.d = v;
    return a;
  }
  static Arg d(double v) {
    Arg a{Arg::D};
    a.d = v;
    return a;
  }
  static Arg arr(const void* p, size_t n) {
    Arg a{Arg::A};
    a.p = p;
    a.n = n;
    return a;
  }
  static Arg null() { return Arg{Arg::N}; }

  void call(Fn fn, std::initializer_list<Arg> args, const Arg* ret = nullptr) {
    w.begin_call(api::function(fn));
    for (const Arg& a : args) put(a);
    if (ret) put(*ret);
    w.end_call();
  }
  void put(const Arg& a) {
    switch (a.k) {
      case Arg::U: w.arg_uint(a.u); break;
      case Arg::I: w.arg_sint(a.i); break;
      case Arg::F: w.arg_f32(static_cast<float>(a.d)); break;
      case Arg::D: w.arg_f64(a.d); break;
      case Arg::A: w.arg_array(a.p, a.n); break;
      case Arg::N: w.arg_null(); break;
    }
  }
};

struct SynthOptions {
  int frames = 3;
  // Pixels recorded as glReadPixels outputs, by readback index; missing: zeros.
  std::vector<std::vector<uint8_t>> readbacks;
  // Called with (readback index, pixels) before they are written (to alter one).
  std::function<void(size_t, std::vector<uint8_t>&)> alter;
};

// Frame 0: 64x48, clear + two immediate-mode triangles + glReadPixels.
// Frame 1: resized to 80x60, a textured quad (glGenTextures output names a
//          trace texture 7 the backend may call anything) + a triangle from a
//          client-side vertex array (ClientArray record) + glReadPixels.
// Frame 2..: a display list (trace list 5) called, depth + stencil tests, glReadPixels.
// Returns the number of glReadPixels calls written; their call numbers in *calls.
inline size_t write_synthetic_trace(const std::string& path, const SynthOptions& opt,
                                    std::vector<uint64_t>* readback_calls = nullptr) {
  SynthWriter s;
  using W = SynthWriter;
  if (!s.open(path)) return 0;
  trace::FramebufferConfig cfg;
  cfg.depth = 24;
  cfg.stencil = 8;
  s.w.context(1, 0, cfg);
  size_t nread = 0;
  uint32_t w = 64, h = 48;
  s.w.make_current(1, 100, w, h);
  auto read = [&](uint32_t rw, uint32_t rh) {
    std::vector<uint8_t> px(static_cast<size_t>(rw) * rh * 4, 0);
    if (nread < opt.readbacks.size() && opt.readbacks[nread].size() == px.size()) px = opt.readbacks[nread];
    if (opt.alter) opt.alter(nread, px);
    if (readback_calls) readback_calls->push_back(s.w.calls());
    s.call(Fn::glReadPixels,
           {W::i(0), W::i(0), W::i(rw), W::i(rh), W::u(GL_RGBA), W::u(GL_UNSIGNED_BYTE), W::arr(nullptr, 0)});
    s.w.output(6, px.data(), px.size());
    ++nread;
  };
  for (int frame = 0; frame < opt.frames; ++frame) {
    if (frame == 1) {
      w = 80;
      h = 60;
      s.w.make_current(1, 100, w, h);  // the resize
    }
    s.call(Fn::glViewport, {W::i(0), W::i(0), W::i(w), W::i(h)});
    s.call(Fn::glClearColor, {W::f(0.1 * frame), W::f(0.2), W::f(0.3), W::f(1.0)});
    s.call(Fn::glClearDepth, {W::d(1.0)});
    s.call(Fn::glClear, {W::u(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)});
    s.call(Fn::glEnable, {W::u(GL_DEPTH_TEST)});
    s.call(Fn::glMatrixMode, {W::u(GL_PROJECTION)});
    s.call(Fn::glLoadIdentity, {});
    s.call(Fn::glOrtho, {W::d(-1), W::d(1), W::d(-1), W::d(1), W::d(-1), W::d(1)});
    s.call(Fn::glMatrixMode, {W::u(GL_MODELVIEW)});
    s.call(Fn::glLoadIdentity, {});
    if (frame == 0) {
      s.call(Fn::glBegin, {W::u(GL_TRIANGLES)});
      s.call(Fn::glColor3f, {W::f(1), W::f(0), W::f(0)});
      s.call(Fn::glVertex3f, {W::f(-0.9), W::f(-0.9), W::f(0.5)});
      s.call(Fn::glColor3f, {W::f(0), W::f(1), W::f(0)});
      s.call(Fn::glVertex3f, {W::f(0.9), W::f(-0.9), W::f(-0.5)});
      s.call(Fn::glColor3f, {W::f(0), W::f(0), W::f(1)});
      s.call(Fn::glVertex3f, {W::f(0), W::f(0.9), W::f(0)});
      s.call(Fn::glColor3f, {W::f(1), W::f(1), W::f(0)});
      s.call(Fn::glVertex3f, {W::f(-0.5), W::f(0.5), W::f(0.9)});
      s.call(Fn::glVertex3f, {W::f(0.5), W::f(0.5), W::f(0.9)});
      s.call(Fn::glVertex3f, {W::f(0), W::f(-0.5), W::f(-0.9)});
      s.call(Fn::glEnd, {});
    } else if (frame == 1) {
      // Texture: trace name 7.
      uint32_t tex = 7;
      s.call(Fn::glGenTextures, {W::i(1), W::arr(nullptr, 0)});
      s.w.output(1, &tex, 4);
      s.call(Fn::glBindTexture, {W::u(GL_TEXTURE_2D), W::u(7)});
      uint8_t texels[4 * 4 * 4];
      for (int t = 0; t < 16; ++t) {
        bool on = ((t & 1) ^ ((t >> 2) & 1)) != 0;
        texels[4 * t + 0] = on ? 255 : 0;
        texels[4 * t + 1] = on ? 255 : 64;
        texels[4 * t + 2] = 0;
        texels[4 * t + 3] = 255;
      }
      s.call(Fn::glTexParameteri, {W::u(GL_TEXTURE_2D), W::u(GL_TEXTURE_MIN_FILTER), W::i(GL_NEAREST)});
      s.call(Fn::glTexParameteri, {W::u(GL_TEXTURE_2D), W::u(GL_TEXTURE_MAG_FILTER), W::i(GL_NEAREST)});
      s.call(Fn::glTexImage2D, {W::u(GL_TEXTURE_2D), W::i(0), W::i(GL_RGBA), W::i(4), W::i(4), W::i(0), W::u(GL_RGBA),
                                W::u(GL_UNSIGNED_BYTE), W::arr(texels, sizeof texels)});
      s.call(Fn::glEnable, {W::u(GL_TEXTURE_2D)});
      s.call(Fn::glColor3f, {W::f(1), W::f(1), W::f(1)});
      s.call(Fn::glBegin, {W::u(GL_QUADS)});
      const float q[4][2] = {{-0.8f, -0.8f}, {0.0f, -0.8f}, {0.0f, 0.0f}, {-0.8f, 0.0f}};
      const float tc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      for (int v = 0; v < 4; ++v) {
        s.call(Fn::glTexCoord2f, {W::f(tc[v][0]), W::f(tc[v][1])});
        s.call(Fn::glVertex2f, {W::f(q[v][0]), W::f(q[v][1])});
      }
      s.call(Fn::glEnd, {});
      s.call(Fn::glDisable, {W::u(GL_TEXTURE_2D)});
      // Client array triangle: vertices 2..4 of an array, drawn with glDrawArrays(first 2).
      const float verts[5][3] = {{9, 9, 9}, {9, 9, 9}, {0.1f, 0.1f, 0}, {0.9f, 0.1f, 0}, {0.5f, 0.9f, 0}};
      s.call(Fn::glEnableClientState, {W::u(GL_VERTEX_ARRAY)});
      s.call(Fn::glVertexPointer, {W::i(3), W::u(GL_FLOAT), W::i(0), W::arr(nullptr, 0)});
      s.call(Fn::glColor3f, {W::f(0), W::f(1), W::f(1)});
      s.w.client_array(trace::ClientArraySlot::Vertex, 3, GL_FLOAT, 12, 2, verts[2], sizeof(float) * 9);
      s.call(Fn::glDrawArrays, {W::u(GL_TRIANGLES), W::i(2), W::i(3)});
      s.call(Fn::glDisableClientState, {W::u(GL_VERTEX_ARRAY)});
    } else {
      if (frame == 2) {
        W::Arg ret = W::u(5);  // the trace's list name
        s.call(Fn::glGenLists, {W::i(1)}, &ret);
        s.call(Fn::glNewList, {W::u(5), W::u(GL_COMPILE)});
        s.call(Fn::glBegin, {W::u(GL_TRIANGLES)});
        s.call(Fn::glColor3f, {W::f(1), W::f(0.5), W::f(0)});
        s.call(Fn::glVertex3f, {W::f(-1), W::f(-1), W::f(0.2)});
        s.call(Fn::glVertex3f, {W::f(1), W::f(-1), W::f(0.2)});
        s.call(Fn::glVertex3f, {W::f(-1), W::f(1), W::f(0.2)});
        s.call(Fn::glEnd, {});
        s.call(Fn::glEndList, {});
      }
      s.call(Fn::glEnable, {W::u(GL_STENCIL_TEST)});
      s.call(Fn::glStencilFunc, {W::u(GL_ALWAYS), W::i(3), W::u(0xff)});
      s.call(Fn::glStencilOp, {W::u(GL_KEEP), W::u(GL_KEEP), W::u(GL_REPLACE)});
      s.call(Fn::glCallList, {W::u(5)});
      s.call(Fn::glDisable, {W::u(GL_STENCIL_TEST)});
    }
    read(w, h);
    s.w.frame_end(1, w, h);
  }
  s.w.close();
  return nread;
}

}  // namespace gltape::test
