// Large data: whatever the writer writes, the reader reads. No chunk's raw
// size may exceed the reader's limit (format/SPEC.md, "Large data"): blobs
// over the limit go in blob parts, huge inline arrays become blobs, huge
// strings are cut. The limits are injected small so most of these run fast;
// LargeData.BlobOver256MiB is the real thing (a few seconds).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>

#include "format_test_util.h"

using namespace gltape;

namespace {

constexpr size_t kLimit = 64u << 10;  // injected chunk limit (the smallest the writer takes)

trace::Header header() {
  trace::Header h;
  h.set("program", "large");
  return h;
}

std::vector<uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct ChunkStats {
  size_t chunks = 0;
  size_t max_raw = 0, max_stored = 0;
};

// Walks the chunk headers of a written trace.
ChunkStats chunk_stats(const std::string& path) {
  std::vector<uint8_t> b = slurp(path);
  ChunkStats s;
  size_t pos = 16 + trace::get_u32(b.data() + 12) + 4;
  while (pos + trace::kChunkHeaderSize <= b.size() && trace::get_u32(b.data() + pos) == trace::kChunkMagic) {
    ++s.chunks;
    s.max_stored = std::max<size_t>(s.max_stored, trace::get_u32(b.data() + pos + 8));
    s.max_raw = std::max<size_t>(s.max_raw, trace::get_u32(b.data() + pos + 12));
    pos += trace::kChunkHeaderSize + trace::get_u32(b.data() + pos + 8);
  }
  EXPECT_EQ(pos + 16, b.size()) << "chunks, then the trailer";
  return s;
}

std::vector<uint8_t> pattern(size_t n, uint32_t seed) {
  std::vector<uint8_t> v(n);
  uint32_t x = seed * 2654435761u + 1;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1103515245u + 12345u;
    v[i] = static_cast<uint8_t>(x >> 24);
  }
  return v;
}

trace::WriterOptions small_limits() {
  trace::WriterOptions o;
  o.max_chunk_raw = kLimit;
  o.blob_part_bytes = 4096;
  return o;
}

trace::ReaderOptions small_reader(size_t cache) {
  trace::ReaderOptions o;
  o.max_chunk_bytes = kLimit;  // the writer's limit is the reader's
  o.blob_cache_bytes = cache;
  return o;
}

void buffer_data(trace::TraceWriter& w, const std::vector<uint8_t>& d) {
  w.begin_call(api::function(api::Fn::glBufferData));
  w.arg_uint(0x8892);
  w.arg_sint(static_cast<int64_t>(d.size()));
  w.arg_blob(d.data(), d.size());
  w.arg_uint(0x88e4);
  w.end_call();
}

bool same(const trace::Value& v, const std::vector<uint8_t>& want) {
  return v.tag == trace::Value::Tag::Data && v.size == want.size() && v.data &&
         std::memcmp(v.data, want.data(), want.size()) == 0;
}

TEST(LargeData, BlobOverTheChunkLimitIsWrittenInPartsAndReadBack) {
  std::string path = test::temp_path("large-parts");
  auto big = pattern(1u << 20, 1);      // 16 times the chunk limit
  auto other = pattern(kLimit * 3, 2);  // evicts big from a small cache
  auto small = pattern(3000, 3);
  trace::TraceWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, header(), small_limits(), &err)) << err;
  buffer_data(w, small);
  buffer_data(w, big);
  w.frame_end(1, 64, 64);
  buffer_data(w, other);
  buffer_data(w, big);  // the same content: the same blob, assembled again
  buffer_data(w, small);
  ASSERT_TRUE(w.close(&err)) << err;

  ChunkStats s = chunk_stats(path);
  EXPECT_LE(s.max_raw, kLimit);
  EXPECT_LE(s.max_stored, kLimit);
  EXPECT_GT(s.chunks, (big.size() + other.size()) / kLimit);

  for (size_t cache : {size_t{100000}, size_t{4u << 20}}) {  // the blob larger than the cache, and not
    trace::TraceReader r;
    ASSERT_TRUE(r.open(path, small_reader(cache))) << r.error();
    EXPECT_EQ(r.version_major(), 1);
    EXPECT_EQ(r.version_minor(), 1);
    const std::vector<uint8_t>* want[] = {&small, &big, nullptr, &other, &big, &small};
    trace::Record rec;
    size_t i = 0;
    while (r.next(rec)) {
      ASSERT_LT(i, std::size(want));
      if (!want[i]) {
        EXPECT_EQ(rec.type, trace::RecordType::FrameEnd);
      } else {
        ASSERT_EQ(rec.type, trace::RecordType::Call) << i;
        EXPECT_EQ(rec.call.args[1].i, static_cast<int64_t>(want[i]->size()));
        EXPECT_TRUE(same(rec.call.args[2], *want[i])) << "record " << i << ", cache " << cache;
      }
      ++i;
    }
    EXPECT_EQ(i, std::size(want));
    EXPECT_TRUE(r.ok()) << r.error();
    EXPECT_TRUE(r.complete());
    EXPECT_EQ(r.calls_read(), 5u);
  }
  std::remove(path.c_str());
}

