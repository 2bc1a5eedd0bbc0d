// Writes synthetic traces for the viewer's tests and seek benchmark.
//
//   view_make_trace OUT.gltape PROGRAM FRAMES TRIANGLES_PER_FRAME
//
// PROGRAM becomes the header's program field (the escaping test gives it
// markup). Each frame, on a 128x128 drawable with depth and stencil: a
// viewport, a clear, depth and stencil tests on, then TRIANGLES_PER_FRAME
// small coloured triangles (glBegin, 3 x glColor3f + glVertex3f, glEnd: 8
// calls each) across the drawable, then a frame end.
#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "gltape/api_model.h"
#include "gltape/trace_writer.h"

namespace {

using gltape::api::Fn;

void call_u(gltape::trace::TraceWriter& w, Fn fn, std::initializer_list<uint64_t> args) {
  w.begin_call(gltape::api::function(fn));
  for (uint64_t a : args) w.arg_uint(a);
  w.end_call();
}
void call_i(gltape::trace::TraceWriter& w, Fn fn, std::initializer_list<int64_t> args) {
  w.begin_call(gltape::api::function(fn));
  for (int64_t a : args) w.arg_sint(a);
  w.end_call();
}
void call_f(gltape::trace::TraceWriter& w, Fn fn, std::initializer_list<float> args) {
  w.begin_call(gltape::api::function(fn));
  for (float a : args) w.arg_f32(a);
  w.end_call();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: view_make_trace OUT.gltape PROGRAM FRAMES TRIANGLES_PER_FRAME\n");
    return 2;
  }
  const int frames = std::atoi(argv[3]);
  const long triangles = std::atol(argv[4]);
  const uint32_t size = 128;
  gltape::trace::TraceWriter w;
  gltape::trace::Header h;
  h.set("program", argv[2]);
  h.set("creator", "tests/viewer/view_make_trace");
  gltape::trace::WriterOptions wo;
  std::string err;
  if (!w.open(argv[1], h, wo, &err)) {
    std::fprintf(stderr, "view_make_trace: %s\n", err.c_str());
    return 1;
  }
  gltape::trace::FramebufferConfig cfg;
  w.context(1, 0, cfg);
  w.make_current(1, 100, size, size);
  for (int f = 0; f < frames; ++f) {
    call_i(w, Fn::glViewport, {0, 0, size, size});
    call_f(w, Fn::glClearColor, {0.1f, 0.1f * static_cast<float>(f % 8), 0.3f, 1.0f});
    call_u(w, Fn::glClear, {GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT});
    call_u(w, Fn::glEnable, {GL_DEPTH_TEST});
    call_u(w, Fn::glEnable, {GL_STENCIL_TEST});
    call_u(w, Fn::glStencilOp, {GL_KEEP, GL_KEEP, GL_INCR});
    for (long t = 0; t < triangles; ++t) {
      // A 4-pixel triangle on a 32x32 grid, its depth and colour from its number.
      float x = -1.0f + 2.0f * static_cast<float>(t % 32) / 32.0f;
      float y = -1.0f + 2.0f * static_cast<float>((t / 32) % 32) / 32.0f;
      float z = static_cast<float>(t % 97) / 97.0f - 0.5f;
      float c = static_cast<float>(t % 11) / 10.0f;
      call_u(w, Fn::glBegin, {GL_TRIANGLES});
      call_f(w, Fn::glColor3f, {c, 1.0f - c, 0.5f});
      call_f(w, Fn::glVertex3f, {x, y, z});
      call_f(w, Fn::glColor3f, {1.0f - c, c, 0.2f});
      call_f(w, Fn::glVertex3f, {x + 0.05f, y, z});
      call_f(w, Fn::glColor3f, {0.5f, c, 1.0f - c});
      call_f(w, Fn::glVertex3f, {x, y + 0.05f, z});
      call_u(w, Fn::glEnd, {});
    }
    w.frame_end(1, size, size);
  }
  if (!w.close(&err)) {
    std::fprintf(stderr, "view_make_trace: %s\n", err.c_str());
    return 1;
  }
  return 0;
}
