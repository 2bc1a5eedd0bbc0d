// Writer and reader throughput on synthetic immediate-mode streams.
//
//   build/bench/format/bench_format [calls]
//
// Prints ns per call for encoding on the calling thread (compression runs on
// the writer's background thread) and for the whole write including
// compression, decode rate in calls/s, and bytes per call, each against the
// targets of issue 2 (encode <= 15 ns/call, decode >= 50 M calls/s).
// Bytes per call against apitrace are measured on real programs by
// bench/capture (apitrace must trace the same program in the same run).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include "gltape/trace_reader.h"
#include "gltape/trace_writer.h"

using namespace gltape;
using Clock = std::chrono::steady_clock;

namespace {

struct Lcg {
  uint32_t s = 12345u;
  float next() {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) * (1.0f / 16777216.0f);
  }
};

// kind 0: random storm (values never repeat), kind 1: a mesh drawn again every
// frame (the same 30000 calls per frame), as a display-list-less gears would.
void emit(trace::TraceWriter& w, int kind, uint64_t calls) {
  const auto& color = api::function(api::Fn::glColor3f);
  const auto& normal = api::function(api::Fn::glNormal3f);
  const auto& vertex = api::function(api::Fn::glVertex3f);
  Lcg rng;
  const uint64_t per_frame = kind == 0 ? 200000 : 30000;
  for (uint64_t i = 0; i < calls; ++i) {
    uint64_t k = i % per_frame;
    if (kind == 1 && k == 0) rng = Lcg{};
    const api::Function& fn = (k % 3 == 0) ? color : (k % 3 == 1) ? normal : vertex;
    w.begin_call(fn);
    w.arg_f32(rng.next());
    w.arg_f32(rng.next());
    w.arg_f32(k % 3 == 1 ? 1.0f : rng.next());
    w.end_call();
    if (k == per_frame - 1) w.frame_end(1, 64, 64);
  }
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t calls = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 6000000;
  std::string path = "/tmp/gltape-bench-format-" + std::to_string(getpid()) + ".gltape";
  const char* names[] = {"random storm", "repeated mesh"};
  for (int kind = 0; kind < 2; ++kind) {
    trace::TraceWriter w;
    std::string err;
    trace::Header h;
    h.set("program", "bench_format");
    if (!w.open(path, h, {}, &err)) {
      std::fprintf(stderr, "bench_format: %s\n", err.c_str());
      return 1;
    }
    auto t0 = Clock::now();
    emit(w, kind, calls);
    auto t1 = Clock::now();
    w.close();
    auto t2 = Clock::now();
    trace::TraceReader r;
    if (!r.open(path)) {
      std::fprintf(stderr, "bench_format: %s\n", r.error().c_str());
      return 1;
    }
    trace::Record rec;
    uint64_t n = 0;
    auto t3 = Clock::now();
    while (r.next(rec)) n += rec.type == trace::RecordType::Call;
    auto t4 = Clock::now();
    double enc = std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(calls);
    double total = std::chrono::duration<double, std::nano>(t2 - t0).count() / static_cast<double>(calls);
    double dec = static_cast<double>(n) / std::chrono::duration<double>(t4 - t3).count();
    double bpc = static_cast<double>(r.file_size()) / static_cast<double>(calls);
    std::printf(
        "%-14s %llu calls: encode %.1f ns/call (target 15: ratio %.2f), with compression %.1f ns/call, "
        "decode %.1f M calls/s (target 50: ratio %.2f), %.2f bytes/call\n",
        names[kind], static_cast<unsigned long long>(calls), enc, 15.0 / enc, total, dec / 1e6, dec / 50e6, bpc);
    std::remove(path.c_str());
  }
  return 0;
}