TEST(LargeData, HugeInlineArrayAndStringStillFitAChunk) {
  std::string path = test::temp_path("large-inline");
  auto pixels = pattern(600000, 4);
  std::string name(300000, 'x');
  trace::TraceWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, header(), small_limits(), &err)) << err;
  // One call whose inline data is huge (arg_inline is for small arrays,
  // but a caller may pass anything).
  w.begin_call(api::function(api::Fn::glTexImage2D));
  for (int a = 0; a < 8; ++a) w.arg_uint(1);
  w.arg_inline(pixels.data(), pixels.size());
  w.end_call();
  // Strings cannot be split: they are cut to the limit / 64.
  w.untraced(name.c_str());
  w.note(name);
  ASSERT_TRUE(w.close(&err)) << err;
  EXPECT_LE(chunk_stats(path).max_raw, kLimit);

  trace::TraceReader r;
  ASSERT_TRUE(r.open(path, small_reader(1u << 20))) << r.error();
  trace::Record rec;
  ASSERT_TRUE(r.next(rec));
  ASSERT_EQ(rec.type, trace::RecordType::Call);
  EXPECT_TRUE(same(rec.call.args[8], pixels));
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::Untraced);
  EXPECT_EQ(rec.text, name.substr(0, kLimit / 64));
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::Note);
  EXPECT_EQ(rec.text.size(), kLimit / 64);
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
}

// Several blobs of one record that do not fit one chunk together; events
// with no call between them.
TEST(LargeData, ManyBlobsOfOneRecordAndLongRunsOfEventsStayUnderTheLimit) {
  std::string path = test::temp_path("large-snapshot");
  const uint32_t side = 96;  // colour and depth 36 KiB each, stencil 9 KiB
  auto rgba = pattern(side * side * 4, 5);
  auto depth_bytes = pattern(side * side * 4, 6);
  auto stencil = pattern(side * side, 7);
  std::vector<float> depth(side * side);
  std::memcpy(depth.data(), depth_bytes.data(), depth_bytes.size());
  trace::WriterOptions o = small_limits();
  o.blob_part_bytes = kLimit / 4;  // the arrays go whole: the chunk is split between them
  trace::TraceWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, header(), o, &err)) << err;
  for (int i = 0; i < 3; ++i) w.snapshot(side, side, rgba.data(), depth.data(), stencil.data());
  for (uint32_t i = 0; i < 20000; ++i) w.thread(i % 7);
  ASSERT_TRUE(w.close(&err)) << err;
  EXPECT_LE(chunk_stats(path).max_raw, kLimit);

  // A cache that holds one array at a time: the second and third
  // snapshots' arrays are read again from their chunks, and each must stay
  // valid while the next is read.
  trace::TraceReader r;
  ASSERT_TRUE(r.open(path, small_reader(40000))) << r.error();
  trace::Record rec;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(r.next(rec)) << r.error();
    ASSERT_EQ(rec.type, trace::RecordType::Snapshot);
    EXPECT_TRUE(same(rec.data, rgba)) << i;
    EXPECT_TRUE(same(rec.depth, depth_bytes)) << i;
    EXPECT_TRUE(same(rec.stencil, stencil)) << i;
  }
  size_t threads = 0;
  while (r.next(rec)) threads += rec.type == trace::RecordType::Thread;
  EXPECT_EQ(threads, 20000u);
  EXPECT_TRUE(r.ok()) << r.error();
}

// Two blobs in parts named by one record, neither in the cache any more.
TEST(LargeData, TwoBlobsInPartsOfOneRecordAreBothValid) {
  std::string path = test::temp_path("large-two");
  const uint32_t side = 256;  // 256 KiB colour, 256 KiB depth, 64 KiB stencil: all in parts
  auto rgba = pattern(side * side * 4, 8);
  auto depth_bytes = pattern(side * side * 4, 9);
  auto stencil = pattern(side * side, 10);
  std::vector<float> depth(side * side);
  std::memcpy(depth.data(), depth_bytes.data(), depth_bytes.size());
  trace::TraceWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, header(), small_limits(), &err)) << err;
  w.snapshot(side, side, rgba.data(), depth.data(), stencil.data());
  auto other = pattern(200000, 11);
  buffer_data(w, other);
  w.snapshot(side, side, rgba.data(), depth.data(), stencil.data());
  ASSERT_TRUE(w.close(&err)) << err;
  EXPECT_LE(chunk_stats(path).max_raw, kLimit);

  trace::TraceReader r;
  ASSERT_TRUE(r.open(path, small_reader(32768))) << r.error();
  trace::Record rec;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(r.next(rec)) << r.error();
    if (i == 1) {
      EXPECT_TRUE(same(rec.call.args[2], other));
      continue;
    }
    ASSERT_EQ(rec.type, trace::RecordType::Snapshot);
    EXPECT_TRUE(same(rec.data, rgba)) << i;
    EXPECT_TRUE(same(rec.depth, depth_bytes)) << i;
    EXPECT_TRUE(same(rec.stencil, stencil)) << i;
  }
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
}

