// Synthetic traces for the conformance tests, written with TraceWriter.
//
// Each frame of the "scene" trace, on a 64x64 drawable with depth and stencil:
//   clear to (0.2, 0.4, 0.6); a red rectangle over the centre (pixel-aligned,
//   z = 0 so window z 0.5, stencil 1); a green triangle in the top right
//   corner (edges that implementations may rasterize a pixel apart; constant z,
//   since a depth slope shows interpolation differences, see the report); a blue
//   rectangle in the bottom left corner. Nothing drawn after the red
//   rectangle covers the centre, so a perturbation there stays visible.
// write_scene_trace records where each frame's calls are (SceneCalls).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "gltape/api_model.h"
#include "gltape/trace_writer.h"

namespace gltape::test {

struct TArg {
  enum Kind { U, I, F, D } k;
  double v;
};
inline TArg tu(uint64_t v) { return {TArg::U, static_cast<double>(v)}; }
inline TArg ti(int64_t v) { return {TArg::I, static_cast<double>(v)}; }
inline TArg tf(double v) { return {TArg::F, v}; }
inline TArg td(double v) { return {TArg::D, v}; }

inline void put_call(trace::TraceWriter& w, api::Fn fn, std::initializer_list<TArg> args) {
  w.begin_call(api::function(fn));
  for (const TArg& a : args) {
    switch (a.k) {
      case TArg::U: w.arg_uint(static_cast<uint64_t>(a.v)); break;
      case TArg::I: w.arg_sint(static_cast<int64_t>(a.v)); break;
      case TArg::F: w.arg_f32(static_cast<float>(a.v)); break;
      case TArg::D: w.arg_f64(a.v); break;
    }
  }
  w.end_call();
}

struct SceneOptions {
  int frames = 3;
  std::string program = "conformance-scene";
  bool triangle = true;           // off: every edge pixel-aligned, the image exactly predictable
  bool snapshots = false;         // record the predicted image as each frame's snapshot
  int wrong_snapshot_frame = -1;  // this frame's snapshot gets one stencil value off
  bool clear_every_frame = true;  // off: only frame 0 clears, what is drawn stays
  bool sloped_triangle = false;   // the triangle's z varies (0.2, -0.3, 0.1): depth interpolation
  bool sample_mask = false;       // each frame calls glSampleMaski(0, ~0) (ARB_texture_multisample, which soft lacks)
  bool stray_pop =
      false;  // each frame pops the modelview stack at depth 0 before the red rectangle (the program's own GL_STACK_UNDERFLOW)
};

struct SceneCalls {
  std::vector<uint64_t> red_rect;  // call number of each frame's red glRectf
  std::vector<uint64_t> blue_rect;
  std::vector<uint64_t> triangle_end;  // the glEnd of each frame's triangle (when drawn)
  std::vector<uint64_t> clear;
  uint64_t calls = 0;
};

constexpr uint32_t kSceneSize = 64;

// The frame the scene draws when triangle is off, as a snapshot would hold it.
inline void predicted_scene(std::vector<uint8_t>* rgba, std::vector<float>* depth, std::vector<uint8_t>* stencil) {
  const uint32_t n = kSceneSize;
  rgba->assign(size_t(n) * n * 4, 0);
  depth->assign(size_t(n) * n, 1.0f);
  stencil->assign(size_t(n) * n, 0);
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x) {
      size_t i = size_t(y) * n + x;
      uint8_t* p = &(*rgba)[i * 4];
      p[0] = 51;
      p[1] = 102;
      p[2] = 153;
      p[3] = 255;
      // Red: NDC -0.5..0.5 covers pixel centres 16.5..47.5.
      if (x >= 16 && x < 48 && y >= 16 && y < 48) {
        p[0] = 255;
        p[1] = 0;
        p[2] = 0;
        (*depth)[i] = 0.5f;
        (*stencil)[i] = 1;
      }
      // Blue: NDC -0.9..-0.6 is window 3.2..12.8: centres 3.5..12.5.
      if (x >= 3 && x < 13 && y >= 3 && y < 13) {
        p[0] = 0;
        p[1] = 0;
        p[2] = 255;
        (*depth)[i] = 0.5f;
        (*stencil)[i] = 1;
      }
    }
}

