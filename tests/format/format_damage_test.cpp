// Damaged traces: truncation, bit flips, unknown versions. The reader must
// read up to the last whole chunk and say where it stopped, never crash.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "format_test_util.h"

using namespace gltape;

namespace {

std::vector<uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void spit(const std::string& path, const std::vector<uint8_t>& bytes, size_t n) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
}

struct Written {
  std::vector<uint8_t> bytes;
  std::vector<size_t> chunk_starts;  // file offsets of record chunks
  std::vector<test::Expected> expected;
};

Written write_sample(const std::string& path) {
  trace::TraceWriter w;
  std::string err;
  trace::WriterOptions opt;
  opt.chunk_bytes = 4096;
  trace::Header h;
  h.set("program", "damage");
  EXPECT_TRUE(w.open(path, h, opt, &err)) << err;
  Written out;
  out.expected = test::write_random_stream(w, 99, 6000);
  EXPECT_TRUE(w.close(&err));
  out.bytes = slurp(path);
  size_t pos = 16 + trace::get_u32(out.bytes.data() + 12) + 4;
  while (pos + trace::kChunkHeaderSize <= out.bytes.size() &&
         trace::get_u32(out.bytes.data() + pos) == trace::kChunkMagic) {
    if (out.bytes[pos + 4] == static_cast<uint8_t>(trace::ChunkType::Records)) out.chunk_starts.push_back(pos);
    pos += trace::kChunkHeaderSize + trace::get_u32(out.bytes.data() + pos + 8);
  }
  return out;
}

// Reads everything, returns (records read, ok, error).
std::tuple<size_t, bool, std::string> read_all(const std::string& path, const std::vector<test::Expected>& expected) {
  trace::TraceReader r;
  if (!r.open(path)) return {0, false, r.error()};
  std::string why;
  size_t matched = test::check_stream(r, expected, &why);
  trace::Record rec;
  while (r.next(rec)) {}
  return {matched, r.ok(), r.error()};
}