// Random streams (every value kind, repeated blobs) under a small limit and
// small parts: most blobs go in parts.
TEST(LargeData, RandomStreamsWithSmallLimitsReadBackIdentically) {
  for (uint32_t seed : {11u, 12u}) {
    std::string path = test::temp_path("large-random-" + std::to_string(seed));
    trace::WriterOptions o = small_limits();
    o.blob_part_bytes = 1024;
    o.background = seed % 2 == 0;
    trace::TraceWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, header(), o, &err)) << err;
    auto expected = test::write_random_stream(w, seed, 8000);
    ASSERT_TRUE(w.close(&err)) << err;
    EXPECT_LE(chunk_stats(path).max_raw, kLimit);
    trace::TraceReader r;
    ASSERT_TRUE(r.open(path, small_reader(20000))) << r.error();
    std::string why;
    EXPECT_EQ(test::check_stream(r, expected, &why), expected.size()) << why;
    trace::Record rec;
    EXPECT_FALSE(r.next(rec));
    EXPECT_TRUE(r.ok()) << r.error();
    std::remove(path.c_str());
  }
}

// Parts must follow each other, in order, with nothing between them.
TEST(LargeData, DamagedBlobPartsAreReportedNotTrusted) {
  auto chunk_of = [](const std::vector<uint8_t>& raw) {
    std::vector<uint8_t> file(16);
    std::memcpy(file.data(), trace::kMagic, 8);
    trace::put_u16(file.data() + 8, 1);
    trace::put_u16(file.data() + 10, 1);
    trace::put_u32(file.data() + 12, 0);
    uint8_t crc[4];
    trace::put_u32(crc, trace::crc32c(file.data() + 8, 8));
    file.insert(file.end(), crc, crc + 4);
    uint8_t h[trace::kChunkHeaderSize] = {};
    trace::put_u32(h, trace::kChunkMagic);
    h[4] = 1;
    trace::put_u32(h + 8, static_cast<uint32_t>(raw.size()));
    trace::put_u32(h + 12, static_cast<uint32_t>(raw.size()));
    trace::put_u32(h + 24, trace::crc32c(raw.data(), raw.size()));
    trace::put_u32(h + 28, trace::crc32c(h, 28));
    file.insert(file.end(), h, h + sizeof h);
    file.insert(file.end(), raw.begin(), raw.end());
    return file;
  };
  auto part = [](std::vector<uint8_t>& raw, uint64_t id, uint64_t total, uint64_t offset, uint64_t n,
                 uint8_t fill = 0x5a) {
    uint8_t b[64];
    uint8_t* q = b;
    *q++ = trace::kOpBlobPart;
    for (uint64_t v : {id, total, offset, n}) q = trace::put_varint(q, v);
    raw.insert(raw.end(), b, q);
    raw.insert(raw.end(), n, fill);
  };
  auto note = [](std::vector<uint8_t>& raw) {
    raw.push_back(static_cast<uint8_t>(trace::Op::Note));
    raw.push_back(3);
    raw.push_back('h');
    raw.push_back('i');
  };
  struct Case {
    const char* what;
    std::vector<uint8_t> raw;
  };
  std::vector<Case> cases(5);
  cases[0].what = "a record between two parts";
  part(cases[0].raw, 1, 200, 0, 100);
  note(cases[0].raw);
  part(cases[0].raw, 1, 200, 100, 100);
  cases[1].what = "a part out of order";
  part(cases[1].raw, 1, 300, 0, 100);
  part(cases[1].raw, 1, 300, 200, 100);
  cases[2].what = "parts longer than the blob";
  part(cases[2].raw, 1, 150, 0, 100);
  part(cases[2].raw, 1, 150, 100, 100);
  cases[3].what = "a total no data backs (must not be allocated)";
  part(cases[3].raw, 1, uint64_t{1} << 60, 0, 100);
  note(cases[3].raw);
  cases[4].what = "another blob's part before the end";
  part(cases[4].raw, 1, 200, 0, 100);
  part(cases[4].raw, 2, 200, 0, 100);
  for (const Case& c : cases) {
    std::vector<uint8_t> file = chunk_of(c.raw);
    trace::TraceReader r;
    ASSERT_TRUE(r.open_memory(file.data(), file.size(), "parts")) << r.error();
    trace::Record rec;
    while (r.next(rec)) {}
    EXPECT_FALSE(r.ok()) << c.what;
    EXPECT_NE(r.error().find("blob part"), std::string::npos) << c.what << ": " << r.error();
  }
  // And the good case: eight blobs of two parts each, then a note. With no
  // cache the reader holds only a few of them; the others are assembled
  // again from their parts when asked for, and all stay valid together.
  std::vector<uint8_t> raw;
  for (uint8_t id = 1; id <= 8; ++id) {
    part(raw, id, 200u + id, 0, 100, id);
    part(raw, id, 200u + id, 100, 100u + id, id);
  }
  note(raw);
  std::vector<uint8_t> file = chunk_of(raw);
  trace::ReaderOptions no_cache;
  no_cache.blob_cache_bytes = 0;
  trace::TraceReader r;
  ASSERT_TRUE(r.open_memory(file.data(), file.size(), "parts", no_cache));
  trace::Record rec;
  ASSERT_TRUE(r.next(rec)) << r.error();
  EXPECT_EQ(rec.text, "hi");
  std::vector<std::span<const uint8_t>> blobs;
  for (uint8_t id = 1; id <= 8; ++id) blobs.push_back(r.blob(id));
  for (uint8_t id = 1; id <= 8; ++id) {
    const auto& b = blobs[id - 1];
    ASSERT_EQ(b.size(), 200u + id);
    EXPECT_EQ(std::count(b.begin(), b.end(), id), static_cast<std::ptrdiff_t>(b.size())) << int(id);
  }
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
}

