// Property tests: random call streams written and read back identically.
#include <gtest/gtest.h>

#include <cstdio>

#include "format_test_util.h"

using namespace gltape;

namespace {

trace::Header test_header() {
  trace::Header h;
  h.set("creator", "gltape tests");
  h.set("program", "random <stream>");
  h.set("command_line", "random --seed");
  return h;
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<uint32_t, bool, size_t>> {};

TEST_P(RoundTrip, RandomStreamReadsBackIdentically) {
  auto [seed, background, chunk] = GetParam();
  std::string path = test::temp_path("roundtrip-" + std::to_string(seed));
  trace::TraceWriter w;
  std::string err;
  trace::WriterOptions opt;
  opt.background = background;
  opt.chunk_bytes = chunk;
  ASSERT_TRUE(w.open(path, test_header(), opt, &err)) << err;
  auto expected = test::write_random_stream(w, seed, 20000);
  ASSERT_TRUE(w.close(&err)) << err;

  trace::TraceReader r;
  ASSERT_TRUE(r.open(path)) << r.error();
  EXPECT_EQ(*r.header().get("program"), "random <stream>");
  std::string why;
  EXPECT_EQ(test::check_stream(r, expected, &why), expected.size()) << why;
  trace::Record rec;
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.complete());
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Seeds, RoundTrip,
                         ::testing::Combine(::testing::Values(1u, 2u, 3u), ::testing::Bool(),
                                            ::testing::Values(size_t{4096}, size_t{1} << 20)));

TEST(RoundTrip, RepeatedBlobIsStoredOnce) {
  std::string path = test::temp_path("blobs");
  std::vector<uint8_t> texture(256 * 256 * 4, 7);
  for (size_t i = 0; i < texture.size(); ++i) texture[i] = static_cast<uint8_t>(i * 31 + (i >> 9));
  const auto& fn = api::function(api::Fn::glTexImage2D);
  uint64_t once = 0;
  for (int copies : {1, 10}) {
    trace::TraceWriter w;
    std::string err;
    ASSERT_TRUE(w.open(path, test_header(), {}, &err)) << err;
    for (int c = 0; c < copies; ++c) {
      w.begin_call(fn);
      for (int a = 0; a < 8; ++a) w.arg_uint(1);
      w.arg_blob(texture.data(), texture.size());
      w.end_call();
    }
    ASSERT_TRUE(w.close(&err));
    trace::TraceReader r;
    ASSERT_TRUE(r.open(path));
    trace::Record rec;
    int calls = 0;
    while (r.next(rec)) {
      ASSERT_EQ(rec.call.args[8].size, texture.size());
      EXPECT_EQ(0, memcmp(rec.call.args[8].data, texture.data(), texture.size()));
      ++calls;
    }
    EXPECT_EQ(calls, copies);
    if (copies == 1) once = r.file_size();
    else EXPECT_LT(r.file_size(), once + 200) << "ten uploads of one texture must cost about one";
  }
  std::remove(path.c_str());
}

TEST(RoundTrip, EvictedBlobsAreReReadFromTheirChunk) {
  std::string path = test::temp_path("evict");
  trace::TraceWriter w;
  std::string err;
  trace::WriterOptions opt;
  opt.chunk_bytes = 8192;
  ASSERT_TRUE(w.open(path, test_header(), opt, &err));
  const auto& fn = api::function(api::Fn::glBufferData);
  std::vector<std::vector<uint8_t>> datas;
  for (int i = 0; i < 40; ++i) {
    datas.emplace_back(100000, static_cast<uint8_t>(i));
    datas.back()[i] = 0xff;
  }
  for (int pass = 0; pass < 2; ++pass)
    for (auto& d : datas) {
      w.begin_call(fn);
      w.arg_uint(0x8892);
      w.arg_sint(static_cast<int64_t>(d.size()));
      w.arg_blob(d.data(), d.size());
      w.arg_uint(0x88e4);
      w.end_call();
    }
  ASSERT_TRUE(w.close(&err));
  trace::ReaderOptions ro;
  ro.blob_cache_bytes = 300000;  // holds 3 of the 40 blobs
  trace::TraceReader r;
  ASSERT_TRUE(r.open(path, ro));
  trace::Record rec;
  size_t i = 0;
  while (r.next(rec)) {
    const auto& want = datas[i % datas.size()];
    ASSERT_EQ(rec.call.args[2].size, want.size()) << i;
    EXPECT_EQ(0, memcmp(rec.call.args[2].data, want.data(), want.size())) << i;
    ++i;
  }
  EXPECT_EQ(i, 80u);
  EXPECT_TRUE(r.ok()) << r.error();
  std::remove(path.c_str());
}

TEST(RoundTrip, EventsRoundTrip) {
  std::string path = test::temp_path("events");
  trace::TraceWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, test_header(), {}, &err));
  trace::FramebufferConfig cfg;
  cfg.accum_red = 16;
  cfg.double_buffered = false;
  w.context(5, 0, cfg);
  w.make_current(5, 0x1234, 300, 200);
  std::vector<uint8_t> rgba(4 * 6, 9);
  std::vector<float> depth(6, 0.5f);
  std::vector<uint8_t> stencil(6, 1);
  w.snapshot(3, 2, rgba.data(), depth.data(), stencil.data());
  w.untraced("glFooEXT");
  w.note("hello");
  w.frame_end(5, 300, 200);
  w.context_destroy(5);
  ASSERT_TRUE(w.close(&err));
  trace::TraceReader r;
  ASSERT_TRUE(r.open(path));
  trace::Record rec;
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::Context);
  EXPECT_EQ(rec.ctx, 5u);
  EXPECT_EQ(rec.config.accum_red, 16u);
  EXPECT_FALSE(rec.config.double_buffered);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::MakeCurrent);
  EXPECT_EQ(rec.width, 300u);
  EXPECT_EQ(rec.drawable, 0x1234u);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::Snapshot);
  EXPECT_EQ(rec.depth.size, 24u);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.text, "glFooEXT");
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.text, "hello");
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::FrameEnd);
  EXPECT_EQ(rec.frame, 0u);
  ASSERT_TRUE(r.next(rec));
  EXPECT_EQ(rec.type, trace::RecordType::ContextDestroy);
  EXPECT_FALSE(r.next(rec));
  EXPECT_TRUE(r.complete());
  std::remove(path.c_str());
}

}  // namespace