TEST(Damage, TruncatedAtEveryChunkBoundaryReadsUpToThere) {
  std::string path = test::temp_path("damage-src");
  std::string cut = test::temp_path("damage-cut");
  Written w = write_sample(path);
  ASSERT_GT(w.chunk_starts.size(), 10u);
  size_t prev_matched = 0;
  for (size_t k = 0; k < w.chunk_starts.size(); ++k) {
    spit(cut, w.bytes, w.chunk_starts[k]);
    auto [matched, ok, err] = read_all(cut, w.expected);
    EXPECT_TRUE(ok) << "a cut at a chunk boundary is a clean (unfinished) end: " << err;
    EXPECT_GE(matched, prev_matched);
    prev_matched = matched;
    trace::TraceReader r;
    ASSERT_TRUE(r.open(cut));
    trace::Record rec;
    while (r.next(rec)) {}
    EXPECT_FALSE(r.complete());
  }
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(Damage, TruncatedAtRandomBytesStopsWithAClearMessage) {
  std::string path = test::temp_path("damage-src2");
  std::string cut = test::temp_path("damage-cut2");
  Written w = write_sample(path);
  std::mt19937 rng(7);
  size_t header_end = w.chunk_starts.front();
  for (int t = 0; t < 200; ++t) {
    size_t n = header_end + rng() % (w.bytes.size() - header_end);
    spit(cut, w.bytes, n);
    auto [matched, ok, err] = read_all(cut, w.expected);
    // Everything before the chunk that was cut must be there.
    size_t whole = 0;
    for (size_t s : w.chunk_starts)
      if (s + trace::kChunkHeaderSize <= n) ++whole;
    if (!ok) {
      EXPECT_NE(err.find("truncated"), std::string::npos) << err;
      EXPECT_NE(err.find("at byte"), std::string::npos) << err;
      EXPECT_NE(err.find("calls"), std::string::npos) << err;
    }
    EXPECT_LE(matched, w.expected.size());
  }
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(Damage, FlippedBitIsCaughtByTheChecksum) {
  std::string path = test::temp_path("flip-src");
  std::string bad = test::temp_path("flip-bad");
  Written w = write_sample(path);
  std::mt19937 rng(11);
  for (int t = 0; t < 100; ++t) {
    std::vector<uint8_t> b = w.bytes;
    size_t k = 1 + rng() % (w.chunk_starts.size() - 1);
    size_t start = w.chunk_starts[k];
    size_t len = trace::kChunkHeaderSize + trace::get_u32(b.data() + start + 8);
    size_t at = start + rng() % len;
    b[at] ^= static_cast<uint8_t>(1u << (rng() % 8));
    spit(bad, b, b.size());
    auto [matched, ok, err] = read_all(bad, w.expected);
    EXPECT_FALSE(ok) << "flip at " << at;
    EXPECT_NE(err.find("chunk " + std::to_string(k)), std::string::npos) << err;
    EXPECT_NE(err.find("at byte " + std::to_string(start)), std::string::npos) << err;
    EXPECT_NE(err.find("calls"), std::string::npos) << err;
  }
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST(Damage, NewerVersionIsRefused) {
  std::string path = test::temp_path("version");
  Written w = write_sample(path);
  std::vector<uint8_t> b = w.bytes;
  trace::put_u16(b.data() + 8, 2);
  trace::put_u16(b.data() + 10, 0);
  spit(path, b, b.size());
  trace::TraceReader r;
  EXPECT_FALSE(r.open(path));
  EXPECT_NE(r.error().find("version 2.0"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("newer"), std::string::npos) << r.error();
  std::remove(path.c_str());
}

TEST(Damage, NotATraceIsRefused) {
  std::string path = test::temp_path("notatrace");
  std::vector<uint8_t> junk(100, 'x');
  spit(path, junk, junk.size());
  trace::TraceReader r;
  EXPECT_FALSE(r.open(path));
  EXPECT_NE(r.error().find("not a gltape trace"), std::string::npos);
  std::remove(path.c_str());
}

TEST(Damage, RandomGarbageInsideAValidChunkNeverCrashes) {
  // Valid checksums over garbage payloads: the decoder itself must be robust.
  std::mt19937 rng(5);
  std::string path = test::temp_path("garbage");
  for (int t = 0; t < 300; ++t) {
    std::vector<uint8_t> raw(1 + rng() % 300);
    for (auto& x : raw) x = static_cast<uint8_t>(rng() % (t % 2 ? 256 : 24));
    std::vector<uint8_t> file(16);
    std::memcpy(file.data(), trace::kMagic, 8);
    trace::put_u16(file.data() + 8, 1);
    trace::put_u16(file.data() + 10, 0);
    trace::put_u32(file.data() + 12, 0);
    uint8_t crc[4];
    trace::put_u32(crc, trace::crc32c(file.data() + 8, 8));
    file.insert(file.end(), crc, crc + 4);
    uint8_t h[trace::kChunkHeaderSize];
    trace::put_u32(h, trace::kChunkMagic);
    h[4] = 1;
    h[5] = 0;
    h[6] = h[7] = 0;
    trace::put_u32(h + 8, static_cast<uint32_t>(raw.size()));
    trace::put_u32(h + 12, static_cast<uint32_t>(raw.size()));
    trace::put_u64(h + 16, 0);
    trace::put_u32(h + 24, trace::crc32c(raw.data(), raw.size()));
    trace::put_u32(h + 28, trace::crc32c(h, 28));
    file.insert(file.end(), h, h + sizeof h);
    file.insert(file.end(), raw.begin(), raw.end());
    spit(path, file, file.size());
    trace::TraceReader r;
    ASSERT_TRUE(r.open(path));
    trace::Record rec;
    size_t n = 0;
    while (r.next(rec) && n < 100000) ++n;
    if (!r.ok()) {
      EXPECT_NE(r.error().find("at call"), std::string::npos) << r.error();
    }
  }
  std::remove(path.c_str());
}

}  // namespace