// A 1.0 trace (no blob parts; what gltape wrote before 1.1) still reads.
TEST(LargeData, VersionOneZeroTracesStillRead) {
  std::string path = test::temp_path("large-v10");
  auto d = pattern(5000, 12);
  {
    trace::TraceWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, header(), {}, &err)) << err;
    buffer_data(w, d);
    ASSERT_TRUE(w.close(&err));
  }
  std::vector<uint8_t> b = slurp(path);
  uint32_t text = trace::get_u32(b.data() + 12);
  trace::put_u16(b.data() + 10, 0);
  trace::put_u32(b.data() + 16 + text, trace::crc32c(b.data() + 8, 8 + text));
  trace::TraceReader r;
  ASSERT_TRUE(r.open_memory(b.data(), b.size(), "v1.0")) << r.error();
  EXPECT_EQ(r.version_minor(), 0);
  trace::Record rec;
  ASSERT_TRUE(r.next(rec)) << r.error();
  EXPECT_TRUE(same(rec.call.args[2], d));
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.complete());
  std::remove(path.c_str());
}

// The real limit: a program uploading one buffer of more than 256 MiB
// (the 268436501-byte chunk that was refused), default writer and reader
// options.
TEST(LargeData, BlobOver256MiB) {
  std::string path = test::temp_path("large-real");
  const size_t n = trace::kMaxChunkRaw + (1u << 20);
  std::vector<uint8_t> big(n);
  for (size_t i = 0; i < n; i += 8) {  // compressible, but not trivially
    uint64_t v = (i >> 12) * 0x9e3779b97f4a7c15ull;
    std::memcpy(big.data() + i, &v, 8);
  }
  auto t0 = std::chrono::steady_clock::now();
  {
    trace::TraceWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, header(), {}, &err)) << err;
    w.begin_call(api::function(api::Fn::glBufferData));
    w.arg_uint(0x8892);
    w.arg_sint(static_cast<int64_t>(n));
    w.arg_array(big.data(), big.size());
    w.arg_uint(0x88e4);
    w.end_call();
    w.frame_end(1, 64, 64);
    ASSERT_TRUE(w.close(&err)) << err;
  }
  ChunkStats s = chunk_stats(path);
  EXPECT_LE(s.max_raw, trace::kMaxChunkRaw);
  EXPECT_LE(s.max_raw, size_t{17} << 20) << "parts of 16 MiB";
  trace::TraceReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  trace::Record rec;
  ASSERT_TRUE(r.next(rec)) << r.error();
  const trace::Value& v = rec.call.args[2];
  ASSERT_EQ(v.size, n);
  ASSERT_NE(v.data, nullptr);
  EXPECT_EQ(std::memcmp(v.data, big.data(), n), 0);
  ASSERT_TRUE(r.next(rec)) << r.error();
  EXPECT_EQ(rec.type, trace::RecordType::FrameEnd);
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.complete());
  std::remove(path.c_str());
  auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
  std::printf("a %zu-byte blob written and read back in %lld ms\n", n, static_cast<long long>(ms));
}

}  // namespace
