// Writes small, diverse traces to seed the fuzzers: make_seeds DIR
#include <cstdio>
#include <string>

#include "../tests/format/format_test_util.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_seeds DIR\n");
    return 2;
  }
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    std::string path = std::string(argv[1]) + "/seed-" + std::to_string(seed) + ".gltape";
    gltape::trace::TraceWriter w;
    gltape::trace::WriterOptions opt;
    opt.chunk_bytes = 4096;
    opt.zstd_level = seed % 2 ? 1 : -5;
    gltape::trace::Header h;
    h.set("program", "seed");
    std::string err;
    if (!w.open(path, h, opt, &err)) {
      std::fprintf(stderr, "make_seeds: %s\n", err.c_str());
      return 1;
    }
    gltape::test::write_random_stream(w, seed, 20 + seed * 30);
    w.close();
  }
  return 0;
}
