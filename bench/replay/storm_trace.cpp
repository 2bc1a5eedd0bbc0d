// bench-replay-storm-trace OUT [--frames N] [--calls-per-frame K]
//
// Writes the gltape trace of prog-storm (tests/programs/storm.c) call for
// call: the same GLUT window (64x64, double-buffered RGBA + depth), the same
// linear congruential values, GL_POINTS. Used by the replay benchmark when
// the capture shim cannot record prog-storm itself (gltape capture is then
// the better source; bench/replay/run.sh prefers it when it works).
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "gltape/api_model.h"
#include "gltape/trace_writer.h"

using gltape::api::Fn;

namespace {

uint32_t lcg_state = 12345u;
float next_random() {
  lcg_state = lcg_state * 1664525u + 1013904223u;
  return static_cast<float>(lcg_state >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT [--frames N] [--calls-per-frame K]\n", argv[0]);
    return 2;
  }
  int frames = 30, calls_per_frame = 200000;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--calls-per-frame")) calls_per_frame = std::atoi(argv[i + 1]);
  }
  gltape::trace::TraceWriter w;
  gltape::trace::Header h;
  h.set("program", "prog-storm (synthesized by bench-replay-storm-trace)");
  std::string err;
  if (!w.open(argv[1], h, {}, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  auto fn = [](Fn f) -> const gltape::api::Function& { return gltape::api::function(f); };
  gltape::trace::FramebufferConfig cfg;
  cfg.alpha = 8;
  cfg.depth = 24;
  cfg.stencil = 0;
  w.context(1, 0, cfg);
  w.make_current(1, 1, 64, 64);
  w.begin_call(fn(Fn::glEnable));
  w.arg_uint(GL_DEPTH_TEST);
  w.end_call();
  w.begin_call(fn(Fn::glViewport));
  w.arg_sint(0);
  w.arg_sint(0);
  w.arg_sint(64);
  w.arg_sint(64);
  w.end_call();
  for (int f = 0; f < frames; ++f) {
    w.begin_call(fn(Fn::glClear));
    w.arg_uint(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    w.end_call();
    int vertices = calls_per_frame / 3;
    w.begin_call(fn(Fn::glBegin));
    w.arg_uint(GL_POINTS);
    w.end_call();
    for (int i = 0; i < vertices; i++) {
      float r = next_random(), g = next_random(), b = next_random();
      w.begin_call(fn(Fn::glColor3f));
      w.arg_f32(r);
      w.arg_f32(g);
      w.arg_f32(b);
      w.end_call();
      float nx = next_random() * 2.0f - 1.0f, ny = next_random() * 2.0f - 1.0f;
      w.begin_call(fn(Fn::glNormal3f));
      w.arg_f32(nx);
      w.arg_f32(ny);
      w.arg_f32(1.0f);
      w.end_call();
      float x = next_random() * 2.0f - 1.0f, y = next_random() * 2.0f - 1.0f, z = next_random() * 2.0f - 1.0f;
      w.begin_call(fn(Fn::glVertex3f));
      w.arg_f32(x);
      w.arg_f32(y);
      w.arg_f32(z);
      w.end_call();
    }
    for (int i = 3 * vertices; i < calls_per_frame; i++) {
      float a = next_random(), b = next_random();
      if (i % 2 == 0) {
        float c = next_random();
        w.begin_call(fn(Fn::glColor3f));
        w.arg_f32(a);
        w.arg_f32(b);
        w.arg_f32(c);
        w.end_call();
      } else {
        w.begin_call(fn(Fn::glNormal3f));
        w.arg_f32(a);
        w.arg_f32(b);
        w.arg_f32(1.0f);
        w.end_call();
      }
    }
    w.begin_call(fn(Fn::glEnd));
    w.end_call();
    w.frame_end(1, 64, 64);
  }
  if (!w.close(&err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  return 0;
}