inline bool write_scene_trace(const std::string& path, const SceneOptions& opt, SceneCalls* calls = nullptr) {
  using api::Fn;
  trace::TraceWriter w;
  trace::Header h;
  h.set("program", opt.program);
  h.set("creator", "tests/conformance");
  trace::WriterOptions wo;
  wo.background = false;
  std::string err;
  if (!w.open(path, h, wo, &err)) return false;
  trace::FramebufferConfig cfg;
  cfg.depth = 24;
  cfg.stencil = 8;
  w.context(1, 0, cfg);
  w.make_current(1, 100, kSceneSize, kSceneSize);
  SceneCalls sc;
  std::vector<uint8_t> rgba, stencil;
  std::vector<float> depth;
  predicted_scene(&rgba, &depth, &stencil);
  for (int f = 0; f < opt.frames; ++f) {
    put_call(w, Fn::glViewport, {ti(0), ti(0), ti(kSceneSize), ti(kSceneSize)});
    put_call(w, Fn::glClearColor, {tf(0.2), tf(0.4), tf(0.6), tf(1.0)});
    put_call(w, Fn::glClearDepth, {td(1.0)});
    put_call(w, Fn::glClearStencil, {ti(0)});
    if (opt.sample_mask) put_call(w, Fn::glSampleMaski, {tu(0), tu(0xFFFFFFFFu)});
    sc.clear.push_back(w.calls());
    if (f == 0 || opt.clear_every_frame)
      put_call(w, Fn::glClear, {tu(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)});
    put_call(w, Fn::glMatrixMode, {tu(GL_PROJECTION)});
    put_call(w, Fn::glLoadIdentity, {});
    put_call(w, Fn::glMatrixMode, {tu(GL_MODELVIEW)});
    put_call(w, Fn::glLoadIdentity, {});
    put_call(w, Fn::glEnable, {tu(GL_DEPTH_TEST)});
    put_call(w, Fn::glEnable, {tu(GL_STENCIL_TEST)});
    put_call(w, Fn::glStencilFunc, {tu(GL_ALWAYS), ti(1), tu(0xff)});
    put_call(w, Fn::glStencilOp, {tu(GL_KEEP), tu(GL_KEEP), tu(GL_REPLACE)});
    put_call(w, Fn::glColor3f, {tf(1), tf(0), tf(0)});
    if (opt.stray_pop) put_call(w, Fn::glPopMatrix, {});
    sc.red_rect.push_back(w.calls());
    put_call(w, Fn::glRectf, {tf(-0.5), tf(-0.5), tf(0.5), tf(0.5)});
    if (opt.triangle) {
      put_call(w, Fn::glBegin, {tu(GL_TRIANGLES)});
      put_call(w, Fn::glColor3f, {tf(0), tf(1), tf(0)});
      put_call(w, Fn::glVertex3f, {tf(0.55 + 0.01 * f), tf(0.6), tf(0.2)});
      put_call(w, Fn::glVertex3f, {tf(0.95), tf(0.57), tf(opt.sloped_triangle ? -0.3 : 0.2)});
      put_call(w, Fn::glVertex3f, {tf(0.8), tf(0.93), tf(opt.sloped_triangle ? 0.1 : 0.2)});
      sc.triangle_end.push_back(w.calls());
      put_call(w, Fn::glEnd, {});
    }
    put_call(w, Fn::glColor3f, {tf(0), tf(0), tf(1)});
    sc.blue_rect.push_back(w.calls());
    put_call(w, Fn::glRectf, {tf(-0.9), tf(-0.9), tf(-0.6), tf(-0.6)});
    put_call(w, Fn::glFlush, {});
    if (opt.snapshots) {
      std::vector<uint8_t> s = stencil;
      if (f == opt.wrong_snapshot_frame) s[size_t(30) * kSceneSize + 30] = 2;
      w.snapshot(kSceneSize, kSceneSize, rgba.data(), depth.data(), s.data());
    }
    w.frame_end(1, kSceneSize, kSceneSize);
  }
  sc.calls = w.calls();
  if (calls) *calls = sc;
  return w.close(&err);
}

}  // namespace gltape::test
